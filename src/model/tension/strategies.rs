//! Tension-distribution strategies on the 2-D feasible polygon (issue 14).
//!
//! Every strategy works in the null-space coordinates of SPEC §6: with a rank-6 `J_b` and
//! M = 8, every solution of `J_b F = W` is `F = F*·1 + g_p + N λ` (`N` orthonormal 8 × 2, `g_p`
//! the particular deviation closest to the target, see [`super::exact`]), and the bounds are
//! the 2M half-planes `F_min − F* − g_p,j ≤ N_j λ ≤ F_max − F* − g_p,j`. The strategies differ
//! only in which point λ of that polygon they pick:
//!
//! | [`Strategy`] | objective | method | exactness |
//! |---|---|---|---|
//! | `MinVariance` | `Σ (F_j − F*)²` (Eq. 29) | [`super::solve_exact`] (dual active set) | exact, KKT-verified |
//! | `MinNorm` | `Σ F_j²` (Borgstrom) | the same QP with target 0 | exact, KKT-verified |
//! | `Centroid` | area centroid of the polygon (Gouttefarde et al. 2015) | polygon by half-plane clipping, shoelace centroid | exact (closed form); mean of the vertices when the area is < 1e-12 of the bounding box (degenerate polygon) |
//! | `Chebyshev` | max_λ min_k dist(λ, edge k) (largest inscribed disc) | LP in (λ, r): every triple of polygon edges | exact (vertex enumeration of the LP); ties (two parallel binding edges) → midpoint of the optimal segment |
//! | `PNorm4` | `Σ (F_j − F*)⁴` (Gosselin & Grenier) | damped Newton in 2-D, then safeguarded 1-D Newton on the violated edges | to [`PNORM_TOLERANCE`] relative in λ |
//! | `RateLimited` | Eq. 29 with `|F_j − F_j,prev| ≤ δ` | the same dual active set with the rate box intersected into the bounds | exact; fallback to the unlimited optimum when empty |
//!
//! The Chebyshev distance is the Euclidean distance in λ, which (N orthonormal) is the
//! Euclidean norm of the tension change `ΔF = N Δλ` within `J_b ΔF = 0`: the radius `r` is the
//! largest internal redistribution of tension, in any direction, that keeps every cable within
//! its bounds.
//!
//! Rank-deficient `J_b`, M ≠ 8, empty polygon, `F_min > F_max` or non-finite input: every
//! strategy returns the minimum-variance answer of [`super::solve_exact`] with its status (the
//! documented infeasible/degenerate fallbacks), so the same status and feasibility record
//! ([`super::is_feasible`]) applies to every strategy. On the polygon path the status is
//! `Optimal` when the equality rule ([`super::equality_check`]) holds for the assembled,
//! clamped tensions and the method converged, `Degenerate` otherwise.
//!
//! No heap allocation: the polygon has at most 2M + 4 vertices in a stack array.
//!
//! Longer than 600 lines because the five strategies are short solvers on the one polygon
//! type and share its private helpers (clipping, vertex enumeration, clamping, assembly);
//! split per strategy when one grows.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra

use nalgebra::SMatrix;

use super::active_set::{NullSpaceQp, QpExit};
use super::exact::{all_finite, finish_with, particular_coefficients};
use super::verify::{equality_check, factor_transpose};
use super::{AllocationStatus, TensionBounds, TensionSolution, Wrench, solve_exact};

/// Stopping tolerance of the p-norm Newton iterations: relative step in λ (|Δλ| ≤ tol·scale,
/// scale = max(|F_min − F*|, |F_max − F*|, 1 N)).
pub const PNORM_TOLERANCE: f64 = 1e-12;

/// Reference step of δ1 (s): δ1 is a bound per 360 s step (Eq. 30); the rate-limited allocator
/// uses `δ = δ1 · Δt / 360 s` for a step Δt (a rate bound of δ1/360 N/s, so that on any 360 s
/// window covered by smaller steps the change never exceeds δ1).
pub const RATE_LIMIT_REFERENCE_STEP: f64 = 360.0;

/// A tension-distribution strategy (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    MinVariance,
    MinNorm,
    Centroid,
    Chebyshev,
    PNorm4,
}

/// Maximum polygon vertices for M cables: the bounding square plus one per half-plane.
const MAX_VERTS: usize = 40;

