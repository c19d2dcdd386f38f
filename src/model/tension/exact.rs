//! [`ExactAllocator`](super::ExactAllocator): null-space reduction + exact active-set QP (SPEC §6).
//!
//! # Problem (Eqs. 27–29)
//!
//! Eq. 27 (statics): `J_b F = W`, with `J_b` the 6 × M structure matrix of Eq. 26 (column j =
//! `[l_j ; V_j^b × l_j]`, body frame, moments about O_b) and `W` the wrench the cables must supply
//! (SPEC §5). Eq. 28: `F_min ≤ F_j ≤ F_max`. Eq. 29: minimise `(1/m) Σ (F_j − F*)²`.
//!
//! # Null-space construction
//!
//! With `g = F − F*·1` the problem is `min ½|g|²` s.t. `J_b g = w := W − J_b F*·1`,
//! `F_min − F* ≤ g_j ≤ F_max − F*` (the factor 1/m only scales the multipliers).
//! A column-pivoted Householder QR `J_bᵀ Π = Q R` (M × 6, rank r revealed by the pivots, see
//! [`AllocationDiagnostics::pivot_ratio`]) gives
//! - `N = Q[:, r..M]`, an orthonormal basis of `ker J_b` (n = M − r columns; n = 2 for the OMEGA
//!   layout with rank 6);
//! - `g_p = Q[:, ..r] y` with `R_{..r,..r}ᵀ y = (Πᵀ w)_{..r}`, the minimum-norm solution of
//!   `J_b g = w`, i.e. the particular tension closest to the target.
//!
//! Every solution is `g = g_p + N λ`, and since `g_p ⟂ ker J_b`,
//! `|g|² = |g_p|² + |λ|²`: the QP is exactly the closest point to the origin of the convex
//! polygon (n = 2) / polytope `{λ : F_min − F* − g_p ≤ N λ ≤ F_max − F* − g_p}` (2M
//! half-planes). It is solved by the finite dual active-set method of `active_set` (private module)
//! (Goldfarb–Idnani with identity Hessian), which for n = 2 is an exact 2-D polygon method and
//! for other n (M ≠ 8, or rank-deficient `J_b`) the general small dense fallback; both use
//! stack arrays only.
//!
//! # KKT check
//!
//! The dual method ends at a KKT point by construction; that is not taken on trust. After the
//! tensions are assembled (active cables put exactly on their bound, all clamped), a cheap
//! post-solve check ([`super::verify`], with the null basis `N` already at hand: 8 + 2·8 flops
//! beyond the residual) verifies primal feasibility (the equality rule
//! [`super::equality_check`] and the bounds, exactly), the signs of the active multipliers and
//! complementarity (`μ_j > 0` only on a cable exactly at `F_min`, `μ_j < 0` only at `F_max`)
//! and stationarity `Nᵀ (F − F* − μ) = 0`, i.e.
//! `F − F* = J_bᵀ ν + Σ_lower μ_j e_j − Σ_upper μ_j e_j`. The report is returned in
//! [`AllocationDiagnostics::kkt`]; the status is [`AllocationStatus::Optimal`] only when `J_b`
//! has rank 6 and the check passed, otherwise [`AllocationStatus::Degenerate`] (never observed
//! on rank-6 problems). The multipliers are in [`AllocationDiagnostics::bound_multipliers`].
//!
//! # Continuity
//!
//! The optimum is unique (strictly convex objective) and, where the feasible polygon has a
//! non-empty interior, a Lipschitz-continuous function of `W`, `J_b` and the bounds; it is
//! piecewise smooth with kinks where a cable reaches or leaves a bound (active-set changes).
//! It does not depend on the basis chosen for `ker J_b` or on the active-set path, so pivot
//! order changes only affect round-off. Near the boundary of feasibility the optimum may move
//! fast (large Lipschitz constant); at the boundary itself the polygon degenerates.
//!
//! # Rank deficiency, infeasibility, non-finite input
//!
//! - rank `J_b` < 6 ([`super::structure_rank`], or M < 6): same method in the larger null
//!   space; if `w` is consistent (the minimum-norm solution passes the equality rule
//!   [`super::equality_check`], with tension scale `max(|F_min|, |F_max|)`) the status is
//!   [`AllocationStatus::Degenerate`], otherwise the problem is infeasible (below).
//! - Infeasible (empty polygon or inconsistent `w`): the bounded tension minimising
//!   `|J_b F − W|` is computed exactly by bounded-variable least squares (`bvls` (private module)); its
//!   image `v* = J_b F` is unique, and among all minimisers the one closest to the target is
//!   then the exact null-space QP with `W` replaced by `v*`. If that second QP reports its
//!   (degenerate) polygon empty by round-off, or its answer has a larger residual than the
//!   BVLS minimiser (beyond `1e-9` relative plus the equality floor — seen where `J_b` is
//!   numerically rank 5), the BVLS minimiser itself is returned. Status
//!   [`AllocationStatus::Infeasible`].
//! - `F_min > F_max` (empty box): every tension is set to `F_max` (the hardware limit is kept),
//!   status `Infeasible`.
//! - NaN/∞ anywhere in `J_b`, `W` or the bounds: tensions = target clamped to the (sanitised)
//!   bounds, status `Degenerate`, residual `+∞` when it cannot be computed. No NaN ever leaves.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra

