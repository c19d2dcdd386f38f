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
use omega_cable::fmi::cable::MODEL_IDENTIFIER;
use omega_cable::model::record::OutputKind;
use omega_cable::report::{DayFigures, DayRecord, plot_day, write_csv};
use std::path::{Path, PathBuf};

mod system;

const DAY: f64 = 86_400.0;
const STEP: f64 = 360.0;

/// A [`DayRecord`] from the FMU outputs at one communication point: every component of the
/// model's output table ([`omega_cable::model::OUTPUTS`]) read back by its FMI name, so the
/// main job names no output itself.
fn record(o: &Sample) -> Result<DayRecord, String> {
    let mut missing = None;
    let record = DayRecord::from_outputs(o.time, |spec, k| {
        let name = spec.fmi_component_name(k);
        let value = match spec.kind {
            OutputKind::Real => o.real(&name),
            OutputKind::Boolean => o.boolean(&name).map(|b| if b { 1.0 } else { 0.0 }),
        };
        value.unwrap_or_else(|| {
            missing.get_or_insert(name);
            f64::NAN
        })
    });
    match missing {
        Some(name) => Err(format!("the FMU declares no output {name:?}")),
        None => Ok(record),
    }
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

    // The system story: the station with the environment FMU, per reaction mode.
    let env_path = fmu_path.with_file_name("OmegaEnvironment.fmu");
    println!(
        "paper_day: station (OmegaEnvironment -> OmegaCable, default layout, {STEP} s steps; winch \
         power and energy drawn = OmegaCable's winchPowerDrawn / winchEnergyDrawn):"
    );
    let runs = [None, Some(1), Some(2)]
        .into_iter()
        .map(|m| system::run_station(&env_path, &fmu_path, m, None, DAY, STEP))
        .collect::<Result<Vec<_>, _>>()?;
    for r in &runs {
        println!("  {}", r.line());
    }
    // The lightest layout feasible all day without disturbance (1° sweep of φ, θ, the model's
    // own sweep), through the same station.
    let lightest = lightest_feasible_layout();
    match lightest {
        Some((phi, theta)) => {
            println!(
                "paper_day: station with the lightest layout feasible all day without SRP (1° sweep): \
                 φ = {:.0}°, θ = {:.0}°",
                phi.to_degrees(),
                theta.to_degrees()
            );
            for m in [Some(1), Some(2)] {
                let r = system::run_station(&env_path, &fmu_path, m, lightest, DAY, STEP)?;
                println!("  {}", r.line());
            }
        }
        None => println!("paper_day: no layout of the 1° sweep is feasible all day"),
    }
    let labels: Vec<&str> = runs.iter().map(|r| r.label.as_str()).collect();
    let tensions: Vec<Vec<[f64; 8]>> = runs.iter().map(|r| r.tensions.clone()).collect();
    let eclipse: Vec<Vec<bool>> = runs.iter().map(|r| r.eclipse.clone()).collect();
    let png = omega_cable::report::plot_system_tensions(
        &out_dir,
        &runs[0].times,
        &labels,
        &tensions,
        &eclipse,
    )?;
    println!("paper_day: wrote {}", png.display());
    Ok(())
}

/// (φ, θ) in rad of the lightest layout (Eq. 33) feasible at every step of the paper's day on
/// the 1° grid φ, θ ∈ [1°, 89°] (λ and everything else at the defaults), if any.
fn lightest_feasible_layout() -> Option<(f64, f64)> {
    use omega_cable::analysis::{GridAxis, SweepGrid, SweepOptions, run_sweep_with};
    let axis = GridAxis {
        start: 1.0,
        stop: 89.0,
        step: 1.0,
    };
    let base = omega_cable::model::Parameters::default();
    let grid = SweepGrid::new(&axis, &axis, &GridAxis::single(base.latitude.to_degrees()));
    let options = SweepOptions {
        margins: false,
        ..SweepOptions::default()
    };
    let layouts = run_sweep_with(&base, &grid, STEP, DAY / 86_400.0, &options, &|| {});
    layouts
        .iter()
        .filter_map(|l| {
            let f = l.figures.filter(|f| f.feasible)?;
            Some((f.reserved_cable_length_m, l.phi_deg, l.theta_deg))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, phi, theta)| (phi.to_radians(), theta.to_radians()))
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
