//! Design sweeps over the layout angles (φ, θ, λ) (Sec. 4.3, SPEC §7).
//!
//! Every layout is simulated over the day independently (its own cable geometry, allocator and
//! [`CriteriaMonitor`], zero external wrench; attitude and wrench, which do not depend on the
//! layout, are shared through a [`SharedTimeline`]) and reduced to a small [`LayoutSummary`]: no
//! trajectory is kept, so memory stays flat as the grid grows. [`run_sweep`] evaluates layouts in
//! parallel with rayon and collects them in grid order, so results are bit-identical whatever the
//! number of threads. Layouts that [`Model::new`] rejects are reported with the reason.
//!
//! Ranking ([`ranking`]): first the layouts that are feasible at every step *and* meet Eq. 32
//! (δ1, δ2), then those feasible at every step, then those infeasible at some step, then the
//! rejected ones; within a class the lightest (Eq. 33, smallest reserved cable length) first,
//! ties broken by the smaller Eq. 30 figure, then grid order. [`pareto_front`] gives the
//! layouts feasible at every step that no other such layout beats on both continuity (Eq. 30)
//! and lightweight (Eq. 33).

use rayon::prelude::*;
use serde::Serialize;

use nalgebra::{Matrix3, Vector3};

use super::DayRecord;
use crate::model::attitude::AttitudeModel;
use crate::model::criteria::CriteriaMonitor;
use crate::model::dynamics::WrenchModel;
use crate::model::geometry::CableGeometry;
use crate::model::kinematics::CableState;
use crate::model::tension::{ClarabelAllocator, ExactAllocator, TensionAllocator, TensionBounds};
use crate::model::{AllocatorKind, Model, Parameters, Wrench};

/// Seconds per day.
pub const DAY_S: f64 = 86400.0;

/// The instants of a run: t_k = k·step for k = 0…n with n = ⌊days·86400/step⌋ (the end
/// point is included when step divides the duration, e.g. 241 instants for 360 s over a day).
pub fn time_grid(step: f64, days: f64) -> impl Iterator<Item = f64> + Clone {
    let n = (days * DAY_S / step * (1.0 + 1e-12)).floor() as usize;
    (0..=n).map(move |k| k as f64 * step)
}

/// Simulate a run of `model` with zero external wrench, running the criteria monitor, and
/// hand each record to `on_record` in time order.
pub fn simulate(model: &mut Model, step: f64, days: f64, mut on_record: impl FnMut(DayRecord)) {
    let p = *model.parameters();
    let mut monitor = CriteriaMonitor::new();
    let zero = Wrench::zeros();
    for t in time_grid(step, days) {
        let sample = model.evaluate(t, &zero);
        monitor.push(&sample.tensions, &sample.lengths);
        on_record(DayRecord::from_sample(&sample, &monitor, &p));
    }
}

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

/// What every layout of a sweep shares at each instant: the concentrator attitude `A^(1b)`
/// and the required wrench W depend on the orbit and the mass properties, not on the layout
/// angles (φ, θ, λ), so a sweep computes them once per instant instead of once per layout.
/// Each layout then runs exactly the cable kinematics and tension allocation that
/// [`Model::evaluate`] runs (same functions, same order: bit-identical figures).
#[derive(Debug, Clone)]
pub struct SharedTimeline {
    /// t_k (s).
    pub times: Vec<f64>,
    /// `A^(1b)(t_k)`.
    pub concentrator_dcm: Vec<Matrix3<f64>>,
    /// W(t_k) with zero external wrench (N, N·m).
    pub wrench: Vec<Wrench>,
}

impl SharedTimeline {
    /// The instants of [`time_grid`] for the non-layout parameters of `base`.
    pub fn new(base: &Parameters, step: f64, days: f64) -> Self {
        let attitude = AttitudeModel::from_parameters(base);
        let dynamics = WrenchModel::from_parameters(base);
        let zero = Wrench::zeros();
        let times: Vec<f64> = time_grid(step, days).collect();
        let mut concentrator_dcm = Vec::with_capacity(times.len());
        let mut wrench = Vec::with_capacity(times.len());
        for &t in &times {
            let a = attitude.evaluate(t);
            concentrator_dcm.push(a.concentrator_dcm);
            wrench.push(dynamics.required_wrench(&a, &zero));
        }
        Self {
            times,
            concentrator_dcm,
            wrench,
        }
    }
}

/// Simulate one layout over the run and summarise it (builds its own [`SharedTimeline`]; a
/// sweep shares one with [`evaluate_layout_on`]).
pub fn evaluate_layout(
    base: &Parameters,
    index: usize,
    angles_deg: (f64, f64, f64),
    step: f64,
    days: f64,
) -> LayoutSummary {
    evaluate_layout_on(
        &SharedTimeline::new(base, step, days),
        base,
        index,
        angles_deg,
    )
}

