//! Design sweeps over the layout angles (φ, θ, λ) (Sec. 4.3, SPEC §7).
//!
//! Every layout is run over the same instants ([`time_grid`]) through the model's own pipeline:
//! the layout-independent steps (attitude, required wrench W with zero external wrench:
//! [`Model::shared_mechanics`]) are computed once per instant into a [`SharedTimeline`], then
//! each layout's [`Model::evaluate_with`] runs the cable kinematics and the tension allocation,
//! and its [`CriteriaMonitor`] the design criteria (Eqs. 30–33) — exactly what
//! [`Model::evaluate`] and a day run do, so a layout's figures are bit-identical to its day
//! run. Each layout is reduced to a small [`LayoutSummary`]: no trajectory is kept, so memory
//! stays flat as the grid grows. [`run_sweep`] evaluates layouts in parallel with rayon and
//! collects them in grid order, so results are bit-identical whatever the number of threads.
//! Layouts that [`Model::new`] rejects are reported with the reason.
//!
//! With [`SweepOptions::margins`] (the default) every instant also gets the SPEC §11 margins
//! ([`crate::model::margins`]) and each layout keeps their minima over the day
//! ([`MarginFigures`]): the worst-case capacity margin, and — exactly, for the instants
//! evaluated — the largest constant external force carried all day along −ŝ (Sun-following
//! solar pressure) and along ±X_b, ±Y_b, ±Z_b. A [`Disturbance`] (constant force and/or the
//! environment's SRP model) can be applied at every instant; the margins are then what is
//! left on top of it.
//!
//! With [`SweepOptions::continuous`] (the default, with the margins) each layout's capacity and
//! Sun-following margins are also located between the samples and its singular passes counted
//! ([`super::continuous::refine_sweep_layout`], [`MarginFigures::continuous`]).
//!
//! Ranking and the Pareto front of the results: [`ranking`](mod@super::ranking). (The
//! disturbance a sweep applies is [`super::disturbance`].)

use nalgebra::Vector3;
use rayon::prelude::*;
use serde::Serialize;

use super::DAY_S;
use super::continuous::{ContinuousFigures, refine_sweep_layout};
pub use super::disturbance::Disturbance;
use crate::model::margins::DisturbanceMargins;
use crate::model::{CriteriaMonitor, Model, Parameters, SharedMechanics, time_grid};

/// One axis of a sweep grid in degrees: `start`, `start + step`, … ≤ `stop`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GridAxis {
    /// First value (°).
    pub start: f64,
    /// Last admissible value (°).
    pub stop: f64,
    /// Spacing (°).
    pub step: f64,
}

impl GridAxis {
    /// A single value.
    pub fn single(value: f64) -> Self {
        Self {
            start: value,
            stop: value,
            step: 1.0,
        }
    }
    /// The values (°), each computed as start + k·step (no accumulated round-off).
    pub fn values(&self) -> Vec<f64> {
        let n = ((self.stop - self.start) / self.step + 1e-9).floor() as usize;
        (0..=n).map(|k| self.start + k as f64 * self.step).collect()
    }
}

impl std::str::FromStr for GridAxis {
    type Err = String;
    /// `A:B:STEP` (inclusive range) or a single value `A`, in degrees.
    fn from_str(s: &str) -> Result<Self, String> {
        let parts: Vec<&str> = s.split(':').collect();
        let num = |t: &str| {
            t.trim()
                .parse::<f64>()
                .map_err(|_| format!("expected a number of degrees but was {t:?}"))
        };
        let axis = match parts.as_slice() {
            [a] => Self::single(num(a)?),
            [a, b, c] => Self {
                start: num(a)?,
                stop: num(b)?,
                step: num(c)?,
            },
            _ => return Err(format!("expected A:B:STEP or a single value but was {s:?}")),
        };
        if !(axis.start.is_finite() && axis.stop.is_finite() && axis.step.is_finite()) {
            return Err(format!("expected finite values but was {s:?}"));
        }
        if axis.step <= 0.0 {
            return Err(format!("expected STEP > 0 but was {}", axis.step));
        }
        if axis.stop < axis.start {
            return Err(format!(
                "expected A <= B but was {} > {}",
                axis.start, axis.stop
            ));
        }
        if (axis.stop - axis.start) / axis.step > 1e6 {
            return Err(format!(
                "expected at most 1e6 values per axis but {s:?} has more"
            ));
        }
        Ok(axis)
    }
}

