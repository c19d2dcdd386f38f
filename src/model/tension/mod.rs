//! Tension distribution for the redundant cables (Eqs. 27–29, SPEC §6).
//!
//! Eq. 27: `J_b F = W` (statics, body frame, moments about O_b); Eq. 28:
//! `F_min ≤ F_j ≤ F_max`; Eq. 29: `min (1/m) Σ_j (F_j − F*)²`.
//!
//! - [`ExactAllocator`] (product default): null-space reduction to the 2-D polygon of SPEC §6
//!   and its exact closest point to the origin by a finite dual active-set method; the same
//!   method in the larger null space when `J_b` is rank deficient or M ≠ 8; exact bounded least
//!   squares when infeasible. No heap allocation. See [`exact`].
//! - [`ClarabelAllocator`]: the same QP by Clarabel (interior point), the independent reference.
//!   See [`clarabel`].
//!
//! Both allocators never return NaN, always respect the bounds exactly when `F_min ≤ F_max`, and
//! report [`AllocationStatus`] and the residual `|J_b F − W|`.

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

pub use super::Wrench;

mod active_set;
mod bvls;
pub mod clarabel;
pub mod exact;
mod qr;

pub use self::clarabel::solve_clarabel;
pub use self::exact::solve_exact;

/// Tension bounds and target of Eqs. 28–29 (N).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TensionBounds {
    /// F_min (pretension).
    pub min: f64,
    /// F*, the target tension.
    pub target: f64,
    /// F_max.
    pub max: f64,
}

/// Outcome class of one allocation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum AllocationStatus {
    /// J_b F = W holds with every bound respected; F is the QP optimum.
    Optimal,
    /// No bounded F satisfies J_b F = W; F is the bounded tension minimising |J_b F − W|.
    Infeasible,
    /// J_b is rank deficient (or the problem otherwise degenerate); F is still a valid answer
    /// of the documented fallback.
    Degenerate,
}

/// Which bound, if any, a cable sits on at the solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ActiveBound {
    Free,
    Lower,
    Upper,
}

/// Result of one allocation for M cables. Never contains NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensionSolution<const M: usize> {
    /// Cable tensions F_j (N).
    pub tensions: [f64; M],
    /// What kind of answer this is.
    pub status: AllocationStatus,
    /// Equality residual |J_b F − W| (Euclidean norm of the 6-vector).
    pub residual: f64,
    /// Active bounds at the solution.
    pub active: [ActiveBound; M],
}

/// Relative tolerance of "J_b F = W holds" (SPEC §8: |J_b F − W| < 1e-9 relative), relative to
/// |W| + ‖J_b‖_F · max_j |F_j|.
pub const EQUALITY_TOLERANCE: f64 = 1e-9;

/// Whether an allocation outcome is a solution of the tension problem: every bound holds (always
/// true of an allocator's answer) and J_b F = W within [`EQUALITY_TOLERANCE`]. `Optimal` always
/// is, `Infeasible` never; `Degenerate` (rank-deficient J_b with a consistent wrench, or a
/// reference solver that stopped early) is when its residual passes the tolerance. This one rule
/// defines the FMU's `tensionFeasible`, the records' and the sweep's feasibility.
pub fn is_feasible<const M: usize>(
    status: AllocationStatus,
    residual: f64,
    tensions: &[f64; M],
    structure: &SMatrix<f64, 6, M>,
    wrench: &Wrench,
) -> bool {
    match status {
        AllocationStatus::Optimal => true,
        AllocationStatus::Infeasible => false,
        AllocationStatus::Degenerate => {
            let largest = tensions.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
            let scale = wrench.norm() + structure.norm() * largest;
            residual.is_finite() && residual <= EQUALITY_TOLERANCE * scale
        }
    }
}

impl<const M: usize> TensionSolution<M> {
    /// [`is_feasible`] for this solution of the problem (`structure`, `wrench`).
    pub fn is_feasible(&self, structure: &SMatrix<f64, 6, M>, wrench: &Wrench) -> bool {
        is_feasible(
            self.status,
            self.residual,
            &self.tensions,
            structure,
            wrench,
        )
    }
}

