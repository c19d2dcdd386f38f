//! Conformance harness on the packaged FMU (`target/fmu/OmegaCable.fmu`), loaded with
//! `libloading` exactly like an importer: unzipped to a temp dir, value references looked up by
//! name in its modelDescription.xml, everything called through the C ABI.
//!
//! Run `cargo run --release -p fmu-build` first (scripts/test.sh does); a missing FMU fails.

use fmi_importer::{Fmu, OutputReader, Sample, Status, functions, packaged_fmu, run_fixed};
use omega_cable::fmi::cable::MODEL_IDENTIFIER;
use std::f64::consts::PI;
use std::ffi::{CStr, c_int};

const DAY: f64 = 86_400.0;
const RAD_S_TO_DEG_H: f64 = 180.0 / PI * 3600.0;
const RAD_S2_TO_DEG_H2: f64 = 180.0 / PI * 3600.0 * 3600.0;
const M_S_TO_M_H: f64 = 3600.0;

fn load() -> Fmu {
    ok(Fmu::load(&packaged_fmu(MODEL_IDENTIFIER)))
}

fn ok<T, E: std::fmt::Display>(r: Result<T, E>) -> T {
    match r {
        Ok(v) => v,
        Err(e) => panic!("{e}"),
    }
}

/// This FMU's outputs by name (a missing output fails the test with its name).
trait Outputs {
    fn get(&self, name: &str) -> f64;
    fn flag(&self, name: &str) -> bool;
    fn length(&self, j: usize) -> f64 {
        self.get(&format!("cable[{j}].length"))
    }
    fn length_rate(&self, j: usize) -> f64 {
        self.get(&format!("cable[{j}].lengthRate"))
    }
    fn tension(&self, j: usize) -> f64 {
        self.get(&format!("cable[{j}].tension"))
    }
    fn feasible(&self) -> bool {
        self.flag("tensionFeasible")
    }
    fn continuous(&self) -> bool {
        self.flag("tensionContinuous")
    }
}

impl Outputs for Sample {
    fn get(&self, name: &str) -> f64 {
        self.real(name)
            .unwrap_or_else(|| panic!("modelDescription.xml declares no Real output {name:?}"))
    }
    fn flag(&self, name: &str) -> bool {
        self.boolean(name)
            .unwrap_or_else(|| panic!("modelDescription.xml declares no Boolean output {name:?}"))
    }
}

fn max_abs(records: &[Sample], name: &str) -> f64 {
    records
        .iter()
        .map(|r| r.get(name).abs())
        .fold(0.0, f64::max)
}

fn assert_close(what: &str, actual: f64, expected: f64, tol: f64) {
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: expected {expected} ± {tol} but was {actual}"
    );
}

fn day(fmu: &Fmu, h: f64) -> Vec<Sample> {
    let inst = ok(fmu.instantiate_with("day", false, false));
    ok(inst.initialize(0.0, Some(DAY)));
    let reader = OutputReader::new(&fmu.md);
    let n = (DAY / h).round() as usize;
    ok(run_fixed(&inst, &reader, 0.0, h, n))
}

