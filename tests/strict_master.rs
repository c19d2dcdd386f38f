//! The station and the FMUs alone run to the end of the day in a master as strict as
//! OMSimulator 3.0 ([`fmi_importer::strict`]: any status but fmi2OK from `fmi2DoStep` or a get
//! ends the run, so does a NaN or ±inf value), with the default `conditionStatus = 1`; and that
//! master is strict indeed: with `conditionStatus = 2` (the old fmi2Warning) it stops at the first
//! infeasible point, exactly where OMSimulator stopped (issue 19).
//!
//! Needs the packaged FMUs and `.ssp` (`cargo run --release -p fmu-build`).

use fmi_importer::strict::{ComponentSpec, Row, SspSystem, StartValue, StrictMaster};
use fmi_importer::{Fmu, packaged_fmu};
use std::path::PathBuf;

const DAY: f64 = 86_400.0;
const H: f64 = 360.0;
const WRENCH: [&str; 6] = [
    "externalForce[1]",
    "externalForce[2]",
    "externalForce[3]",
    "externalTorque[1]",
    "externalTorque[2]",
    "externalTorque[3]",
];

fn station_ssp() -> PathBuf {
    packaged_fmu("OmegaCable")
        .parent()
        .and_then(|p| p.parent())
        .map(|target| target.join("systems").join("OmegaStation.ssp"))
        .expect("target directory")
}

fn condition_status(code: i32) -> (String, StartValue) {
    ("conditionStatus".to_string(), StartValue::Integer(code))
}

/// The station `.ssp` under the strict master, the cable's start values extended by `extra`.
fn run_station(extra: &[(String, StartValue)]) -> Result<Vec<Row>, fmi_importer::Error> {
    let system = SspSystem::open(&station_ssp())?;
    let fmus: Vec<Fmu> = system
        .fmu_paths()
        .iter()
        .map(|p| Fmu::load(p))
        .collect::<Result<_, _>>()?;
    let starts: Vec<Vec<(String, StartValue)>> = system
        .ssd
        .components
        .iter()
        .map(|c| {
            let mut p = c.parameters.clone();
            if c.name == "cable" {
                p.extend_from_slice(extra);
            }
            p
        })
        .collect();
    let components: Vec<ComponentSpec> = system
        .ssd
        .components
        .iter()
        .zip(&fmus)
        .zip(&starts)
        .map(|((c, f), s)| (c.name.as_str(), f, s.as_slice()))
        .collect();
    let step = system
        .ssd
        .step_size
        .expect("the SSD's oms:FixedStepMaster step");
    let stop = system
        .ssd
        .stop_time
        .expect("the SSD's DefaultExperiment stopTime");
    let mut master = StrictMaster::new(&components, &system.ssd.connections, 0.0)?;
    master.run(0.0, stop, step, &mut |_| Vec::new())
}

/// One FMU alone under the strict master, its inputs from `input(t)` before each step.
fn run_alone(
    id: &str,
    starts: &[(String, StartValue)],
    input: &mut dyn FnMut(f64) -> Vec<(String, f64)>,
) -> Result<Vec<Row>, fmi_importer::Error> {
    let fmu = Fmu::load(&packaged_fmu(id))?;
    let mut master = StrictMaster::new(&[("fmu", &fmu, starts)], &[], 0.0)?;
    master.run(0.0, DAY, H, &mut |t| {
        input(t)
            .into_iter()
            .map(|(n, x)| ("fmu".to_string(), n, x))
            .collect()
    })
}

/// Times of the rows whose `component.tensionFeasible` is false.
fn infeasible_times(rows: &[Row], component: &str) -> Vec<f64> {
    rows.iter()
        .filter(|r| r.boolean(component, "tensionFeasible") == Some(false))
        .map(|r| r.time)
        .collect()
}

/// The failure of a strict run that had to stop at the step ending at `t_end`.
fn assert_stopped_at(result: Result<Vec<Row>, fmi_importer::Error>, t_end: f64, component: &str) {
    let e = match result {
        Ok(rows) => panic!(
            "the strict master ran to {} s",
            rows.last().map_or(0.0, |r| r.time)
        ),
        Err(e) => e,
    };
    let t_start = t_end - H;
    assert!(
        e.message.starts_with(&format!(
            "t = {t_start}: [stepUntil] fmi2_doStep failed for FMU {component}"
        )),
        "{}",
        e.message
    );
    assert_eq!(
        e.status,
        Some(fmi_importer::Status::Warning),
        "{}",
        e.message
    );
    assert!(e.message.contains("infeasible"), "{}", e.message);
}

#[test]
fn the_station_ssp_runs_the_day_in_a_strict_master_and_shows_its_infeasible_points() {
    let rows = run_station(&[]).unwrap_or_else(|e| panic!("{}", e.message));
    assert_eq!(rows.len(), 241);
    assert_eq!(rows.last().map(|r| r.time), Some(DAY));
    // The environment's binding (reaction mode 2) reached the FMU: |W_ext| ≈ 32 N.
    let force = |r: &Row| {
        (1..=3)
            .map(|k| {
                r.real("environment", &format!("externalForce[{k}]"))
                    .unwrap()
                    .powi(2)
            })
            .sum::<f64>()
            .sqrt()
    };
    assert!(
        rows.iter()
            .skip(1)
            .all(|r| force(r) > 30.0 && force(r) < 35.0)
    );
    // Infeasibility stays visible in the outputs: the flag and the residual.
    let infeasible = infeasible_times(&rows, "cable");
    // OMSimulator v3.0.0-114 (same schedule: initial outputs copied to the inputs, Jacobi
    // steps of 360 s) stopped at t = 3960 s, the first of 71-74 infeasible points (issue 19).
    assert_eq!(infeasible.first(), Some(&3960.0), "{infeasible:?}");
    assert!(infeasible.len() > 10, "{infeasible:?}");
    for r in rows.iter().filter(|r| infeasible.contains(&r.time)) {
        assert!(r.real("cable", "tensionResidual").unwrap() > 0.0);
    }
    // With the old default (fmi2Warning) the same master stops where OMSimulator did.
    assert_stopped_at(run_station(&[condition_status(2)]), infeasible[0], "cable");
}

