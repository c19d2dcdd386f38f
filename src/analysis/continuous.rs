//! Worst cases between samples (issue 13): the local minima of the SPEC §11 margins and of the
//! conditioning σ_min/σ_max of the scaled J_b, located in continuous time.
//!
//! Every day-level figure of a run is taken at the communication points (the [`time_grid`]);
//! the mechanism's worst moments fall between them. The paper's layout (50°, 60°, λ 60°) loses
//! rank at four instants a day, where the available wrench set collapses to a slab and the
//! capacity margin drops to ~1e-7 N while the 360-s grid never shows less than ~0.67 N.
//!
//! # Method
//!
//! 1. **Bracket** on the sample grid: every discrete local minimum `k` of the sampled sequence
//!    (`v_k < v_{k−1}` — or k the first sample — and `v_k ≤ v_{k+1}`) brackets a local minimum
//!    of the continuous function in `[t_{k−1}, t_{k+1}]` (clipped at the ends of the run).
//! 2. **Refine** each bracket with bounded Brent minimisation ([`brent_minimize`]: golden
//!    section with parabolic steps; the margins are continuous and piecewise smooth, σ_min is
//!    V-shaped at a rank loss) to [`TIME_TOLERANCE_S`] = 1 ms in time. The model is evaluated
//!    exactly at any t ([`Mechanism::margins_at`], [`Mechanism::capacity_margin_at`]: the one
//!    pipeline's attitude, kinematics and wrench, then the zonotope), never interpolated. The
//!    reported minimum is never above the sampled one.
//! 3. **Singular instants**: the minima of σ_min/σ_max of the scaled `Ĵ_b` (rows 4–6 divided
//!    by R_1, SPEC §11) refined to [`SINGULAR_TIME_TOLERANCE_S`]; a minimum below
//!    [`SINGULAR_RATIO`] = 1e-6 is a singular instant, reported with the **lost wrench
//!    direction**: the left singular vector of σ_min, a unit scaled wrench `(F, T/R_1)` the
//!    cables cannot produce at that instant. In a sweep (no SVD at every sample, for speed) a
//!    singular pass is counted at each refined capacity-margin minimum below
//!    [`SINGULAR_SCREEN_N`] whose σ_min/σ_max, refined within ±[`SINGULAR_WINDOW_S`], is below
//!    the threshold: a rank loss flattens Z, so the capacity margin there is
//!    `s ≤ r √m σ_min ≈ 0` (r = (F_max − F_min)/2, m cables: the width of Z along the lost
//!    direction), and its minimum lies at the singular instant (both tested equal on the
//!    paper's layout and on (40°, 70°, 50°)).
//!
//! # What bracketing can miss: a Lipschitz bound
//!
//! A dip narrower than the grid between two samples of a monotone stretch forms no discrete
//! local minimum and is not bracketed. How deep it could be is bounded: while the required
//! wrench is available, the capacity margin is the distance of ŵ to the boundary of Z, i.e.
//! `s(t) = min_{|n|=1} (h_{Z(t)}(n) − n·ŵ(t))` with the support function
//! `h_Z(n) = Σ_j max(F_min n·ĵ_j, F_max n·ĵ_j)`. Each term is Lipschitz in t with constant
//! `L = F_s Σ_j |dĵ_j/dt| + |dŵ/dt|` (F_s = max(|F_min|, |F_max|)), and so is their minimum
//! over n. With `v = A^(b1) V_j^1`, `d/dt v = ω × v`: `|dl_j/dt| ≤ |ω| |v_j| / L_j` and
//! `|d(v_j × l_j)/dt| ≤ |ω| |v_j| (1 + |v_j| / L_j)`, where ω is the concentrator's rate relative
//! to b. Over one interval of length Δt the rate is bounded by `|ω| + |ω̇| Δt/2` at either end
//! and the lengths by `L_j − |v_j| ω_sup Δt/2` (first order, the attitude law is smooth on the
//! scale of a day); `dŵ/dt` is a central difference (×1.1). Then on `[t_k, t_{k+1}]`
//!
//! ```text
//!   s(t) ≥ (s_k + s_{k+1} − L Δt) / 2,
//! ```
//!
//! and [`ContinuousDay::capacity_lower_bound_n`] is the smallest such bound over the day: no
//! minimum, bracketed or not, lies below it (tested against a dense scan). It is a certificate,
//! not an estimate: with the paper's 360-s grid it is loose (`L Δt` is a few N), and it shrinks
//! with the step as Δt².
//!
//! [`time_grid`]: crate::model::time_grid

