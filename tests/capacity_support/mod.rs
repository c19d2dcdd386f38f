//! Brute-force references for the capacity margin (SPEC §11), independent of
//! `omega_cable::model::capacity`: facet normals from cofactors (5 × 5 determinants by
//! nalgebra's LU, not the module's Householder walk), the support function by enumerating the
//! 2^m tension corners or by one Clarabel LP per direction, and the directional margin as the
//! LP `max σ s.t. J_b F = W + σ (d, 0), F_min ≤ F ≤ F_max`.
#![allow(dead_code)]

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{DMatrix, SMatrix, SVector, Vector3, Vector6};
use omega_cable::model::Wrench;

/// `Ĵ = diag(1, 1, 1, 1/ℓ, 1/ℓ, 1/ℓ) J`.
pub fn scaled<const M: usize>(j: &SMatrix<f64, 6, M>, ell: f64) -> SMatrix<f64, 6, M> {
    let mut s = *j;
    for c in 0..M {
        for i in 3..6 {
            s[(i, c)] /= ell;
        }
    }
    s
}

pub fn scaled_wrench(w: &Wrench, ell: f64) -> Vector6<f64> {
    Vector6::new(w[0], w[1], w[2], w[3] / ell, w[4] / ell, w[5] / ell)
}

/// Unit normals of every 5-subset of rank 5, by cofactors: n_k = (−1)^k det(A without row k).
pub fn cofactor_normals<const M: usize>(
    js: &SMatrix<f64, 6, M>,
) -> Vec<([usize; 5], Vector6<f64>)> {
    let mut out = Vec::new();
    let mut idx = [0usize; 5];
    fn rec<const M: usize>(
        js: &SMatrix<f64, 6, M>,
        depth: usize,
        start: usize,
        idx: &mut [usize; 5],
        out: &mut Vec<([usize; 5], Vector6<f64>)>,
    ) {
        if depth == 5 {
            let mut n = Vector6::zeros();
            for k in 0..6 {
                let minor = DMatrix::from_fn(5, 5, |r, c| {
                    let row = if r < k { r } else { r + 1 };
                    js[(row, idx[c])]
                });
                let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                n[k] = sign * minor.determinant();
            }
            let vol: f64 = idx.iter().map(|&c| js.column(c).norm()).product();
            if n.norm() > 1e-10 * vol {
                out.push((*idx, n.normalize()));
            }
            return;
        }
        for c in start..M {
            idx[depth] = c;
            rec(js, depth + 1, c + 1, idx, out);
        }
    }
    rec(js, 0, 0, &mut idx, &mut out);
    out
}

/// All 2^M corner wrenches `Ĵ F`, F_j ∈ {F_min, F_max}.
pub fn corners<const M: usize>(js: &SMatrix<f64, 6, M>, min: f64, max: f64) -> Vec<Vector6<f64>> {
    (0..1usize << M)
        .map(|mask| {
            let f = SVector::<f64, M>::from_fn(|j, _| if mask >> j & 1 == 1 { max } else { min });
            js * f
        })
        .collect()
}

/// Margin by hyperplane shifting with cofactor normals and corner-enumerated support values:
/// `min_{n, ±} (max_corner ±n·c − ±n·ŵ)`. Full-rank Ĵ only.
pub fn corner_margin<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    w: &Wrench,
    min: f64,
    max: f64,
    ell: f64,
) -> f64 {
    let js = scaled(j, ell);
    let cs = corners(&js, min, max);
    let wh = scaled_wrench(w, ell);
    let mut s = f64::INFINITY;
    for (_, n) in cofactor_normals(&js) {
        for sign in [1.0, -1.0] {
            let u = n * sign;
            let h = cs
                .iter()
                .map(|c| u.dot(c))
                .fold(f64::NEG_INFINITY, f64::max);
            s = s.min(h - u.dot(&wh));
        }
    }
    s
}

fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        max_iter: 500,
        tol_gap_abs: 1e-11,
        tol_gap_rel: 1e-11,
        tol_feas: 1e-11,
        ..DefaultSettings::default()
    }
}

