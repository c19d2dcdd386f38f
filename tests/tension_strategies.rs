//! The strategies of `tension::strategies` against independent references on seeded random
//! problems (issue 14, item 3).
//!
//! The reference polygon is built independently of the library: null basis from the
//! eigenvectors of `J_bᵀ J_b` (nalgebra `SymmetricEigen`), particular solution `J_bᵀ (J_b J_bᵀ)⁻¹ w`,
//! vertices by enumerating every pair of the 16 lines (not by clipping).
//! - minimum 2-norm: Clarabel with target 0, objective Σ F² to 1e-6 relative;
//! - centroid: shoelace over the enumerated vertices, tensions to 1e-6 of the tension scale;
//! - Chebyshev: every triple of the 16 constraints (LP vertex enumeration), radius to 1e-6
//!   relative, and no point of a 80 × 80 grid has a larger radius;
//! - 4-norm: KKT certificate in 2-D (gradient = non-negative combination of the active normals,
//!   1e-6 relative) and no grid point / vertex is better (1e-9 relative);
//! - rate-limited: brute-force closest point of the tightened polygon (projections on every
//!   line + every vertex), objective to 1e-6 relative; the limit never exceeded when held.

#![allow(clippy::needless_range_loop)]

use omega_test_support::tension_support;

use nalgebra::{SMatrix, SymmetricEigen};
use omega_cable::model::tension::{
    AllocationStatus, Strategy, TensionBounds, Wrench, solve_clarabel, solve_exact,
    solve_rate_limited, solve_strategy,
};
use tension_support::*;

const CASES: usize = 1000;

/// Independent 2-D reference problem: F = F* + gp + N λ, lo ≤ N λ ≤ hi.
struct Ref {
    n: [[f64; 2]; 8],
    gp: [f64; 8],
    lo: [f64; 8],
    hi: [f64; 8],
    target: f64,
}

impl Ref {
    fn new(j: &SMatrix<f64, 6, 8>, w: &Wrench, b: &TensionBounds) -> Self {
        let jtj = j.transpose() * j;
        let eig = SymmetricEigen::new(jtj);
        let mut idx: Vec<usize> = (0..8).collect();
        idx.sort_by(|&a, &c| eig.eigenvalues[a].partial_cmp(&eig.eigenvalues[c]).unwrap());
        let mut n = [[0.0; 2]; 8];
        for r in 0..8 {
            n[r] = [eig.eigenvectors[(r, idx[0])], eig.eigenvectors[(r, idx[1])]];
        }
        let ones = SMatrix::<f64, 8, 1>::repeat(b.target);
        let wr = w - j * ones;
        let jjt = j * j.transpose();
        let y = jjt.lu().solve(&wr).unwrap();
        let g = j.transpose() * y;
        let mut gp = [0.0; 8];
        let mut lo = [0.0; 8];
        let mut hi = [0.0; 8];
        for r in 0..8 {
            gp[r] = g[r];
            lo[r] = b.min - b.target - g[r];
            hi[r] = b.max - b.target - g[r];
        }
        Self {
            n,
            gp,
            lo,
            hi,
            target: b.target,
        }
    }
    /// Constraint c as a·x ≤ b.
    fn hp(&self, c: usize) -> ([f64; 2], f64) {
        let r = c / 2;
        if c.is_multiple_of(2) {
            ([-self.n[r][0], -self.n[r][1]], -self.lo[r])
        } else {
            (self.n[r], self.hi[r])
        }
    }
    fn feasible(&self, x: &[f64; 2], tol: f64) -> bool {
        (0..16).all(|c| {
            let (a, b) = self.hp(c);
            a[0] * x[0] + a[1] * x[1] <= b + tol
        })
    }
    fn tensions(&self, x: &[f64; 2]) -> [f64; 8] {
        let mut f = [0.0; 8];
        for r in 0..8 {
            f[r] = self.target + self.gp[r] + self.n[r][0] * x[0] + self.n[r][1] * x[1];
        }
        f
    }
    /// λ of tensions F (least squares: N orthonormal).
    fn lambda(&self, f: &[f64; 8]) -> [f64; 2] {
        let mut x = [0.0; 2];
        for r in 0..8 {
            let d = f[r] - self.target - self.gp[r];
            x[0] += self.n[r][0] * d;
            x[1] += self.n[r][1] * d;
        }
        x
    }
    fn vertices(&self, tol: f64) -> Vec<[f64; 2]> {
        let mut v: Vec<[f64; 2]> = Vec::new();
        for c1 in 0..16 {
            for c2 in c1 + 1..16 {
                let (a1, b1) = self.hp(c1);
                let (a2, b2) = self.hp(c2);
                let det = a1[0] * a2[1] - a1[1] * a2[0];
                if det.abs() < 1e-12 {
                    continue;
                }
                let x = [
                    (b1 * a2[1] - b2 * a1[1]) / det,
                    (a1[0] * b2 - a2[0] * b1) / det,
                ];
                if self.feasible(&x, tol)
                    && !v.iter().any(|p| (p[0] - x[0]).hypot(p[1] - x[1]) < tol)
                {
                    v.push(x);
                }
            }
        }
        let (mx, my) = v.iter().fold((0.0, 0.0), |(a, b), p| (a + p[0], b + p[1]));
        let (mx, my) = (mx / v.len() as f64, my / v.len() as f64);
        v.sort_by(|p, q| {
            (p[1] - my)
                .atan2(p[0] - mx)
                .partial_cmp(&(q[1] - my).atan2(q[0] - mx))
                .unwrap()
        });
        v
    }
    fn radius(&self, x: &[f64; 2]) -> f64 {
        (0..16)
            .map(|c| {
                let (a, b) = self.hp(c);
                (b - a[0] * x[0] - a[1] * x[1]) / a[0].hypot(a[1])
            })
            .fold(f64::INFINITY, f64::min)
    }
}