/// The 2-D problem data: `F = F*·1 + gp + N λ`, half-planes `lo_j ≤ N_j λ ≤ hi_j`.
#[derive(Debug, Clone, Copy)]
pub struct NullPolygon<const M: usize> {
    /// Null basis (first two rows used; `[[f64; M]; M]` for the active-set solver).
    pub basis: [[f64; M]; M],
    /// Particular deviation from the target.
    pub gp: [f64; M],
    pub lo: [f64; M],
    pub hi: [f64; M],
    /// Bound on |λ| (radius of the bounding square).
    pub radius: f64,
}

impl<const M: usize> NullPolygon<M> {
    /// The polygon of a rank-6, M = 8 problem; `None` for every other case (non-finite input,
    /// `F_min > F_max`, rank ≠ 6, null space ≠ 2-D).
    pub fn new(
        structure: &SMatrix<f64, 6, M>,
        wrench: &Wrench,
        bounds: &TensionBounds,
    ) -> Option<Self> {
        let finite = all_finite(structure.as_slice())
            && all_finite(wrench.as_slice())
            && bounds.min.is_finite()
            && bounds.max.is_finite()
            && bounds.target.is_finite();
        if !finite || bounds.min > bounds.max || M != 8 {
            return None;
        }
        let target = bounds.target;
        let mut w = [0.0; 6];
        for i in 0..6 {
            let row_sum: f64 = (0..M).map(|j| structure[(i, j)]).sum();
            w[i] = wrench[i] - row_sum * target;
        }
        let qr = factor_transpose(structure);
        if qr.rank != 6 {
            return None;
        }
        let mut v = [[0.0; M]; 3];
        v[0][6] = 1.0;
        v[1][7] = 1.0;
        v[2] = particular_coefficients(&qr, &w);
        qr.apply_q_many(&mut v, 3);
        let mut basis = [[0.0; M]; M];
        basis[0] = v[0];
        basis[1] = v[1];
        let gp = v[2];
        let (l, u) = (bounds.min - target, bounds.max - target);
        let mut lo = [0.0; M];
        let mut hi = [0.0; M];
        for j in 0..M {
            lo[j] = l - gp[j];
            hi[j] = u - gp[j];
        }
        let radius = (M as f64).sqrt() * l.abs().max(u.abs()) * 1.01 + 1.0;
        Some(Self {
            basis,
            gp,
            lo,
            hi,
            radius,
        })
    }

    /// Row j of N.
    #[inline]
    pub fn row(&self, j: usize) -> [f64; 2] {
        [self.basis[0][j], self.basis[1][j]]
    }

    /// Half-plane `c` as `a·λ ≤ b`: `c = 2j` lower bound of cable j, `2j + 1` upper.
    #[inline]
    pub fn half_plane(&self, c: usize) -> ([f64; 2], f64) {
        let j = c >> 1;
        let n = self.row(j);
        if c & 1 == 0 {
            ([-n[0], -n[1]], -self.lo[j])
        } else {
            (n, self.hi[j])
        }
    }

    /// Deviations `g = gp + N λ`.
    #[inline]
    pub fn deviations(&self, x: &[f64; 2]) -> [f64; M] {
        let mut g = self.gp;
        for j in 0..M {
            g[j] += self.basis[0][j] * x[0] + self.basis[1][j] * x[1];
        }
        g
    }

    /// The feasible polygon by clipping the bounding square with the 2M half-planes.
    pub fn clip(&self) -> Polygon {
        let r = self.radius;
        let mut poly = Polygon {
            v: [[0.0; 2]; MAX_VERTS],
            edge: [usize::MAX; MAX_VERTS],
            len: 4,
        };
        poly.v[0] = [-r, -r];
        poly.v[1] = [r, -r];
        poly.v[2] = [r, r];
        poly.v[3] = [-r, r];
        let mut out = poly;
        for c in 0..2 * M {
            let (a, b) = self.half_plane(c);
            out.len = 0;
            let n = poly.len;
            for i in 0..n {
                let p = poly.v[i];
                let q = poly.v[(i + 1) % n];
                let e = poly.edge[i];
                let sp = a[0] * p[0] + a[1] * p[1] - b;
                let sq = a[0] * q[0] + a[1] * q[1] - b;
                let inter = || {
                    let t = sp / (sp - sq);
                    [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]
                };
                if sp <= 0.0 {
                    out.push(p, e);
                    if sq > 0.0 {
                        out.push(inter(), c);
                    }
                } else if sq <= 0.0 {
                    out.push(inter(), e);
                }
            }
            if out.len == 0 {
                return out;
            }
            poly = out;
        }
        poly
    }
}