fn csc(rows: usize, cols: usize, entry: impl Fn(usize, usize) -> f64) -> CscMatrix<f64> {
    let mut colptr = vec![0];
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    for c in 0..cols {
        for r in 0..rows {
            let v = entry(r, c);
            if v != 0.0 {
                rowval.push(r);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows, cols, colptr, rowval, nzval)
}

/// Support function `max_F u·Ĵ F` over the box by one Clarabel LP, in the scaled variable
/// `x = (F − F_mid)/r ∈ [−1, 1]`.
pub fn lp_support<const M: usize>(
    js: &SMatrix<f64, 6, M>,
    min: f64,
    max: f64,
    u: &Vector6<f64>,
) -> f64 {
    let mid = 0.5 * (min + max);
    let r = 0.5 * (max - min);
    let g: Vec<f64> = (0..M).map(|j| u.dot(&js.column(j).into_owned())).collect();
    let p = CscMatrix::new(M, M, vec![0; M + 1], vec![], vec![]);
    let q: Vec<f64> = g.iter().map(|v| -v).collect();
    let a = csc(2 * M, M, |row, c| {
        if row == c {
            1.0
        } else if row == c + M {
            -1.0
        } else {
            0.0
        }
    });
    let b = vec![1.0; 2 * M];
    let cones = [SupportedConeT::NonnegativeConeT(2 * M)];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings()).expect("setup");
    solver.solve();
    assert!(
        matches!(solver.solution.status, SolverStatus::Solved),
        "LP status {:?}",
        solver.solution.status
    );
    let x = &solver.solution.x;
    let center: f64 = g.iter().sum::<f64>() * mid;
    center + r * g.iter().zip(x).map(|(gi, xi)| gi * xi).sum::<f64>()
}

/// Margin with one LP per facet direction (cofactor normals, ± each).
pub fn lp_margin<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    w: &Wrench,
    min: f64,
    max: f64,
    ell: f64,
) -> f64 {
    let js = scaled(j, ell);
    let wh = scaled_wrench(w, ell);
    let mut s = f64::INFINITY;
    for (_, n) in cofactor_normals(&js) {
        for sign in [1.0, -1.0] {
            let u = n * sign;
            s = s.min(lp_support(&js, min, max, &u) - u.dot(&wh));
        }
    }
    s
}

/// `max σ s.t. J_b F = W + σ (d, 0), F_min ≤ F ≤ F_max, σ ≥ 0` by Clarabel, rows scaled to the
/// wrench norm of length ℓ; `None` when infeasible.
pub fn lp_directional<const M: usize>(
    j: &SMatrix<f64, 6, M>,
    w: &Wrench,
    d: &Vector3<f64>,
    min: f64,
    max: f64,
    ell: f64,
) -> Option<f64> {
    let js = scaled(j, ell);
    let wh = scaled_wrench(w, ell);
    let d = d.normalize();
    let mid = 0.5 * (min + max);
    let r = 0.5 * (max - min);
    // Variables (x, σ) with F = mid + r x; equality r Ĵ x − σ d̂ = ŵ − Ĵ mid 1.
    let n = M + 1;
    let p = CscMatrix::new(n, n, vec![0; n + 1], vec![], vec![]);
    let mut q = vec![0.0; n];
    q[M] = -1.0;
    let a = csc(6 + 2 * M + 1, n, |row, c| {
        if row < 6 {
            if c < M {
                r * js[(row, c)]
            } else if row < 3 {
                -d[row]
            } else {
                0.0
            }
        } else if row < 6 + M {
            if c == row - 6 { 1.0 } else { 0.0 }
        } else if row < 6 + 2 * M {
            if c == row - 6 - M { -1.0 } else { 0.0 }
        } else if c == M {
            -1.0
        } else {
            0.0
        }
    });
    let mut b: Vec<f64> = (0..6)
        .map(|i| wh[i] - (0..M).map(|c| js[(i, c)]).sum::<f64>() * mid)
        .collect();
    b.extend(std::iter::repeat_n(1.0, 2 * M));
    b.push(0.0);
    let cones = [
        SupportedConeT::ZeroConeT(6),
        SupportedConeT::NonnegativeConeT(2 * M + 1),
    ];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings()).expect("setup");
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Some(solver.solution.x[M]),
        _ => None,
    }
}