/// Simulate one layout over the instants of `timeline` (built from `base`) and summarise it.
/// The layout is validated like [`Model::new`] (parameter ranges, then the cable geometry);
/// a rejected layout is returned with the reason.
pub fn evaluate_layout_on(
    timeline: &SharedTimeline,
    base: &Parameters,
    index: usize,
    (phi_deg, theta_deg, latitude_deg): (f64, f64, f64),
) -> LayoutSummary {
    let mut p = *base;
    p.phi = phi_deg.to_radians();
    p.theta = theta_deg.to_radians();
    p.latitude = latitude_deg.to_radians();
    let mut summary = LayoutSummary {
        index,
        phi_deg,
        theta_deg,
        latitude_deg,
        class: LayoutClass::Rejected,
        figures: None,
        rejected: None,
    };
    let geometry = match p
        .validate()
        .and_then(|()| CableGeometry::from_parameters(&p))
    {
        Ok(g) => g,
        Err(e) => {
            summary.rejected = Some(e.to_string());
            return summary;
        }
    };
    let f = match p.allocator {
        AllocatorKind::Exact => run_layout(timeline, &p, &geometry, ExactAllocator::default()),
        AllocatorKind::Clarabel => {
            run_layout(timeline, &p, &geometry, ClarabelAllocator::default())
        }
    };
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
    p: &Parameters,
    geometry: &CableGeometry,
    mut allocator: impl TensionAllocator,
) -> LayoutFigures {
    let bounds = TensionBounds {
        min: p.tension_min,
        target: p.tension_target,
        max: p.tension_max,
    };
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
    };
    let origin = Vector3::zeros();
    for (dcm, wrench) in timeline.concentrator_dcm.iter().zip(&timeline.wrench) {
        let cables = CableState::new(geometry, dcm, &origin);
        let s = allocator.allocate(&cables.structure, wrench, &bounds);
        monitor.push(&s.tensions, &cables.lengths);
        f.steps += 1;
        if !s.is_feasible(&cables.structure, wrench) {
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
    f.continuous = monitor.is_continuous(p.delta1, p.delta2);
    f.reserved_cable_length_m = monitor.reserved_cable_length();
    f
}

/// Evaluate every layout of `grid` in parallel (rayon's global pool); results in grid order,
/// bit-identical for any thread count. `progress` is called once per finished layout.
pub fn run_sweep(
    base: &Parameters,
    grid: &SweepGrid,
    step: f64,
    days: f64,
    progress: &(dyn Fn() + Sync),
) -> Vec<LayoutSummary> {
    let timeline = SharedTimeline::new(base, step, days);
    (0..grid.len())
        .into_par_iter()
        .map(|i| {
            let s = evaluate_layout_on(&timeline, base, i, grid.layout(i));
            progress();
            s
        })
        .collect()
}

fn sort_key(s: &LayoutSummary) -> (LayoutClass, f64, f64) {
    match s.figures {
        Some(f) => (s.class, f.reserved_cable_length_m, f.max_tension_step_n),
        None => (s.class, f64::INFINITY, f64::INFINITY),
    }
}

/// Indices of `layouts` best first (see the module doc).
pub fn ranking(layouts: &[LayoutSummary]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..layouts.len()).collect();
    order.sort_by(|&a, &b| {
        let (ca, la, sa) = sort_key(&layouts[a]);
        let (cb, lb, sb) = sort_key(&layouts[b]);
        ca.cmp(&cb)
            .then(la.total_cmp(&lb))
            .then(sa.total_cmp(&sb))
            .then(a.cmp(&b))
    });
    order
}

/// Indices of the layouts feasible at every step that are Pareto-optimal in
/// (Eq. 30 max tension step, Eq. 33 reserved length), lightest first.
pub fn pareto_front(layouts: &[LayoutSummary]) -> Vec<usize> {
    let mut feasible: Vec<(usize, f64, f64)> = layouts
        .iter()
        .enumerate()
        .filter_map(|(i, s)| match s.figures {
            Some(f) if f.feasible => Some((i, f.reserved_cable_length_m, f.max_tension_step_n)),
            _ => None,
        })
        .collect();
    feasible.sort_by(|a, b| {
        a.1.total_cmp(&b.1)
            .then(a.2.total_cmp(&b.2))
            .then(a.0.cmp(&b.0))
    });
    let mut front = Vec::new();
    let mut best_step = f64::INFINITY;
    for (i, _, step) in feasible {
        if step < best_step {
            front.push(i);
            best_step = step;
        }
    }
    front
}

