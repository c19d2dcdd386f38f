//! The one rank test, the one equality (feasibility) rule and the post-solve KKT check shared
//! by both allocators, the FMU's `tensionFeasible`, the day records, the sweep and the capacity
//! margin ([`crate::model::capacity`]).
//!
//! # Rank test
//!
//! [`structure_rank`]: column-pivoted Householder QR of `J_bᵀ` (M × 6); a pivot is dependent
//! when its residual column norm is `≤ 1e-10 · |R_00|` (the largest). The exact allocator uses
//! the factorisation itself, Clarabel's status mapping uses the rank from this function.
//!
//! # Equality rule (Eq. 27 holds)
//!
//! With the residual `r = J_b F − W = (r_F, r_T)` split into its force (N) and torque (N·m)
//! blocks, `J_F`, `J_T` the force and moment rows of `J_b` and `F_s = max_j |F_j|`:
//!
//! ```text
//!   |r_F| ≤ ε_rel |F_W| + ε_floor ‖J_F‖_F F_s      and      |r_T| ≤ ε_rel |T_W| + ε_floor ‖J_T‖_F F_s
//! ```
//!
//! with `ε_rel =` [`EQUALITY_TOLERANCE`] `= 1e-9` (relative to the wrench itself) and
//! `ε_floor =` [`EQUALITY_FLOOR`] `= 1e-11` (an absolute floor at ~5·10⁴ × the round-off of
//! `J_b F`; it does not depend on `W`). For the OMEGA layout with the default bounds, at
//! `W = 0` the floor is ≈ 8e-9 N on the force block and ≈ 3e-6 N·m on the torque block
//! (≈ 2e-9 N in the scaled wrench `T / R_1`); the achieved residuals are ≈ 1e-13 N and
//! ≈ 1e-10 N·m. The rule is blockwise, so it needs no length; it implies the same rule in the
//! scaled wrench norm of the capacity margin, `‖(r_F, r_T/ℓ)‖ ≤ ε_rel ‖(F_W, T_W/ℓ)‖ +
//! ‖(floor_F, floor_T/ℓ)‖`, for *every* length ℓ (triangle inequality) — in particular for
//! ℓ = R_1 (SPEC §11). See [`EqualityCheck::scaled_tolerance`].
//!
//! # KKT check
//!
//! [`verify_kkt`] checks a claimed optimum of `min ½ Σ (F_j − F*)²`, `J_b F = W`, bounds:
//! primal (the equality rule and the bounds, exactly), dual signs and complementarity (a
//! multiplier `μ_j > 0` only on a cable exactly at `F_min`, `μ_j < 0` only at `F_max`) and
//! stationarity `F − F* − μ ∈ range J_bᵀ`, i.e. `|Nᵀ (F − F* − μ)| ≤ 1e-10 · s` with `N` an
//! orthonormal basis of `ker J_b` and `s = max(|F_min|, |F_max|, |F*|, max |μ_j|)`.

use nalgebra::SMatrix;

use super::qr::ColPivQr;
use super::{AllocationStatus, TensionBounds, Wrench};

/// `ε_rel`: relative part of the equality rule, relative to each block of `W` (see the module
/// documentation).
pub const EQUALITY_TOLERANCE: f64 = 1e-9;

/// `ε_floor`: the absolute floor of the equality rule, relative to `‖J_block‖_F · max_j |F_j|`.
pub const EQUALITY_FLOOR: f64 = 1e-11;

/// Relative tolerance of the stationarity test of [`verify_kkt`].
pub const STATIONARITY_TOLERANCE: f64 = 1e-10;

/// Column-pivoted QR of `J_bᵀ` (the factorisation the rank test reads).
pub(crate) fn factor_transpose<const M: usize>(structure: &SMatrix<f64, 6, M>) -> ColPivQr<M, 6> {
    let mut jt = [[0.0; M]; 6];
    for (i, col) in jt.iter_mut().enumerate() {
        for (j, v) in col.iter_mut().enumerate() {
            *v = structure[(i, j)];
        }
    }
    ColPivQr::<M, 6>::factor(jt, 6)
}

/// Numerical rank of `J_b` (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StructureRank {
    /// Rank (≤ 6).
    pub rank: usize,
    /// `|R_{r−1,r−1}| / |R_00|`: ≈ σ_min/σ_max of `J_b` (0 for the zero matrix).
    pub pivot_ratio: f64,
}

