//! Tension distribution for the redundant cables (Eqs. 27–29, SPEC §6).
//!
//! Eq. 27: `J_b F = W` (statics, body frame, moments about O_b); Eq. 28:
//! `F_min ≤ F_j ≤ F_max`; Eq. 29: `min (1/m) Σ_j (F_j − F*)²`.
//!
//! - [`ExactAllocator`] (product default): null-space reduction to the 2-D polygon of SPEC §6
//!   and its exact closest point to the origin by a finite dual active-set method; the same
//!   method in the larger null space when `J_b` is rank deficient or M ≠ 8; exact bounded least
//!   squares when infeasible. No heap allocation. See [`exact`].
//! - [`StrategyAllocator`]: the other strategies of [`strategies`] (minimum 2-norm, polygon
//!   area centroid, Chebyshev centre, 4-norm about the target) and [`solve_rate_limited`]
//!   (minimum variance with the δ1 rate limit), on the same 2-D polygon.
//! - [`ClarabelAllocator`]: the same QP by Clarabel (interior point), the independent reference.
//!   See [`clarabel`].
//!
//! Both allocators never return NaN, always respect the bounds exactly when `F_min ≤ F_max`, and
//! report [`AllocationStatus`] and the residual `|J_b F − W|`. Both decide rank deficiency by
//! [`structure_rank`] and whether `J_b F = W` holds by [`equality_check`]; [`is_feasible`] is the
//! one feasibility rule (module [`verify`]).

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

pub use super::Wrench;

mod active_set;
mod bvls;
pub mod clarabel;
pub mod exact;
pub(crate) mod qr;
pub mod sensitivity;
pub mod strategies;
pub mod verify;

pub use self::clarabel::solve_clarabel;
pub use self::exact::solve_exact;
pub use self::sensitivity::{NotDifferentiable, TensionSensitivity, tension_sensitivity};
pub use self::strategies::{
    RATE_LIMIT_REFERENCE_STEP, RateLimitedSolution, Strategy, StrategyReport, solve_rate_limited,
    solve_strategy,
};
pub use self::verify::{
    EQUALITY_FLOOR, EQUALITY_TOLERANCE, EqualityCheck, KktReport, StructureRank, equality_check,
    is_feasible, structure_rank, verify_kkt,
};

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
    /// Rank-6 `J_b`, `J_b F = W` holds by [`equality_check`] with every bound respected, and F
    /// is the QP optimum: for the exact allocator the post-solve KKT check ([`verify_kkt`])
    /// passed; for Clarabel its status was `Solved`/`AlmostSolved` and the equality rule passed.
    Optimal,
    /// No bounded F satisfies J_b F = W; F is the bounded tension minimising |J_b F − W|.
    Infeasible,
    /// J_b is rank deficient, the input is not finite, or the solver's answer could not be
    /// certified (exact: KKT check failed; Clarabel: stopped early or its residual fails the
    /// equality rule); F is still a bounded answer of the documented fallback, feasible only
    /// when [`is_feasible`] says so.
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

/// Diagnostics of one exact allocation (the KKT check and the conditioning).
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
    /// The post-solve KKT check of the returned tensions ([`verify_kkt`] with the allocator's
    /// own null basis); `None` on the infeasible, empty-box and non-finite paths.
    pub kkt: Option<KktReport>,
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
            kkt: None,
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
    /// The post-solve KKT check ran and passed ([`AllocationDiagnostics::kkt`]).
    pub kkt_verified: bool,
}

/// The default allocator: exact closest point of the 2-D feasible polygon in null-space
/// coordinates (SPEC §6), general dense active set when the null space is not 2-D.
/// See [`exact`] for the algorithm, the KKT check and continuity.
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
            kkt_verified: diag.kkt.is_some_and(|k| k.verified()),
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

/// One of the [`Strategy`] variants as an allocator (no heap allocation per solve).
#[derive(Debug, Clone)]
pub struct StrategyAllocator {
    strategy: Strategy,
    last: StrategyReport,
}

impl StrategyAllocator {
    /// An allocator for `strategy`.
    pub fn new(strategy: Strategy) -> Self {
        Self {
            strategy,
            last: StrategyReport::default(),
        }
    }
    /// The strategy.
    pub fn strategy(&self) -> Strategy {
        self.strategy
    }
    /// Details of the last solve.
    pub fn last_report(&self) -> StrategyReport {
        self.last
    }
}

impl TensionAllocator for StrategyAllocator {
    fn allocate<const M: usize>(
        &mut self,
        structure: &SMatrix<f64, 6, M>,
        wrench: &Wrench,
        bounds: &TensionBounds,
    ) -> TensionSolution<M> {
        let (sol, report) = solve_strategy(self.strategy, structure, wrench, bounds);
        self.last = report;
        sol
    }
}