/// Everything a sweep produced, as written to `sweep.json`.
#[derive(Debug, Clone, Serialize)]
pub struct SweepReport {
    /// Base parameters (SI, rad); φ, θ, λ are replaced per layout.
    pub base_parameters: Parameters,
    /// Time step (s).
    pub step_s: f64,
    /// Duration (days).
    pub days: f64,
    /// The grid.
    pub grid: SweepGrid,
    /// Layouts evaluated (grid size).
    pub layouts_total: usize,
    /// Layouts rejected by the model.
    pub layouts_rejected: usize,
    /// Layouts feasible at every step.
    pub layouts_feasible: usize,
    /// Layouts feasible at every step and meeting Eq. 32.
    pub layouts_meeting_eq32: usize,
    /// Smallest Eq. 30 figure among layouts feasible at every step (N).
    pub smallest_feasible_max_tension_step_n: Option<f64>,
    /// Grid indices best first.
    pub ranking: Vec<usize>,
    /// Pareto front of continuity (Eq. 30) vs lightweight (Eq. 33), lightest first.
    pub pareto_front: Vec<usize>,
    /// The paper's layout (φ, θ, λ) = (50°, 60°, 60°) if it is on the grid: (index, rank 1-based).
    pub paper_layout: Option<(usize, usize)>,
    /// Every layout, in grid order.
    pub layouts: Vec<LayoutSummary>,
}

impl SweepReport {
    /// Rank and summarise the layouts of a finished sweep.
    pub fn new(
        base_parameters: Parameters,
        step_s: f64,
        days: f64,
        grid: SweepGrid,
        layouts: Vec<LayoutSummary>,
    ) -> Self {
        let ranking = ranking(&layouts);
        let pareto_front = pareto_front(&layouts);
        let count = |c: LayoutClass| layouts.iter().filter(|s| s.class == c).count();
        let paper_index = layouts.iter().position(|s| {
            (s.phi_deg - 50.0).abs() < 1e-9
                && (s.theta_deg - 60.0).abs() < 1e-9
                && (s.latitude_deg - 60.0).abs() < 1e-9
        });
        let paper_layout = paper_index.and_then(|i| {
            ranking
                .iter()
                .position(|&r| r == i)
                .map(|rank| (i, rank + 1))
        });
        let smallest = layouts
            .iter()
            .filter_map(|s| {
                s.figures
                    .filter(|f| f.feasible)
                    .map(|f| f.max_tension_step_n)
            })
            .min_by(f64::total_cmp);
        Self {
            base_parameters,
            step_s,
            days,
            layouts_total: layouts.len(),
            layouts_rejected: count(LayoutClass::Rejected),
            layouts_feasible: count(LayoutClass::MeetsEq32) + count(LayoutClass::Feasible),
            layouts_meeting_eq32: count(LayoutClass::MeetsEq32),
            smallest_feasible_max_tension_step_n: smallest,
            grid,
            ranking,
            pareto_front,
            paper_layout,
            layouts,
        }
    }
}

/// The sweep CSV header (one row per layout, grid order).
pub const SWEEP_CSV_HEADER: [&str; 17] = [
    "index",
    "phi_deg",
    "theta_deg",
    "latitude_deg",
    "rank",
    "class",
    "steps",
    "infeasible_steps",
    "feasible",
    "max_residual_N",
    "max_tension_step_N",
    "max_tension_second_difference_N",
    "meets_eq32",
    "reserved_cable_length_m",
    "min_tension_N",
    "max_tension_N",
    "rejected",
];

/// Write one row per layout in grid order (rejected layouts have empty figure cells and the
/// reason in `rejected`).
pub fn write_sweep_csv(path: &std::path::Path, report: &SweepReport) -> std::io::Result<()> {
    let mut rank = vec![0usize; report.layouts.len()];
    for (r, &i) in report.ranking.iter().enumerate() {
        rank[i] = r + 1;
    }
    let to_io = |e: csv::Error| std::io::Error::other(e.to_string());
    let mut w = csv::Writer::from_path(path).map_err(to_io)?;
    w.write_record(SWEEP_CSV_HEADER).map_err(to_io)?;
    for s in &report.layouts {
        let class = match s.class {
            LayoutClass::MeetsEq32 => "meets_eq32",
            LayoutClass::Feasible => "feasible",
            LayoutClass::Infeasible => "infeasible",
            LayoutClass::Rejected => "rejected",
        };
        let mut row = vec![
            s.index.to_string(),
            s.phi_deg.to_string(),
            s.theta_deg.to_string(),
            s.latitude_deg.to_string(),
            rank[s.index].to_string(),
            class.to_string(),
        ];
        match s.figures {
            Some(f) => row.extend([
                f.steps.to_string(),
                f.infeasible_steps.to_string(),
                f.feasible.to_string(),
                f.max_residual_n.to_string(),
                f.max_tension_step_n.to_string(),
                f.max_tension_second_difference_n.to_string(),
                f.continuous.to_string(),
                f.reserved_cable_length_m.to_string(),
                f.min_tension_n.to_string(),
                f.max_tension_n.to_string(),
            ]),
            None => row.extend(std::iter::repeat_n(String::new(), 10)),
        }
        row.push(s.rejected.clone().unwrap_or_default());
        w.write_record(&row).map_err(to_io)?;
    }
    w.flush()
}