use nalgebra::SMatrix;
use serde::Serialize;

use super::disturbance::Disturbance;
use crate::model::capacity::MarginAccuracy;
pub use crate::model::interval::{TIME_TOLERANCE_S, brent_minimize};
use crate::model::margins::DIRECTIONS;
use crate::model::{CABLE_COUNT, Mechanism, Model, Parameters, StructureMatrix, time_grid};

/// Time tolerance of the singular instants (s): tighter, so that σ_min/σ_max at the reported
/// instant is at the level of the rank loss itself.
pub const SINGULAR_TIME_TOLERANCE_S: f64 = 1e-6;
/// σ_min/σ_max of the scaled `Ĵ_b` below which an instant is singular.
pub const SINGULAR_RATIO: f64 = 1e-6;
/// A sweep looks for a singular pass at each refined capacity-margin minimum below this (N).
pub const SINGULAR_SCREEN_N: f64 = 1e-2;
/// Half-width of the window in which a sweep refines σ_min/σ_max around such a minimum (s).
pub const SINGULAR_WINDOW_S: f64 = 2.0;
/// Safety factor on the finite-difference wrench rate of the Lipschitz bound.
const WRENCH_RATE_FACTOR: f64 = 1.1;

/// Indices of the discrete local minima of `values` (see the module doc): `v_k < v_{k−1}` (or
/// k = 0) and `v_k ≤ v_{k+1}` (or k the last). A constant run counts once, at its first index.
/// Non-finite values are never minima.
pub fn local_minima(values: &[f64]) -> Vec<usize> {
    let n = values.len();
    (0..n)
        .filter(|&k| {
            let v = values[k];
            v.is_finite()
                && (k == 0 || v < values[k - 1] || !values[k - 1].is_finite())
                && (k + 1 == n || v <= values[k + 1] || !values[k + 1].is_finite())
        })
        .collect()
}

/// The bracket `[t_{k−1}, t_{k+1}]` of sample `k` (clipped at the ends).
fn bracket(times: &[f64], k: usize) -> (f64, f64) {
    (
        times[k.saturating_sub(1)],
        times[(k + 1).min(times.len() - 1)],
    )
}

/// One local minimum located in continuous time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContinuousMinimum {
    /// Instant of the minimum (s), to [`TIME_TOLERANCE_S`].
    pub time_s: f64,
    /// The minimum (N for margins; σ_min/σ_max for the conditioning).
    pub value: f64,
    /// The sample that bracketed it (s).
    pub sampled_time_s: f64,
    /// The value at that sample.
    pub sampled_value: f64,
}

/// An instant where the scaled `Ĵ_b` loses rank (σ_min/σ_max < [`SINGULAR_RATIO`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SingularInstant {
    /// The instant (s), to [`SINGULAR_TIME_TOLERANCE_S`].
    pub time_s: f64,
    /// σ_min/σ_max of the scaled `Ĵ_b` there.
    pub ratio: f64,
    /// The lost wrench direction: the unit left singular vector of σ_min in the scaled wrench
    /// space, force part (body frame).
    pub lost_force: [f64; 3],
    /// Its torque part, divided by R_1 (body frame, about O_b).
    pub lost_torque_per_r1: [f64; 3],
}

/// The conditioning of the scaled structure matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conditioning {
    /// σ_min/σ_max.
    pub ratio: f64,
    /// Left singular vector of σ_min (scaled wrench space, unit).
    pub lost_direction: [f64; 6],
}