/// The SPEC §8 kinematic figures (Sec. 3 and 4.1), measured on the FMU outputs.
fn check_kinematics(records: &[Sample]) {
    let deg = 180.0 / PI;
    let amp = |n: &str| max_abs(records, n) * deg;
    let rate = |n: &str| max_abs(records, n) * RAD_S_TO_DEG_H;
    let acc = |n: &str| max_abs(records, n) * RAD_S2_TO_DEG_H2;
    // Sec. 3, ±0.01 in the printed unit.
    assert_close(
        "α1 amplitude (deg)",
        amp("concentrator.alpha"),
        23.4333,
        0.01,
    );
    assert_close(
        "γ1 amplitude (deg)",
        amp("concentrator.gamma"),
        23.4333,
        0.01,
    );
    assert_close("β1 amplitude (deg)", amp("concentrator.beta"), 2.3635, 0.01);
    assert_close(
        "max |α̇1| (deg/h)",
        rate("concentrator.alphaRate"),
        5.9652,
        0.01,
    );
    assert_close(
        "max |γ̇1| (deg/h)",
        rate("concentrator.gammaRate"),
        5.9652,
        0.01,
    );
    assert_close(
        "max |α̈1| (deg/h²)",
        acc("concentrator.alphaAcc"),
        1.6905,
        0.01,
    );
    assert_close(
        "max |γ̈1| (deg/h²)",
        acc("concentrator.gammaAcc"),
        1.6905,
        0.01,
    );
    assert_close(
        "max |β̇1| (deg/h)",
        rate("concentrator.betaRate"),
        1.2371,
        0.01,
    );
    assert_close(
        "max |β̈1| (deg/h²)",
        acc("concentrator.betaAcc"),
        0.6483,
        0.01,
    );
    assert_close(
        "PV max |α̇2| about Z_b (deg/h)",
        rate("pv.alphaRate"),
        6.5014,
        0.01,
    );
    assert_close(
        "PV max |β̇2| about X_b (deg/h)",
        rate("pv.betaRate"),
        5.9652,
        0.01,
    );
    assert_close("PV max |β̈2| (deg/h²)", acc("pv.betaAcc"), 1.7021, 0.01);
    assert_close("PV max |α̈2| (deg/h²)", acc("pv.alphaAcc"), 1.4329, 0.01);
    assert_close("PV max |γ̈2| (deg/h²)", acc("pv.gammaAcc"), 0.6819, 0.01);
    let g2: Vec<f64> = records
        .iter()
        .map(|r| r.get("pv.gammaRate") * RAD_S_TO_DEG_H)
        .collect();
    let g2min = g2.iter().copied().fold(f64::INFINITY, f64::min);
    let g2max = g2.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert_close("PV min γ̇2 (deg/h)", g2min, 13.7629, 0.01);
    assert_close("PV max γ̇2 (deg/h)", g2max, 16.3484, 0.01);
    // γ2 unwrapped: 0 → 2π over the day, monotone.
    let last = records.last().map_or(0.0, |r| r.get("pv.gamma"));
    assert_close("γ2 at the end of the day (rad)", last, 2.0 * PI, 1e-6);
    // α1 lags γ1 by 6 h.
    let six_h = records
        .iter()
        .position(|r| (r.time - 21_600.0).abs() < 1e-9)
        .unwrap_or(0);
    assert!(six_h > 0, "no communication point at 6 h");
    for k in six_h..records.len() {
        let a = records[k].get("concentrator.alpha");
        let g = records[k - six_h].get("concentrator.gamma");
        assert!(
            (a - g).abs() < 1e-9,
            "α1(t) = γ1(t − 6 h) at t = {}: {a} vs {g}",
            records[k].time
        );
    }
    // Sec. 4.1, ±0.1 m and ±0.05 m/h.
    let lengths = |f: fn(f64, f64) -> f64, init: f64| {
        records
            .iter()
            .flat_map(|r| (1..=8).map(move |j| r.length(j)))
            .fold(init, f)
    };
    assert_close("max cable length (m)", lengths(f64::max, 0.0), 1339.02, 0.1);
    assert_close(
        "min cable length (m)",
        lengths(f64::min, f64::INFINITY),
        1049.93,
        0.1,
    );
    let change = (1..=8)
        .map(|j| {
            let l: Vec<f64> = records.iter().map(|r| r.length(j)).collect();
            l.iter().copied().fold(0.0, f64::max) - l.iter().copied().fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    assert_close("max daily length change (m)", change, 289.09, 0.1);
    let ldot = records
        .iter()
        .flat_map(|r| (1..=8).map(move |j| r.length_rate(j).abs()))
        .fold(0.0, f64::max)
        * M_S_TO_M_H;
    assert_close("max |L̇| (m/h)", ldot, 42.51, 0.05);
    // Point reflections: cables j and j+4 behave the same.
    for r in records {
        for j in 1..=4 {
            assert!((r.length(j) - r.length(j + 4)).abs() < 1e-6);
            assert!((r.tension(j) - r.tension(j + 4)).abs() < 1e-6);
        }
    }
}

/// Tension range over 8 cables and feasibility (±0.05 N).
fn check_tension_range(records: &[Sample]) {
    let all = || {
        records
            .iter()
            .flat_map(|r| (1..=8).map(move |j| r.tension(j)))
    };
    let fmin = all().fold(f64::INFINITY, f64::min);
    let fmax = all().fold(f64::NEG_INFINITY, f64::max);
    assert_close("min tension (N)", fmin, 16.37, 0.05);
    assert_close("max tension (N)", fmax, 289.30, 0.05);
    for r in records {
        assert!(r.feasible(), "tension problem infeasible at t = {}", r.time);
        assert!(
            r.get("tensionResidual") < 1e-9 * 1000.0,
            "residual {} at t = {}",
            r.get("tensionResidual"),
            r.time
        );
        for i in 1..=3 {
            // Uniform gravity: the required wrench vanishes (to round-off).
            assert!(r.get(&format!("wrench.force[{i}]")).abs() < 1e-3);
            assert!(r.get(&format!("wrench.torque[{i}]")).abs() < 1e-1);
        }
    }
}

/// Eq. 30/31/33 computed here from the tension/length outputs (independently of the FMU's
/// running criteria) and compared with the FMU's running-criteria outputs at the end.
fn check_criteria(records: &[Sample], expect_step: Option<(f64, f64)>) {
    let mut step: f64 = 0.0;
    let mut second: f64 = 0.0;
    for k in 1..records.len() {
        for j in 1..=8 {
            step = step.max((records[k].tension(j) - records[k - 1].tension(j)).abs());
            if k + 1 < records.len() {
                let d2 = records[k + 1].tension(j) - 2.0 * records[k].tension(j)
                    + records[k - 1].tension(j);
                second = second.max(d2.abs());
            }
        }
    }
    let reserved: f64 = (1..=8)
        .map(|j| records.iter().map(|r| r.length(j)).fold(0.0, f64::max))
        .sum();
    let end = match records.last().cloned() {
        Some(e) => e,
        None => panic!("no records"),
    };
    assert_close(
        "maxTensionStep vs own Eq. 30",
        end.get("maxTensionStep"),
        step,
        1e-9,
    );
    assert_close(
        "maxTensionSecondDifference vs own Eq. 31",
        end.get("maxTensionSecondDifference"),
        second,
        1e-9,
    );
    assert_close(
        "reservedCableLength vs own Eq. 33",
        end.get("reservedCableLength"),
        reserved,
        1e-6,
    );
    assert_eq!(
        end.continuous(),
        step <= 2.0 && second <= 2.0,
        "tensionContinuous vs own Eq. 32 (δ1 = δ2 = 2 N)"
    );
    if let Some((s, d2)) = expect_step {
        assert_close("max |ΔF| per step (N)", step, s, 0.05);
        assert_close("max 2nd difference (N)", second, d2, 0.05);
    }
}

#[test]
fn every_fmi2_symbol_resolves_and_version_strings() {
    let fmu = load();
    assert_eq!(
        fmu.binary.missing_symbols(functions::all()),
        Vec::<String>::new()
    );
    // SAFETY: static NUL-terminated strings by the standard.
    let version = unsafe { CStr::from_ptr((fmu.binary.f.get_version)()) };
    let platform = unsafe { CStr::from_ptr((fmu.binary.f.get_types_platform)()) };
    assert_eq!(version.to_str(), Ok("2.0"));
    assert_eq!(platform.to_str(), Ok("default"));
    assert_eq!(fmu.md.root_attr("fmiVersion"), "2.0");
}

#[test]
fn paper_day_at_360_s_reproduces_spec_figures() {
    let fmu = load();
    let records = day(&fmu, 360.0);
    assert_eq!(records.len(), 241);
    check_kinematics(&records);
    check_tension_range(&records);
    check_criteria(&records, Some((5.25, 0.214)));
    let reserved = records.last().map_or(0.0, |r| r.get("reservedCableLength"));
    eprintln!("360 s day: reservedCableLength = {reserved:.3} m");
}

#[test]
fn day_at_1_s_matches_360_s_day_at_common_points() {
    let fmu = load();
    let fine = day(&fmu, 1.0);
    assert_eq!(fine.len(), 86_401);
    check_kinematics(&fine);
    check_tension_range(&fine);
    check_criteria(&fine, None);
    let coarse = day(&fmu, 360.0);
    // The model is algebraic in time: outputs at t do not depend on the step grid (the running
    // criteria do; compare the instantaneous outputs only): every continuous Real output of
    // the output table (the FMU must declare each of them) except `unstretchedLengthRate`,
    // whose tension term is a backward difference between communication points (SPEC 12).
    let instantaneous: Vec<String> = omega_cable::model::record::fmi_order()
        .iter()
        .filter(|c| !c.spec.discrete && c.spec.kind == omega_cable::model::record::OutputKind::Real)
        .map(|c| c.spec.fmi_component_name(c.index))
        .filter(|n| !n.ends_with("unstretchedLengthRate"))
        .collect();
    for name in &instantaneous {
        assert!(
            coarse[0].real_names().contains(name),
            "the FMU lacks {name}"
        );
    }
    for (k, c) in coarse.iter().enumerate() {
        let f = &fine[k * 360];
        assert_eq!(f.time, c.time);
        for name in &instantaneous {
            let (a, b) = (f.get(name), c.get(name));
            assert!(
                (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                "output {name} at t = {}: 1 s grid {a} vs 360 s grid {b}",
                c.time
            );
        }
    }
}

#[test]
fn two_instances_alive_at_once_give_identical_results() {
    let fmu = load();
    let a = ok(fmu.instantiate("A"));
    let b = ok(fmu.instantiate("B"));
    ok(a.initialize(0.0, Some(DAY)));
    ok(b.initialize(0.0, Some(DAY)));
    let reader = OutputReader::new(&fmu.md);
    for k in 0..240 {
        let t = k as f64 * 360.0;
        ok(a.do_step(t, 360.0));
        ok(b.do_step(t, 360.0));
        let (ra, rb) = (
            ok(reader.read(&a, t + 360.0)),
            ok(reader.read(&b, t + 360.0)),
        );
        assert_eq!(ra, rb, "instances differ after the step at t = {t}");
    }
}

#[test]
fn logger_receives_component_environment_and_instance_name() {
    let fmu = load();
    let inst = ok(fmu.instantiate("harnessLogger"));
    ok(inst.initialize(0.0, Some(DAY)));
    ok(inst.do_step(0.0, 360.0));
    // Wrong communication point: an error that must be logged (FMI-rules L4).
    let status = inst.do_step_raw(361.0, 360.0);
    assert_eq!(
        status,
        Status::Error as c_int,
        "fmi2DoStep(361) after a step to 360 must be fmi2Error"
    );
    let log = inst.log();
    let msg = log
        .iter()
        .find(|r| r.status == Status::Error as c_int && r.message.contains("fmi2DoStep"));
    let msg = match msg {
        Some(m) => m,
        None => panic!("no fmi2Error message mentioning fmi2DoStep was logged: {log:?}"),
    };
    assert_eq!(
        msg.environment,
        inst.env_ptr(),
        "componentEnvironment not propagated"
    );
    assert_eq!(msg.instance_name, "harnessLogger");
    assert!(
        !msg.message.ends_with('\n'),
        "message ends with a newline: {:?}",
        msg.message
    );
    for r in &log {
        assert_eq!(r.environment, inst.env_ptr());
        assert_eq!(r.instance_name, "harnessLogger");
        assert!(
            fmu.md.log_categories.contains(&r.category) || r.category.is_empty(),
            "category {:?} not declared in LogCategories {:?}",
            r.category,
            fmu.md.log_categories
        );
    }
}

#[test]
fn state_get_set_is_bit_identical_and_reset_reruns() {
    let fmu = load();
    let inst = ok(fmu.instantiate("state"));
    ok(inst.initialize(0.0, Some(DAY)));
    let reader = OutputReader::new(&fmu.md);
    for k in 0..50 {
        ok(inst.do_step(k as f64 * 360.0, 360.0));
    }
    let state = ok(inst.get_state());
    let first: Vec<Sample> = (50..80)
        .map(|k| {
            ok(inst.do_step(k as f64 * 360.0, 360.0));
            ok(reader.read(&inst, (k + 1) as f64 * 360.0))
        })
        .collect();
    ok(inst.set_state(&state));
    let again: Vec<Sample> = (50..80)
        .map(|k| {
            ok(inst.do_step(k as f64 * 360.0, 360.0));
            ok(reader.read(&inst, (k + 1) as f64 * 360.0))
        })
        .collect();
    assert_eq!(first, again);
    ok(inst.free_state(state));
    // Reset → identical rerun from the start.
    let mut from_start = Vec::new();
    ok(inst.reset());
    ok(inst.initialize(0.0, Some(DAY)));
    for k in 0..80 {
        ok(inst.do_step(k as f64 * 360.0, 360.0));
        if k >= 50 {
            from_start.push(ok(reader.read(&inst, (k + 1) as f64 * 360.0)));
        }
    }
    assert_eq!(first, from_start);
}

/// Where cargo puts the examples built with this test binary (`cargo test` builds them).
fn example_binary(name: &str) -> std::path::PathBuf {
    let exe = match std::env::current_exe() {
        Ok(p) => p,
        Err(e) => panic!("current_exe: {e}"),
    };
    // target/<profile>/deps/fmu_harness-… → target/<profile>/examples/<name>
    let profile_dir = exe
        .parent()
        .and_then(|p| p.parent())
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default();
    let path = profile_dir.join("examples").join(name);
    assert!(
        path.exists(),
        "{} not found: build the examples with `cargo build --examples` (cargo test --workspace does)",
        path.display()
    );
    path
}

#[test]
fn serialized_state_restores_in_another_process_bit_identically() {
    let fmu = load();
    let inst = ok(fmu.instantiate("serializer"));
    ok(inst.initialize(0.0, Some(DAY)));
    let reader = OutputReader::new(&fmu.md);
    for k in 0..100 {
        ok(inst.do_step(k as f64 * 360.0, 360.0));
    }
    let state = ok(inst.get_state());
    let bytes = ok(inst.serialize(&state));
    ok(inst.free_state(state));
    let mut expected = String::new();
    for k in 100..140 {
        ok(inst.do_step(k as f64 * 360.0, 360.0));
        let o = ok(reader.read(&inst, (k + 1) as f64 * 360.0));
        for x in &o.reals {
            expected.push_str(&format!("{:016x}\n", x.to_bits()));
        }
        expected.push_str(&format!("{} {}\n", o.feasible(), o.continuous()));
    }
    let dir = ok(tempfile::tempdir().map_err(|e| e.to_string()));
    let state_file = dir.path().join("state.bin");
    ok(std::fs::write(&state_file, &bytes).map_err(|e| e.to_string()));
    let out = std::process::Command::new(example_binary("state_restore"))
        .arg(packaged_fmu(MODEL_IDENTIFIER))
        .arg(&state_file)
        .args(["36000", "360", "40"])
        .output();
    let out = ok(out.map_err(|e| e.to_string()));
    assert!(
        out.status.success(),
        "state_restore failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got = String::from_utf8_lossy(&out.stdout);
    assert_eq!(got.lines().count(), expected.lines().count());
    assert!(got == expected, "continued run in another process differs");
}
