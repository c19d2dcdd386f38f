//! The `omega-cable` command line: day runs and design sweeps.
//!
//! ```text
//! omega-cable day   [--phi DEG --theta DEG --latitude DEG --step S --days N
//!                    --gravity uniform|gradient --allocator exact|clarabel --config FILE] --out DIR
//! omega-cable sweep --phi A:B:STEP --theta A:B:STEP [--latitude A:B:STEP|DEG] [--step S]
//!                   [--days N] [--config FILE] [--top N] [--no-plots] --out DIR
//! omega-cable config            # print a config file with every key at its default
//! ```
//! Parameters: paper defaults (SPEC §9), overridden by `--config FILE` (see [`config`]),
//! overridden by flags. Angles on the command line and in the config file are in degrees.
//! `--quiet` hides the progress bar and the summary (errors still go to stderr); the progress
//! bar is drawn on stderr only when it is a terminal and the run lasts longer than a second.
//! Exit status: 0 on success, 1 on a runtime error (bad config, rejected parameters, I/O),
//! 2 on a usage error.

pub mod config;
mod progress;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::model::{AllocatorKind, GravityModel, Model, Parameters};
use crate::report::sweep::{
    self, GridAxis, LayoutClass, LayoutSummary, SweepGrid, SweepReport, time_grid,
};
use crate::report::{self, DayFigures, DayRecord, HeatCell};
use config::{ConfigFile, describe_parameter_error};
use progress::Progress;

/// SSPS-OMEGA cable mechanism: simulate a day, sweep cable layouts.
#[derive(Debug, Parser)]
#[command(name = "omega-cable", version, about, long_about = None)]
pub struct Cli {
    /// No progress bar and no summary on stdout (for CI).
    #[arg(long, short, global = true)]
    pub quiet: bool,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate the mechanism over a day: CSV, PNG plots (paper Figs. 7–11), SPEC §8 table.
    Day(DayArgs),
    /// Evaluate every layout of a (φ, θ[, λ]) grid over a day and rank them (Eqs. 30–33).
    Sweep(SweepArgs),
    /// Print a TOML config file with every key at its default value.
    Config,
}

/// Model options shared by `day` and `sweep`.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Time step between evaluations (s).
    #[arg(
        long,
        default_value_t = 360.0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    pub step: f64,
    /// Duration (days).
    #[arg(
        long,
        default_value_t = 1.0,
        value_name = "N",
        allow_negative_numbers = true
    )]
    pub days: f64,
    /// Gravity model (SPEC §5).
    #[arg(long, value_enum)]
    pub gravity: Option<GravityArg>,
    /// Tension allocator (SPEC §6).
    #[arg(long, value_enum)]
    pub allocator: Option<AllocatorArg>,
    /// Model parameters from a TOML or JSON file (keys: `omega-cable config`); flags override.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Skip the PNG plots.
    #[arg(long)]
    pub no_plots: bool,
}