fn problem(rng: &mut Rng, case: usize) -> (SMatrix<f64, 6, 8>, Wrench, TensionBounds) {
    let j = random_structure::<8>(rng);
    let b = random_bounds(rng);
    let bias = [0.0, 0.5, 0.9][case % 3];
    let w = feasible_wrench(rng, &j, &b, bias);
    (j, w, b)
}

fn scale(b: &TensionBounds) -> f64 {
    (b.max - b.target)
        .abs()
        .max((b.min - b.target).abs())
        .max(1.0)
}

#[test]
fn min_norm_matches_clarabel_with_zero_target() {
    let mut rng = Rng::new(1401);
    let mut worst = 0.0_f64;
    for case in 0..CASES {
        let (j, w, b) = problem(&mut rng, case);
        let (s, _) = solve_strategy(Strategy::MinNorm, &j, &w, &b);
        assert_eq!(s.status, AllocationStatus::Optimal, "case {case}");
        assert_bounded(&s, &b, "min norm");
        let c = solve_clarabel(&j, &w, &TensionBounds { target: 0.0, ..b });
        let fs: f64 = s.tensions.iter().map(|f| f * f).sum();
        let fc: f64 = c.tensions.iter().map(|f| f * f).sum();
        let rel = (fs - fc) / fc.max(1e-300);
        worst = worst.max(rel.abs());
        assert!(rel <= 1e-6, "case {case}: Σ F² {fs} vs Clarabel {fc}");
        assert!(
            rel >= -1e-6,
            "case {case}: Clarabel not optimal? {fs} vs {fc}"
        );
    }
    eprintln!("min norm: worst relative objective gap vs Clarabel {worst:.2e}");
}

#[test]
fn centroid_matches_vertex_enumeration() {
    let mut rng = Rng::new(1402);
    let mut worst = 0.0_f64;
    for case in 0..CASES {
        let (j, w, b) = problem(&mut rng, case);
        let (s, rep) = solve_strategy(Strategy::Centroid, &j, &w, &b);
        assert!(rep.polygon, "case {case}");
        assert_eq!(s.status, AllocationStatus::Optimal, "case {case}");
        assert_bounded(&s, &b, "centroid");
        let r = Ref::new(&j, &w, &b);
        let sc = scale(&b);
        let v = r.vertices(1e-9 * sc);
        let o = v[0];
        let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 1..v.len() - 1 {
            let p = [v[i][0] - o[0], v[i][1] - o[1]];
            let q = [v[i + 1][0] - o[0], v[i + 1][1] - o[1]];
            let cr = p[0] * q[1] - q[0] * p[1];
            a2 += cr;
            cx += cr * (p[0] + q[0]);
            cy += cr * (p[1] + q[1]);
        }
        let c = [o[0] + cx / (3.0 * a2), o[1] + cy / (3.0 * a2)];
        let f = r.tensions(&c);
        for k in 0..8 {
            let d = (f[k] - s.tensions[k]).abs() / sc;
            worst = worst.max(d);
            assert!(
                d <= 1e-6,
                "case {case} cable {k}: {} vs {}",
                s.tensions[k],
                f[k]
            );
        }
    }
    eprintln!("centroid: worst tension difference / scale {worst:.2e}");
}

