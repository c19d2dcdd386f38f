//! The main job: the paper's day (φ = 50°, θ = λ = 60°, 0…86 400 s at 360 s) run **through the
//! packaged FMU** (`target/fmu/OmegaCable.fmu`, loaded with libloading like any importer), the
//! outputs collected as [`omega_cable::report::DayRecord`]s, the SPEC §8 figure table printed
//! next to the paper's and SPEC's values, `out/paper_day.csv` written and Figs. 7–11 plotted to
//! `out/`.
//!
//! `cargo run --release -p fmu-build && cargo run --release --example paper_day [-- <fmu> <out-dir>]`
//! (scripts/paper-day.sh).

#[path = "common/fmi2_importer.rs"]
mod importer;

use importer::{Fmu, OutputReader, Outputs, default_fmu_path};
use nalgebra::Vector3;
use omega_cable::model::DisturbanceMargins;
use omega_cable::model::attitude::EulerMotion;
use omega_cable::report::{DayFigures, DayRecord, plot_day, write_csv};
use std::path::PathBuf;

const DAY: f64 = 86_400.0;
const STEP: f64 = 360.0;

fn euler(o: &Outputs, body: &str) -> EulerMotion {
    let v = |suffix: &str| {
        Vector3::new(
            o.get(&format!("{body}.alpha{suffix}")),
            o.get(&format!("{body}.beta{suffix}")),
            o.get(&format!("{body}.gamma{suffix}")),
        )
    };
    EulerMotion {
        angles: v(""),
        rates: v("Rate"),
        accelerations: v("Acc"),
    }
}

/// A [`DayRecord`] from the FMU outputs at one communication point.
fn record(o: &Outputs) -> DayRecord {
    let cable = |f: fn(&Outputs, usize) -> f64| std::array::from_fn(|j| f(o, j + 1));
    let mut wrench = [0.0; 6];
    for i in 0..3 {
        wrench[i] = o.get(&format!("wrench.force[{}]", i + 1));
        wrench[i + 3] = o.get(&format!("wrench.torque[{}]", i + 1));
    }
    DayRecord {
        time: o.time,
        concentrator: euler(o, "concentrator"),
        pv: euler(o, "pv"),
        lengths: cable(Outputs::length),
        length_rates: cable(Outputs::length_rate),
        tensions: cable(Outputs::tension),
        unstretched_lengths: std::array::from_fn(|j| {
            o.get(&format!("cable[{}].unstretchedLength", j + 1))
        }),
        wrench,
        feasible: o.feasible,
        residual: o.get("tensionResidual"),
        max_tension_step: o.get("maxTensionStep"),
        max_tension_second_difference: o.get("maxTensionSecondDifference"),
        tension_continuous: o.continuous,
        reserved_cable_length: o.get("reservedCableLength"),
        margins: margins(o, ""),
        min_margins: margins(o, "min"),
    }
}

/// The SPEC §11 margin outputs (`capacityMargin`, … or `minCapacityMargin`, …).
fn margins(o: &Outputs, prefix: &str) -> DisturbanceMargins {
    let name = |base: &str| {
        if prefix.is_empty() {
            base.to_string()
        } else {
            let mut c = base.chars();
            let first = c.next().map(|f| f.to_ascii_uppercase()).unwrap_or(' ');
            format!("{prefix}{first}{}", c.as_str())
        }
    };
    let axis = |base: &str| std::array::from_fn(|k| o.get(&format!("{}[{}]", name(base), k + 1)));
    DisturbanceMargins {
        capacity: o.get(&name("capacityMargin")),
        solar_pressure: o.get(&name("solarPressureMargin")),
        axis_plus: axis("axisMarginPositive"),
        axis_minus: axis("axisMarginNegative"),
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let fmu_path = args.first().map_or_else(default_fmu_path, PathBuf::from);
    let out_dir = args.get(1).map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("out"),
        PathBuf::from,
    );
    let fmu = Fmu::load(&fmu_path)?;
    let inst = fmu.instantiate_with("paper_day", false, true)?;
    inst.initialize(0.0, Some(DAY))?;
    let reader = OutputReader::new(&fmu);
    let n = (DAY / STEP).round() as usize;
    let outputs = importer::run_fixed(&inst, &reader, 0.0, STEP, n)?;
    inst.terminate()?;
    let records: Vec<DayRecord> = outputs.iter().map(record).collect();

    println!(
        "paper_day: {} communication points through {} (GUID {})",
        records.len(),
        fmu_path.display(),
        fmu.md.root_attr("guid")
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