/// A convex polygon, counter-clockwise; `edge[i]` is the half-plane of the edge from `v[i]` to
/// `v[i+1]` (`usize::MAX` for the bounding square).
#[derive(Debug, Clone, Copy)]
pub struct Polygon {
    pub v: [[f64; 2]; MAX_VERTS],
    pub edge: [usize; MAX_VERTS],
    pub len: usize,
}

impl Polygon {
    #[inline]
    fn push(&mut self, p: [f64; 2], e: usize) {
        if self.len < MAX_VERTS {
            self.v[self.len] = p;
            self.edge[self.len] = e;
            self.len += 1;
        }
    }

    /// Signed area and area centroid (shoelace about the first vertex); the vertex mean when
    /// the area is below `1e-12 · scale²` (a degenerate polygon).
    pub fn centroid(&self, scale: f64) -> ([f64; 2], f64) {
        let n = self.len;
        let o = self.v[0];
        let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 1..n.saturating_sub(1) {
            let p = [self.v[i][0] - o[0], self.v[i][1] - o[1]];
            let q = [self.v[i + 1][0] - o[0], self.v[i + 1][1] - o[1]];
            let cr = p[0] * q[1] - q[0] * p[1];
            a2 += cr;
            cx += cr * (p[0] + q[0]);
            cy += cr * (p[1] + q[1]);
        }
        if a2.abs() > 2e-12 * scale * scale {
            ([o[0] + cx / (3.0 * a2), o[1] + cy / (3.0 * a2)], 0.5 * a2)
        } else {
            let (mut mx, mut my) = (0.0, 0.0);
            for p in &self.v[..n] {
                mx += p[0];
                my += p[1];
            }
            ([mx / n as f64, my / n as f64], 0.5 * a2)
        }
    }
}

/// Result details of [`solve_strategy`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StrategyReport {
    /// The polygon path was taken (rank 6, M = 8, non-empty polygon).
    pub polygon: bool,
    /// λ chosen (polygon path only).
    pub lambda: [f64; 2],
    /// Newton / LP iterations (p-norm: Newton steps; Chebyshev: triples tried).
    pub iterations: usize,
    /// The iterative method converged to its tolerance (always true for the exact ones).
    pub converged: bool,
}

/// Solve with `strategy`; see the module documentation.
pub fn solve_strategy<const M: usize>(
    strategy: Strategy,
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
) -> (TensionSolution<M>, StrategyReport) {
    let mut report = StrategyReport::default();
    match strategy {
        Strategy::MinVariance => {
            report.converged = true;
            return (solve_exact(structure, wrench, bounds).0, report);
        }
        Strategy::MinNorm => {
            report.converged = true;
            let b = TensionBounds {
                target: 0.0,
                ..*bounds
            };
            return (solve_exact(structure, wrench, &b).0, report);
        }
        _ => {}
    }
    let fallback = || solve_exact(structure, wrench, bounds).0;
    let Some(np) = NullPolygon::new(structure, wrench, bounds) else {
        return (fallback(), report);
    };
    let poly = np.clip();
    if poly.len < 1 {
        return (fallback(), report);
    }
    let scale = (bounds.min - bounds.target)
        .abs()
        .max((bounds.max - bounds.target).abs())
        .max(1.0);
    let (x, iterations, converged) = match strategy {
        Strategy::Centroid => (poly.centroid(scale).0, 0, true),
        Strategy::Chebyshev => chebyshev(&np, &poly, scale),
        Strategy::PNorm4 => p_norm(&np, &poly, 4, scale),
        Strategy::MinVariance | Strategy::MinNorm => unreachable!(),
    };
    report.polygon = true;
    report.lambda = x;
    report.iterations = iterations;
    report.converged = converged;
    let g = np.deviations(&x);
    let tensions = clamp_tensions(&g, bounds.target, bounds.min, bounds.max, None);
    (
        finish_polygon(structure, wrench, bounds, tensions, converged),
        report,
    )
}