/// σ_min/σ_max of `Ĵ_b` (rows 4–6 of `structure` divided by `length`) and the left singular
/// vector of σ_min.
pub fn conditioning(structure: &StructureMatrix, length: f64) -> Conditioning {
    let mut scaled: SMatrix<f64, 6, CABLE_COUNT> = *structure;
    for i in 3..6 {
        for j in 0..CABLE_COUNT {
            scaled[(i, j)] /= length;
        }
    }
    let svd = nalgebra::SVD::new(scaled, true, false);
    let sv = svd.singular_values;
    let (mut imin, mut smax) = (0, 0.0_f64);
    for i in 0..sv.len() {
        if sv[i] < sv[imin] {
            imin = i;
        }
        smax = smax.max(sv[i]);
    }
    let mut lost = [0.0; 6];
    if let Some(u) = svd.u {
        for (i, l) in lost.iter_mut().enumerate() {
            *l = u[(i, imin)];
        }
    }
    Conditioning {
        ratio: if smax > 0.0 { sv[imin] / smax } else { 0.0 },
        lost_direction: lost,
    }
}

/// Exact evaluations of one layout at any instant.
struct Probe<'a> {
    mechanism: &'a Mechanism,
    parameters: &'a Parameters,
    disturbance: &'a Disturbance,
    evaluations: usize,
}

impl<'a> Probe<'a> {
    fn new(model: &'a Model, disturbance: &'a Disturbance) -> Self {
        Self {
            mechanism: model.mechanism(),
            parameters: model.parameters(),
            disturbance,
            evaluations: 0,
        }
    }
    /// Capacity margin (N); +∞ if it cannot be computed (never expected).
    fn capacity(&mut self, t: f64) -> f64 {
        self.evaluations += 1;
        self.mechanism
            .capacity_margin_at(
                self.parameters,
                t,
                &self.disturbance.external(t),
                MarginAccuracy::Reported,
            )
            .unwrap_or(f64::INFINITY)
    }
    /// Directional margin `k` ([`crate::model::DisturbanceMargins::directional`] order).
    fn directional(&mut self, k: usize, t: f64) -> f64 {
        self.evaluations += 1;
        if k == 0 {
            return self
                .mechanism
                .solar_pressure_margin_at(self.parameters, t, &self.disturbance.external(t))
                .unwrap_or(f64::INFINITY);
        }
        self.mechanism
            .margins_at(self.parameters, t, &self.disturbance.external(t))
            .map_or(f64::INFINITY, |m| m.directional()[k])
    }
    fn conditioning(&mut self, t: f64) -> Conditioning {
        self.evaluations += 1;
        let m = self.mechanism.mechanics(t, &self.disturbance.external(t));
        conditioning(&m.cables.structure, self.mechanism.margin_length())
    }
    /// Refine every discrete local minimum of `values` (sampled at `times`) of the function
    /// `f`, skipping samples at or below `floor` (a directional margin cannot go below 0).
    fn refine_all(
        &mut self,
        times: &[f64],
        values: &[f64],
        floor: f64,
        xtol: f64,
        f: &mut impl FnMut(&mut Self, f64) -> f64,
    ) -> Vec<ContinuousMinimum> {
        local_minima(values)
            .into_iter()
            .map(|k| {
                let (a, b) = bracket(times, k);
                let sampled = ContinuousMinimum {
                    time_s: times[k],
                    value: values[k],
                    sampled_time_s: times[k],
                    sampled_value: values[k],
                };
                if values[k] <= floor || a == b {
                    return sampled;
                }
                let (x, v, _) = brent_minimize(&mut |t| f(self, t), a, b, xtol);
                if v < values[k] {
                    ContinuousMinimum {
                        time_s: x,
                        value: v,
                        ..sampled
                    }
                } else {
                    sampled
                }
            })
            .collect()
    }
}

