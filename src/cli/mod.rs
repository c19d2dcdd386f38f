//! The `omega-cable` command line: day runs and design sweeps.
//!
//! ```text
//! omega-cable day   [--phi DEG --theta DEG --latitude DEG --step S --days N
//!                    --gravity CHOICE --allocator CHOICE --config FILE] --out DIR
//! omega-cable sweep --phi A:B:STEP --theta A:B:STEP [--latitude A:B:STEP|DEG] [--step S]
//!                   [--days N] [--config FILE] [--top N] [--no-plots] [--rank lightweight|robust]
//!                   [--disturbance-force FX,FY,FZ] [--srp CHOICE] [--no-margins]
//!                   [--carry N] --out DIR
//! omega-cable config            # print a config file with every key at its default
//! ```
//! A CHOICE is a label of the parameter's declaration (`gravityModel`, `allocator`,
//! `reactionMode`: [`crate::model::table::ChoiceEnum`]); `--help` lists them with their meaning.
//! Parameters: paper defaults (SPEC §9), overridden by `--config FILE` (see [`config`]),
//! overridden by flags. Angles on the command line and in the config file are in degrees.
//! `--quiet` hides the progress bar and the summary (errors still go to stderr); the progress
//! bar is drawn on stderr only when it is a terminal and the run lasts longer than a second.
//! Exit status: 0 on success, 1 on a runtime error (bad config, rejected parameters, I/O),
//! 2 on a usage error.
//!
//! Longer than 600 lines because the four commands share their argument types, the parameter
//! assembly from flags and config, and the error type; each command's body is one function
//! (`day`, `sweep`, `compare`): move a command to its own module when it grows.

pub mod config;
mod progress;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand, ValueEnum};

use rayon::prelude::*;