/// The grid of layouts: every (φ, θ, λ) combination, φ-major, then θ, then λ.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepGrid {
    /// φ values (°).
    pub phi_deg: Vec<f64>,
    /// θ values (°).
    pub theta_deg: Vec<f64>,
    /// λ values (°).
    pub latitude_deg: Vec<f64>,
}

impl SweepGrid {
    /// The grid spanned by three axes.
    pub fn new(phi: &GridAxis, theta: &GridAxis, latitude: &GridAxis) -> Self {
        Self {
            phi_deg: phi.values(),
            theta_deg: theta.values(),
            latitude_deg: latitude.values(),
        }
    }
    /// Number of layouts.
    pub fn len(&self) -> usize {
        self.phi_deg.len() * self.theta_deg.len() * self.latitude_deg.len()
    }
    /// True for an empty grid.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// (φ, θ, λ) in degrees of layout `index` (grid order).
    pub fn layout(&self, index: usize) -> (f64, f64, f64) {
        let nl = self.latitude_deg.len();
        let nt = self.theta_deg.len();
        (
            self.phi_deg[index / (nt * nl)],
            self.theta_deg[(index / nl) % nt],
            self.latitude_deg[index % nl],
        )
    }
}

/// The day figures of one evaluated layout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LayoutFigures {
    /// Instants evaluated.
    pub steps: usize,
    /// Instants whose tension problem was infeasible.
    pub infeasible_steps: usize,
    /// Feasible at every instant.
    pub feasible: bool,
    /// Largest |J_b F − W| (N).
    pub max_residual_n: f64,
    /// Eq. 30 (N), from the criteria monitor.
    pub max_tension_step_n: f64,
    /// Eq. 31 (N), from the criteria monitor.
    pub max_tension_second_difference_n: f64,
    /// Eq. 32 holds (max step ≤ δ1 and max 2nd difference ≤ δ2).
    pub continuous: bool,
    /// Eq. 33: Σ_j max_t L_j (m).
    pub reserved_cable_length_m: f64,
    /// Smallest tension (N).
    pub min_tension_n: f64,
    /// Largest tension (N).
    pub max_tension_n: f64,
    /// SPEC §11 margins over the day (None when the sweep did not compute them).
    pub margins: Option<MarginFigures>,
}

/// The SPEC §11 margins of one layout over the day (N): minima over the instants evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MarginFigures {
    /// Smallest capacity margin (negative when the required wrench is not available at some
    /// instant).
    pub min_capacity_margin_n: f64,
    /// Largest constant external force along −ŝ^b (Sun-following solar pressure, the paper's
    /// Sun) carried at every instant.
    pub min_solar_pressure_margin_n: f64,
    /// Largest constant external force along +X_b, +Y_b, +Z_b carried at every instant.
    pub min_axis_margin_positive_n: [f64; 3],
    /// Largest constant external force along −X_b, −Y_b, −Z_b carried at every instant.
    pub min_axis_margin_negative_n: [f64; 3],
    /// Instants whose margins could not be computed (bad input; never expected).
    pub margin_errors: usize,
    /// The same worst cases located between the samples ([`super::continuous`]): the
    /// continuous-time minima of the capacity and Sun-following margins and the singular passes.
    pub continuous: Option<ContinuousFigures>,
}

impl MarginFigures {
    fn from_minima(m: &DisturbanceMargins, errors: u64) -> Self {
        Self {
            min_capacity_margin_n: m.capacity,
            min_solar_pressure_margin_n: m.solar_pressure,
            min_axis_margin_positive_n: m.axis_plus,
            min_axis_margin_negative_n: m.axis_minus,
            margin_errors: errors as usize,
            continuous: None,
        }
    }
    /// The capacity margin the robust ranking uses: the continuous-time minimum when it was
    /// computed, else the sampled one.
    pub fn worst_capacity_margin_n(&self) -> f64 {
        self.continuous
            .map_or(self.min_capacity_margin_n, |c| c.min_capacity_margin_n)
    }
    /// The largest constant force carried all day along the worst body axis direction (N).
    pub fn min_axis_margin_n(&self) -> f64 {
        self.min_axis_margin_positive_n
            .iter()
            .chain(&self.min_axis_margin_negative_n)
            .fold(f64::INFINITY, |a, &b| a.min(b))
    }
}