/// `F* + g` clamped to `[F_min, F_max]` (and to the rate box `prev ± δ` when given), with
/// values within 1e-12 relative of a bound put on it.
fn clamp_tensions<const M: usize>(
    g: &[f64; M],
    target: f64,
    fmin: f64,
    fmax: f64,
    rate: Option<(&[f64; M], f64)>,
) -> [f64; M] {
    let snap = 1e-12 * fmin.abs().max(fmax.abs()).max(target.abs());
    let mut f = [0.0; M];
    for j in 0..M {
        let (mut lo, mut hi) = (fmin, fmax);
        if let Some((prev, d)) = rate {
            lo = lo.max(prev[j] - d);
            hi = hi.min(prev[j] + d);
        }
        let v = target + g[j];
        f[j] = if v <= lo + snap {
            lo
        } else if v >= hi - snap {
            hi
        } else {
            v
        };
        f[j] = f[j].clamp(fmin, fmax);
        if let Some((prev, d)) = rate {
            // `prev ± d` rounded: step towards prev until |F − prev| ≤ d holds as computed
            // (at most a few ulps; never leaves [F_min, F_max] since prev − d ≤ F ≤ prev + d
            // was only missed by rounding).
            for _ in 0..8 {
                if (f[j] - prev[j]).abs() <= d {
                    break;
                }
                let towards = if f[j] > prev[j] {
                    f[j].next_down()
                } else {
                    f[j].next_up()
                };
                f[j] = towards.clamp(fmin, fmax);
            }
        }
    }
    f
}

fn finish_polygon<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
    tensions: [f64; M],
    converged: bool,
) -> TensionSolution<M> {
    let status = if converged && equality_check(structure, wrench, &tensions).holds() {
        AllocationStatus::Optimal
    } else {
        AllocationStatus::Degenerate
    };
    finish_with(
        structure, wrench, tensions, bounds.min, bounds.max, status, None,
    )
}

/// Chebyshev centre: max r s.t. `a_k·λ + r|a_k| ≤ b_k` over the polygon's edges, by every
/// triple of edges (the LP optimum is a vertex of the 3-D LP); ties → midpoint of the extreme
/// maximisers.
fn chebyshev<const M: usize>(
    np: &NullPolygon<M>,
    poly: &Polygon,
    scale: f64,
) -> ([f64; 2], usize, bool) {
    let n = poly.len;
    // Edge constraints (distinct, proper ones).
    let mut a = [[0.0; 2]; MAX_VERTS];
    let mut b = [0.0; MAX_VERTS];
    let mut na = [0.0; MAX_VERTS];
    let mut k = 0;
    for i in 0..n {
        let c = poly.edge[i];
        if c == usize::MAX || poly.edge[..i].contains(&c) {
            continue;
        }
        let (ai, bi) = np.half_plane(c);
        let norm = ai[0].hypot(ai[1]);
        if norm < 1e-300 {
            continue;
        }
        a[k] = ai;
        b[k] = bi;
        na[k] = norm;
        k += 1;
    }
    if k < 3 {
        return (poly.centroid(scale).0, 0, true);
    }
    let tol = 1e-12 * scale;
    let mut best_r = f64::NEG_INFINITY;
    let mut first = [0.0; 2];
    let mut last = [0.0; 2];
    let mut tried = 0;
    for i in 0..k {
        for j in i + 1..k {
            for l in j + 1..k {
                tried += 1;
                // Solve [a_i na_i; a_j na_j; a_l na_l] [x y r]ᵀ = [b_i b_j b_l] (Cramer).
                let m = [
                    [a[i][0], a[i][1], na[i]],
                    [a[j][0], a[j][1], na[j]],
                    [a[l][0], a[l][1], na[l]],
                ];
                let rhs = [b[i], b[j], b[l]];
                let det = det3(&m);
                if det.abs() < 1e-14 {
                    continue;
                }
                let mut sol = [0.0; 3];
                for c in 0..3 {
                    let mut mc = m;
                    for r in 0..3 {
                        mc[r][c] = rhs[r];
                    }
                    sol[c] = det3(&mc) / det;
                }
                let r = sol[2];
                if r < best_r - tol {
                    continue;
                }
                let ok =
                    (0..k).all(|q| a[q][0] * sol[0] + a[q][1] * sol[1] + r * na[q] <= b[q] + tol);
                if !ok {
                    continue;
                }
                let p = [sol[0], sol[1]];
                if r > best_r + tol {
                    best_r = r;
                    first = p;
                    last = p;
                } else {
                    // Tie: keep the two extreme maximisers along the optimal segment.
                    let d_last = (p[0] - first[0]).hypot(p[1] - first[1]);
                    let d_cur = (last[0] - first[0]).hypot(last[1] - first[1]);
                    if d_last > d_cur {
                        last = p;
                    }
                }
            }
        }
    }
    if best_r == f64::NEG_INFINITY {
        return (poly.centroid(scale).0, tried, false);
    }
    (
        [0.5 * (first[0] + last[0]), 0.5 * (first[1] + last[1])],
        tried,
        true,
    )
}

