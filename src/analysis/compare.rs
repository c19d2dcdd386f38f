//! Tension-distribution strategies side by side over a day (issue 14, item 4).
//!
//! [`compare_strategies`] runs the day of one parameter set once per strategy of
//! [`compared`] through the model's own pipeline ([`Model::step`] with a fresh criteria
//! monitor, like the `day` command) and reduces each run to [`StrategyFigures`]. The worst-case
//! capacity margin is that of the wrench-feasible set, which depends on `J_b`, `W` and the
//! bounds only — it is the same for every strategy and reported as such; what differs between
//! strategies is the tension headroom `min_j min(F_j − F_min, F_max − F_j)`.
//!
//! [`compare_sweeps`] runs a layout sweep once per strategy and counts the layouts that meet
//! Eq. 32 with it. Formatting (Markdown, CSV, plots) is [`crate::report::compare`]'s.

use serde::Serialize;

use crate::model::pipeline::time_grid;
use crate::model::table::ChoiceEnum;
use crate::model::{AllocatorKind, CriteriaMonitor, Model, ParameterError, Parameters, Wrench};

use super::DAY_S;
use super::sweep::{LayoutClass, LayoutSummary, SweepGrid, SweepOptions, run_sweep_with};

/// The strategies compared: every allocator of [`AllocatorKind`]'s declaration but the
/// reference solver of the default strategy (Clarabel solves the same problem as `Exact`), in
/// code order, with their labels.
pub fn compared() -> std::vec::IntoIter<(AllocatorKind, &'static str)> {
    AllocatorKind::VARIANTS
        .iter()
        .filter(|&&k| k != AllocatorKind::Clarabel)
        .map(|&k| (k, k.label()))
        .collect::<Vec<_>>()
        .into_iter()
}

/// The figures of one strategy over the run.
#[derive(Debug, Clone, Serialize)]
pub struct StrategyFigures {
    /// Allocator label.
    pub strategy: &'static str,
    /// Eq. 30: max_t max_j |F_j(t+Δt) − F_j(t)| (N).
    pub max_step: f64,
    /// Eq. 31: max |F_j(t+Δt) − 2F_j(t) + F_j(t−Δt)| (N).
    pub max_second_difference: f64,
    /// Smallest and largest tension of the run (N).
    pub tension_min: f64,
    pub tension_max: f64,
    /// max_t max_j |F_j − F*| (N).
    pub max_deviation: f64,
    /// RMS over the run and the cables of F_j − F* (N).
    pub rms_deviation: f64,
    /// min_t min_j min(F_j − F_min, F_max − F_j) (N).
    pub min_headroom: f64,
    /// Worst (smallest) capacity margin of the run (N, scaled wrench norm with length R_1);
    /// strategy-independent.
    pub worst_capacity_margin: Option<f64>,
    /// Every instant feasible.
    pub all_feasible: bool,
    /// Eq. 32 met with δ1, δ2 of the parameters.
    pub eq32: bool,
    /// Instants at which the rate limit could not be held (rate-limited only).
    pub rate_limit_failures: usize,
    /// The tensions at every instant (for the plots / CSV).
    #[serde(skip)]
    pub tensions: Vec<[f64; 8]>,
    /// The instants (s).
    #[serde(skip)]
    pub times: Vec<f64>,
}