use nalgebra::SMatrix;

use super::active_set::{NullSpaceQp, QpExit};
use super::bvls::bvls;
use super::qr::ColPivQr;
use super::verify::{
    EQUALITY_FLOOR, block_norms_from_qr, equality_check_scaled, factor_transpose, kkt_with_basis,
};
use super::{
    ActiveBound, AllocationDiagnostics, AllocationStatus, SolvePath, TensionBounds,
    TensionSolution, Wrench,
};

/// Relative distance to a bound below which a tension is put exactly on the bound (1e-9 N at
/// 1000 N: round-off of the null-space arithmetic, physically irrelevant).
const SNAP_TOL: f64 = 1e-12;

/// Solve Eq. 29 exactly; see the module documentation.
pub fn solve_exact<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
) -> (TensionSolution<M>, AllocationDiagnostics<M>) {
    let finite = all_finite(structure.as_slice())
        && all_finite(wrench.as_slice())
        && bounds.min.is_finite()
        && bounds.max.is_finite()
        && bounds.target.is_finite();
    if !finite {
        return non_finite_fallback(structure, wrench, bounds);
    }
    let (fmin, fmax, target) = (bounds.min, bounds.max, bounds.target);
    let mut diag = AllocationDiagnostics::<M>::new();
    if fmin > fmax {
        diag.path = SolvePath::EmptyBox;
        let tensions = [fmax; M];
        let sol = finish(
            structure,
            wrench,
            tensions,
            fmax,
            fmax,
            AllocationStatus::Infeasible,
        );
        return (sol, diag);
    }
    let (l, u) = (fmin - target, fmax - target);

    // w = W − J F*·1
    let mut w = [0.0; 6];
    for i in 0..6 {
        let row_sum: f64 = (0..M).map(|j| structure[(i, j)]).sum();
        w[i] = wrench[i] - row_sum * target;
    }

    // Column-pivoted QR of J_bᵀ (M × 6): the one rank test.
    let qr = factor_transpose(structure);
    let rank = qr.rank;
    let n = M - rank;
    diag.rank = rank;
    diag.null_dim = n;
    diag.pivot_ratio = qr.pivot_ratio;
    diag.path = if n == 2 {
        SolvePath::NullSpacePolygon
    } else {
        SolvePath::NullSpaceGeneral
    };

    // Orthonormal null basis N = Q[:, r..M] and the particular solution g_p = Q [y; 0].
    let mut basis = [[0.0; M]; M];
    let gp = if n == 2 {
        // Hot path: the three vectors in one pass over the reflectors.
        let mut v = [[0.0; M]; 3];
        v[0][rank] = 1.0;
        v[1][rank + 1] = 1.0;
        v[2] = particular_coefficients(&qr, &w);
        qr.apply_q_many(&mut v, 3);
        basis[0] = v[0];
        basis[1] = v[1];
        v[2]
    } else {
        for (k, b) in basis.iter_mut().enumerate().take(n) {
            b[rank + k] = 1.0;
        }
        qr.apply_q_many(&mut basis, n);
        particular(&qr, &w)
    };
    let consistent = rank == 6 || {
        let mut fp = gp;
        for v in fp.iter_mut() {
            *v += target;
        }
        let block = block_norms_from_qr(&qr);
        equality_check_scaled(structure, wrench, &fp, fmin.abs().max(fmax.abs()), block).holds()
    };

    if consistent && let Some((g, iters, mult, certified)) = null_space_qp(&basis, n, &gp, l, u) {
        diag.iterations = iters;
        diag.bound_multipliers = mult;
        let tensions = assemble(&g, target, fmin, fmax, &mult);
        let block = block_norms_from_qr(&qr);
        let kkt = kkt_with_basis(
            structure, wrench, bounds, &tensions, &mult, &basis, n, block,
        );
        diag.kkt = Some(kkt);
        let status = if rank == 6 && certified && kkt.verified() {
            AllocationStatus::Optimal
        } else {
            AllocationStatus::Degenerate
        };
        // The check already has |r_F| and |r_T|: |J_b F − W| = hypot of the two.
        let residual = kkt
            .equality
            .force_residual
            .hypot(kkt.equality.torque_residual);
        return (
            finish_with(
                structure,
                wrench,
                tensions,
                fmin,
                fmax,
                status,
                Some(residual),
            ),
            diag,
        );
    }

    // Infeasible: bounded least squares, then the closest-to-target minimiser.
    diag.path = SolvePath::BoundedLeastSquares;
    let mut cols = [[0.0; 6]; M];
    for (j, col) in cols.iter_mut().enumerate() {
        for (i, v) in col.iter_mut().enumerate() {
            *v = structure[(i, j)];
        }
    }
    let ls = bvls(&cols, &w, &[l; M], &[u; M]);
    diag.iterations = ls.iterations;
    let mut v = [0.0; 6];
    for (col, gj) in cols.iter().zip(&ls.x) {
        for i in 0..6 {
            v[i] += col[i] * gj;
        }
    }
    let gp2 = particular(&qr, &v);
    let mut tensions = match null_space_qp(&basis, n, &gp2, l, u) {
        Some((g, iters, mult, _)) => {
            diag.iterations += iters;
            diag.bound_multipliers = mult;
            assemble(&g, target, fmin, fmax, &mult)
        }
        None => assemble(&ls.x, target, fmin, fmax, &[0.0; M]),
    };
    // Cables held at a bound with a non-zero least-squares gradient are at that bound in every
    // minimiser (the gradient Jᵀ(w − J g) is the same for all of them): keep them exactly there,
    // removing the round-off of the (degenerate) second QP.
    let mut r = w;
    for i in 0..6 {
        r[i] -= v[i];
    }
    let r_norm = r.iter().map(|x| x * x).sum::<f64>().sqrt();
    let threshold = 1e-8 * structure.norm() * r_norm;
    for (j, col) in cols.iter().enumerate() {
        let grad: f64 = (0..6).map(|i| col[i] * r[i]).sum();
        if grad.abs() > threshold {
            if ls.x[j] == l {
                tensions[j] = fmin;
            } else if ls.x[j] == u {
                tensions[j] = fmax;
            }
        }
    }
    let sol = finish(
        structure,
        wrench,
        tensions,
        fmin,
        fmax,
        AllocationStatus::Infeasible,
    );
    // Guard: the closest-to-target minimiser must not have a larger residual than the BVLS
    // minimiser itself (beyond round-off). Where J_b is numerically rank deficient (the
    // singular instants of SPEC §6) the second QP and the snapping above work in the truncated
    // rank-5 system and can miss the weak direction; then the BVLS minimiser is returned.
    let ls_sol = finish(
        structure,
        wrench,
        assemble(&ls.x, target, fmin, fmax, &[0.0; M]),
        fmin,
        fmax,
        AllocationStatus::Infeasible,
    );
    let slack =
        1e-9 * ls_sol.residual + EQUALITY_FLOOR * structure.norm() * fmin.abs().max(fmax.abs());
    if sol.residual <= ls_sol.residual + slack {
        (sol, diag)
    } else {
        (ls_sol, diag)
    }
}

