//! Shared helpers of the `tension_*` integration tests: a seeded RNG, random cable layouts,
//! random problems and an independent KKT check.
#![allow(dead_code)]

use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector3};
use omega_cable::model::Wrench;
use omega_cable::model::tension::{
    ActiveBound, AllocationStatus, ClarabelAllocator, ExactAllocator, SolvePath, TensionAllocator,
    TensionBounds, TensionSolution,
};

/// SplitMix64: a tiny, well-known, seeded generator (deterministic tests, no extra crate).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    pub fn vec3(&mut self, half: f64) -> Vector3<f64> {
        Vector3::new(
            self.range(-half, half),
            self.range(-half, half),
            self.range(-half, half),
        )
    }
}

/// Random 3-D layout of M cables: frame anchors in a ±2 m cube, platform anchors in a ±0.5 m
/// cube; column j = [u_j ; b_j × u_j] (u_j from the platform anchor towards the frame anchor).
pub fn random_structure<const M: usize>(rng: &mut Rng) -> SMatrix<f64, 6, M> {
    let mut j = SMatrix::<f64, 6, M>::zeros();
    for c in 0..M {
        let a = rng.vec3(2.0);
        let b = rng.vec3(0.5);
        let u = (a - b).normalize();
        let m = b.cross(&u);
        for i in 0..3 {
            j[(i, c)] = u[i];
            j[(i + 3, c)] = m[i];
        }
    }
    j
}

/// Random bounds: F_min ∈ [0, 50], F_max ∈ F_min + [100, 1000], target inside.
pub fn random_bounds(rng: &mut Rng) -> TensionBounds {
    let min = rng.range(0.0, 50.0);
    let max = min + rng.range(100.0, 1000.0);
    let target = rng.range(min, max);
    TensionBounds { min, target, max }
}

/// A feasible wrench `W = J F0` with F0 in the box; `bias` ∈ [0, 1] is the probability that a
/// cable of F0 is placed within 3 % of the box width from a bound (not on it, so the polygon
/// keeps a non-empty interior), which makes active bounds at the optimum frequent.
pub fn feasible_wrench<const M: usize>(
    rng: &mut Rng,
    j: &SMatrix<f64, 6, M>,
    b: &TensionBounds,
    bias: f64,
) -> Wrench {
    let mut f0 = SVector::<f64, M>::zeros();
    for c in 0..M {
        let v = rng.unit();
        let width = b.max - b.min;
        f0[c] = if rng.unit() < bias {
            let off = 0.03 * width * rng.unit();
            if v < 0.5 { b.min + off } else { b.max - off }
        } else {
            b.min + (b.max - b.min) * v
        };
    }
    j * f0
}

/// `|W| + F_max |J|_F`: the scale of the relative equality residual used in the tests.
pub fn residual_scale<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    w: &Wrench,
    b: &TensionBounds,
) -> f64 {
    w.norm() + b.max.abs().max(b.min.abs()) * j.norm()
}

/// Bounds hold exactly (no tolerance) and nothing is NaN.
pub fn assert_bounded<const M: usize>(s: &TensionSolution<M>, b: &TensionBounds, what: &str) {
    for (c, &f) in s.tensions.iter().enumerate() {
        assert!(f.is_finite(), "{what}: cable {c} tension not finite: {f}");
        assert!(
            f >= b.min && f <= b.max,
            "{what}: cable {c} tension {f} outside [{}, {}]",
            b.min,
            b.max
        );
    }
    assert!(!s.residual.is_nan(), "{what}: residual NaN");
}

