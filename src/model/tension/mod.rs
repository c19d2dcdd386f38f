//! Tension distribution for the redundant cables (Eqs. 27–29, SPEC §6).
//!
//! CONTRACT (skeleton): the tension owner implements; keep these public names and meanings.

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

use super::Wrench;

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

/// The default allocator: exact closest point of the 2-D feasible polygon in null-space
/// coordinates (SPEC §6), general dense active set when the null space is not 2-D.
#[derive(Debug, Clone, Default)]
pub struct ExactAllocator {
    _private: (),
}

/// The same QP solved by Clarabel (interior point), the independent reference.
#[derive(Debug, Clone, Default)]
pub struct ClarabelAllocator {
    _private: (),
}