/// The continuous-time worst cases of one layout over a run ([`analyse_day`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContinuousDay {
    /// Step of the sample grid (s).
    pub step_s: f64,
    /// Samples of the grid.
    pub samples: usize,
    /// Every local minimum of the capacity margin (N), in time order.
    pub capacity: Vec<ContinuousMinimum>,
    /// Every local minimum of each directional margin (N), in
    /// [`crate::model::DisturbanceMargins::directional`] order (SRP, +X, −X, +Y, −Y, +Z, −Z).
    pub directional: Vec<Vec<ContinuousMinimum>>,
    /// Every local minimum of σ_min/σ_max of the scaled `Ĵ_b`.
    pub conditioning: Vec<ContinuousMinimum>,
    /// The singular instants (σ_min/σ_max < [`SINGULAR_RATIO`]).
    pub singular: Vec<SingularInstant>,
    /// Largest Lipschitz constant of the capacity margin over the intervals (N/s).
    pub lipschitz_n_per_s: f64,
    /// No value of the capacity margin over the run lies below this (N; the module doc's
    /// bound; −∞ when the wrench is not available at some sample).
    pub capacity_lower_bound_n: f64,
    /// Sampled minimum of the capacity margin (N).
    pub sampled_min_capacity_n: f64,
    /// Model evaluations spent on the refinement (not counting the samples).
    pub evaluations: usize,
}

fn overall(minima: &[ContinuousMinimum]) -> Option<ContinuousMinimum> {
    minima
        .iter()
        .copied()
        .min_by(|a, b| a.value.total_cmp(&b.value))
}

impl ContinuousDay {
    /// The smallest capacity margin in continuous time.
    pub fn min_capacity(&self) -> Option<ContinuousMinimum> {
        overall(&self.capacity)
    }
    /// The smallest directional margin `k` in continuous time.
    pub fn min_directional(&self, k: usize) -> Option<ContinuousMinimum> {
        self.directional.get(k).and_then(|m| overall(m))
    }
}

/// Lipschitz constant of the capacity margin at sample `t` valid for ±`half` s around it (the
/// module doc's bound).
fn lipschitz_at(model: &Model, disturbance: &Disturbance, t: f64, half: f64) -> f64 {
    let mech = model.mechanism();
    let p = model.parameters();
    let m = mech.mechanics(t, &disturbance.external(t));
    let r1 = mech.margin_length();
    let omega =
        m.attitude.concentrator_rate.norm() + m.attitude.concentrator_rate_derivative.norm() * half;
    let f_s = p.tension_min.abs().max(p.tension_max.abs());
    let mut sum = 0.0;
    for j in 0..CABLE_COUNT {
        let v = m.cables.concentrator_points[j].norm();
        let length = (m.cables.lengths[j] - v * omega * half).max(f64::MIN_POSITIVE);
        let dl = omega * v / length;
        let dm = omega * v + v * dl;
        sum += dl + dm / r1;
    }
    let h = 1.0;
    let scaled = |t: f64| {
        let w = mech.mechanics(t, &disturbance.external(t)).wrench;
        nalgebra::Vector6::new(w[0], w[1], w[2], w[3] / r1, w[4] / r1, w[5] / r1)
    };
    let dw = (scaled(t + h) - scaled(t - h)).norm() / (2.0 * h);
    f_s * sum + WRENCH_RATE_FACTOR * dw
}