/// Independent KKT check of a claimed optimum `F` of `min ½|F − F*|²`, `J F = W`, box:
/// least squares for `(ν, μ)` in `F − F* = Jᵀν + Σ_lower μ_j e_j − Σ_upper μ_j e_j`
/// (cables *at* a bound only, so complementarity holds by construction), then stationarity
/// residual and multiplier signs are checked. Returns the smallest multiplier found.
pub fn assert_kkt<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    b: &TensionBounds,
    s: &TensionSolution<M>,
    what: &str,
) -> f64 {
    let at: Vec<(usize, f64)> = (0..M)
        .filter_map(|c| match s.active[c] {
            ActiveBound::Lower => Some((c, 1.0)),
            ActiveBound::Upper => Some((c, -1.0)),
            ActiveBound::Free => None,
        })
        .collect();
    for &(c, sign) in &at {
        let bound = if sign > 0.0 { b.min } else { b.max };
        assert_eq!(
            s.tensions[c], bound,
            "{what}: cable {c} flagged active but not at its bound"
        );
    }
    let cols = 6 + at.len();
    let mut a = DMatrix::<f64>::zeros(M, cols);
    for c in 0..M {
        for i in 0..6 {
            a[(c, i)] = j[(i, c)];
        }
    }
    for (k, &(c, sign)) in at.iter().enumerate() {
        a[(c, 6 + k)] = sign;
    }
    let g = DVector::<f64>::from_iterator(M, s.tensions.iter().map(|f| f - b.target));
    let svd = a.clone().svd(true, true);
    let mut x = svd.solve(&g, 1e-12).expect("svd solve");
    let scale = g.norm() + b.max;
    let negative = (0..at.len()).any(|k| x[6 + k] < -1e-7 * scale);
    if negative {
        // Multipliers are not unique (more active bounds than null-space dimensions): look for
        // a non-negative set with Clarabel, min ½|A x − g|² s.t. μ ≥ 0.
        x = nonnegative_multipliers(&a, &g, at.len());
    }
    let stat = (&a * &x - &g).norm();
    assert!(
        stat <= 1e-8 * scale,
        "{what}: stationarity residual {stat:e} (scale {scale:e}), active {at:?}"
    );
    let mut min_mu = f64::INFINITY;
    for k in 0..at.len() {
        let mu = x[6 + k];
        min_mu = min_mu.min(mu);
        assert!(
            mu >= -1e-7 * scale,
            "{what}: negative multiplier {mu:e} on cable {} (dual infeasible)",
            at[k].0
        );
    }
    min_mu
}

/// Non-negative multipliers when they are not unique: with `Z` an orthonormal basis of ker J
/// (from nalgebra's SVD), `F − F* − Sμ ∈ range Jᵀ ⇔ Zᵀ S μ = Zᵀ (F − F*)`; solve that for
/// `μ ≥ 0` by Lawson–Hanson NNLS, then recover ν by least squares.
fn nonnegative_multipliers(a: &DMatrix<f64>, g: &DVector<f64>, n_mu: usize) -> DVector<f64> {
    let m = a.nrows();
    let jt = a.columns(0, 6).into_owned(); // M × 6 = Jᵀ
    let svd = jt.clone().svd(true, false);
    let u = svd.u.expect("svd u");
    let smax = svd.singular_values.max();
    let rank = svd
        .singular_values
        .iter()
        .filter(|s| **s > 1e-10 * smax)
        .count();
    // Complete the range basis to R^M by Gram–Schmidt on the unit vectors: ker J.
    let mut basis: Vec<DVector<f64>> = Vec::new();
    let range: Vec<DVector<f64>> = (0..rank).map(|k| u.column(k).into_owned()).collect();
    for e in 0..m {
        let mut v = DVector::<f64>::zeros(m);
        v[e] = 1.0;
        for r in range.iter().chain(basis.iter()) {
            let d = r.dot(&v);
            v -= r * d;
        }
        let n = v.norm();
        if n > 1e-8 {
            basis.push(v / n);
        }
        if range.len() + basis.len() == m {
            break;
        }
    }
    let z = DMatrix::from_columns(&basis); // M × n
    let s = a.columns(6, n_mu).into_owned();
    let bm = z.transpose() * &s;
    let c = z.transpose() * g;
    let mu = nnls(&bm, &c);
    // ν from Jᵀ ν = g − S μ.
    let rhs = g - &s * &mu;
    let nu = jt.svd(true, true).solve(&rhs, 1e-12).expect("svd solve");
    let mut x = DVector::<f64>::zeros(6 + n_mu);
    x.rows_mut(0, 6).copy_from(&nu);
    x.rows_mut(6, n_mu).copy_from(&mu);
    x
}