/// No NaN or ±∞ in `v` (branch-free: an all-ones exponent marks both).
#[inline]
pub(super) fn all_finite(v: &[f64]) -> bool {
    const EXP: u64 = 0x7FF0_0000_0000_0000;
    let mut bad = 0u64;
    for x in v {
        bad |= u64::from(x.to_bits() & EXP == EXP);
    }
    bad == 0
}

/// Minimum-norm solution of `J g = w` over the first `rank` pivoted rows.
fn particular<const M: usize>(qr: &ColPivQr<M, 6>, w: &[f64; 6]) -> [f64; M] {
    let mut y = particular_coefficients(qr, w);
    qr.apply_q(&mut y);
    y
}

/// `y` with `R_{..r,..r}ᵀ y = (Πᵀ w)_{..r}` (zero beyond the rank): `g_p = Q y`.
pub(super) fn particular_coefficients<const M: usize>(
    qr: &ColPivQr<M, 6>,
    w: &[f64; 6],
) -> [f64; M] {
    let rank = qr.rank;
    let mut y = [0.0; M];
    for k in 0..rank {
        let mut s = w[qr.perm[k]];
        for i in 0..k {
            s -= qr.r(i, k) * y[i];
        }
        y[k] = s * qr.inv_diag[k];
    }
    y
}