/// Run the day of `base` (step `step` s, `days` days, no external wrench) once per strategy.
pub fn compare_strategies(
    base: &Parameters,
    step: f64,
    days: f64,
) -> Result<Vec<StrategyFigures>, ParameterError> {
    let mut out = Vec::with_capacity(compared().len());
    for (kind, label) in compared() {
        let mut p = *base;
        p.allocator = kind;
        let mut model = Model::new(p)?;
        let mut monitor = CriteriaMonitor::new();
        let zero = Wrench::zeros();
        let mut f = StrategyFigures {
            strategy: label,
            max_step: 0.0,
            max_second_difference: 0.0,
            tension_min: f64::INFINITY,
            tension_max: f64::NEG_INFINITY,
            max_deviation: 0.0,
            rms_deviation: 0.0,
            min_headroom: f64::INFINITY,
            worst_capacity_margin: None,
            all_feasible: true,
            eq32: false,
            rate_limit_failures: 0,
            tensions: Vec::new(),
            times: Vec::new(),
        };
        let mut sq = 0.0;
        let mut n = 0usize;
        for t in time_grid(0.0, days * DAY_S, step) {
            let (record, sample) = model.step(t, &zero, &mut monitor);
            f.all_feasible &= record.feasible;
            if !record.rate_limit_held {
                f.rate_limit_failures += 1;
            }
            for &x in &sample.tensions {
                f.tension_min = f.tension_min.min(x);
                f.tension_max = f.tension_max.max(x);
                let d = x - p.tension_target;
                f.max_deviation = f.max_deviation.max(d.abs());
                sq += d * d;
                n += 1;
                f.min_headroom = f
                    .min_headroom
                    .min((x - p.tension_min).min(p.tension_max - x));
            }
            f.tensions.push(sample.tensions);
            f.times.push(t);
        }
        f.rms_deviation = (sq / n.max(1) as f64).sqrt();
        f.worst_capacity_margin =
            (monitor.margin_counts().0 > 0).then(|| monitor.min_margins().capacity);
        f.max_step = monitor.max_tension_step();
        f.max_second_difference = monitor.max_tension_second_difference();
        f.eq32 = monitor.is_continuous(p.delta1, p.delta2);
        out.push(f);
    }
    Ok(out)
}

/// The sweep of one strategy, reduced to what Eq. 32 asks (issue 14, item 4).
#[derive(Debug, Clone, Serialize)]
pub struct StrategySweep {
    /// Allocator label.
    pub strategy: &'static str,
    /// Layouts of the grid.
    pub layouts: usize,
    /// Layouts feasible at every instant.
    pub feasible: usize,
    /// Layouts feasible at every instant that meet Eq. 32 (δ1, δ2 of the parameters).
    pub meets_eq32: usize,
    /// Among the layouts feasible all day, the one with the smallest Eq. 30 figure:
    /// (φ, θ, λ in degrees, max |ΔF| in N).
    pub smoothest: Option<(f64, f64, f64, f64)>,
    /// Wall time of the sweep (s), measured here; the same machine runs every strategy.
    pub seconds: f64,
}

/// The sweep of `grid` (other parameters from `base`, no margins: they do not depend on the
/// strategy) once per strategy of [`compared`], through [`run_sweep_with`].
pub fn compare_sweeps(
    base: &Parameters,
    grid: &SweepGrid,
    step: f64,
    days: f64,
) -> Vec<StrategySweep> {
    let options = SweepOptions {
        margins: false,
        ..SweepOptions::default()
    };
    compared()
        .map(|(kind, label)| {
            let p = Parameters {
                allocator: kind,
                ..*base
            };
            let t0 = std::time::Instant::now();
            let layouts = run_sweep_with(&p, grid, step, days, &options, &|| {});
            let seconds = t0.elapsed().as_secs_f64();
            let feasible: Vec<&LayoutSummary> = layouts
                .iter()
                .filter(|l| l.figures.is_some_and(|f| f.feasible))
                .collect();
            let smoothest = feasible
                .iter()
                .filter_map(|l| l.figures.map(|f| (l, f.max_tension_step_n)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(l, step)| (l.phi_deg, l.theta_deg, l.latitude_deg, step));
            StrategySweep {
                strategy: label,
                layouts: layouts.len(),
                feasible: feasible.len(),
                meets_eq32: layouts
                    .iter()
                    .filter(|l| l.class == LayoutClass::MeetsEq32)
                    .count(),
                smoothest,
                seconds,
            }
        })
        .collect()
}