#[inline]
fn det3(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Value, gradient and Hessian of `Σ g_j^p` (p even) at λ.
#[inline]
fn pnorm_derivs<const M: usize>(
    np: &NullPolygon<M>,
    x: &[f64; 2],
    p: i32,
) -> (f64, [f64; 2], [f64; 3]) {
    let g = np.deviations(x);
    let (mut f, mut gr, mut h) = (0.0, [0.0; 2], [0.0; 3]);
    let pf = p as f64;
    for j in 0..M {
        let n = np.row(j);
        let gp2 = g[j].powi(p - 2);
        let gp1 = gp2 * g[j];
        f += gp1 * g[j];
        let c1 = pf * gp1;
        gr[0] += c1 * n[0];
        gr[1] += c1 * n[1];
        let c2 = pf * (pf - 1.0) * gp2;
        h[0] += c2 * n[0] * n[0];
        h[1] += c2 * n[0] * n[1];
        h[2] += c2 * n[1] * n[1];
    }
    (f, gr, h)
}

/// `Σ (F_j − F*)^p` (p even) over the polygon: damped Newton for the unconstrained minimiser
/// from the minimum-variance point; if it lies outside, the constrained minimum lies on an
/// edge whose half-plane it violates (convexity), found by safeguarded Newton on the convex
/// 1-D restriction of each such edge.
fn p_norm<const M: usize>(
    np: &NullPolygon<M>,
    poly: &Polygon,
    p: i32,
    scale: f64,
) -> ([f64; 2], usize, bool) {
    let tol = PNORM_TOLERANCE * scale;
    // Start: the minimum-variance point (closest point of the polygon to the origin).
    let qp = NullSpaceQp {
        n: 2,
        basis: &np.basis,
        lo: &np.lo,
        hi: &np.hi,
    };
    let res = qp.solve_2d();
    let mut x = if res.exit == QpExit::Infeasible {
        poly.centroid(scale).0
    } else {
        [res.x[0], res.x[1]]
    };
    let mut iters = 0;
    let mut converged = false;
    let (mut f, mut gr, mut h) = pnorm_derivs(np, &x, p);
    while iters < 100 {
        iters += 1;
        let det = h[0] * h[2] - h[1] * h[1];
        if det.is_nan() || det <= 0.0 {
            break;
        }
        let d = [
            -(h[2] * gr[0] - h[1] * gr[1]) / det,
            -(h[0] * gr[1] - h[1] * gr[0]) / det,
        ];
        let slope = gr[0] * d[0] + gr[1] * d[1];
        let mut t = 1.0;
        let mut accepted = false;
        for _ in 0..60 {
            let xn = [x[0] + t * d[0], x[1] + t * d[1]];
            let (fnew, gn, hn) = pnorm_derivs(np, &xn, p);
            if fnew <= f + 1e-4 * t * slope || t * d[0].hypot(d[1]) <= tol {
                x = xn;
                f = fnew;
                gr = gn;
                h = hn;
                accepted = true;
                break;
            }
            t *= 0.5;
        }
        if !accepted || t * d[0].hypot(d[1]) <= tol {
            converged = accepted;
            break;
        }
    }
    let inside = |y: &[f64; 2]| {
        (0..2 * M).all(|c| {
            let (a, b) = np.half_plane(c);
            a[0] * y[0] + a[1] * y[1] <= b + tol
        })
    };
    if converged && inside(&x) {
        return (x, iters, true);
    }
    // Boundary: edges whose half-plane the unconstrained minimiser violates (all edges when
    // Newton did not converge).
    let mut best = (f64::INFINITY, poly.v[0]);
    let mut all_ok = true;
    for i in 0..poly.len {
        let c = poly.edge[i];
        if c == usize::MAX {
            continue;
        }
        if converged {
            let (a, b) = np.half_plane(c);
            if a[0] * x[0] + a[1] * x[1] <= b {
                continue;
            }
        }
        let p0 = poly.v[i];
        let p1 = poly.v[(i + 1) % poly.len];
        let d = [p1[0] - p0[0], p1[1] - p0[1]];
        let len = d[0].hypot(d[1]);
        let at = |t: f64| [p0[0] + t * d[0], p0[1] + t * d[1]];
        let dphi = |t: f64| {
            let (_, g, h) = pnorm_derivs(np, &at(t), p);
            (
                g[0] * d[0] + g[1] * d[1],
                h[0] * d[0] * d[0] + 2.0 * h[1] * d[0] * d[1] + h[2] * d[1] * d[1],
            )
        };
        let t = if len <= tol {
            0.0
        } else {
            let (g0, _) = dphi(0.0);
            let (g1, _) = dphi(1.0);
            if g0 >= 0.0 {
                0.0
            } else if g1 <= 0.0 {
                1.0
            } else {
                let (mut lo, mut hi) = (0.0, 1.0);
                let mut t = 0.5;
                let mut ok = false;
                for _ in 0..100 {
                    iters += 1;
                    let (g, h2) = dphi(t);
                    if g > 0.0 {
                        hi = t;
                    } else {
                        lo = t;
                    }
                    let mut tn = if h2 > 0.0 {
                        t - g / h2
                    } else {
                        0.5 * (lo + hi)
                    };
                    if !(tn > lo && tn < hi) {
                        tn = 0.5 * (lo + hi);
                    }
                    if (tn - t).abs() * len <= tol || (hi - lo) * len <= tol {
                        t = tn;
                        ok = true;
                        break;
                    }
                    t = tn;
                }
                all_ok &= ok;
                t
            }
        };
        let y = at(t);
        let fy = pnorm_derivs(np, &y, p).0;
        if fy < best.0 {
            best = (fy, y);
        }
    }
    (best.1, iters, all_ok && best.0.is_finite())
}

/// Result of [`solve_rate_limited`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateLimitedSolution<const M: usize> {
    pub solution: TensionSolution<M>,
    /// `|F_j − F_j,prev| ≤ δ` holds for every cable (checked on the returned tensions); true
    /// without a previous tension vector.
    pub held: bool,
}

