//! Ranking of the layouts of a sweep and their Pareto front (Sec. 4.3, SPEC §7).
//!
//! Ranking ([`ranking`]): first the layouts that are feasible at every step *and* meet Eq. 32
//! (δ1, δ2), then those feasible at every step, then those infeasible at some step, then the
//! rejected ones; within a class the lightest (Eq. 33, smallest reserved cable length) first,
//! ties broken by the smaller Eq. 30 figure, then grid order. [`pareto_front`] gives the
//! layouts feasible at every step that no other such layout beats on both continuity (Eq. 30)
//! and lightweight (Eq. 33). [`SweepReport`] gathers a finished sweep with both.
//!
//! **Robust ranking** ([`robust_ranking`], `--rank robust`): by the score
//!
//! ```text
//!   ρ = s_min / L_res   [N/m],   s_min = min over the day of the capacity margin (SPEC §11),
//!                                L_res = Σ_j max_t L_j (Eq. 33),
//! ```
//!
//! with `s_min` the **continuous-time** minimum ([`super::continuous`], located between the
//! samples to 1 ms; the sampled minimum only when the sweep did not refine, e.g. a table
//! rebuilt without that column): the worst-case capacity margin bought per metre of reserved
//! cable, largest first; ties by the
//! larger `s_min`, then grid order; layouts without margins (rejected, or margins not computed)
//! last. A layout infeasible at some instant has `s_min < 0` and so ranks below every layout
//! feasible all day. [`robust_pareto_front`]: the layouts feasible at every step that no other
//! such layout beats on all three of lightweight (Eq. 33, smaller), worst-case margin
//! (`s_min`, larger) and continuity (Eq. 30, smaller).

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

/// How `omega-cable sweep` ranks layouts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum RankBy {
    /// Feasibility and Eq. 32 classes, then lightest ([`ranking`]).
    #[default]
    Lightweight,
    /// Largest worst-case capacity margin per metre of cable ([`robust_ranking`]).
    Robust,
}

/// The robust score ρ = s_min / L_res (N/m) of a layout, if it has margins.
pub fn robust_score(s: &LayoutSummary) -> Option<f64> {
    let f = s.figures?;
    let m = f.margins?;
    Some(m.worst_capacity_margin_n() / f.reserved_cable_length_m)
}

/// Indices of `layouts` by the robust score, best first (see the module doc).
pub fn robust_ranking(layouts: &[LayoutSummary]) -> Vec<usize> {
    let key = |i: usize| {
        let s = &layouts[i];
        let m = s
            .figures
            .and_then(|f| f.margins)
            .map(|m| m.worst_capacity_margin_n());
        (robust_score(s), m)
    };
    let mut order: Vec<usize> = (0..layouts.len()).collect();
    order.sort_by(|&a, &b| {
        let (ra, ma) = key(a);
        let (rb, mb) = key(b);
        match (ra, rb) {
            (Some(x), Some(y)) => y
                .total_cmp(&x)
                .then(mb.unwrap_or(0.0).total_cmp(&ma.unwrap_or(0.0))),
            (Some(_), None) => std::cmp::Ordering::Less,
            (None, Some(_)) => std::cmp::Ordering::Greater,
            (None, None) => std::cmp::Ordering::Equal,
        }
        .then(a.cmp(&b))
    });
    order
}

