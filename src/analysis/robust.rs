//! The smallest `tensionMax` with which a layout carries a given constant disturbance all day
//! (issue 10 item 5).
//!
//! For fixed F_min the available wrench set `Z(F_max)` grows with F_max (a bigger tension box),
//! so "W(t) − σ e ∈ Z(F_max) at every instant" is monotone in F_max and bisection on F_max
//! finds the smallest one, to a relative 1e-9. The question is answered by the SPEC §11
//! margins ([`crate::model::margins`]), not by the allocator: the tension *target* F* plays no
//! part in feasibility (any F* in [F_min, F_max] gives a feasible allocation when one exists).
//! When even F_max = 1e9 N does not carry it (an instant where J_b is singular for that
//! direction, or the disturbance has a component off the range of J_b) the answer is `None`.

use serde::Serialize;

use super::sweep::{SharedTimeline, layout_parameters};
use crate::model::margins::DIRECTIONS;
use crate::model::{Model, Parameters, Sample};

/// Largest F_max tried (N).
pub const TENSION_MAX_CEILING: f64 = 1e9;

/// The answer for one layout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TensionMaxNeed {
    /// Grid index of the layout.
    pub index: usize,
    /// (φ, θ, λ) (°).
    pub angles_deg: (f64, f64, f64),
    /// Smallest F_max (N) with which the disturbance is carried at every instant; None when
    /// no F_max up to [`TENSION_MAX_CEILING`] does.
    pub tension_max_n: Option<f64>,
}

/// Every instant of `timeline` for the layout `angles_deg` of `base` (allocation included;
/// only the structure matrix and the wrench are used).
fn samples(timeline: &SharedTimeline, base: &Parameters, angles: (f64, f64, f64)) -> Vec<Sample> {
    match Model::new(layout_parameters(base, angles)) {
        Ok(mut model) => timeline
            .instants
            .iter()
            .map(|s| model.evaluate_with(s))
            .collect(),
        Err(_) => Vec::new(),
    }
}

/// Does the layout carry `force` N along direction `direction` (index into
/// [`crate::model::DisturbanceMargins::directional`]) at every instant, with F_max = `fmax`?
fn carries(
    model: &Model,
    p: &Parameters,
    samples: &[Sample],
    timeline: &SharedTimeline,
    direction: usize,
    force: f64,
    fmax: f64,
) -> bool {
    let p = Parameters {
        tension_max: fmax,
        tension_target: p.tension_target.min(fmax),
        ..*p
    };
    samples.iter().zip(&timeline.sun).all(|(s, sun)| {
        model
            .mechanism()
            .margins_with_sun(&p, s, sun)
            .is_ok_and(|m| m.capacity >= 0.0 && m.directional()[direction] >= force)
    })
}

/// The smallest F_max (N, F_min of `base`) with which layout `angles_deg` carries a constant
/// external force of `force` N along `direction` (0 = −ŝ, Sun-following SRP; 1…6 = +X, −X, +Y,
/// −Y, +Z, −Z) at every instant of `timeline`, on top of the timeline's own disturbance.
pub fn smallest_tension_max(
    timeline: &SharedTimeline,
    base: &Parameters,
    index: usize,
    angles_deg: (f64, f64, f64),
    direction: usize,
    force: f64,
) -> TensionMaxNeed {
    let mut need = TensionMaxNeed {
        index,
        angles_deg,
        tension_max_n: None,
    };
    let Ok(model) = Model::new(layout_parameters(base, angles_deg)) else {
        return need;
    };
    if direction >= DIRECTIONS {
        return need;
    }
    let samples = samples(timeline, base, angles_deg);
    let p = *model.parameters();
    let ok = |fmax: f64| carries(&model, &p, &samples, timeline, direction, force, fmax);
    let mut lo = p.tension_min;
    if ok(lo) {
        need.tension_max_n = Some(lo);
        return need;
    }
    let mut hi = p.tension_max.max(2.0 * lo);
    while !ok(hi) {
        lo = hi;
        hi *= 2.0;
        if hi > TENSION_MAX_CEILING {
            return need;
        }
    }
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    need.tension_max_n = Some(hi);
    need
}