/// Minimum variance (Eq. 29) with `|F_j − previous_j| ≤ max_step` for every cable. Without
/// `previous`, or when the rate-limited polygon is empty (or the problem is not on the 2-D
/// polygon path), the unlimited optimum of [`super::solve_exact`] is returned and `held` is
/// whether that answer happens to respect the limit.
pub fn solve_rate_limited<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
    previous: Option<&[f64; M]>,
    max_step: f64,
) -> RateLimitedSolution<M> {
    let unlimited = || {
        let solution = solve_exact(structure, wrench, bounds).0;
        let held = previous.is_none_or(|prev| within(&solution.tensions, prev, max_step));
        RateLimitedSolution { solution, held }
    };
    let Some(prev) = previous else {
        return unlimited();
    };
    if max_step.is_nan() || max_step < 0.0 || !all_finite(prev) {
        return unlimited();
    }
    let Some(mut np) = NullPolygon::new(structure, wrench, bounds) else {
        return unlimited();
    };
    let target = bounds.target;
    for j in 0..M {
        let base = target + np.gp[j];
        np.lo[j] = np.lo[j].max(prev[j] - max_step - base);
        np.hi[j] = np.hi[j].min(prev[j] + max_step - base);
        if np.lo[j] > np.hi[j] {
            return unlimited();
        }
    }
    let qp = NullSpaceQp {
        n: 2,
        basis: &np.basis,
        lo: &np.lo,
        hi: &np.hi,
    };
    let res = qp.solve_2d();
    if res.exit == QpExit::Infeasible {
        return unlimited();
    }
    let g = np.deviations(&[res.x[0], res.x[1]]);
    let tensions = clamp_tensions(&g, target, bounds.min, bounds.max, Some((prev, max_step)));
    let solution = finish_polygon(
        structure,
        wrench,
        bounds,
        tensions,
        res.exit == QpExit::Optimal,
    );
    if solution.status == AllocationStatus::Optimal {
        let held = within(&solution.tensions, prev, max_step);
        RateLimitedSolution { solution, held }
    } else {
        unlimited()
    }
}

fn within<const M: usize>(f: &[f64; M], prev: &[f64; M], d: f64) -> bool {
    f.iter().zip(prev).all(|(a, b)| (a - b).abs() <= d)
}