#[test]
fn chebyshev_matches_lp_vertex_enumeration_and_grid() {
    let mut rng = Rng::new(1403);
    let mut worst = 0.0_f64;
    for case in 0..CASES {
        let (j, w, b) = problem(&mut rng, case);
        let (s, _) = solve_strategy(Strategy::Chebyshev, &j, &w, &b);
        assert_eq!(s.status, AllocationStatus::Optimal, "case {case}");
        assert_bounded(&s, &b, "chebyshev");
        let r = Ref::new(&j, &w, &b);
        let sc = scale(&b);
        let ours = r.radius(&r.lambda(&s.tensions));
        // LP: every triple of the 16 constraints.
        let mut best = f64::NEG_INFINITY;
        for c1 in 0..16 {
            for c2 in c1 + 1..16 {
                for c3 in c2 + 1..16 {
                    let rows: Vec<[f64; 4]> = [c1, c2, c3]
                        .iter()
                        .map(|&c| {
                            let (a, bb) = r.hp(c);
                            [a[0], a[1], a[0].hypot(a[1]), bb]
                        })
                        .collect();
                    let m = nalgebra::Matrix3::new(
                        rows[0][0], rows[0][1], rows[0][2], rows[1][0], rows[1][1], rows[1][2],
                        rows[2][0], rows[2][1], rows[2][2],
                    );
                    let rhs = nalgebra::Vector3::new(rows[0][3], rows[1][3], rows[2][3]);
                    if let Some(x) = m.lu().solve(&rhs) {
                        let p = [x[0], x[1]];
                        if x.iter().all(|v| v.is_finite()) && r.radius(&p) >= x[2] - 1e-9 * sc {
                            best = best.max(r.radius(&p));
                        }
                    }
                }
            }
        }
        let rel = (best - ours) / best.abs().max(1e-9 * sc);
        worst = worst.max(rel.abs());
        assert!(rel.abs() <= 1e-6, "case {case}: radius {ours} vs LP {best}");
        // Grid over the vertices' bounding box.
        let v = r.vertices(1e-9 * sc);
        let (x0, x1, y0, y1) = v.iter().fold(
            (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ),
            |(a, bb, c, d), p| (a.min(p[0]), bb.max(p[0]), c.min(p[1]), d.max(p[1])),
        );
        for ix in 0..=80 {
            for iy in 0..=80 {
                let p = [
                    x0 + (x1 - x0) * ix as f64 / 80.0,
                    y0 + (y1 - y0) * iy as f64 / 80.0,
                ];
                assert!(
                    r.radius(&p) <= ours + 1e-9 * sc,
                    "case {case}: grid point better"
                );
            }
        }
    }
    eprintln!("chebyshev: worst relative radius gap vs LP enumeration {worst:.2e}");
}

#[test]
fn four_norm_kkt_and_grid() {
    let mut rng = Rng::new(1404);
    let mut worst = 0.0_f64;
    for case in 0..CASES {
        let (j, w, b) = problem(&mut rng, case);
        let (s, rep) = solve_strategy(Strategy::PNorm4, &j, &w, &b);
        assert!(rep.converged, "case {case}");
        assert_eq!(s.status, AllocationStatus::Optimal, "case {case}");
        assert_bounded(&s, &b, "4-norm");
        let r = Ref::new(&j, &w, &b);
        let sc = scale(&b);
        let x = r.lambda(&s.tensions);
        let obj =
            |p: &[f64; 2]| -> f64 { r.tensions(p).iter().map(|f| (f - r.target).powi(4)).sum() };
        let fstar = obj(&x);
        // KKT in 2-D: ∇f + Σ μ_c a_c = 0, μ ≥ 0 on active constraints.
        let g: [f64; 2] = {
            let f = r.tensions(&x);
            let mut g = [0.0; 2];
            for k in 0..8 {
                let d = 4.0 * (f[k] - r.target).powi(3);
                g[0] += d * r.n[k][0];
                g[1] += d * r.n[k][1];
            }
            g
        };
        let gscale = 4.0 * sc.powi(3) * 8.0;
        let active: Vec<usize> = (0..16)
            .filter(|&c| {
                let (a, bb) = r.hp(c);
                bb - a[0] * x[0] - a[1] * x[1] <= 1e-7 * sc
            })
            .collect();
        let mut best_res = g[0].hypot(g[1]);
        for &c1 in &active {
            let (a, _) = r.hp(c1);
            // μ = −g·a/|a|², residual |g + μ a|
            let mu = -(g[0] * a[0] + g[1] * a[1]) / (a[0] * a[0] + a[1] * a[1]);
            if mu >= 0.0 {
                best_res = best_res.min((g[0] + mu * a[0]).hypot(g[1] + mu * a[1]));
            }
            for &c2 in &active {
                let (a2, _) = r.hp(c2);
                let det = a[0] * a2[1] - a[1] * a2[0];
                if det.abs() < 1e-12 {
                    continue;
                }
                let m1 = (-g[0] * a2[1] + g[1] * a2[0]) / det;
                let m2 = (-a[0] * g[1] + a[1] * g[0]) / det;
                if m1 >= -1e-9 * gscale && m2 >= -1e-9 * gscale {
                    best_res = 0.0;
                }
            }
        }
        let rel = best_res / gscale;
        worst = worst.max(rel);
        assert!(
            rel <= 1e-6,
            "case {case}: KKT residual {rel:e}, active {active:?}"
        );
        // Grid and vertices: nothing feasible is better.
        let v = r.vertices(1e-9 * sc);
        for p in &v {
            assert!(obj(p) >= fstar * (1.0 - 1e-9), "case {case}: vertex better");
        }
        let (x0, x1, y0, y1) = v.iter().fold(
            (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ),
            |(a, bb, c, d), p| (a.min(p[0]), bb.max(p[0]), c.min(p[1]), d.max(p[1])),
        );
        for ix in 0..=40 {
            for iy in 0..=40 {
                let p = [
                    x0 + (x1 - x0) * ix as f64 / 40.0,
                    y0 + (y1 - y0) * iy as f64 / 40.0,
                ];
                if r.feasible(&p, 0.0) {
                    assert!(
                        obj(&p) >= fstar * (1.0 - 1e-9),
                        "case {case}: grid point better"
                    );
                }
            }
        }
    }
    eprintln!("4-norm: worst relative KKT residual {worst:.2e}");
}

