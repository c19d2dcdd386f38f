//! The packaged FMI 3.0 archive `target/fmu/fmi3/OmegaCable.fmu` loaded with libloading by
//! `fmi_importer::fmi3` exactly as an importer does, next to the FMI 2.0 archive: one day at
//! 360 s with a time-varying external wrench and cable temperatures set through both C ABIs;
//! every output element equals the FMI 2.0 output at every communication point (1e-9
//! relative; in fact bit for bit: the same core). Plus FMU state serialization through the
//! binary, and a state of one interface refused by the other.

use fmi_importer::fmi3::{Fmu3, packaged_fmu3};
use fmi_importer::{Fmu, packaged_fmu};
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::tables::Fmu as _;

fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// The inputs at time t (a slow SRP-like force, a torque, warm sunlit cables).
fn inputs(t: f64) -> ([f64; 3], [f64; 3], [f64; 8]) {
    let w = 2.0 * std::f64::consts::PI * t / 86400.0;
    let f = [0.05 * w.cos(), 0.02 * w.sin(), 0.03];
    let m = [1.0 * w.sin(), 0.0, -0.5 * w.cos()];
    let mut temps = [293.15; 8];
    for (j, x) in temps.iter_mut().enumerate() {
        *x += 20.0 * (w + j as f64).sin();
    }
    (f, m, temps)
}

#[test]
fn fmi3_day_equals_fmi2_day_at_every_communication_point() {
    let fmu3 = Fmu3::load(&packaged_fmu3("OmegaCable")).unwrap();
    let fmu2 = Fmu::load(&packaged_fmu("OmegaCable")).unwrap();
    assert_eq!(fmu3.md.root["fmiVersion"], "3.0");
    let i3 = fmu3.instantiate("fmi3", false).unwrap();
    let i2 = fmu2.instantiate_with("fmi2", false, false).unwrap();
    // an Enumeration parameter through fmi3SetInt64, the same Integer through fmi2SetInteger
    assert_eq!(i3.get_int64("allocator").unwrap(), [1]);
    i3.set_int64("gravityModel", &[2]).unwrap();
    i2.set_integer("gravityModel", 2).unwrap();
    assert_eq!(i3.get_int64("gravityModel").unwrap(), [2]);
    i3.initialize(0.0, Some(86400.0)).unwrap();
    i2.initialize(0.0, Some(86400.0)).unwrap();
    let table = CableFmu::table3();
    let outputs: Vec<_> = table
        .variables()
        .iter()
        .filter(|v| v.causality == omega_cable::fmi::variables::Causality::Output)
        .collect();
    let mut compared = 0usize;
    let (h, n) = (360.0, 240);
    for step in 0..=n {
        let t = step as f64 * h;
        let (f, m, temps) = inputs(t);
        i3.set_float64("externalForce", &f).unwrap();
        i3.set_float64("externalTorque", &m).unwrap();
        i3.set_float64("cableTemperature", &temps).unwrap();
        let mut w2 = f.to_vec();
        w2.extend_from_slice(&m);
        w2.extend_from_slice(&temps);
        let mut names2: Vec<String> = (1..=3).map(|k| format!("externalForce[{k}]")).collect();
        names2.extend((1..=3).map(|k| format!("externalTorque[{k}]")));
        names2.extend((1..=8).map(|k| format!("cableTemperature[{k}]")));
        let refs: Vec<&str> = names2.iter().map(String::as_str).collect();
        i2.set_reals(&refs, &w2).unwrap();
        for v in &outputs {
            let names: Vec<&str> = v.elements.iter().map(|e| e.name.as_str()).collect();
            match v.type_name() {
                "Float64" => {
                    let a = i3.get_float64(&v.name).unwrap();
                    let vrs: Vec<u32> = names.iter().map(|n| i2.vr(n).unwrap()).collect();
                    let b = i2.get_reals(&vrs).unwrap();
                    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
                        assert!(
                            close(*x, *y),
                            "{}[{}] at t = {t}: FMI 3.0 {x} vs FMI 2.0 {y}",
                            v.name,
                            k + 1
                        );
                        compared += 1;
                    }
                }
                "Boolean" => {
                    let a = i3.get_boolean(&v.name).unwrap();
                    let b = i2.get_booleans(&[i2.vr(names[0]).unwrap()]).unwrap();
                    assert_eq!(a, b, "{} at t = {t}", v.name);
                    compared += 1;
                }
                other => panic!("unexpected output type {other}"),
            }
        }
        if step < n {
            let r = i3.do_step(t, h).unwrap();
            assert!(!r.early_return && !r.event_handling_needed && !r.terminate_simulation);
            assert_eq!(r.last_successful_time, t + h);
            i2.do_step(t, h).unwrap();
        }
    }
    let per_point = compared / (n + 1);
    assert_eq!(
        per_point,
        omega_cable::model::OUTPUTS
            .iter()
            .map(|o| o.len())
            .sum::<usize>()
    );
    i3.terminate().unwrap();
    i2.terminate().unwrap();
}