#[derive(Debug, Args)]
pub struct DayArgs {
    /// φ: antenna attachment angle from +Y_b (°).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub phi: Option<f64>,
    /// θ: concentrator attachment azimuth (°).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub theta: Option<f64>,
    /// λ: concentrator attachment latitude (°).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub latitude: Option<f64>,
    #[command(flatten)]
    pub model: ModelArgs,
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// φ grid A:B:STEP (°), inclusive.
    #[arg(long, value_name = "A:B:STEP")]
    pub phi: GridAxis,
    /// θ grid A:B:STEP (°), inclusive.
    #[arg(long, value_name = "A:B:STEP")]
    pub theta: GridAxis,
    /// λ grid A:B:STEP or a single value (°); default: the config's/paper's λ.
    #[arg(long, value_name = "A:B:STEP|DEG")]
    pub latitude: Option<GridAxis>,
    /// How many top layouts to print.
    #[arg(long, default_value_t = 10, value_name = "N")]
    pub top: usize,
    #[command(flatten)]
    pub model: ModelArgs,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum GravityArg {
    Uniform,
    Gradient,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum AllocatorArg {
    Exact,
    Clarabel,
}

/// A failed run.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Config(#[from] config::ConfigError),
    #[error("{0}")]
    Parameters(String),
    #[error("{flag}: expected {expected} but was {actual}")]
    Argument {
        flag: &'static str,
        expected: &'static str,
        actual: String,
    },
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("plotting {path}: {message}")]
    Plot { path: String, message: String },
}

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> CliError + '_ {
    move |source| CliError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Entry point of the `omega-cable` binary.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("omega-cable: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Run a parsed command line.
pub fn run(cli: &Cli) -> Result<(), CliError> {
    match &cli.command {
        Command::Day(args) => run_day(args, cli.quiet),
        Command::Sweep(args) => run_sweep(args, cli.quiet),
        Command::Config => {
            let text = toml::to_string(&ConfigFile::from_parameters(&Parameters::default()))
                .map_err(|e| CliError::Parameters(e.to_string()))?;
            print!(
                "# omega-cable model parameters (angles in degrees, units in key names)\n{text}"
            );
            Ok(())
        }
    }
}

/// Defaults ← config file ← flags, checked (errors name the key / flag).
fn parameters(
    model: &ModelArgs,
    phi: Option<f64>,
    theta: Option<f64>,
    latitude: Option<f64>,
) -> Result<Parameters, CliError> {
    let mut p = Parameters::default();
    if let Some(path) = &model.config {
        ConfigFile::load(path)?.apply(&mut p);
    }
    if let Some(v) = phi {
        p.phi = v.to_radians();
    }
    if let Some(v) = theta {
        p.theta = v.to_radians();
    }
    if let Some(v) = latitude {
        p.latitude = v.to_radians();
    }
    if let Some(g) = model.gravity {
        p.gravity = match g {
            GravityArg::Uniform => GravityModel::Uniform,
            GravityArg::Gradient => GravityModel::Gradient,
        };
    }
    if let Some(a) = model.allocator {
        p.allocator = match a {
            AllocatorArg::Exact => AllocatorKind::Exact,
            AllocatorArg::Clarabel => AllocatorKind::Clarabel,
        };
    }
    p.validate()
        .map_err(|e| CliError::Parameters(describe_parameter_error(&e)))?;
    Ok(p)
}

fn check_time(model: &ModelArgs) -> Result<(), CliError> {
    if !(model.step.is_finite() && model.step > 0.0) {
        return Err(CliError::Argument {
            flag: "--step",
            expected: "a time step > 0 s",
            actual: model.step.to_string(),
        });
    }
    if !(model.days.is_finite() && model.days > 0.0) {
        return Err(CliError::Argument {
            flag: "--days",
            expected: "a duration > 0 days",
            actual: model.days.to_string(),
        });
    }
    if model.days * sweep::DAY_S / model.step > 1e7 {
        return Err(CliError::Argument {
            flag: "--step",
            expected: "at most 1e7 steps per run",
            actual: format!("{} s over {} days", model.step, model.days),
        });
    }
    Ok(())
}

fn run_day(args: &DayArgs, quiet: bool) -> Result<(), CliError> {
    check_time(&args.model)?;
    let p = parameters(&args.model, args.phi, args.theta, args.latitude)?;
    let mut model =
        Model::new(p).map_err(|e| CliError::Parameters(describe_parameter_error(&e)))?;
    let out = &args.model.out;
    std::fs::create_dir_all(out).map_err(io_error(out))?;

    let steps = time_grid(args.model.step, args.model.days).count();
    let progress = Progress::new(steps as u64, "day", quiet);
    let mut records: Vec<DayRecord> = Vec::with_capacity(steps);
    sweep::simulate(&mut model, args.model.step, args.model.days, |r| {
        records.push(r);
        progress.inc();
    });
    progress.finish();

    let csv_path = out.join("day.csv");
    report::write_csv(&csv_path, &records).map_err(io_error(&csv_path))?;
    let figures = DayFigures::from_records(&records);
    let json_path = out.join("figures.json");
    let json = serde_json::to_string_pretty(&figures).map_err(|e| CliError::Io {
        path: json_path.display().to_string(),
        source: e.into(),
    })?;
    std::fs::write(&json_path, json).map_err(io_error(&json_path))?;
    let mut written = vec![csv_path, json_path];
    if !args.model.no_plots {
        let plots = report::plot_day(out, &records).map_err(|e| CliError::Plot {
            path: out.display().to_string(),
            message: e.to_string(),
        })?;
        written.extend(plots);
    }
    if !quiet {
        let mut s = String::new();
        s.push_str(&format!(
            "omega-cable day: φ = {}°, θ = {}°, λ = {}°, {} steps of {} s, gravity {:?}, allocator {:?}\n\n",
            config::tidy(p.phi.to_degrees()),
            config::tidy(p.theta.to_degrees()),
            config::tidy(p.latitude.to_degrees()),
            records.len(),
            args.model.step,
            p.gravity,
            p.allocator
        ));
        s.push_str(&figures.table());
        let reference = Parameters {
            allocator: p.allocator,
            ..Parameters::default()
        };
        if p != reference || args.model.step != 360.0 || args.model.days != 1.0 {
            s.push_str(
                "NOTE: this run differs from the SPEC §8 reference case (parameters, step or duration): compare the paper/SPEC columns with care.\n",
            );
        }
        if figures.max_tension_step_n > p.delta1 {
            s.push_str(&format!(
                "Eq. 32 not met: max tension step {:.4} N > δ1 = {} N (SPEC §7: no layout meets δ1 = 2 N under these conventions).\n",
                figures.max_tension_step_n, p.delta1
            ));
        }
        if figures.infeasible_samples > 0 {
            s.push_str(&format!(
                "WARNING: the tension problem was infeasible at {} of {} steps (max residual {:.3e} N).\n",
                figures.infeasible_samples, figures.samples, figures.max_residual_n
            ));
        }
        s.push_str("\nwritten:\n");
        for w in &written {
            s.push_str(&format!("  {}\n", w.display()));
        }
        let _ = std::io::stdout().write_all(s.as_bytes());
    }
    Ok(())
}

fn describe_layout(s: &LayoutSummary) -> String {
    match (&s.figures, &s.rejected) {
        (Some(f), _) => format!(
            "φ = {:>6.2}°  θ = {:>6.2}°  λ = {:>6.2}°  {:<10}  Eq.33 {:>9.2} m  Eq.30 {:>8.4} N  Eq.31 {:>8.4} N  F {:>7.2}…{:>7.2} N{}",
            s.phi_deg,
            s.theta_deg,
            s.latitude_deg,
            match s.class {
                LayoutClass::MeetsEq32 => "meets32",
                LayoutClass::Feasible => "feasible",
                LayoutClass::Infeasible => "INFEAS.",
                LayoutClass::Rejected => "rejected",
            },
            f.reserved_cable_length_m,
            f.max_tension_step_n,
            f.max_tension_second_difference_n,
            f.min_tension_n,
            f.max_tension_n,
            if f.infeasible_steps > 0 {
                format!("  ({} infeasible steps)", f.infeasible_steps)
            } else {
                String::new()
            }
        ),
        (None, reason) => format!(
            "φ = {:>6.2}°  θ = {:>6.2}°  λ = {:>6.2}°  rejected: {}",
            s.phi_deg,
            s.theta_deg,
            s.latitude_deg,
            reason.as_deref().unwrap_or("?")
        ),
    }
}

fn run_sweep(args: &SweepArgs, quiet: bool) -> Result<(), CliError> {
    check_time(&args.model)?;
    // Validate the base parameters with the grid's first layout angles (the others are checked
    // per layout: rejected layouts are reported, not fatal).
    let mut base = parameters(&args.model, None, None, None)?;
    let latitude = args
        .latitude
        .unwrap_or_else(|| GridAxis::single(config::tidy(base.latitude.to_degrees())));
    let grid = SweepGrid::new(&args.phi, &args.theta, &latitude);
    if grid.len() > 10_000_000 {
        return Err(CliError::Argument {
            flag: "--phi/--theta/--latitude",
            expected: "at most 1e7 layouts",
            actual: grid.len().to_string(),
        });
    }
    let (phi0, theta0, lat0) = grid.layout(0);
    base.phi = phi0.to_radians();
    base.theta = theta0.to_radians();
    base.latitude = lat0.to_radians();

    let out = &args.model.out;
    std::fs::create_dir_all(out).map_err(io_error(out))?;
    let progress = Progress::new(grid.len() as u64, "sweep", quiet);
    let start = std::time::Instant::now();
    let layouts = sweep::run_sweep(&base, &grid, args.model.step, args.model.days, &|| {
        progress.inc()
    });
    let elapsed = start.elapsed();
    progress.finish();
    let report = SweepReport::new(base, args.model.step, args.model.days, grid, layouts);

    let csv_path = out.join("sweep.csv");
    sweep::write_sweep_csv(&csv_path, &report).map_err(io_error(&csv_path))?;
    let json_path = out.join("sweep.json");
    let json = serde_json::to_string_pretty(&report).map_err(|e| CliError::Io {
        path: json_path.display().to_string(),
        source: e.into(),
    })?;
    std::fs::write(&json_path, json).map_err(io_error(&json_path))?;
    let mut written = vec![csv_path, json_path];
    if !args.model.no_plots {
        written.extend(heat_maps(out, &report)?);
    }

    if !quiet {
        let _ = std::io::stdout()
            .write_all(sweep_summary(&report, elapsed, &written, args.top).as_bytes());
    }
    Ok(())
}

fn sweep_summary(
    report: &SweepReport,
    elapsed: std::time::Duration,
    written: &[PathBuf],
    top: usize,
) -> String {
    let mut s = String::new();
    let delta1 = report.base_parameters.delta1;
    let delta2 = report.base_parameters.delta2;
    s.push_str(&format!(
        "omega-cable sweep: {} layouts ({} φ × {} θ × {} λ), {} steps of {} s each, {:.2} s on {} threads\n",
        report.layouts_total,
        report.grid.phi_deg.len(),
        report.grid.theta_deg.len(),
        report.grid.latitude_deg.len(),
        time_grid(report.step_s, report.days).count(),
        report.step_s,
        elapsed.as_secs_f64(),
        rayon::current_num_threads()
    ));
    s.push_str(&format!(
        "feasible at every step: {}; meeting Eq. 32 (δ1 = {delta1} N, δ2 = {delta2} N): {}; rejected by the model: {}\n",
        report.layouts_feasible, report.layouts_meeting_eq32, report.layouts_rejected
    ));
    if report.layouts_meeting_eq32 == 0 {
        match report.smallest_feasible_max_tension_step_n {
            Some(m) => s.push_str(&format!(
                "No layout meets Eq. 32: the smallest max tension step of a feasible layout is {m:.4} N > δ1 = {delta1} N.\n\
                 (SPEC §7: under these conventions no layout meets δ1 = 2 N; the ranking below is by feasibility, then lightweight.)\n"
            )),
            None => s.push_str("No layout is feasible at every step.\n"),
        }
    }
    s.push_str(&format!(
        "\ntop {} layouts (feasible and Eq. 32 first, then lightest by Eq. 33):\n",
        report.ranking.len().min(top)
    ));
    for (rank, &i) in report.ranking.iter().take(top).enumerate() {
        s.push_str(&format!(
            "  #{:<4} {}\n",
            rank + 1,
            describe_layout(&report.layouts[i])
        ));
    }
    s.push_str(&format!(
        "\nPareto front, continuity (Eq. 30) vs lightweight (Eq. 33), {} layouts{}:\n",
        report.pareto_front.len(),
        if report.pareto_front.len() > 10 {
            ", first 10"
        } else {
            ""
        }
    ));
    for &i in report.pareto_front.iter().take(10) {
        s.push_str(&format!("  {}\n", describe_layout(&report.layouts[i])));
    }
    match report.paper_layout {
        Some((i, rank)) => s.push_str(&format!(
            "\nthe paper's layout (50°, 60°, λ 60°): rank {rank} of {}{}\n  {}\n",
            report.layouts_total,
            if report.pareto_front.contains(&i) {
                ", on the Pareto front"
            } else {
                ", not on the Pareto front"
            },
            describe_layout(&report.layouts[i])
        )),
        None => s.push_str("\nthe paper's layout (50°, 60°, λ 60°) is not on this grid.\n"),
    }
    s.push_str("\nwritten:\n");
    for w in written {
        s.push_str(&format!("  {}\n", w.display()));
    }
    s
}

/// One heat map per criterion (and per λ when the grid has several).
fn heat_maps(out: &Path, report: &SweepReport) -> Result<Vec<PathBuf>, CliError> {
    type Pick = fn(&sweep::LayoutFigures) -> f64;
    // (file stem, title, colour-bar label, value, meaningful for layouts infeasible somewhere)
    let criteria: [(&str, &str, &str, Pick, bool); 5] = [
        (
            "lightweight",
            "lightweight (Eq. 33): reserved cable length",
            "Σ_j max_t L_j (m)",
            |f| f.reserved_cable_length_m,
            true,
        ),
        (
            "max_tension_step",
            "continuity (Eq. 30): max tension step",
            "max |ΔF| per step (N)",
            |f| f.max_tension_step_n,
            false,
        ),
        (
            "max_tension_second_difference",
            "continuity (Eq. 31): max tension second difference",
            "max |Δ²F| (N)",
            |f| f.max_tension_second_difference_n,
            false,
        ),
        (
            "max_tension",
            "largest tension over the day",
            "max F (N)",
            |f| f.max_tension_n,
            false,
        ),
        (
            "infeasible_steps",
            "tension feasibility: infeasible steps",
            "steps without a bounded solution",
            |f| f.infeasible_steps as f64,
            true,
        ),
    ];
    let g = &report.grid;
    let (nt, nl) = (g.theta_deg.len(), g.latitude_deg.len());
    let mut written = Vec::new();
    for (il, &lat) in g.latitude_deg.iter().enumerate() {
        // Best layout at this latitude.
        let best = report
            .ranking
            .iter()
            .copied()
            .find(|&i| i % nl == il && report.layouts[i].figures.is_some());
        for (name, title, desc, pick, infeasible_meaningful) in criteria {
            let file = if nl > 1 {
                format!("sweep_{name}_lat{lat}.png")
            } else {
                format!("sweep_{name}.png")
            };
            let path = out.join(file);
            let cells: Vec<HeatCell> = (0..g.phi_deg.len() * nt)
                .map(|k| {
                    let s = &report.layouts[k * nl + il];
                    match s.figures {
                        Some(f) if !f.feasible && !infeasible_meaningful => HeatCell::Excluded,
                        Some(f) => HeatCell::Value {
                            value: pick(&f),
                            marked: !f.feasible,
                        },
                        None => HeatCell::Missing,
                    }
                })
                .collect();
            let mut highlights = vec![(50.0, 60.0, "paper (φ 50°, θ 60°)".to_string())];
            if let Some(b) = best {
                let s = &report.layouts[b];
                highlights.push((
                    s.phi_deg,
                    s.theta_deg,
                    format!("rank 1 (φ {}°, θ {}°)", s.phi_deg, s.theta_deg),
                ));
            }
            let full_title = format!("{title} — λ = {lat}°, {} s steps", report.step_s);
            report::plot_heat_map(
                &path,
                &full_title,
                "φ: antenna attachment angle (°)",
                "θ: concentrator attachment azimuth (°)",
                &g.phi_deg,
                &g.theta_deg,
                &cells,
                desc,
                &highlights,
            )
            .map_err(|e| CliError::Plot {
                path: path.display().to_string(),
                message: e.to_string(),
            })?;
            written.push(path);
        }
    }
    Ok(written)
}
