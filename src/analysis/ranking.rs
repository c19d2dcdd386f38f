//! Ranking of the layouts of a sweep and their Pareto front (Sec. 4.3, SPEC §7).
//!
//! Ranking ([`ranking`]): first the layouts that are feasible at every step *and* meet Eq. 32
//! (δ1, δ2), then those feasible at every step, then those infeasible at some step, then the
//! rejected ones; within a class the lightest (Eq. 33, smallest reserved cable length) first,
//! ties broken by the smaller Eq. 30 figure, then grid order. [`pareto_front`] gives the
//! layouts feasible at every step that no other such layout beats on both continuity (Eq. 30)
//! and lightweight (Eq. 33). [`SweepReport`] gathers a finished sweep with both.

use serde::Serialize;

use super::sweep::{LayoutClass, LayoutSummary, SweepGrid};
use crate::model::Parameters;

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