#[test]
fn omega_cable_alone_under_5_n_runs_the_day_strictly_and_warns_only_on_request() {
    let mut five_newton = |_t: f64| vec![("externalForce[1]".to_string(), 5.0)];
    let rows =
        run_alone("OmegaCable", &[], &mut five_newton).unwrap_or_else(|e| panic!("{}", e.message));
    assert_eq!(rows.len(), 241);
    let infeasible = infeasible_times(&rows, "fmu");
    assert!(!infeasible.is_empty());
    assert_stopped_at(
        run_alone("OmegaCable", &[condition_status(2)], &mut five_newton),
        infeasible[0],
        "fmu",
    );
    // conditionStatus = 3: fmi2Error at the same point
    let e = run_alone("OmegaCable", &[condition_status(3)], &mut five_newton).unwrap_err();
    assert_eq!(e.status, Some(fmi_importer::Status::Error), "{}", e.message);
    // The low-margin warning is a condition too: with a warning force the run still ends, and
    // the interval minima below it are in the outputs.
    let warn = [("marginWarningForce".to_string(), StartValue::Real(1.0))];
    let rows = run_alone("OmegaCable", &warn, &mut |_| Vec::new())
        .unwrap_or_else(|e| panic!("{}", e.message));
    let low = rows
        .iter()
        .filter(|r| r.real("fmu", "intervalMinCapacityMargin").unwrap() < 1.0)
        .count();
    assert!(low >= 4, "{low}");
    let with_warning = [warn[0].clone(), condition_status(2)];
    let e = run_alone("OmegaCable", &with_warning, &mut |_| Vec::new()).unwrap_err();
    assert!(e.message.contains("marginWarningForce"), "{}", e.message);
}

#[test]
fn the_fmus_alone_under_mode_2_solar_pressure_run_the_day_strictly() {
    let mode2 = [("reactionMode".to_string(), StartValue::Integer(2))];
    let env = run_alone("OmegaEnvironment", &mode2, &mut |_| Vec::new())
        .unwrap_or_else(|e| panic!("{}", e.message));
    assert_eq!(env.len(), 241);
    // the cable FMU fed with the environment's W_ext of the end of each step
    let wrench = |t: f64| -> Vec<(String, f64)> {
        let row = env
            .iter()
            .find(|r| (r.time - (t + H)).abs() < 1e-6)
            .expect("an environment row at the end of the step");
        WRENCH
            .iter()
            .map(|n| (n.to_string(), row.real("fmu", n).unwrap()))
            .collect()
    };
    let mut input = wrench;
    let rows = run_alone("OmegaCable", &[], &mut input).unwrap_or_else(|e| panic!("{}", e.message));
    assert_eq!(rows.len(), 241);
    let infeasible = infeasible_times(&rows, "fmu");
    assert!(!infeasible.is_empty());
    let mut input = wrench;
    assert_stopped_at(
        run_alone("OmegaCable", &[condition_status(2)], &mut input),
        infeasible[0],
        "fmu",
    );
}

/// FMI 3.0: the same policy through the one evaluation outcome, so the cable FMU alone under
/// 5 N returns fmi3OK from every `fmi3DoStep` and every get, and its values stay finite, while
/// its outputs show the infeasible points; `conditionStatus = 2` gives fmi3Warning there.
#[test]
fn omega_cable_fmi3_alone_under_5_n_returns_ok_at_every_step() {
    use fmi_importer::Status;
    use fmi_importer::fmi3::{Fmu3, packaged_fmu3};
    let fmu = Fmu3::load(&packaged_fmu3("OmegaCable")).unwrap_or_else(|e| panic!("{}", e.message));
    let run = |code: i64| -> (usize, Option<f64>) {
        let i = fmu.instantiate("strict3", true).unwrap();
        if code != 1 {
            // conditionStatus is an Enumeration (Int64 access in FMI 3.0) set before init
            i.set_int64("conditionStatus", &[code]).unwrap();
        }
        assert_eq!(i.initialize(0.0, None).unwrap(), Status::Ok);
        i.set_float64("externalForce", &[5.0, 0.0, 0.0]).unwrap();
        let (mut infeasible, mut first_warning) = (0, None);
        let mut t = 0.0;
        while t < DAY {
            let (raw, step) = i.do_step_raw(t, H);
            t += H;
            let feasible = i.get_boolean("tensionFeasible").unwrap()[0];
            if code == 1 {
                assert_eq!(raw, 0, "fmi3DoStep at {t}: {:?}", i.log().last());
                assert_eq!(step.status, Status::Ok);
            } else if raw != 0 && first_warning.is_none() {
                assert_eq!(raw, Status::Warning as i32);
                first_warning = Some(t);
            }
            assert!(
                i.get_float64("cable.tension")
                    .unwrap()
                    .iter()
                    .all(|x| x.is_finite())
            );
            if !feasible {
                infeasible += 1;
            }
        }
        (infeasible, first_warning)
    };
    let (infeasible, none) = run(1);
    assert!(infeasible > 0);
    assert_eq!(none, None);
    let (_, warned) = run(2);
    assert!(warned.is_some());
}
