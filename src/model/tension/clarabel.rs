//! [`ClarabelAllocator`](super::ClarabelAllocator): Eq. 29 solved by the Clarabel interior-point solver, the independent
//! reference for [`ExactAllocator`](super::ExactAllocator) (it allocates; not for the hot path).
//!
//! Formulation (variables `F`, Clarabel's `min ½xᵀPx + qᵀx, Ax + s = b, s ∈ K`):
//! scaled deviations `x = (F − F*)/s`, `s = max(|F_min|, |F_max|, |F*|, 1)`; `P = I`, `q = 0`,
//! `A = [D J_b; I; −I]`, `b = [D (W − J_b F*·1)/s; (F_max − F*)/s·1; (F* − F_min)/s·1]`,
//! with `D` the inverse row norms of `J_b` (moment rows are O(radius) ≫ force rows),
//! `K = {0}⁶ × R₊^{2M}`; tolerances `1e-12` (absolute/relative gap, feasibility).
//!
//! Status mapping: `Solved`/`AlmostSolved` → `Optimal` only when `J_b` has rank 6 by the shared
//! rank test ([`super::structure_rank`]) **and** the snapped, clamped tensions pass the shared
//! equality rule ([`super::equality_check`]); otherwise `Degenerate` (so an `AlmostSolved`
//! answer counts as feasible only when its residual passes the same check as the exact
//! allocator's); `PrimalInfeasible`/`AlmostPrimalInfeasible` → `Infeasible`, and then the
//! bounded least-squares problem `min ½|J_b F − W|² + ½δ|F − F*|²` over the box is solved
//! in residual form (δ = 1e-12 in scaled units, a small regularisation that picks —
//! approximately — the minimiser closest to the target); anything else (iteration limit, numerical error) → `Degenerate` with the
//! target clamped to the bounds. Tensions within `1e-7·max(1, F_max)` of a bound are snapped
//! onto it, then all are clamped, so bounds hold exactly; a solved answer then gets one
//! least-squares refinement step of `J_b F = W` on its free cables (`polish`). Non-finite input is handled as in
//! the exact allocator.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::SMatrix;

use super::exact::sanitize;
use super::{
    ActiveBound, AllocationStatus, TensionBounds, TensionSolution, Wrench, equality_check,
    structure_rank,
};

fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        max_iter: 500,
        tol_gap_abs: 1e-12,
        tol_gap_rel: 1e-12,
        tol_feas: 1e-12,
        ..DefaultSettings::default()
    }
}