/// The one rank test of both allocators.
pub fn structure_rank<const M: usize>(structure: &SMatrix<f64, 6, M>) -> StructureRank {
    let qr = factor_transpose(structure);
    StructureRank {
        rank: qr.rank,
        pivot_ratio: qr.pivot_ratio,
    }
}

/// Outcome of the equality rule for one tension vector (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EqualityCheck {
    /// `|r_F|` (N).
    pub force_residual: f64,
    /// `|r_T|` (N·m).
    pub torque_residual: f64,
    /// `ε_rel |F_W| + ε_floor ‖J_F‖_F F_s` (N).
    pub force_tolerance: f64,
    /// `ε_rel |T_W| + ε_floor ‖J_T‖_F F_s` (N·m).
    pub torque_tolerance: f64,
    /// The floor parts alone (N, N·m).
    pub floor: [f64; 2],
}

impl EqualityCheck {
    /// `J_b F = W` holds (false on NaN).
    pub fn holds(&self) -> bool {
        self.force_residual <= self.force_tolerance && self.torque_residual <= self.torque_tolerance
    }

    /// The residual in the scaled wrench norm `‖(r_F, r_T/ℓ)‖` (N).
    pub fn scaled_residual(&self, length: f64) -> f64 {
        self.force_residual.hypot(self.torque_residual / length)
    }

    /// The tolerance the rule implies in the scaled wrench norm of length `ℓ`:
    /// `ε_rel ‖ŵ‖ + ‖(floor_F, floor_T/ℓ)‖` (N), where `‖ŵ‖` is the scaled norm of `W`.
    pub fn scaled_tolerance(&self, scaled_wrench_norm: f64, length: f64) -> f64 {
        EQUALITY_TOLERANCE * scaled_wrench_norm + self.floor[0].hypot(self.floor[1] / length)
    }
}

/// Frobenius norms of the force rows and of the moment rows of `J_b`.
pub(crate) fn block_norms<const M: usize>(structure: &SMatrix<f64, 6, M>) -> [f64; 2] {
    let mut n = [0.0f64; 2];
    for j in 0..M {
        for i in 0..6 {
            n[i / 3] += structure[(i, j)] * structure[(i, j)];
        }
    }
    [n[0].sqrt(), n[1].sqrt()]
}

/// `(‖J_F‖_F, ‖J_T‖_F)` from the squared row norms of `J_b` (the column norms of `J_bᵀ` that
/// its QR already has).
pub(crate) fn block_norms_from_qr<const M: usize>(qr: &ColPivQr<M, 6>) -> [f64; 2] {
    let n = &qr.column_norm2;
    [(n[0] + n[1] + n[2]).sqrt(), (n[3] + n[4] + n[5]).sqrt()]
}

/// Apply the equality rule to `J_b F − W` with tension scale `tension_scale` (`max_j |F_j|` for
/// a solution) and the block norms `block = (‖J_F‖_F, ‖J_T‖_F)`.
pub(crate) fn equality_check_scaled<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    tensions: &[f64; M],
    tension_scale: f64,
    block: [f64; 2],
) -> EqualityCheck {
    let mut r = [0.0f64; 6];
    for (i, ri) in r.iter_mut().enumerate() {
        let mut s = -wrench[i];
        for (j, f) in tensions.iter().enumerate() {
            s += structure[(i, j)] * f;
        }
        *ri = s;
    }
    let norm3 = |v: &[f64]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let [jf, jt] = block;
    let floor = [
        EQUALITY_FLOOR * jf * tension_scale,
        EQUALITY_FLOOR * jt * tension_scale,
    ];
    let wf = norm3(&wrench.as_slice()[..3]);
    let wt = norm3(&wrench.as_slice()[3..]);
    EqualityCheck {
        force_residual: norm3(&r[..3]),
        torque_residual: norm3(&r[3..]),
        force_tolerance: EQUALITY_TOLERANCE * wf + floor[0],
        torque_tolerance: EQUALITY_TOLERANCE * wt + floor[1],
        floor,
    }
}

/// The equality rule for the tensions `F` (see the module documentation).
pub fn equality_check<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    tensions: &[f64; M],
) -> EqualityCheck {
    let scale = tensions.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
    equality_check_scaled(structure, wrench, tensions, scale, block_norms(structure))
}