#[test]
fn rate_limited_matches_brute_force_and_never_exceeds_when_held() {
    let mut rng = Rng::new(1405);
    let (mut held_count, mut fallback_count) = (0, 0);
    let mut worst = 0.0_f64;
    for case in 0..CASES {
        let (j, w, b) = problem(&mut rng, case);
        // Previous tensions: the optimum of a nearby problem (perturbed wrench).
        let mut w2 = w;
        for i in 0..6 {
            w2[i] += rng.range(-5.0, 5.0);
        }
        let prev = solve_exact(&j, &w2, &b).0.tensions;
        let delta = rng.range(0.1, 20.0);
        let rl = solve_rate_limited(&j, &w, &b, Some(&prev), delta);
        assert_bounded(&rl.solution, &b, "rate limited");
        let r = Ref::new(&j, &w, &b);
        let sc = scale(&b);
        // Tightened reference polygon.
        let mut t = Ref { ..r };
        for k in 0..8 {
            let base = r.target + r.gp[k];
            t.lo[k] = r.lo[k].max(prev[k] - delta - base);
            t.hi[k] = r.hi[k].min(prev[k] + delta - base);
        }
        let mut cands = t.vertices(1e-9 * sc);
        for c in 0..16 {
            let (a, bb) = t.hp(c);
            let s = bb / (a[0] * a[0] + a[1] * a[1]);
            cands.push([a[0] * s, a[1] * s]);
        }
        cands.push([0.0, 0.0]);
        let best = cands
            .iter()
            .filter(|p| t.feasible(p, 1e-9 * sc))
            .map(|p| p[0] * p[0] + p[1] * p[1])
            .fold(f64::INFINITY, f64::min);
        let limited_feasible = (0..8).all(|k| t.lo[k] <= t.hi[k]) && best.is_finite();
        if rl.held {
            held_count += 1;
            for k in 0..8 {
                assert!(
                    (rl.solution.tensions[k] - prev[k]).abs() <= delta,
                    "case {case}: held but cable {k} moved {}",
                    (rl.solution.tensions[k] - prev[k]).abs()
                );
            }
            assert_eq!(rl.solution.status, AllocationStatus::Optimal, "case {case}");
            let ours: f64 = rl
                .solution
                .tensions
                .iter()
                .map(|f| (f - b.target).powi(2))
                .sum();
            let base: f64 = r.gp.iter().map(|g| g * g).sum();
            let rel = (ours - (base + best)) / (base + best).max(1.0);
            worst = worst.max(rel.abs());
            assert!(
                rel.abs() <= 1e-6,
                "case {case}: {ours} vs brute force {}",
                base + best
            );
        } else {
            fallback_count += 1;
            assert!(
                !limited_feasible,
                "case {case}: limited polygon non-empty but not held: best {best:e} status {:?} lo-hi {:?}",
                rl.solution.status,
                (0..8).map(|k| t.hi[k] - t.lo[k]).collect::<Vec<_>>()
            );
            let u = solve_exact(&j, &w, &b).0;
            assert_eq!(u.tensions, rl.solution.tensions, "case {case}: fallback");
        }
    }
    eprintln!(
        "rate limited: {held_count} held, {fallback_count} fell back; worst objective gap {worst:.2e}"
    );
    assert!(held_count > 100 && fallback_count > 10);
}
