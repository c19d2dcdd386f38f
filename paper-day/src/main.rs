//! The main job: the paper's day (φ = 50°, θ = λ = 60°, 0…86 400 s at 360 s) run **through the
//! packaged FMU** (`target/fmu/OmegaCable.fmu`, loaded with libloading like any importer), the
//! outputs collected as [`omega_cable::report::DayRecord`]s, the SPEC §8 figure table printed
//! next to the paper's and SPEC's values, `out/paper_day.csv` written and Figs. 7–11 plotted to
//! `out/`.
//!
//! `cargo run --release -p fmu-build && cargo run --release -p paper-day [-- <fmu> <out-dir>]`
//! (scripts/paper-day.sh). A workspace crate of its own with normal dependencies only, so the
//! main job compiles no dev-dependency.

use fmi_importer::{Fmu, OutputReader, Sample, packaged_fmu, run_fixed};
use nalgebra::Vector3;
use omega_cable::fmi::model_description::MODEL_IDENTIFIER;
use omega_cable::model::attitude::EulerMotion;
use omega_cable::report::{DayFigures, DayRecord, plot_day, write_csv};
use std::path::{Path, PathBuf};

const DAY: f64 = 86_400.0;
const STEP: f64 = 360.0;

/// A Real output by name.
fn real(o: &Sample, name: &str) -> Result<f64, String> {
    o.real(name)
        .ok_or_else(|| format!("the FMU declares no Real output {name:?}"))
}

/// A Boolean output by name.
fn boolean(o: &Sample, name: &str) -> Result<bool, String> {
    o.boolean(name)
        .ok_or_else(|| format!("the FMU declares no Boolean output {name:?}"))
}

fn euler(o: &Sample, body: &str) -> Result<EulerMotion, String> {
    let v = |suffix: &str| -> Result<Vector3<f64>, String> {
        Ok(Vector3::new(
            real(o, &format!("{body}.alpha{suffix}"))?,
            real(o, &format!("{body}.beta{suffix}"))?,
            real(o, &format!("{body}.gamma{suffix}"))?,
        ))
    };
    Ok(EulerMotion {
        angles: v("")?,
        rates: v("Rate")?,
        accelerations: v("Acc")?,
    })
}

/// The eight values of `cable[j].<quantity>`.
fn cables(o: &Sample, quantity: &str) -> Result<[f64; 8], String> {
    let mut out = [0.0; 8];
    for (j, x) in out.iter_mut().enumerate() {
        *x = real(o, &format!("cable[{}].{quantity}", j + 1))?;
    }
    Ok(out)
}

/// A [`DayRecord`] from the FMU outputs at one communication point.
fn record(o: &Sample) -> Result<DayRecord, String> {
    let mut wrench = [0.0; 6];
    for i in 0..3 {
        wrench[i] = real(o, &format!("wrench.force[{}]", i + 1))?;
        wrench[i + 3] = real(o, &format!("wrench.torque[{}]", i + 1))?;
    }
    Ok(DayRecord {
        time: o.time,
        concentrator: euler(o, "concentrator")?,
        pv: euler(o, "pv")?,
        lengths: cables(o, "length")?,
        length_rates: cables(o, "lengthRate")?,
        tensions: cables(o, "tension")?,
        wrench,
        feasible: boolean(o, "tensionFeasible")?,
        residual: real(o, "tensionResidual")?,
        max_tension_step: real(o, "maxTensionStep")?,
        max_tension_second_difference: real(o, "maxTensionSecondDifference")?,
        tension_continuous: boolean(o, "tensionContinuous")?,
        reserved_cable_length: real(o, "reservedCableLength")?,
    })
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let fmu_path = args
        .first()
        .map_or_else(|| packaged_fmu(MODEL_IDENTIFIER), PathBuf::from);
    let out_dir = args.get(1).map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../out"),
        PathBuf::from,
    );
    let fmu = Fmu::load(&fmu_path)?;
    let inst = fmu.instantiate_with("paper_day", false, true)?;
    inst.initialize(0.0, Some(DAY))?;
    let reader = OutputReader::new(&fmu.md);
    let n = (DAY / STEP).round() as usize;
    let outputs = run_fixed(&inst, &reader, 0.0, STEP, n)?;
    inst.terminate()?;
    let records = outputs
        .iter()
        .map(record)
        .collect::<Result<Vec<DayRecord>, String>>()?;

    println!(
        "paper_day: {} communication points through {} (GUID {})",
        records.len(),
        fmu_path.display(),
        fmu.md.guid()
    );
    println!("{}", DayFigures::from_records(&records).table());
    let infeasible = records.iter().filter(|r| !r.feasible).count();
    println!("paper_day: infeasible points: {infeasible}");

    std::fs::create_dir_all(&out_dir)?;
    let csv = out_dir.join("paper_day.csv");
    write_csv(&csv, &records)?;
    println!("paper_day: wrote {}", csv.display());
    for png in plot_day(&out_dir, &records)? {
        println!("paper_day: wrote {}", png.display());
    }
    Ok(())
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("paper_day: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
