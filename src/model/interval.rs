//! The continuous-time minimum of the capacity margin over one communication interval (issue
//! 13 item 3): what the FMU reports as `intervalMinCapacityMargin` and the day run as the column
//! `interval_min_capacity_margin_N`, and the report once per pass below the margin of a
//! configurable disturbance (`marginWarningForce`, N; 0 — the default — disables it: the
//! paper's own layout passes through singular instants four times a day, where the margin is
//! 0; the FMI status of the report is `conditionStatus`'s, OK by default). Also the one bounded minimiser
//! ([`brent_minimize`]) the analysis layer's refinement uses ([`crate::analysis::continuous`]).
//!
//! # Interval rule (cheap enough for every FMU step)
//!
//! At the communication points t_k the margin s_k is computed anyway. The monitor keeps s_k and
//! the slope of s arriving at t_k. Over `[t_k, t_{k+1}]` the minimum is `min(s_k, s_{k+1})`
//! unless the margin leaves t_k decreasing (slope < 0) and arrives at t_{k+1} increasing: then
//! the interval holds an interior local minimum, refined by Brent on the model's exact
//! evaluation ([`crate::model::Mechanism::capacity_margin_at`]) to [`VALUE_TOLERANCE_N`] in
//! value (at the interval's end slopes) or [`TIME_TOLERANCE_S`] in time, whichever is reached
//! first: first within ±1 s of the intersection of the two end tangents when that window
//! brackets a minimum (a V-shaped singular pass: ~16 evaluations), else on the whole interval
//! (~27). The search evaluates at [`MarginAccuracy::Search`] (the cheap kernel path down to the
//! rank test), the instant found once more at [`MarginAccuracy::Reported`]: that value is the
//! output. The slope at
//! t_{k+1} is the secant when the margin rose over the interval, and otherwise a one-sided
//! difference over `δ = min(1 s, h/8)` (one extra evaluation, on about half the steps). An
//! interval whose margin dips and recovers between two samples with a positive slope at t_k is
//! not refined (the analysis layer's [`crate::analysis::continuous`] bounds that case); the
//! singular passes of the paper's layout are V-shaped dips, always caught (tested).
//!
//! The inputs (external wrench) are held over the interval at their values of the step (the
//! co-simulation zero-order hold).

use serde::{Deserialize, Serialize};

use super::capacity::MarginAccuracy;

/// Time tolerance of the refined minima (s).
pub const TIME_TOLERANCE_S: f64 = 1e-3;

/// Value tolerance of the interval rule (N): its search in time stops at
/// `max(TIME_TOLERANCE_S, VALUE_TOLERANCE_N / (4 L))`, `L` the larger end slope of the interval
/// (N/s), i.e. once the margin can change by at most this much across the remaining bracket.
/// Within a convex dip or a V-shaped singular pass no slope exceeds the end slopes, so the
/// reported minimum is within this of the true one. It matters at the singular passes: there
/// the rank test finds `J_b` rank deficient over ≈ 20 ms around the instant, the margin is
/// ≈ 0 throughout (a flat zonotope has no interior), and the paper's V (4.4e-3 N/s) stops at
/// ≈ 6 ms instead of 1 ms: 3 evaluations fewer per pass.
pub const VALUE_TOLERANCE_N: f64 = 1e-4;

/// Bounded Brent minimisation of `f` on `[a, b]` (golden section with parabolic steps; the
/// algorithm of Brent 1973 / scipy's `fminbound`) to an absolute tolerance `xtol` in x.
/// Returns `(x, f(x), evaluations)`. `f` should be unimodal on `[a, b]`; otherwise a local
/// minimum is found.
pub fn brent_minimize(
    f: &mut impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    xtol: f64,
) -> (f64, f64, usize) {
    const GOLDEN: f64 = 0.381_966_011_250_105_1; // (3 − √5)/2
    const REL: f64 = 1e-12;
    const MAX_EVALUATIONS: usize = 200;
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut fulc = a + GOLDEN * (b - a);
    let (mut nfc, mut xf) = (fulc, fulc);
    let (mut rat, mut e) = (0.0_f64, 0.0_f64);
    let mut fx = f(xf);
    let mut evaluations = 1;
    let (mut ffulc, mut fnfc) = (fx, fx);
    let mut xm = 0.5 * (a + b);
    let mut tol1 = REL * xf.abs() + xtol / 3.0;
    let mut tol2 = 2.0 * tol1;
    while (xf - xm).abs() > tol2 - 0.5 * (b - a) && evaluations < MAX_EVALUATIONS {
        let mut golden = true;
        if e.abs() > tol1 {
            golden = false;
            let mut r = (xf - nfc) * (fx - ffulc);
            let mut q = (xf - fulc) * (fx - fnfc);
            let mut p = (xf - fulc) * q - (xf - nfc) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            r = e;
            e = rat;
            if p.abs() < (0.5 * q * r).abs() && p > q * (a - xf) && p < q * (b - xf) {
                rat = p / q;
                let x = xf + rat;
                if (x - a) < tol2 || (b - x) < tol2 {
                    rat = if xm >= xf { tol1 } else { -tol1 };
                }
            } else {
                golden = true;
            }
        }
        if golden {
            e = if xf >= xm { a - xf } else { b - xf };
            rat = GOLDEN * e;
        }
        let step = if rat >= 0.0 { 1.0 } else { -1.0 } * rat.abs().max(tol1);
        let x = xf + step;
        let fu = f(x);
        evaluations += 1;
        if fu <= fx {
            if x >= xf {
                a = xf;
            } else {
                b = xf;
            }
            (fulc, ffulc) = (nfc, fnfc);
            (nfc, fnfc) = (xf, fx);
            (xf, fx) = (x, fu);
        } else {
            if x < xf {
                a = x;
            } else {
                b = x;
            }
            if fu <= fnfc || nfc == xf {
                (fulc, ffulc) = (nfc, fnfc);
                (nfc, fnfc) = (x, fu);
            } else if fu <= ffulc || fulc == xf || fulc == nfc {
                (fulc, ffulc) = (x, fu);
            }
        }
        xm = 0.5 * (a + b);
        tol1 = REL * xf.abs() + xtol / 3.0;
        tol2 = 2.0 * tol1;
    }
    (xf, fx, evaluations)
}