/// What a sweep computes besides the SPEC §7 criteria.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepOptions {
    /// Compute the SPEC §11 margins at every instant ([`MarginFigures`]).
    pub margins: bool,
    /// External wrench applied at every instant.
    pub disturbance: Disturbance,
    /// With the margins, also locate their worst cases between the samples
    /// ([`super::continuous`], [`MarginFigures::continuous`]).
    pub continuous: bool,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            margins: true,
            disturbance: Disturbance::default(),
            continuous: true,
        }
    }
}

/// Where a layout stands in the ranking (best class first).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LayoutClass {
    /// Feasible at every step and Eq. 32 holds.
    MeetsEq32,
    /// Feasible at every step, Eq. 32 violated.
    Feasible,
    /// Infeasible at some step.
    Infeasible,
    /// `Model::new` rejected the parameters.
    Rejected,
}

/// The result of one layout.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LayoutSummary {
    /// Grid index.
    pub index: usize,
    /// φ (°).
    pub phi_deg: f64,
    /// θ (°).
    pub theta_deg: f64,
    /// λ (°).
    pub latitude_deg: f64,
    /// Ranking class.
    pub class: LayoutClass,
    /// Figures (None when rejected).
    pub figures: Option<LayoutFigures>,
    /// Why the model rejected the layout.
    pub rejected: Option<String>,
}

/// What every layout of a sweep shares at each instant: attitude and required wrench
/// ([`Model::shared_mechanics`], zero external wrench) depend on the orbit and the mass
/// properties, not on the layout angles (φ, θ, λ), so a sweep computes them once per instant
/// instead of once per layout.
#[derive(Debug, Clone)]
pub struct SharedTimeline {
    /// Steps 1 and 3 at each instant t_k of the run.
    pub instants: Vec<SharedMechanics>,
    /// ŝ^b at each instant (the paper's Sun, [`crate::model::Mechanism::sun_direction`]).
    pub sun: Vec<Vector3<f64>>,
    /// The external wrench the instants were computed with (the continuous-time refinement
    /// evaluates it between them).
    pub disturbance: Disturbance,
}

impl SharedTimeline {
    /// The instants of [`time_grid`]`(0, days · 86 400 s, step)` evaluated by `model` (any
    /// layout of the sweep: the shared part does not depend on it), no external wrench.
    pub fn new(model: &Model, step: f64, days: f64) -> Self {
        Self::with_disturbance(model, step, days, &Disturbance::default())
    }
    /// The same with the external wrench of `disturbance` at every instant.
    pub fn with_disturbance(
        model: &Model,
        step: f64,
        days: f64,
        disturbance: &Disturbance,
    ) -> Self {
        let times: Vec<f64> = time_grid(0.0, days * DAY_S, step).collect();
        Self {
            instants: times
                .iter()
                .map(|&t| model.shared_mechanics(t, &disturbance.external(t)))
                .collect(),
            sun: times
                .iter()
                .map(|&t| model.mechanism().sun_direction(t))
                .collect(),
            disturbance: *disturbance,
        }
    }
    /// Empty (no instant).
    pub fn empty() -> Self {
        Self {
            instants: Vec::new(),
            sun: Vec::new(),
            disturbance: Disturbance::default(),
        }
    }
}

/// The parameters of layout (φ, θ, λ) in degrees: `base` with the three angles replaced.
pub fn layout_parameters(
    base: &Parameters,
    (phi_deg, theta_deg, latitude_deg): (f64, f64, f64),
) -> Parameters {
    Parameters {
        phi: phi_deg.to_radians(),
        theta: theta_deg.to_radians(),
        latitude: latitude_deg.to_radians(),
        ..*base
    }
}