/// A solver of Eq. 29: min (1/m) Σ (F_j − F*)² s.t. J_b F = W, F_min ≤ F ≤ F_max.
pub trait TensionAllocator {
    /// Solve for M cables with structure matrix `structure` (6 × M) and required wrench `wrench`.
    fn allocate<const M: usize>(
        &mut self,
        structure: &SMatrix<f64, 6, M>,
        wrench: &Wrench,
        bounds: &TensionBounds,
    ) -> TensionSolution<M>;
}

/// Which branch of the exact allocator produced a solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum SolvePath {
    /// Rank-6 `J_b` with M = 8: exact closest point of the 2-D polygon.
    #[default]
    NullSpacePolygon,
    /// Null space of dimension ≠ 2 (M ≠ 8 or rank-deficient `J_b`): same dual active set in
    /// n dimensions.
    NullSpaceGeneral,
    /// Infeasible: bounded least squares, then closest-to-target minimiser.
    BoundedLeastSquares,
    /// `F_min > F_max`.
    EmptyBox,
    /// NaN or ∞ in the input.
    NonFiniteInput,
}

/// Diagnostics of one exact allocation (the KKT certificate and the conditioning).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AllocationDiagnostics<const M: usize> {
    /// Numerical rank of `J_b` (column-pivoted QR of `J_bᵀ`).
    pub rank: usize,
    /// Dimension of the null space searched, `M − rank`.
    pub null_dim: usize,
    /// `|R_{r−1,r−1}| / |R_00|` of the pivoted QR of `J_bᵀ`: ≈ σ_min/σ_max of `J_b` (0 = zero
    /// matrix). Small values flag the near-singular layouts of SPEC §6.
    pub pivot_ratio: f64,
    /// Active-set (or BVLS) iterations.
    pub iterations: usize,
    /// Bound multipliers μ_j for the objective `½ Σ (F_j − F*)²` (multiply by 2/m for Eq. 29):
    /// `> 0` lower bound active, `< 0` upper bound active, 0 free. Stationarity:
    /// `F − F* = J_bᵀ ν + μ` for some ν.
    pub bound_multipliers: [f64; M],
    /// Branch taken.
    pub path: SolvePath,
}

impl<const M: usize> AllocationDiagnostics<M> {
    fn new() -> Self {
        Self {
            rank: 0,
            null_dim: 0,
            pivot_ratio: 0.0,
            iterations: 0,
            bound_multipliers: [0.0; M],
            path: SolvePath::NullSpacePolygon,
        }
    }
}

/// Scalar diagnostics of the last exact allocation (kept by [`ExactAllocator`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LastSolve {
    /// See [`AllocationDiagnostics::rank`].
    pub rank: usize,
    /// See [`AllocationDiagnostics::pivot_ratio`].
    pub pivot_ratio: f64,
    /// See [`AllocationDiagnostics::iterations`].
    pub iterations: usize,
    /// See [`AllocationDiagnostics::path`].
    pub path: SolvePath,
}

/// The default allocator: exact closest point of the 2-D feasible polygon in null-space
/// coordinates (SPEC §6), general dense active set when the null space is not 2-D.
/// See [`exact`] for the algorithm, the certificate and continuity.
#[derive(Debug, Clone, Default)]
pub struct ExactAllocator {
    last: LastSolve,
}

impl ExactAllocator {
    /// Diagnostics of the last call to [`TensionAllocator::allocate`].
    pub fn last_solve(&self) -> LastSolve {
        self.last
    }
}

impl TensionAllocator for ExactAllocator {
    fn allocate<const M: usize>(
        &mut self,
        structure: &SMatrix<f64, 6, M>,
        wrench: &Wrench,
        bounds: &TensionBounds,
    ) -> TensionSolution<M> {
        let (sol, diag) = solve_exact(structure, wrench, bounds);
        self.last = LastSolve {
            rank: diag.rank,
            pivot_ratio: diag.pivot_ratio,
            iterations: diag.iterations,
            path: diag.path,
        };
        sol
    }
}

/// The same QP solved by Clarabel (interior point), the independent reference.
/// See [`clarabel`] for the formulation and the status mapping.
#[derive(Debug, Clone, Default)]
pub struct ClarabelAllocator {
    _private: (),
}

impl TensionAllocator for ClarabelAllocator {
    fn allocate<const M: usize>(
        &mut self,
        structure: &SMatrix<f64, 6, M>,
        wrench: &Wrench,
        bounds: &TensionBounds,
    ) -> TensionSolution<M> {
        solve_clarabel(structure, wrench, bounds)
    }
}