/// Half-width of the window tried around the tangents' intersection (s).
const TANGENT_WINDOW_S: f64 = 1.0;

/// The end slopes are known, so the minimum of a V-shaped dip (a singular pass) lies near the
/// intersection x of the two end tangents: when `f(x) ≤ f(x ± w)` (three evaluations) the
/// window `[x − w, x + w]` brackets a local minimum and Brent needs ~14 evaluations instead of
/// ~27 on the whole interval. None: no such bracket (then the whole interval is searched).
fn tangent_bracket(
    f: &mut impl FnMut(f64) -> f64,
    (a, fa, sa): (f64, f64, f64),
    (b, fb, sb): (f64, f64, f64),
) -> Option<(f64, f64)> {
    let x = ((fb - fa) + sa * a - sb * b) / (sa - sb);
    let w = TANGENT_WINDOW_S.min(0.25 * (b - a));
    if !(x.is_finite() && x - w > a && x + w < b) {
        return None;
    }
    let c = f(x);
    (c <= f(x - w) && c <= f(x + w)).then_some((x - w, x + w))
}

/// The running state of the interval rule (module doc), carried in the FMU state.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct IntervalMinimum {
    /// A previous capacity margin exists.
    started: bool,
    /// Time of the last sample (s).
    last_time: f64,
    /// Capacity margin at the last sample (N).
    last_capacity: f64,
    /// Slope of the capacity margin arriving at the last sample (N/s).
    last_slope: f64,
    /// Minimum over the last interval (N).
    min: f64,
    /// Its instant (s).
    min_time: f64,
    /// The last interval was below the warning force.
    below: bool,
    /// Passes below the warning force so far.
    passes: u64,
    /// Intervals refined so far.
    refined: u64,
}