/// Run one layout over the instants of `timeline` (built from a model whose parameters differ
/// from `base` at most in φ, θ, λ) and summarise it. The layout is validated by
/// [`Model::new`]; a rejected layout is returned with the reason.
pub fn evaluate_layout(
    timeline: &SharedTimeline,
    base: &Parameters,
    index: usize,
    angles_deg: (f64, f64, f64),
) -> LayoutSummary {
    evaluate_layout_with(timeline, base, index, angles_deg, true)
}

/// [`evaluate_layout`], with or without the SPEC §11 margins (with their continuous-time
/// worst cases when computed).
pub fn evaluate_layout_with(
    timeline: &SharedTimeline,
    base: &Parameters,
    index: usize,
    angles_deg: (f64, f64, f64),
    margins: bool,
) -> LayoutSummary {
    let options = SweepOptions {
        margins,
        ..SweepOptions::default()
    };
    evaluate_layout_options(timeline, base, index, angles_deg, &options)
}

/// [`evaluate_layout`] with the [`SweepOptions`] `margins` and `continuous` (the disturbance is
/// the timeline's).
pub fn evaluate_layout_options(
    timeline: &SharedTimeline,
    base: &Parameters,
    index: usize,
    angles_deg: (f64, f64, f64),
    options: &SweepOptions,
) -> LayoutSummary {
    let (phi_deg, theta_deg, latitude_deg) = angles_deg;
    let mut summary = LayoutSummary {
        index,
        phi_deg,
        theta_deg,
        latitude_deg,
        class: LayoutClass::Rejected,
        figures: None,
        rejected: None,
    };
    let mut model = match Model::new(layout_parameters(base, angles_deg)) {
        Ok(m) => m,
        Err(e) => {
            summary.rejected = Some(e.to_string());
            return summary;
        }
    };
    let f = run_layout(
        timeline,
        &mut model,
        options.margins,
        options.margins && options.continuous,
    );
    summary.class = match (f.feasible, f.continuous) {
        (true, true) => LayoutClass::MeetsEq32,
        (true, false) => LayoutClass::Feasible,
        _ => LayoutClass::Infeasible,
    };
    summary.figures = Some(f);
    summary
}

fn run_layout(
    timeline: &SharedTimeline,
    model: &mut Model,
    margins: bool,
    continuous: bool,
) -> LayoutFigures {
    let mut monitor = CriteriaMonitor::new();
    let mut f = LayoutFigures {
        steps: 0,
        infeasible_steps: 0,
        feasible: true,
        max_residual_n: 0.0,
        max_tension_step_n: 0.0,
        max_tension_second_difference_n: 0.0,
        continuous: true,
        reserved_cable_length_m: 0.0,
        min_tension_n: f64::INFINITY,
        max_tension_n: f64::NEG_INFINITY,
        margins: None,
    };
    let p = *model.parameters();
    let n = if margins { timeline.instants.len() } else { 0 };
    let (mut capacity, mut srp) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (k, shared) in timeline.instants.iter().enumerate() {
        let s = model.evaluate_with(shared);
        monitor.push_sample(&s);
        if margins {
            let m = model.mechanism().margins_with_sun(&p, &s, &timeline.sun[k]);
            capacity.push(m.map_or(f64::NAN, |m| m.capacity));
            srp.push(m.map_or(f64::NAN, |m| m.solar_pressure));
            let _ = monitor.push_margins(m);
        }
        f.steps += 1;
        if !s.is_feasible() {
            f.infeasible_steps += 1;
        }
        f.max_residual_n = f.max_residual_n.max(s.residual);
        for &tension in &s.tensions {
            f.min_tension_n = f.min_tension_n.min(tension);
            f.max_tension_n = f.max_tension_n.max(tension);
        }
    }
    f.feasible = f.infeasible_steps == 0;
    f.max_tension_step_n = monitor.max_tension_step();
    f.max_tension_second_difference_n = monitor.max_tension_second_difference();
    let p = model.parameters();
    f.continuous = monitor.is_continuous(p.delta1, p.delta2);
    f.reserved_cable_length_m = monitor.reserved_cable_length();
    if margins {
        let (_, errors) = monitor.margin_counts();
        let mut m = MarginFigures::from_minima(monitor.min_margins(), errors);
        if continuous && !capacity.is_empty() {
            let times: Vec<f64> = timeline.instants.iter().map(|s| s.time).collect();
            m.continuous = Some(refine_sweep_layout(
                model,
                &timeline.disturbance,
                &times,
                &capacity,
                &srp,
            ));
        }
        f.margins = Some(m);
    }
    f
}