/// QP in null-space coordinates; returns `g = g_p + N λ`, iterations, signed multipliers
/// (`> 0` lower bound, `< 0` upper bound) and whether the KKT point was certified (false only
/// at the iteration cap, never observed; reported as `Degenerate`), or `None` if the polygon is
/// empty.
fn null_space_qp<const M: usize>(
    basis: &[[f64; M]; M],
    n: usize,
    gp: &[f64; M],
    l: f64,
    u: f64,
) -> Option<([f64; M], usize, [f64; M], bool)> {
    let mut lo = [0.0; M];
    let mut hi = [0.0; M];
    for j in 0..M {
        lo[j] = l - gp[j];
        hi[j] = u - gp[j];
    }
    let qp = NullSpaceQp {
        n,
        basis,
        lo: &lo,
        hi: &hi,
    };
    let res = if n == 2 { qp.solve_2d() } else { qp.solve() };
    if res.exit == QpExit::Infeasible {
        return None;
    }
    let mut g = *gp;
    for (k, b) in basis.iter().enumerate().take(n) {
        for j in 0..M {
            g[j] += b[j] * res.x[k];
        }
    }
    let mut mult = [0.0; M];
    for (&i, &ui) in res.active.iter().zip(&res.u).take(res.q) {
        let j = i >> 1;
        mult[j] = if i & 1 == 0 { ui } else { -ui };
    }
    Some((g, res.iterations, mult, res.exit == QpExit::Optimal))
}

/// Tensions from deviations: active cables, and cables within round-off
/// (`SNAP_TOL · max(|F_min|, |F_max|, |F*|)`) of a bound, are put exactly on it; all clamped.
fn assemble<const M: usize>(
    g: &[f64; M],
    target: f64,
    fmin: f64,
    fmax: f64,
    mult: &[f64; M],
) -> [f64; M] {
    let snap = SNAP_TOL * fmin.abs().max(fmax.abs()).max(target.abs());
    let mut f = [0.0; M];
    for j in 0..M {
        let v = target + g[j];
        f[j] = if mult[j] > 0.0 || v <= fmin + snap {
            fmin
        } else if mult[j] < 0.0 || v >= fmax - snap {
            fmax
        } else {
            v
        };
    }
    f
}

/// ‖v‖₂ without overflow or underflow in the squares: max|v_i| · ‖v / max|v_i|‖₂ (a wrench of
/// 1e300 N has a residual of 1e300 N, not inf).
fn overflow_free_norm(v: &nalgebra::Vector6<f64>) -> f64 {
    let scale = v.amax();
    if scale > 0.0 && scale.is_finite() {
        scale * (v / scale).norm()
    } else {
        scale
    }
}

/// Residual, active flags and the final NaN guard.
fn finish<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    tensions: [f64; M],
    fmin: f64,
    fmax: f64,
    status: AllocationStatus,
) -> TensionSolution<M> {
    finish_with(structure, wrench, tensions, fmin, fmax, status, None)
}

/// [`finish`] with the residual `|J_b F − W|` already known for these (finite) tensions.
pub(super) fn finish_with<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    tensions: [f64; M],
    fmin: f64,
    fmax: f64,
    status: AllocationStatus,
    known_residual: Option<f64>,
) -> TensionSolution<M> {
    let mut tensions = tensions;
    let mut status = status;
    let mut known_residual = known_residual;
    if !all_finite(&tensions) {
        tensions = [fmin.max(0.0).min(fmax); M];
        status = AllocationStatus::Degenerate;
        known_residual = None;
    }
    let residual = known_residual.unwrap_or_else(|| {
        let f = nalgebra::SVector::<f64, M>::from_column_slice(&tensions);
        overflow_free_norm(&(structure * f - wrench))
    });
    let residual = if residual.is_finite() {
        residual
    } else {
        f64::INFINITY
    };
    let mut active = [ActiveBound::Free; M];
    for (a, &t) in active.iter_mut().zip(&tensions) {
        *a = if t <= fmin {
            ActiveBound::Lower
        } else if t >= fmax {
            ActiveBound::Upper
        } else {
            ActiveBound::Free
        };
    }
    TensionSolution {
        tensions,
        status,
        residual,
        active,
    }
}

fn non_finite_fallback<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
) -> (TensionSolution<M>, AllocationDiagnostics<M>) {
    let (lo, hi, target) = sanitize(bounds);
    let mut diag = AllocationDiagnostics::<M>::new();
    diag.path = SolvePath::NonFiniteInput;
    let sol = finish(
        structure,
        wrench,
        [target; M],
        lo,
        hi,
        AllocationStatus::Degenerate,
    );
    (sol, diag)
}

/// Finite `(lo, hi, target)` with `lo ≤ target ≤ hi` from possibly non-finite bounds:
/// a non-finite `F_min` becomes 0, a non-finite (or smaller) `F_max` becomes `F_min`, and a
/// non-finite target becomes `F_min`.
pub(crate) fn sanitize(bounds: &TensionBounds) -> (f64, f64, f64) {
    let lo = if bounds.min.is_finite() {
        bounds.min
    } else {
        0.0
    };
    let hi = if bounds.max.is_finite() && bounds.max >= lo {
        bounds.max
    } else {
        lo
    };
    let target = if bounds.target.is_finite() {
        bounds.target.clamp(lo, hi)
    } else {
        lo
    };
    (lo, hi, target)
}