/// Lawson–Hanson NNLS: min |B x − c| s.t. x ≥ 0.
fn nnls(b: &DMatrix<f64>, c: &DVector<f64>) -> DVector<f64> {
    let n = b.ncols();
    let mut x = DVector::<f64>::zeros(n);
    let mut passive = vec![false; n];
    let tol = 1e-12 * (b.norm() * c.norm()).max(1e-300);
    for _ in 0..(10 * n + 10) {
        let w = b.transpose() * (c - b * &x);
        let t = (0..n)
            .filter(|&j| !passive[j] && w[j] > tol)
            .max_by(|&i, &j| w[i].total_cmp(&w[j]));
        let Some(t) = t else { break };
        passive[t] = true;
        for _ in 0..(10 * n + 10) {
            let idx: Vec<usize> = (0..n).filter(|&j| passive[j]).collect();
            let bp = DMatrix::from_columns(&idx.iter().map(|&j| b.column(j)).collect::<Vec<_>>());
            let zp = bp.svd(true, true).solve(c, 1e-14).expect("svd solve");
            let mut z = DVector::<f64>::zeros(n);
            for (k, &j) in idx.iter().enumerate() {
                z[j] = zp[k];
            }
            if idx.iter().all(|&j| z[j] > 0.0) {
                x = z;
                break;
            }
            let alpha = idx
                .iter()
                .filter(|&&j| z[j] <= 0.0)
                .map(|&j| x[j] / (x[j] - z[j]))
                .fold(f64::INFINITY, f64::min);
            x = &x + (&z - &x) * alpha;
            for &j in &idx {
                if x[j] <= 1e-15 * (1.0 + x.amax()) {
                    x[j] = 0.0;
                    passive[j] = false;
                }
            }
        }
    }
    x
}

/// KKT conditions of min ½|J F − W|² over the box.
pub fn assert_bounded_least_squares<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    w: &Wrench,
    b: &TensionBounds,
    s: &TensionSolution<M>,
    what: &str,
) {
    let f = nalgebra::SVector::<f64, M>::from_column_slice(&s.tensions);
    let r = w - j * f;
    let g = j.transpose() * r;
    let tol = 1e-9 * j.norm() * (r.norm() + residual_scale(j, w, b));
    for k in 0..M {
        match s.active[k] {
            ActiveBound::Free => assert!(
                g[k].abs() <= tol,
                "{what}: free cable {k} gradient {:e} (tol {tol:e})",
                g[k]
            ),
            ActiveBound::Lower => assert!(
                g[k] <= tol,
                "{what}: cable {k} at F_min but gradient {:e} pulls it up",
                g[k]
            ),
            ActiveBound::Upper => assert!(
                g[k] >= -tol,
                "{what}: cable {k} at F_max but gradient {:e} pushes it down",
                g[k]
            ),
        }
    }
}

/// Exact vs Clarabel on one problem: both report `status`, the exact one took `path`; bounds hold
/// exactly, relative residual < 1e-9, same tensions to 1e-4 N, independent KKT certificate.
/// Returns the exact solution.
pub fn check_against_clarabel<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    w: &Wrench,
    b: &TensionBounds,
    status: AllocationStatus,
    path: SolvePath,
    what: &str,
) -> TensionSolution<M> {
    let mut exact = ExactAllocator::default();
    let e = exact.allocate(j, w, b);
    let c = ClarabelAllocator::default().allocate(j, w, b);
    assert_eq!(
        e.status,
        status,
        "{what}: exact status ({:?})",
        exact.last_solve()
    );
    assert_eq!(c.status, status, "{what}: clarabel status");
    assert_eq!(exact.last_solve().path, path, "{what}: path");
    assert_bounded(&e, b, what);
    assert_bounded(&c, b, what);
    let scale = residual_scale(j, w, b);
    assert!(
        e.residual < 1e-9 * scale,
        "{what}: residual {:e}",
        e.residual
    );
    for k in 0..M {
        assert!(
            (e.tensions[k] - c.tensions[k]).abs() <= 1e-4,
            "{what}: cable {k}: exact {} vs clarabel {}",
            e.tensions[k],
            c.tensions[k]
        );
    }
    assert_kkt(j, b, &e, what);
    e
}