/// Bracket and refine every local minimum of the capacity margin, the seven directional
/// margins and σ_min/σ_max of `model`'s layout over [`time_grid`]`(0, days · 86 400 s, step)`
/// with the external wrench of `disturbance`; list the singular instants and the Lipschitz
/// lower bound (module doc).
pub fn analyse_day(
    model: &Model,
    disturbance: &Disturbance,
    step: f64,
    days: f64,
) -> ContinuousDay {
    let times: Vec<f64> = time_grid(0.0, days * super::DAY_S, step).collect();
    let mut probe = Probe::new(model, disturbance);
    let p = *model.parameters();
    let mech = model.mechanism();
    let mut capacity = Vec::with_capacity(times.len());
    let mut directional: Vec<Vec<f64>> = (0..DIRECTIONS)
        .map(|_| Vec::with_capacity(times.len()))
        .collect();
    let mut cond = Vec::with_capacity(times.len());
    for &t in &times {
        let ext = disturbance.external(t);
        match mech.margins_at(&p, t, &ext) {
            Ok(m) => {
                capacity.push(m.capacity);
                for (k, d) in m.directional().iter().enumerate() {
                    directional[k].push(*d);
                }
            }
            Err(_) => {
                capacity.push(f64::NAN);
                directional.iter_mut().for_each(|d| d.push(f64::NAN));
            }
        }
        let m = mech.mechanics(t, &ext);
        cond.push(conditioning(&m.cables.structure, mech.margin_length()).ratio);
    }
    let cap = probe.refine_all(
        &times,
        &capacity,
        f64::NEG_INFINITY,
        TIME_TOLERANCE_S,
        &mut |p, t| p.capacity(t),
    );
    let dirs: Vec<Vec<ContinuousMinimum>> = (0..DIRECTIONS)
        .map(|k| {
            probe.refine_all(
                &times,
                &directional[k],
                0.0,
                TIME_TOLERANCE_S,
                &mut |p, t| p.directional(k, t),
            )
        })
        .collect();
    let conditioning_minima = probe.refine_all(
        &times,
        &cond,
        f64::NEG_INFINITY,
        SINGULAR_TIME_TOLERANCE_S,
        &mut |p, t| p.conditioning(t).ratio,
    );
    let singular = conditioning_minima
        .iter()
        .filter(|m| m.value < SINGULAR_RATIO)
        .map(|m| singular_instant(&mut probe, m.time_s))
        .collect();
    // Lipschitz bound per interval.
    let mut lipschitz = 0.0_f64;
    let mut bound = f64::INFINITY;
    let rates: Vec<f64> = times
        .windows(2)
        .map(|w| 0.5 * (w[1] - w[0]))
        .chain(std::iter::once(0.0))
        .enumerate()
        .map(|(k, half)| {
            let half = if k + 1 == times.len() && k > 0 {
                0.5 * (times[k] - times[k - 1])
            } else {
                half
            };
            lipschitz_at(model, disturbance, times[k], half)
        })
        .collect();
    for k in 0..times.len().saturating_sub(1) {
        let l = rates[k].max(rates[k + 1]);
        lipschitz = lipschitz.max(l);
        let (s0, s1) = (capacity[k], capacity[k + 1]);
        let b = if s0 >= 0.0 && s1 >= 0.0 {
            0.5 * (s0 + s1 - l * (times[k + 1] - times[k]))
        } else {
            f64::NEG_INFINITY
        };
        bound = bound.min(b);
    }
    if times.len() == 1 {
        bound = capacity[0];
    }
    let sampled_min_capacity_n = capacity.iter().copied().fold(f64::INFINITY, f64::min);
    ContinuousDay {
        step_s: step,
        samples: times.len(),
        capacity: cap,
        directional: dirs,
        conditioning: conditioning_minima,
        singular,
        lipschitz_n_per_s: lipschitz,
        capacity_lower_bound_n: bound,
        sampled_min_capacity_n,
        evaluations: probe.evaluations,
    }
}

fn singular_instant(probe: &mut Probe<'_>, t: f64) -> SingularInstant {
    let c = probe.conditioning(t);
    let d = c.lost_direction;
    SingularInstant {
        time_s: t,
        ratio: c.ratio,
        lost_force: [d[0], d[1], d[2]],
        lost_torque_per_r1: [d[3], d[4], d[5]],
    }
}