use crate::analysis::{
    self, DAY_S, DayFigures, Disturbance, GridAxis, RankBy, SweepGrid, SweepOptions, SweepReport,
    instant_count, run_day,
};
use crate::environment::ReactionMode;
use crate::model::DayRecord;
use crate::model::table::ChoiceEnum;
use crate::model::{AllocatorKind, GravityModel, Model, Parameters};
use crate::report::{self, sweep_heat_maps, sweep_summary, write_sweep_csv};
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
    /// Run the day once per tension-distribution strategy and compare them (issue 14):
    /// compare.md (table), compare.json, compare_tensions.csv, compare_tensions.png; with
    /// --sweep-phi and --sweep-theta also a layout sweep per strategy (compare_sweep.md,
    /// compare_sweep.json). --allocator is ignored.
    Compare(CompareArgs),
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
    #[arg(long, value_parser = choice::<GravityModel>())]
    pub gravity: Option<GravityModel>,
    /// Tension allocator (SPEC §6).
    #[arg(long, value_parser = choice::<AllocatorKind>())]
    pub allocator: Option<AllocatorKind>,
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
pub struct CompareArgs {
    #[command(flatten)]
    pub day: DayArgs,
    /// φ grid A:B:STEP (°) of the per-strategy sweep (with --sweep-theta).
    #[arg(long, value_name = "A:B:STEP", requires = "sweep_theta")]
    pub sweep_phi: Option<GridAxis>,
    /// θ grid A:B:STEP (°) of the per-strategy sweep (with --sweep-phi).
    #[arg(long, value_name = "A:B:STEP", requires = "sweep_phi")]
    pub sweep_theta: Option<GridAxis>,
    /// λ grid A:B:STEP or a single value (°) of the per-strategy sweep; default: the day's λ.
    #[arg(long, value_name = "A:B:STEP|DEG")]
    pub sweep_latitude: Option<GridAxis>,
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
    /// Ranking: `lightweight` (feasible and Eq. 32 first, then lightest) or `robust` (largest
    /// worst-case capacity margin per metre of cable, min_t s / Σ_j max_t L_j).
    #[arg(long, value_enum, default_value_t = RankArg::Lightweight)]
    pub rank: RankArg,
    /// Constant external force on concentrator + PV at every step, body frame (N): FX,FY,FZ.
    #[arg(long, value_name = "FX,FY,FZ", allow_hyphen_values = true)]
    pub disturbance_force: Option<String>,
    /// Solar-radiation pressure of the environment model (SPEC §10, paper's fixed Sun) at
    /// every step, with this reaction mode.
    #[arg(long, value_parser = choice::<ReactionMode>())]
    pub srp: Option<ReactionMode>,
    /// Skip the SPEC §11 margins (faster; no robust ranking).
    #[arg(long)]
    pub no_margins: bool,
    /// Find the smallest tensionMax with which each of the top layouts (and the paper's)
    /// carries this constant Sun-following force (N) all day.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub carry: Option<f64>,
    #[command(flatten)]
    pub model: ModelArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RankArg {
    Lightweight,
    Robust,
}

/// The value parser of a choice parameter's flag: its labels, each with its description as
/// help, from the one declaration ([`ChoiceEnum`]).
fn choice<K: ChoiceEnum + Send + Sync>() -> impl TypedValueParser<Value = K> {
    let values = K::CHOICES
        .iter()
        .map(|c| PossibleValue::new(c.label).help(c.description));
    PossibleValuesParser::new(values).map(|label| K::from_label(&label).unwrap_or(K::DEFAULT))
}

/// `FX,FY,FZ` (N), three finite numbers.
fn parse_force(text: &str) -> Result<[f64; 3], CliError> {
    let bad = || CliError::Argument {
        flag: "--disturbance-force",
        expected: "three finite numbers FX,FY,FZ (N)",
        actual: text.to_string(),
    };
    let parts: Vec<f64> = text
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    match parts.as_slice() {
        [x, y, z] if parts.iter().all(|v| v.is_finite()) => Ok([*x, *y, *z]),
        _ => Err(bad()),
    }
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
        Command::Day(args) => day_command(args, cli.quiet),
        Command::Sweep(args) => sweep_command(args, cli.quiet),
        Command::Compare(args) => compare_command(args, cli.quiet),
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
        p.gravity = g;
    }
    if let Some(a) = model.allocator {
        p.allocator = a;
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
    if model.days * DAY_S / model.step > 1e7 {
        return Err(CliError::Argument {
            flag: "--step",
            expected: "at most 1e7 steps per run",
            actual: format!("{} s over {} days", model.step, model.days),
        });
    }
    Ok(())
}

fn compare_command(args: &CompareArgs, quiet: bool) -> Result<(), CliError> {
    use crate::analysis::compare;
    use crate::report::compare as text;
    let day = &args.day;
    check_time(&day.model)?;
    let p = parameters(&day.model, day.phi, day.theta, day.latitude)?;
    let out = &day.model.out;
    std::fs::create_dir_all(out).map_err(io_error(out))?;
    let rows = compare::compare_strategies(&p, day.model.step, day.model.days)
        .map_err(|e| CliError::Parameters(describe_parameter_error(&e)))?;
    let table = text::markdown_table(&rows);
    let write = |name: &str, text: &str| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(io_error(&path))
    };
    write("compare.md", &table)?;
    write("compare_tensions.csv", &text::tensions_csv(&rows))?;
    let json =
        serde_json::to_string_pretty(&rows).map_err(|e| CliError::Parameters(e.to_string()))?;
    write("compare.json", &json)?;
    if !day.model.no_plots {
        let labels: Vec<&str> = rows.iter().map(|r| r.strategy).collect();
        let tensions: Vec<Vec<[f64; 8]>> = rows.iter().map(|r| r.tensions.clone()).collect();
        let times = rows.first().map(|r| r.times.clone()).unwrap_or_default();
        crate::report::plot_strategy_tensions(out, &times, &labels, &tensions).map_err(|e| {
            CliError::Plot {
                path: out.join("compare_tensions.png").display().to_string(),
                message: e.to_string(),
            }
        })?;
    }
    let sweep_table = match (&args.sweep_phi, &args.sweep_theta) {
        (Some(phi), Some(theta)) => {
            let latitude = args
                .sweep_latitude
                .unwrap_or_else(|| GridAxis::single(p.latitude.to_degrees()));
            let grid = SweepGrid::new(phi, theta, &latitude);
            let sweeps = compare::compare_sweeps(&p, &grid, day.model.step, day.model.days);
            let t = text::sweep_markdown_table(&sweeps);
            write("compare_sweep.md", &t)?;
            let json = serde_json::to_string_pretty(&sweeps)
                .map_err(|e| CliError::Parameters(e.to_string()))?;
            write("compare_sweep.json", &json)?;
            Some(t)
        }
        _ => None,
    };
    if !quiet {
        print!(
            "omega-cable compare: φ = {}°, θ = {}°, λ = {}°, step {} s, δ1 = {} N, δ2 = {} N\n\n{table}",
            p.phi.to_degrees(),
            p.theta.to_degrees(),
            p.latitude.to_degrees(),
            day.model.step,
            p.delta1,
            p.delta2
        );
        if let Some(t) = sweep_table {
            print!("\nper-strategy sweep:\n\n{t}");
        }
    }
    Ok(())
}

