//! FMI 2.0 Model Exchange on the packaged FMU (the same archive and binary as co-simulation),
//! loaded with libloading through the `fmi-importer` crate, which knows only the standard:
//! the ME day equals the CS day at the communication points (bit for bit: the same instance
//! core evaluates the same points), with inputs, with trial points an integrator discards, and
//! the Model Exchange misuse rules (state-vector sizes, time going back, the other interface's
//! functions and FMU states, NULL pointers).
//!
//! Run `cargo run --release -p fmu-build` first (scripts/test.sh does); a missing FMU fails.

use fmi_importer::run_model_exchange;
use fmi_importer::{Fmu, Instance, OutputReader, Sample, Status, packaged_fmu, run_fixed};
use omega_cable::fmi::cable::MODEL_IDENTIFIER;

fn load() -> Fmu {
    match Fmu::load(&packaged_fmu(MODEL_IDENTIFIER)) {
        Ok(f) => f,
        Err(e) => panic!("{e}"),
    }
}

fn ok<T>(r: fmi_importer::Result<T>) -> T {
    r.unwrap_or_else(|e| panic!("{e}"))
}

fn assert_same(a: &[Sample], b: &[Sample], names: &[String], what: &str) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x.time, y.time);
        for (k, (p, q)) in x.reals.iter().zip(&y.reals).enumerate() {
            assert!(
                p.to_bits() == q.to_bits() || (p - q).abs() <= 1e-12 * p.abs().max(q.abs()),
                "{what}: t = {}, {}: ME {q} vs CS {p}",
                x.time,
                names[k]
            );
        }
        assert_eq!(x.booleans, y.booleans, "{what}: t = {}", x.time);
    }
}

#[test]
fn model_exchange_day_equals_the_co_simulation_day() {
    let fmu = load();
    let reader = OutputReader::new(&fmu.md);
    let cs = ok(fmu.instantiate("cs"));
    ok(cs.initialize(0.0, Some(86400.0)));
    let a = ok(run_fixed(&cs, &reader, 0.0, 360.0, 240));
    let me = ok(fmu.instantiate_model_exchange("me"));
    ok(me.initialize_model_exchange(0.0, Some(86400.0)));
    let b = ok(run_model_exchange(&me, &reader, 0.0, 360.0, 240));
    assert_same(&a, &b, reader.real_names(), "default day");
    // the running criteria really ran (SPEC §8: 5.25 N largest step)
    let last = b.last().unwrap();
    assert!((last.real("maxTensionStep").unwrap() - 5.25).abs() < 0.01);
    assert!(last.real("winchEnergyDrawn").unwrap() > 3e5);
    ok(me.terminate());
}

/// Drive both interfaces with the same inputs at every point; ME also visits trial points
/// between them (set time, read outputs, never completed) like an integrator's rejected or
/// internal evaluations, which must leave no trace.
#[test]
fn inputs_and_discarded_trial_points_give_the_co_simulation_results() {
    let fmu = load();
    let reader = OutputReader::new(&fmu.md);
    let names = [
        "externalForce[2]",
        "externalTorque[3]",
        "cableTemperature[4]",
    ];
    let input = |t: f64| {
        [
            0.01 * (t / 7200.0).sin(),
            0.3 * (t / 5000.0).cos(),
            290.0 + 5.0 * (t / 9000.0).sin(),
        ]
    };
    let cs = ok(fmu.instantiate("cs"));
    ok(cs.set_reals(&["thermalExpansion", "cableStiffness"], &[1e-5, 5e6]));
    ok(cs.initialize(0.0, None));
    let me = ok(fmu.instantiate_model_exchange("me"));
    ok(me.set_reals(&["thermalExpansion", "cableStiffness"], &[1e-5, 5e6]));
    ok(me.setup_experiment(0.0, None));
    ok(me.enter_initialization_mode());
    ok(me.set_reals(&names, &input(0.0)));
    ok(me.exit_initialization_mode());
    ok(me.event_iteration());
    ok(me.enter_continuous_time_mode());
    ok(cs.set_reals(&names, &input(0.0)));
    let (mut a, mut b) = (
        vec![ok(reader.read(&cs, 0.0))],
        vec![ok(reader.read(&me, 0.0))],
    );
    let h = 360.0;
    for k in 1..=120 {
        let t = k as f64 * h;
        ok(cs.do_step(t - h, h));
        ok(cs.set_reals(&names, &input(t)));
        a.push(ok(reader.read(&cs, t)));
        // trial points: ahead of t and between, outputs read, then discarded
        for trial in [t + 100.0, t - 0.5 * h] {
            ok(me.set_time(trial));
            ok(me.set_reals(&names, &input(trial)));
            let _ = ok(reader.read(&me, trial));
        }
        ok(me.set_time(t));
        ok(me.set_reals(&names, &input(t)));
        let (event, terminate) = ok(me.completed_integrator_step());
        assert!(!event && !terminate);
        b.push(ok(reader.read(&me, t)));
    }
    assert_same(&a, &b, reader.real_names(), "inputs and trial points");
}