impl IntervalMinimum {
    /// Minimum of the capacity margin over the last interval (N; the sample's own value at the
    /// first sample, 0 before any).
    pub fn min(&self) -> f64 {
        self.min
    }
    /// The instant of [`Self::min`] (s).
    pub fn min_time(&self) -> f64 {
        self.min_time
    }
    /// Passes below the warning force so far (a pass: consecutive intervals below it).
    pub fn passes(&self) -> u64 {
        self.passes
    }
    /// Intervals refined by Brent so far.
    pub fn refined(&self) -> u64 {
        self.refined
    }
    /// Every stored number is finite.
    pub fn is_finite(&self) -> bool {
        [
            self.last_time,
            self.last_capacity,
            self.last_slope,
            self.min,
            self.min_time,
        ]
        .iter()
        .all(|x| x.is_finite())
    }
    /// Push the capacity margin `capacity` (None: could not be computed; the state is kept)
    /// sampled at `t`, with `margin(τ, accuracy)` the exact capacity margin at any τ of the
    /// interval (the slopes and the search use [`MarginAccuracy::Search`], the minimum found is
    /// evaluated [`MarginAccuracy::Reported`]);
    /// `warning` the warning force (N; 0 or less: no warning). Returns true when this interval
    /// starts a new pass below `warning` (log the Warning once).
    pub fn push(
        &mut self,
        t: f64,
        capacity: Option<f64>,
        mut margin: impl FnMut(f64, MarginAccuracy) -> f64,
        warning: f64,
    ) -> bool {
        let Some(s) = capacity.filter(|s| s.is_finite()) else {
            return false;
        };
        if !self.started || t.partial_cmp(&self.last_time) != Some(std::cmp::Ordering::Greater) {
            // First sample (or no time elapsed): the interval is the instant itself; the slope
            // leaving it from one extra evaluation a second later.
            if !self.started {
                let d = 1.0;
                let ahead = margin(t + d, MarginAccuracy::Search);
                self.last_slope = if ahead.is_finite() {
                    (ahead - s) / d
                } else {
                    0.0
                };
            }
            self.started = true;
            self.min = s;
            self.min_time = t;
        } else {
            let h = t - self.last_time;
            let secant = (s - self.last_capacity) / h;
            let d = (h / 8.0).min(1.0);
            let tangent = |margin: &mut dyn FnMut(f64, MarginAccuracy) -> f64| {
                let before = margin(t - d, MarginAccuracy::Search);
                if before.is_finite() {
                    (s - before) / d
                } else {
                    secant
                }
            };
            // The secant when the margin rose; then, in an interval to refine, the tangent at
            // its end anyway (for the tangents' intersection).
            let end_slope = if secant < 0.0 || self.last_slope < 0.0 {
                tangent(&mut margin)
            } else {
                secant
            };
            let (mut m, mut mt) = if s < self.last_capacity {
                (s, t)
            } else {
                (self.last_capacity, self.last_time)
            };
            if self.last_slope < 0.0 && end_slope > 0.0 {
                self.refined += 1;
                let finite = |v: f64| if v.is_finite() { v } else { f64::INFINITY };
                let mut f = |x: f64| finite(margin(x, MarginAccuracy::Search));
                let (a, fa, sa) = (self.last_time, self.last_capacity, self.last_slope);
                let (lo, hi) =
                    tangent_bracket(&mut f, (a, fa, sa), (t, s, end_slope)).unwrap_or((a, t));
                let slope = sa.abs().max(end_slope.abs());
                let xtol = TIME_TOLERANCE_S.max(VALUE_TOLERANCE_N / (4.0 * slope));
                let (x, _, _) = brent_minimize(&mut f, lo, hi, xtol);
                let v = finite(margin(x, MarginAccuracy::Reported));
                if v < m {
                    (m, mt) = (v, x);
                }
            }
            self.min = m;
            self.min_time = mt;
            self.last_slope = end_slope;
        }
        self.last_time = t;
        self.last_capacity = s;
        let below = warning > 0.0 && self.min < warning;
        let new_pass = below && !self.below;
        self.below = below;
        if new_pass {
            self.passes += 1;
        }
        new_pass
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_smooth_and_kinked_minima_to_the_tolerance() {
        let (x, fx, n) = brent_minimize(&mut |x: f64| (x - 1.234_567).powi(2), 0.0, 3.0, 1e-6);
        assert!((x - 1.234_567).abs() < 1e-6 && fx < 1e-11, "{x} {fx}");
        assert!(n < 20, "{n} evaluations on a parabola");
        let (x, _, n) = brent_minimize(&mut |x: f64| (x - 5609.16).abs(), 5400.0, 5760.0, 1e-3);
        assert!((x - 5609.16).abs() < 1e-3, "{x}");
        assert!(n < 60, "{n}");
    }

    #[test]
    fn a_curved_asymmetric_dip_is_found_to_the_value_tolerance() {
        // Arms −0.02 and +0.005 N/s with curvature: the tangents' intersection misses the
        // minimum (0 N at t = 510.3 s), the search has to find it.
        let f = |t: f64| {
            let x = t - 510.3;
            (if x < 0.0 { -0.02 * x } else { 0.005 * x }) + 1e-6 * x * x
        };
        let mut m = IntervalMinimum::default();
        for k in 0..3 {
            let t = k as f64 * 360.0;
            m.push(t, Some(f(t)), |t, _| f(t), 0.0);
        }
        assert_eq!(m.refined(), 1);
        assert!(
            (0.0..=VALUE_TOLERANCE_N).contains(&m.min()),
            "{} N at {} s",
            m.min(),
            m.min_time()
        );
        assert!(
            (m.min_time() - 510.3).abs() <= VALUE_TOLERANCE_N / 0.005,
            "{m:?}"
        );
    }

    #[test]
    fn a_v_dip_between_samples_is_found_and_warned_once() {
        // V-shaped dip to 0 at t = 150 between samples 0, 360, 720 …
        let f = |t: f64| ((t - 510.0).abs() * 0.01).min(5.0);
        let mut m = IntervalMinimum::default();
        let mut warnings = 0;
        for k in 0..6 {
            let t = k as f64 * 360.0;
            if m.push(t, Some(f(t)), |t, _| f(t), 0.5) {
                warnings += 1;
            }
            if k == 2 {
                assert!(
                    m.min() < 1e-4 && (m.min_time() - 510.0).abs() < 1e-3,
                    "{m:?}"
                );
            }
        }
        assert_eq!(warnings, 1);
        assert_eq!(m.passes(), 1);
        assert_eq!(m.refined(), 1);
    }
}