fn day_command(args: &DayArgs, quiet: bool) -> Result<(), CliError> {
    check_time(&args.model)?;
    let p = parameters(&args.model, args.phi, args.theta, args.latitude)?;
    let mut model =
        Model::new(p).map_err(|e| CliError::Parameters(describe_parameter_error(&e)))?;
    let out = &args.model.out;
    std::fs::create_dir_all(out).map_err(io_error(out))?;

    let steps = instant_count(args.model.step, args.model.days);
    let progress = Progress::new(steps as u64, "day", quiet);
    let mut records: Vec<DayRecord> = Vec::with_capacity(steps);
    run_day(&mut model, args.model.step, args.model.days, |r| {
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
    let continuous = analysis::analyse_day(
        &model,
        &analysis::Disturbance::default(),
        args.model.step,
        args.model.days,
    );
    let continuous_path = out.join("continuous.json");
    let json = serde_json::to_string_pretty(&continuous).map_err(|e| CliError::Io {
        path: continuous_path.display().to_string(),
        source: e.into(),
    })?;
    std::fs::write(&continuous_path, json).map_err(io_error(&continuous_path))?;
    let mut written = vec![csv_path, json_path, continuous_path];
    if !args.model.no_plots {
        if let Some(worst) = continuous.min_capacity() {
            let (fine, samples) = analysis::continuous::margin_window(
                &model,
                &analysis::Disturbance::default(),
                worst.time_s,
                1800.0,
                1.0,
                args.model.step,
            );
            let minima = continuous
                .capacity
                .iter()
                .filter(|m| (m.time_s - worst.time_s).abs() <= 1800.0)
                .map(|m| (m.time_s, m.value))
                .collect();
            let profile = report::DipProfile {
                fine,
                samples,
                minima,
            };
            let path = out.join("continuous_margin.png");
            report::plot_dip(
                &path,
                &format!(
                    "Margins ±30 min around the worst capacity margin (t = {:.4} h): samples every {} s vs continuous time",
                    worst.time_s / 3600.0,
                    args.model.step
                ),
                &profile,
            )
            .map_err(|e| CliError::Plot {
                path: path.display().to_string(),
                message: e.to_string(),
            })?;
            written.push(path);
        }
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
        for (what, value, bound, name) in [
            (
                "max tension step (Eq. 30)",
                figures.max_tension_step_n,
                p.delta1,
                "δ1",
            ),
            (
                "max tension second difference (Eq. 31)",
                figures.max_tension_second_difference_n,
                p.delta2,
                "δ2",
            ),
        ] {
            if value > bound {
                s.push_str(&format!(
                    "Eq. 32 not met: {what} {value:.4} N > {name} = {bound} N.\n"
                ));
            }
        }
        if let Some(last) = records.last() {
            let m = &last.min_margins;
            let axis = m
                .axis_plus
                .iter()
                .chain(&m.axis_minus)
                .fold(f64::INFINITY, |a, &b| a.min(b));
            s.push_str(&format!(
                "SPEC §11 over the {} steps: worst capacity margin {:.4} N; largest constant force carried at every step: {:.4} N away from the Sun (SRP), {:.4} N along the worst body axis (sampled minima: between steps they can be lower).\n",
                records.len(),
                m.capacity,
                m.solar_pressure,
                axis
            ));
        }
        s.push_str(&report::continuous_summary(&continuous));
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

fn sweep_command(args: &SweepArgs, quiet: bool) -> Result<(), CliError> {
    check_time(&args.model)?;
    // The base parameters are validated with the config's layout; every grid layout is then
    // checked by the sweep (rejected layouts are reported, not fatal). The report's base
    // carries the grid's first layout angles.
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

    let force = match &args.disturbance_force {
        Some(text) => parse_force(text)?,
        None => [0.0; 3],
    };
    let srp = args.srp;
    let disturbance =
        Disturbance::new(&base, force, srp).map_err(|e| CliError::Parameters(e.to_string()))?;
    if let Some(n) = args.carry {
        if !(n.is_finite() && n >= 0.0) {
            return Err(CliError::Argument {
                flag: "--carry",
                expected: "a force >= 0 N",
                actual: n.to_string(),
            });
        }
        if args.no_margins {
            return Err(CliError::Argument {
                flag: "--carry",
                expected: "margins (drop --no-margins)",
                actual: "--no-margins".to_string(),
            });
        }
    }
    let options = SweepOptions {
        margins: !args.no_margins,
        disturbance,
        continuous: true,
    };

    let out = &args.model.out;
    std::fs::create_dir_all(out).map_err(io_error(out))?;
    let progress = Progress::new(grid.len() as u64, "sweep", quiet);
    let start = std::time::Instant::now();
    let layouts = analysis::run_sweep_with(
        &base,
        &grid,
        args.model.step,
        args.model.days,
        &options,
        &|| progress.inc(),
    );
    let elapsed = start.elapsed();
    progress.finish();
    let rank_by = match args.rank {
        RankArg::Lightweight => RankBy::Lightweight,
        RankArg::Robust => RankBy::Robust,
    };
    let mut report = SweepReport::ranked(
        base,
        args.model.step,
        args.model.days,
        grid,
        layouts,
        rank_by,
    );
    report.disturbance_force_n = force;
    report.disturbance_srp_mode = srp.map(|m| m.code());
    if let Some(n) = args.carry {
        let model =
            Model::new(base).map_err(|e| CliError::Parameters(describe_parameter_error(&e)))?;
        let timeline = analysis::SharedTimeline::with_disturbance(
            &model,
            args.model.step,
            args.model.days,
            &disturbance,
        );
        let mut which: Vec<usize> = report.ranking.iter().copied().take(args.top).collect();
        if let Some((i, _)) = report.paper_layout
            && !which.contains(&i)
        {
            which.push(i);
        }
        report.carry_force_n = Some(n);
        report.tension_max_needs = which
            .par_iter()
            .map(|&i| {
                let s = &report.layouts[i];
                analysis::smallest_tension_max(
                    &timeline,
                    &base,
                    i,
                    (s.phi_deg, s.theta_deg, s.latitude_deg),
                    0,
                    n,
                )
            })
            .collect();
    }

    let csv_path = out.join("sweep.csv");
    write_sweep_csv(&csv_path, &report).map_err(io_error(&csv_path))?;
    let json_path = out.join("sweep.json");
    // Streamed to the file (no whole-document string: peak memory stays flat in the grid size).
    let file = std::fs::File::create(&json_path).map_err(io_error(&json_path))?;
    let mut writer = std::io::BufWriter::new(file);
    serde_json::to_writer_pretty(&mut writer, &report)
        .map_err(|e| CliError::Io {
            path: json_path.display().to_string(),
            source: e.into(),
        })
        .and_then(|()| writer.flush().map_err(io_error(&json_path)))?;
    let mut written = vec![csv_path, json_path];
    if !args.model.no_plots {
        written.extend(sweep_heat_maps(out, &report).map_err(|(path, message)| {
            CliError::Plot {
                path: path.display().to_string(),
                message,
            }
        })?);
    }

    if !quiet {
        let threads = rayon::current_num_threads();
        let mut text = sweep_summary(&report, elapsed, threads, &written, args.top);
        if let Some(n) = report.carry_force_n {
            text.push_str(&report::describe_tension_max_needs(
                &report.tension_max_needs,
                n,
                base.tension_min,
            ));
        }
        let _ = std::io::stdout().write_all(text.as_bytes());
    }
    Ok(())
}