/// The one feasibility rule: the allocator did not report the problem infeasible, the residual
/// is finite, and `J_b F = W` holds by [`equality_check`] (recomputed from `structure`,
/// `tensions` and `wrench`; every bound holds for any allocator answer). This defines the FMU's
/// `tensionFeasible`, the records' and the sweep's feasibility, and agrees with the sign of the
/// capacity margin (see [`crate::model::capacity`]).
pub fn is_feasible<const M: usize>(
    status: AllocationStatus,
    residual: f64,
    tensions: &[f64; M],
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
) -> bool {
    status != AllocationStatus::Infeasible
        && residual.is_finite()
        && equality_check(structure, wrench, tensions).holds()
}

/// Result of [`verify_kkt`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KktReport {
    /// Primal: the equality rule.
    pub equality: EqualityCheck,
    /// Primal: `F_min ≤ F_j ≤ F_max` for every cable, exactly.
    pub bounds_hold: bool,
    /// Dual signs and complementarity: `μ_j > 0` only at `F_j = F_min`, `μ_j < 0` only at
    /// `F_j = F_max`.
    pub multipliers_consistent: bool,
    /// `|Nᵀ (F − F* − μ)|` (N).
    pub stationarity: f64,
    /// `1e-10 · max(|F_min|, |F_max|, |F*|, max |μ_j|)` (N).
    pub stationarity_tolerance: f64,
}

impl KktReport {
    /// Every KKT condition holds.
    pub fn verified(&self) -> bool {
        self.equality.holds()
            && self.bounds_hold
            && self.multipliers_consistent
            && self.stationarity <= self.stationarity_tolerance
    }
}

/// KKT check with a given orthonormal null basis (`basis[k]`, k < n) and the block norms of
/// `J_b`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn kkt_with_basis<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
    tensions: &[f64; M],
    multipliers: &[f64; M],
    basis: &[[f64; M]; M],
    n: usize,
    block: [f64; 2],
) -> KktReport {
    let (fmin, fmax, target) = (bounds.min, bounds.max, bounds.target);
    let mut bounds_hold = true;
    let mut consistent = true;
    let mut g = [0.0; M];
    let mut mu_max = 0.0f64;
    for j in 0..M {
        let (f, mu) = (tensions[j], multipliers[j]);
        bounds_hold &= f >= fmin && f <= fmax;
        consistent &=
            mu.is_finite() && (mu == 0.0 || (mu > 0.0 && f == fmin) || (mu < 0.0 && f == fmax));
        g[j] = f - target - mu;
        mu_max = mu_max.max(mu.abs());
    }
    let mut stat2 = 0.0;
    for b in basis.iter().take(n) {
        let d: f64 = b.iter().zip(&g).map(|(x, y)| x * y).sum();
        stat2 += d * d;
    }
    let stationarity = if stat2.is_finite() {
        stat2.sqrt()
    } else {
        f64::INFINITY
    };
    let scale = fmin.abs().max(fmax.abs()).max(target.abs()).max(mu_max);
    let f_scale = tensions.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
    KktReport {
        equality: equality_check_scaled(structure, wrench, tensions, f_scale, block),
        bounds_hold,
        multipliers_consistent: consistent,
        stationarity,
        stationarity_tolerance: STATIONARITY_TOLERANCE * scale,
    }
}

/// Post-solve KKT check of a claimed optimum `F` of Eq. 29 with bound multipliers `μ` (sign
/// convention of [`super::AllocationDiagnostics::bound_multipliers`]: `> 0` lower bound,
/// `< 0` upper bound, for the objective `½ Σ (F_j − F*)²`). Independent of how `F` was
/// computed; the null basis comes from [`structure_rank`]'s factorisation.
pub fn verify_kkt<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
    bounds: &TensionBounds,
    tensions: &[f64; M],
    multipliers: &[f64; M],
) -> KktReport {
    let qr = factor_transpose(structure);
    let n = M - qr.rank;
    let mut basis = [[0.0; M]; M];
    for (k, b) in basis.iter_mut().enumerate().take(n) {
        b[qr.rank + k] = 1.0;
    }
    qr.apply_q_many(&mut basis, n);
    let block = block_norms_from_qr(&qr);
    kkt_with_basis(
        structure,
        wrench,
        bounds,
        tensions,
        multipliers,
        &basis,
        n,
        block,
    )
}