fn initialized_me(fmu: &Fmu) -> Instance<'_> {
    let me = ok(fmu.instantiate_model_exchange("me"));
    ok(me.initialize_model_exchange(0.0, None));
    me
}

fn last_message(inst: &Instance<'_>) -> String {
    inst.log()
        .last()
        .map(|r| r.message.clone())
        .unwrap_or_default()
}

#[test]
fn model_exchange_misuse_is_rejected_and_leaves_the_instance_unchanged() {
    let fmu = load();
    let me = initialized_me(&fmu);
    ok(me.me_step(360.0));
    let tension = ok(fmu.vr("cable[1].tension"));
    let before = ok(me.get_reals(&[tension]));
    let err = |r: fmi_importer::Result<Vec<f64>>| r.expect_err("rejected").status;
    // state vectors: nx = 0, nz = 0
    assert_eq!(err(me.continuous_states(1)), Some(Status::Error));
    assert!(last_message(&me).contains("fmi2GetContinuousStates: expected nx = 0"));
    assert_eq!(err(me.event_indicators(2)), Some(Status::Error));
    assert!(
        last_message(&me)
            .contains("expected ni = 0 (no continuous states / event indicators) but was 2")
    );
    assert_eq!(err(me.derivatives(3)), Some(Status::Error));
    assert!(me.set_continuous_states(&[1.0]).is_err());
    assert!(last_message(&me).contains("fmi2SetContinuousStates: expected nx = 0"));
    // time: finite, not before the last completed step
    assert!(me.set_time(f64::NAN).is_err());
    assert!(last_message(&me).contains("fmi2SetTime: expected a finite time but was NaN"));
    assert!(me.set_time(100.0).is_err());
    assert!(last_message(&me).contains("last completed integrator step or event, t = 360"));
    // co-simulation functions on a Model Exchange instance
    assert!(me.do_step(360.0, 360.0).is_err());
    assert!(last_message(&me).contains(
        "fmi2DoStep: illegal call: a co-simulation function, but the instance was instantiated \
         for Model Exchange"
    ));
    // a co-simulation FMU state (stepComplete) cannot be set into a Model Exchange instance
    let cs = ok(fmu.instantiate("cs"));
    ok(cs.initialize(0.0, None));
    let state = ok(cs.get_state());
    let bytes = ok(cs.serialize(&state));
    ok(cs.free_state(state));
    let foreign = ok(me.deserialize(&bytes));
    assert!(me.set_state(&foreign).is_err());
    assert!(last_message(&me).contains("taken in state stepComplete of the other interface"));
    ok(me.free_state(foreign));
    // NULL out pointers
    // SAFETY: a live component; the NULL pointers are what is tested.
    let s =
        unsafe { (me.f.completed_integrator_step)(me.component, 1, std::ptr::null_mut(), &mut 0) };
    assert_eq!(s, Status::Error as i32);
    assert!(last_message(&me).contains("enterEventMode is NULL"));
    // SAFETY: as above.
    let s = unsafe { (me.f.new_discrete_states)(me.component, std::ptr::null_mut()) };
    assert_eq!(
        s,
        Status::Error as i32,
        "illegal in continuous-time mode anyway"
    );
    // unchanged
    assert_eq!(ok(me.get_reals(&[tension])), before);
    ok(me.me_step(720.0));
    // a Model Exchange FMU state round-trips within Model Exchange
    let s = ok(me.get_state());
    ok(me.me_step(1080.0));
    let later = ok(me.get_reals(&[tension]));
    ok(me.set_state(&s));
    ok(me.me_step(1080.0));
    assert_eq!(ok(me.get_reals(&[tension])), later);
    ok(me.free_state(s));
}

#[test]
fn events_commit_and_tunables_apply_at_new_discrete_states() {
    let fmu = load();
    let me = initialized_me(&fmu);
    ok(me.me_step(360.0));
    let tension = ok(fmu.vr("cable[1].tension"));
    let f0 = ok(me.get_reals(&[tension]))[0];
    ok(me.enter_event_mode());
    ok(me.set_reals(&["tensionTarget"], &[150.0]));
    // pending until the event iteration
    assert_eq!(ok(me.get_reals(&[tension]))[0], f0);
    let info = ok(me.new_discrete_states());
    assert_eq!(info, fmi_importer::EventInfo::default());
    let f1 = ok(me.get_reals(&[tension]))[0];
    assert!((f1 - f0).abs() > 1.0, "the new target applies: {f0} → {f1}");
    // an inconsistent target is rejected at the event, nothing changes
    ok(me.set_reals(&["tensionTarget"], &[5000.0]));
    assert!(me.new_discrete_states().is_err());
    assert!(last_message(&me).contains("fmi2NewDiscreteStates: "));
    ok(me.set_reals(&["tensionTarget"], &[150.0]));
    ok(me.event_iteration());
    ok(me.enter_continuous_time_mode());
    ok(me.me_step(720.0));
    // fixed parameters cannot be set after initialization, not even in event mode
    ok(me.enter_event_mode());
    assert!(me.set_reals(&["phi"], &[0.5]).is_err());
}