/// The capacity and Sun-following margins of `model` every `fine` s over `[center − half,
/// center + half]` (clipped at 0) and at the samples of the grid of step `step` in it:
/// `(fine, samples)`, each `(t s, capacity N, Sun-following N)` (what the day command's
/// `continuous_margin.png` plots).
#[allow(clippy::type_complexity)]
pub fn margin_window(
    model: &Model,
    disturbance: &Disturbance,
    center: f64,
    half: f64,
    fine: f64,
    step: f64,
) -> (Vec<(f64, f64, f64)>, Vec<(f64, f64, f64)>) {
    let (a, b) = ((center - half).max(0.0), center + half);
    let at = |t: f64| {
        let ext = disturbance.external(t);
        let m = model.mechanism().margins_at(model.parameters(), t, &ext);
        m.map_or((t, f64::NAN, f64::NAN), |m| {
            (t, m.capacity, m.solar_pressure)
        })
    };
    let n = ((b - a) / fine).round() as usize;
    let dense = (0..=n).map(|i| at(a + i as f64 * fine)).collect();
    let k0 = (a / step).ceil() as u64;
    let k1 = (b / step).floor() as u64;
    let samples = (k0..=k1).map(|k| at(k as f64 * step)).collect();
    (dense, samples)
}

/// The continuous-time figures of one layout in a sweep ([`refine_sweep_layout`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContinuousFigures {
    /// Smallest capacity margin in continuous time (N).
    pub min_capacity_margin_n: f64,
    /// Its instant (s).
    pub min_capacity_margin_time_s: f64,
    /// Smallest Sun-following SRP margin in continuous time (N): the largest constant
    /// Sun-following force carried at *every* instant.
    pub min_solar_pressure_margin_n: f64,
    /// Singular passes per run (module doc: counted at the capacity-margin minima).
    pub singular_passes: usize,
    /// Model evaluations spent.
    pub evaluations: usize,
}

/// The refinement of one sweep layout: `times` the sample grid, `capacity` and `srp` the
/// sampled capacity and Sun-following margins there (what the sweep computed anyway).
pub fn refine_sweep_layout(
    model: &Model,
    disturbance: &Disturbance,
    times: &[f64],
    capacity: &[f64],
    srp: &[f64],
) -> ContinuousFigures {
    let mut probe = Probe::new(model, disturbance);
    let cap = probe.refine_all(
        times,
        capacity,
        f64::NEG_INFINITY,
        TIME_TOLERANCE_S,
        &mut |p, t| p.capacity(t),
    );
    let sun = probe.refine_all(times, srp, 0.0, TIME_TOLERANCE_S, &mut |p, t| {
        p.directional(0, t)
    });
    let mut singular_passes = 0;
    for m in cap.iter().filter(|m| m.value < SINGULAR_SCREEN_N) {
        let lo = (m.time_s - SINGULAR_WINDOW_S).max(times[0]);
        let hi = (m.time_s + SINGULAR_WINDOW_S).min(times[times.len() - 1]);
        let (_, ratio, _) = brent_minimize(
            &mut |t| probe.conditioning(t).ratio,
            lo,
            hi,
            SINGULAR_TIME_TOLERANCE_S,
        );
        if ratio < SINGULAR_RATIO {
            singular_passes += 1;
        }
    }
    let best = overall(&cap);
    ContinuousFigures {
        min_capacity_margin_n: best.map_or(f64::NAN, |m| m.value),
        min_capacity_margin_time_s: best.map_or(f64::NAN, |m| m.time_s),
        min_solar_pressure_margin_n: overall(&sun).map_or(f64::NAN, |m| m.value),
        singular_passes,
        evaluations: probe.evaluations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_minima_rules() {
        assert_eq!(local_minima(&[3.0, 1.0, 2.0, 2.0, 0.5]), [1, 4]);
        assert_eq!(local_minima(&[1.0, 1.0, 1.0]), [0]);
        assert_eq!(local_minima(&[1.0, 2.0, 2.0, 3.0]), [0]);
        assert_eq!(local_minima(&[2.0, f64::NAN, 1.0]), [0, 2]);
        assert!(local_minima(&[]).is_empty());
    }
}