/// Evaluate every layout of `grid` (the other parameters from `base`) over
/// [`time_grid`]`(0, days · 86 400 s, step)` in parallel (rayon's global pool); results in grid
/// order, bit-identical for any thread count. `progress` is called once per finished layout.
pub fn run_sweep(
    base: &Parameters,
    grid: &SweepGrid,
    step: f64,
    days: f64,
    progress: &(dyn Fn() + Sync),
) -> Vec<LayoutSummary> {
    run_sweep_with(base, grid, step, days, &SweepOptions::default(), progress)
}

/// [`run_sweep`] with explicit [`SweepOptions`] (margins on/off, a disturbance).
pub fn run_sweep_with(
    base: &Parameters,
    grid: &SweepGrid,
    step: f64,
    days: f64,
    options: &SweepOptions,
    progress: &(dyn Fn() + Sync),
) -> Vec<LayoutSummary> {
    // The shared part comes from the first layout the model accepts; without one, every
    // layout is rejected and nothing is shared.
    let timeline = (0..grid.len())
        .find_map(|i| Model::new(layout_parameters(base, grid.layout(i))).ok())
        .map_or(SharedTimeline::empty(), |m| {
            SharedTimeline::with_disturbance(&m, step, days, &options.disturbance)
        });
    (0..grid.len())
        .into_par_iter()
        .map(|i| {
            let s = evaluate_layout_options(&timeline, base, i, grid.layout(i), options);
            progress();
            s
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{DayFigures, run_day};

    /// A sweep layout's figures are bit-identical to the figures measured on its own day run
    /// (the same model pipeline, the same instants); a layout outside (0, π/2) is rejected.
    #[test]
    fn sweep_figures_are_those_of_the_day_run_of_each_layout() {
        let base = Parameters::default();
        let grid = SweepGrid::new(
            &GridAxis {
                start: 0.0,
                stop: 60.0,
                step: 30.0,
            },
            &GridAxis::single(60.0),
            &GridAxis::single(60.0),
        );
        let layouts = run_sweep(&base, &grid, 1800.0, 1.0, &|| {});
        assert_eq!(layouts.len(), 3);
        assert_eq!(layouts[0].class, LayoutClass::Rejected);
        assert!(layouts[0].rejected.as_deref().unwrap().contains("phi"));
        for s in &layouts[1..] {
            let sweep = s.figures.expect("a valid layout");
            let mut model = Model::new(layout_parameters(
                &base,
                (s.phi_deg, s.theta_deg, s.latitude_deg),
            ))
            .unwrap();
            let mut records = Vec::new();
            run_day(&mut model, 1800.0, 1.0, |r| records.push(r));
            let day = DayFigures::from_records(&records);
            assert_eq!(sweep.steps, day.samples);
            assert_eq!(sweep.infeasible_steps, day.infeasible_samples);
            assert_eq!(sweep.max_tension_step_n, day.max_tension_step_n);
            assert_eq!(
                sweep.max_tension_second_difference_n,
                day.max_tension_second_difference_n
            );
            assert_eq!(sweep.reserved_cable_length_m, day.reserved_cable_length_m);
            assert_eq!(sweep.min_tension_n, day.min_tension_n);
            assert_eq!(sweep.max_tension_n, day.max_tension_n);
            assert_eq!(sweep.max_residual_n, day.max_residual_n);
            let m = sweep.margins.expect("margins computed by default");
            let last = records.last().unwrap().min_margins;
            assert_eq!(m.min_capacity_margin_n, last.capacity);
            assert_eq!(m.min_solar_pressure_margin_n, last.solar_pressure);
            assert_eq!(m.min_axis_margin_positive_n, last.axis_plus);
            assert_eq!(m.min_axis_margin_negative_n, last.axis_minus);
            let by_hand = records
                .iter()
                .map(|r| r.margins.capacity)
                .fold(f64::INFINITY, f64::min);
            assert_eq!(m.min_capacity_margin_n, by_hand);
        }
    }
}