/// Dense (column-major, upper triangle only when `upper`) to CSC, skipping exact zeros.
fn csc(
    rows: usize,
    cols: usize,
    entry: impl Fn(usize, usize) -> f64,
    upper: bool,
) -> CscMatrix<f64> {
    let mut colptr = Vec::with_capacity(cols + 1);
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    colptr.push(0);
    for c in 0..cols {
        let last = if upper { (c + 1).min(rows) } else { rows };
        for r in 0..last {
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

/// Run Clarabel; `None` if the setup itself failed.
fn run(
    p: &CscMatrix<f64>,
    q: &[f64],
    a: &CscMatrix<f64>,
    b: &[f64],
    cones: &[SupportedConeT<f64>],
) -> Option<(SolverStatus, Vec<f64>)> {
    let mut solver = DefaultSolver::new(p, q, a, b, cones, settings()).ok()?;
    solver.solve();
    Some((solver.solution.status, solver.solution.x.clone()))
}

/// Solve Eq. 29 with Clarabel; see the module documentation.
pub fn solve_clarabel<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
) -> TensionSolution<M> {
    let finite = structure.iter().all(|v| v.is_finite())
        && wrench.iter().all(|v| v.is_finite())
        && bounds.min.is_finite()
        && bounds.max.is_finite()
        && bounds.target.is_finite();
    if !finite {
        let (lo, hi, target) = sanitize(bounds);
        return finish(
            structure,
            wrench,
            vec![target; M],
            lo,
            hi,
            AllocationStatus::Degenerate,
        );
    }
    let (fmin, fmax, target) = (bounds.min, bounds.max, bounds.target);
    if fmin > fmax {
        return finish(
            structure,
            wrench,
            vec![fmax; M],
            fmax,
            fmax,
            AllocationStatus::Infeasible,
        );
    }
    let rank = structure_rank(structure).rank;

    // Scaled deviations g = (F − F*)/s, s = max(|F_min|, |F_max|, |F*|, 1): O(1) data so that
    // Clarabel's tolerances are relative to the tensions.
    let s = fmin.abs().max(fmax.abs()).max(target.abs()).max(1.0);
    // Equilibrated equality rows (force rows are O(1), moment rows O(radius)).
    let mut row_scale = [1.0; 6];
    for (i, rs) in row_scale.iter_mut().enumerate() {
        let n = structure.row(i).norm();
        if n > 0.0 {
            *rs = 1.0 / n;
        }
    }
    let p = csc(M, M, |r, c| if r == c { 1.0 } else { 0.0 }, true);
    let q = vec![0.0; M];
    let a = csc(
        6 + 2 * M,
        M,
        |r, c| {
            if r < 6 {
                structure[(r, c)] * row_scale[r]
            } else if r < 6 + M && r - 6 == c {
                1.0
            } else if r >= 6 + M && r - 6 - M == c {
                -1.0
            } else {
                0.0
            }
        },
        false,
    );
    let mut b: Vec<f64> = (0..6)
        .map(|i| {
            (wrench[i] - (0..M).map(|j| structure[(i, j)]).sum::<f64>() * target) / s * row_scale[i]
        })
        .collect();
    b.extend(std::iter::repeat_n((fmax - target) / s, M));
    b.extend(std::iter::repeat_n((target - fmin) / s, M));
    let cones = [
        SupportedConeT::ZeroConeT(6),
        SupportedConeT::NonnegativeConeT(2 * M),
    ];
    let unscale = |g: Vec<f64>| -> Vec<f64> { g.iter().map(|v| target + s * v).collect() };
    let fallback = vec![target.clamp(fmin, fmax); M];
    match run(&p, &q, &a, &b, &cones) {
        Some((SolverStatus::Solved | SolverStatus::AlmostSolved, x)) => {
            let x = unscale(x);
            let claimed = if rank == 6 {
                AllocationStatus::Optimal
            } else {
                AllocationStatus::Degenerate
            };
            let mut sol = finish(structure, wrench, x, fmin, fmax, claimed);
            polish(structure, wrench, &mut sol, fmin, fmax);
            if sol.status == AllocationStatus::Optimal
                && !equality_check(structure, wrench, &sol.tensions).holds()
            {
                sol.status = AllocationStatus::Degenerate;
            }
            sol
        }
        Some((SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible, _)) => {
            let x =
                bounded_least_squares(structure, wrench, fmin, fmax, target).unwrap_or(fallback);
            finish(
                structure,
                wrench,
                x,
                fmin,
                fmax,
                AllocationStatus::Infeasible,
            )
        }
        _ => finish(
            structure,
            wrench,
            fallback,
            fmin,
            fmax,
            AllocationStatus::Degenerate,
        ),
    }
}

/// `min ½|J F − W|² + ½δ|F − F*|²` over the box, with Clarabel, in the well-conditioned
/// residual form: variables `(g, r)` with `g = (F − F*)/s`, equality `J g − r = (W − J F*·1)/s`,
/// objective `½|r|² + ½δ|g|²` (no `J_bᵀJ_b`, whose conditioning is the square of `J_b`'s).
fn bounded_least_squares<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    fmin: f64,
    fmax: f64,
    target: f64,
) -> Option<Vec<f64>> {
    let s = fmin.abs().max(fmax.abs()).max(target.abs()).max(1.0);
    let delta = 1e-12;
    let n = M + 6;
    let p = csc(
        n,
        n,
        |r, c| {
            if r != c {
                0.0
            } else if r < M {
                delta
            } else {
                1.0
            }
        },
        true,
    );
    let q = vec![0.0; n];
    let a = csc(
        6 + 2 * M,
        n,
        |r, c| {
            if r < 6 {
                if c < M {
                    structure[(r, c)]
                } else if c - M == r {
                    -1.0
                } else {
                    0.0
                }
            } else if c >= M {
                0.0
            } else if r < 6 + M && r - 6 == c {
                1.0
            } else if r >= 6 + M && r - 6 - M == c {
                -1.0
            } else {
                0.0
            }
        },
        false,
    );
    let mut b: Vec<f64> = (0..6)
        .map(|i| (wrench[i] - (0..M).map(|j| structure[(i, j)]).sum::<f64>() * target) / s)
        .collect();
    b.extend(std::iter::repeat_n((fmax - target) / s, M));
    b.extend(std::iter::repeat_n((target - fmin) / s, M));
    let cones = [
        SupportedConeT::ZeroConeT(6),
        SupportedConeT::NonnegativeConeT(2 * M),
    ];
    match run(&p, &q, &a, &b, &cones)? {
        (SolverStatus::Solved | SolverStatus::AlmostSolved, x) => {
            Some(x.iter().take(M).map(|v| target + s * v).collect())
        }
        _ => None,
    }
}

/// One refinement step of `J_b F = W` on the free cables (as in OSQP's solution polishing):
/// `F_free += J_freeᵀ⁺ (W − J_b F)` (SVD pseudo-inverse), then clamped to the bounds. The interior
/// point answer is accurate to Clarabel's tolerance (~1e-10 relative in the worst cases
/// measured), above the equality rule's floor; the step removes that residual without moving
/// the tensions by more than it. Kept only if it reduces the residual.
fn polish<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    sol: &mut TensionSolution<M>,
    fmin: f64,
    fmax: f64,
) {
    let free: Vec<usize> = (0..M)
        .filter(|&j| sol.active[j] == ActiveBound::Free)
        .collect();
    if free.is_empty() {
        return;
    }
    let f = nalgebra::SVector::<f64, M>::from_column_slice(&sol.tensions);
    let r = wrench - structure * f;
    let jf = nalgebra::DMatrix::from_fn(6, free.len(), |i, k| structure[(i, free[k])]);
    let rhs = nalgebra::DVector::from_column_slice(r.as_slice());
    let Ok(delta) = jf.svd(true, true).solve(&rhs, 1e-12 * structure.norm()) else {
        return;
    };
    let mut tensions = sol.tensions;
    for (k, &j) in free.iter().enumerate() {
        tensions[j] = (tensions[j] + delta[k]).clamp(fmin, fmax);
    }
    let g = nalgebra::SVector::<f64, M>::from_column_slice(&tensions);
    let residual = (structure * g - wrench).norm();
    if residual.is_finite() && residual < sol.residual && tensions.iter().all(|t| t.is_finite()) {
        sol.tensions = tensions;
        sol.residual = residual;
    }
}

fn finish<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    x: Vec<f64>,
    fmin: f64,
    fmax: f64,
    status: AllocationStatus,
) -> TensionSolution<M> {
    let snap = 1e-7 * fmax.abs().max(1.0);
    let mut tensions = [0.0; M];
    let mut active = [ActiveBound::Free; M];
    let mut status = status;
    let ok = x.len() == M && x.iter().all(|v| v.is_finite());
    if !ok {
        status = AllocationStatus::Degenerate;
    }
    for j in 0..M {
        let v = if ok { x[j] } else { fmin };
        let (t, a) = if v <= fmin + snap {
            (fmin, ActiveBound::Lower)
        } else if v >= fmax - snap {
            (fmax, ActiveBound::Upper)
        } else {
            (v, ActiveBound::Free)
        };
        tensions[j] = t;
        active[j] = a;
    }
    let f = nalgebra::SVector::<f64, M>::from_column_slice(&tensions);
    let residual = (structure * f - wrench).norm();
    TensionSolution {
        tensions,
        status,
        residual: if residual.is_finite() {
            residual
        } else {
            f64::INFINITY
        },
        active,
    }
}
