//! Tension-distribution strategies side by side over a day (issue 14, item 4).
//!
//! [`compare_strategies`] runs the day of one parameter set once per strategy of
//! [`COMPARED`] through the model's own pipeline ([`Model::step`] with a fresh criteria
//! monitor, like the `day` command) and reduces each run to [`StrategyFigures`]. The worst-case
//! capacity margin is that of the wrench-feasible set, which depends on `J_b`, `W` and the
//! bounds only — it is the same for every strategy and reported as such; what differs between
//! strategies is the tension headroom `min_j min(F_j − F_min, F_max − F_j)`.

use serde::Serialize;

use crate::model::capacity::capacity_margin;
use crate::model::pipeline::time_grid;
use crate::model::{AllocatorKind, CriteriaMonitor, Model, ParameterError, Parameters, Wrench};

use super::DAY_S;

/// The strategies compared, with their CLI / config labels.
pub const COMPARED: [(AllocatorKind, &str); 6] = [
    (AllocatorKind::Exact, "exact"),
    (AllocatorKind::MinNorm, "min-norm"),
    (AllocatorKind::Centroid, "centroid"),
    (AllocatorKind::Chebyshev, "chebyshev"),
    (AllocatorKind::FourNorm, "four-norm"),
    (AllocatorKind::RateLimited, "rate-limited"),
];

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
    let mut out = Vec::with_capacity(COMPARED.len());
    for (kind, label) in COMPARED {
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
            if let Ok(m) = capacity_margin(
                &sample.structure,
                &sample.wrench,
                p.tension_min,
                p.tension_max,
                p.concentrator_radius,
            ) {
                f.worst_capacity_margin = Some(
                    f.worst_capacity_margin
                        .map_or(m.value, |w: f64| w.min(m.value)),
                );
            }
            f.tensions.push(sample.tensions);
            f.times.push(t);
        }
        f.rms_deviation = (sq / n.max(1) as f64).sqrt();
        f.max_step = monitor.max_tension_step();
        f.max_second_difference = monitor.max_tension_second_difference();
        f.eq32 = monitor.is_continuous(p.delta1, p.delta2);
        out.push(f);
    }
    Ok(out)
}

/// The comparison as a Markdown table (the README's design section).
pub fn markdown_table(rows: &[StrategyFigures]) -> String {
    let mut s = String::from(
        "| strategy | max \\|ΔF\\| (N) | max 2nd diff. (N) | tension range (N) | max \\|F − F*\\| (N) | RMS F − F* (N) | min headroom (N) | worst capacity margin (N) | all feasible | Eq. 32 | rate limit not held |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {:.3} | {:.3} | {:.2} – {:.2} | {:.2} | {:.2} | {:.2} | {} | {} | {} | {} |\n",
            r.strategy,
            r.max_step,
            r.max_second_difference,
            r.tension_min,
            r.tension_max,
            r.max_deviation,
            r.rms_deviation,
            r.min_headroom,
            r.worst_capacity_margin
                .map_or("n/a".to_string(), |m| format!("{m:.3}")),
            if r.all_feasible { "yes" } else { "no" },
            if r.eq32 { "**met**" } else { "no" },
            r.rate_limit_failures,
        ));
    }
    s
}

/// Per-instant tensions of every strategy as CSV: `time_s,<strategy>_cable<j>,…`.
pub fn tensions_csv(rows: &[StrategyFigures]) -> String {
    let mut s = String::from("time_s");
    for r in rows {
        for j in 1..=8 {
            s.push_str(&format!(",{}_cable{j}", r.strategy));
        }
    }
    s.push('\n');
    let n = rows.first().map_or(0, |r| r.times.len());
    for k in 0..n {
        s.push_str(&format!("{}", rows[0].times[k]));
        for r in rows {
            for x in &r.tensions[k] {
                s.push_str(&format!(",{x}"));
            }
        }
        s.push('\n');
    }
    s
}