#[test]
fn fmi3_fmu_state_round_trips_through_the_binary_and_refuses_fmi2_states() {
    let fmu3 = Fmu3::load(&packaged_fmu3("OmegaCable")).unwrap();
    let i = fmu3.instantiate("state", false).unwrap();
    i.initialize(0.0, None).unwrap();
    for k in 0..10 {
        i.do_step(k as f64 * 360.0, 360.0).unwrap();
    }
    let s = i.get_state().unwrap();
    let bytes = i.serialize(&s).unwrap();
    i.free_state(s).unwrap();
    let mut expect = Vec::new();
    for k in 10..20 {
        i.do_step(k as f64 * 360.0, 360.0).unwrap();
        expect.push(i.get_float64("cable.tension").unwrap());
    }
    let restored = i.deserialize(&bytes).unwrap();
    i.set_state(&restored).unwrap();
    i.free_state(restored).unwrap();
    for (k, e) in (10..20).zip(&expect) {
        i.do_step(k as f64 * 360.0, 360.0).unwrap();
        assert_eq!(
            &i.get_float64("cable.tension").unwrap(),
            e,
            "step {k} after restore"
        );
    }
    // an FMI 2.0 state of the same model is refused (other token hash)
    let fmu2 = Fmu::load(&packaged_fmu("OmegaCable")).unwrap();
    let i2 = fmu2.instantiate_with("fmi2", false, false).unwrap();
    i2.initialize(0.0, None).unwrap();
    let s2 = i2.get_state().unwrap();
    let bytes2 = i2.serialize(&s2).unwrap();
    i2.free_state(s2).unwrap();
    let e = i.deserialize(&bytes2).unwrap_err();
    assert!(e.message.contains("different FMU"), "{e}");
    // and the FMI 3.0 state by the FMI 2.0 binary
    let e = i2.deserialize(&bytes).unwrap_err();
    assert!(e.message.contains("different FMU"), "{e}");
}

#[test]
fn every_fmi3_function_is_exported_and_log_messages_arrive() {
    let fmu3 = Fmu3::load(&packaged_fmu3("OmegaCable")).unwrap();
    let missing = fmu3
        .binary
        .missing_symbols(fmi_importer::functions::FMI3_FUNCTIONS);
    assert!(missing.is_empty(), "{missing:?}");
    let i = fmu3.instantiate("log", true).unwrap();
    i.initialize(0.0, None).unwrap();
    assert!(i.do_step(5.0, 360.0).is_err());
    let log = i.log();
    let last = log.last().unwrap();
    assert_eq!(last.status, 3);
    assert_eq!(last.category, "logStatusError");
    assert!(
        last.message
            .starts_with("fmi3DoStep: expected currentCommunicationPoint = 0 but was 5"),
        "{last:?}"
    );
    assert_eq!(
        last.environment,
        i.sink.env_ptr() as usize,
        "instanceEnvironment passed back"
    );
}