/// Indices of the layouts feasible at every step (with margins) that are Pareto-optimal in
/// (Eq. 33 reserved length ↓, worst-case capacity margin ↑, Eq. 30 max tension step ↓),
/// lightest first.
pub fn robust_pareto_front(layouts: &[LayoutSummary]) -> Vec<usize> {
    let mut pts: Vec<(usize, f64, f64, f64)> = layouts
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let f = s.figures.filter(|f| f.feasible)?;
            let m = f.margins?;
            Some((
                i,
                f.reserved_cable_length_m,
                -m.worst_capacity_margin_n(),
                f.max_tension_step_n,
            ))
        })
        .collect();
    pts.sort_by(|a, b| {
        a.1.total_cmp(&b.1)
            .then(a.2.total_cmp(&b.2))
            .then(a.3.total_cmp(&b.3))
            .then(a.0.cmp(&b.0))
    });
    let dominates = |a: &(usize, f64, f64, f64), b: &(usize, f64, f64, f64)| {
        a.1 <= b.1 && a.2 <= b.2 && a.3 <= b.3 && (a.1 < b.1 || a.2 < b.2 || a.3 < b.3)
    };
    let mut front: Vec<(usize, f64, f64, f64)> = Vec::new();
    // Sorted by the first objective: a point can only be dominated by one before it, and a
    // dominated point's dominator is on the front or dominated by a front point.
    for p in pts {
        if !front.iter().any(|q| dominates(q, &p)) {
            front.push(p);
        }
    }
    front.into_iter().map(|p| p.0).collect()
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
    /// How [`Self::ranking`] ranks.
    pub rank_by: RankBy,
    /// Grid indices best first.
    pub ranking: Vec<usize>,
    /// Grid indices by the robust score ([`robust_ranking`]), best first (empty without
    /// margins).
    pub robust_ranking: Vec<usize>,
    /// Pareto front of continuity (Eq. 30) vs lightweight (Eq. 33), lightest first.
    pub pareto_front: Vec<usize>,
    /// Pareto front of lightweight vs worst-case margin vs continuity ([`robust_pareto_front`]).
    pub robust_pareto_front: Vec<usize>,
    /// The layout carrying the largest constant Sun-following SRP force all day:
    /// (index, force in N).
    pub largest_solar_pressure_carried: Option<(usize, f64)>,
    /// The disturbance applied at every instant, as given (N; SRP reaction mode or none).
    pub disturbance_force_n: [f64; 3],
    /// SRP reaction mode applied at every instant (1 free-flying, 2 antenna station keeping).
    pub disturbance_srp_mode: Option<i32>,
    /// `--carry`: the constant Sun-following force (N) whose smallest tensionMax was sought.
    pub carry_force_n: Option<f64>,
    /// The smallest tensionMax of the layouts it was sought for ([`super::smallest_tension_max`]).
    pub tension_max_needs: Vec<super::TensionMaxNeed>,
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
        Self::ranked(
            base_parameters,
            step_s,
            days,
            grid,
            layouts,
            RankBy::Lightweight,
        )
    }

    /// [`Self::new`] ranked by `rank_by`.
    pub fn ranked(
        base_parameters: Parameters,
        step_s: f64,
        days: f64,
        grid: SweepGrid,
        layouts: Vec<LayoutSummary>,
        rank_by: RankBy,
    ) -> Self {
        let has_margins = layouts
            .iter()
            .any(|s| s.figures.is_some_and(|f| f.margins.is_some()));
        let robust = if has_margins {
            robust_ranking(&layouts)
        } else {
            Vec::new()
        };
        let ranking = match rank_by {
            RankBy::Robust if has_margins => robust.clone(),
            _ => ranking(&layouts),
        };
        let rank_by = if has_margins {
            rank_by
        } else {
            RankBy::Lightweight
        };
        let pareto_front = pareto_front(&layouts);
        let robust_front = robust_pareto_front(&layouts);
        let largest = layouts
            .iter()
            .enumerate()
            .filter_map(|(i, s)| {
                let f = s.figures.filter(|f| f.feasible)?;
                Some((i, f.margins?.min_solar_pressure_margin_n))
            })
            .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)));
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
            rank_by,
            ranking,
            robust_ranking: robust,
            pareto_front,
            robust_pareto_front: robust_front,
            largest_solar_pressure_carried: largest,
            disturbance_force_n: [0.0; 3],
            disturbance_srp_mode: None,
            carry_force_n: None,
            tension_max_needs: Vec::new(),
            paper_layout,
            layouts,
        }
    }
}
