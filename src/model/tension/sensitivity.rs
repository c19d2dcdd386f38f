//! Exact derivatives of the exact tension allocation ([`super::solve_exact`]) with respect to
//! the required wrench `W` and the target tension `F*`.
//!
//! # Where they come from
//!
//! On a feasible problem the optimum of Eq. 29 is piecewise linear in `W` (and in `F*`): on
//! each region where the active set `A` (cables on a bound, `F_A = b_A`) does not change, the
//! free cables `Fr` solve
//!
//! `min ½ |F_Fr − F*·1|²  s.t.  J_Fr F_Fr = W − J_A b_A`,
//!
//! whose KKT system `F_Fr − F*·1 = J_Frᵀ ν, J_Fr F_Fr = W − J_A b_A` gives, with `J_Fr` of full
//! row rank 6 (at least 6 free cables),
//!
//! - `∂F_Fr/∂W = J_Fr⁺ = J_Frᵀ (J_Fr J_Frᵀ)⁻¹` (8 × 6 with zero rows for `A`), and
//! - `∂F_Fr/∂F* = (I − J_Fr⁺ J_Fr) 1_Fr`, the projection of the all-ones vector onto `ker J_Fr`
//!   (zero for `A`: a cable on a bound stays there).
//!
//! Both are computed from one Householder QR of the 8 × 6 matrix `Aᵀ` whose row `j` is column
//! `j` of `J_b` for a free cable and zero for an active one (orthogonal transformations, so the
//! conditioning is that of `J_Fr`, not its square): `Aᵀ = Q R`, `J_Fr⁺ = Q R⁻ᵀ`,
//! `∂F/∂F* = 1_Fr − Q Qᵀ 1_Fr`. About 0.3 µs, no heap allocation.
//!
//! # Kinks (active-set changes)
//!
//! The derivative is that of the branch whose active set is the one **at the solution as
//! returned**: every cable that is exactly on a bound (the allocator snaps cables within
//! round-off of a bound onto it) is held there. Away from kinks this is the derivative. At a
//! kink — a cable on a bound with zero multiplier, i.e. just touching it — it is the
//! **one-sided** derivative for the directions in which that cable stays on its bound (its
//! multiplier grows); for the other side (the cable leaves the bound) the derivative of the
//! branch without it applies, which this function does not return. It is always one element of
//! the Clarke generalised Jacobian (the allocation is Lipschitz there).
//!
//! When fewer than six cables are free, or `J_Fr` is numerically rank deficient (the singular
//! instants of the OMEGA layout), the allocation is not differentiable in every direction and
//! [`tension_sensitivity`] returns an error; also for infeasible or degenerate allocations
//! (the least-squares branch is not differentiated).

use nalgebra::{SMatrix, SVector};

use super::{ActiveBound, AllocationStatus, TensionBounds, TensionSolution};

/// `R_kk` relative to the norm of row k of `J_Fr` below which `J_Fr` is treated as rank
/// deficient (the part of that row independent of the earlier rows).
pub const RANK_TOLERANCE: f64 = 1e-10;

/// The derivatives of the allocated tensions at one solution (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensionSensitivity<const M: usize> {
    /// `∂F/∂W` (M × 6; rows of cables on a bound are zero).
    pub wrench: SMatrix<f64, M, 6>,
    /// `∂F/∂F*` (zero for cables on a bound).
    pub target: [f64; M],
    /// The active set the derivative holds fixed.
    pub active: [ActiveBound; M],
}

/// Why the allocation has no derivative at this solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NotDifferentiable {
    /// The allocation is infeasible or degenerate (status given).
    Status(AllocationStatus),
    /// Fewer than six cables are free, or the free cables' structure matrix is rank deficient:
    /// a kink in every direction.
    RankDeficient {
        /// Number of free cables.
        free: usize,
    },
    /// The selected allocator is not a minimum-variance one ([`crate::model::tangent`]).
    Allocator(crate::model::AllocatorKind),
}

impl std::fmt::Display for NotDifferentiable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Status(s) => write!(
                f,
                "the tension allocation is {s:?}, not Optimal: its derivative is not defined"
            ),
            Self::RankDeficient { free } => write!(
                f,
                "the structure matrix of the {free} free cables has rank < 6: the allocation has \
                 a kink in every direction"
            ),
            Self::Allocator(a) => write!(
                f,
                "allocator {a:?}: derivatives are provided for the minimum-variance allocators \
                 (exact, clarabel) only"
            ),
        }
    }
}

impl<const M: usize> TensionSensitivity<M> {
    /// `∂F/∂W · dw + ∂F/∂F* · d_target`.
    pub fn apply(&self, dw: &[f64; 6], d_target: f64) -> [f64; M] {
        let dw = SVector::<f64, 6>::from_column_slice(dw);
        let df = self.wrench * dw;
        std::array::from_fn(|j| df[j] + self.target[j] * d_target)
    }
}

/// The derivatives of `solution` (from [`super::solve_exact`] on `structure`, `bounds`) with
/// respect to the required wrench and the target; see the module docs for kinks.
pub fn tension_sensitivity<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    solution: &TensionSolution<M>,
    bounds: &TensionBounds,
) -> Result<TensionSensitivity<M>, NotDifferentiable> {
    sensitivity_at(structure, &solution.tensions, solution.status, bounds)
}

/// [`tension_sensitivity`] from the tensions and status of an exact allocation.
pub fn sensitivity_at<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    tensions: &[f64; M],
    status: AllocationStatus,
    bounds: &TensionBounds,
) -> Result<TensionSensitivity<M>, NotDifferentiable> {
    if status != AllocationStatus::Optimal {
        return Err(NotDifferentiable::Status(status));
    }
    let active: [ActiveBound; M] = std::array::from_fn(|j| {
        let f = tensions[j];
        if f <= bounds.min {
            ActiveBound::Lower
        } else if f >= bounds.max {
            ActiveBound::Upper
        } else {
            ActiveBound::Free
        }
    });
    sensitivity_for_active_set(structure, &active)
}

/// [`tension_sensitivity`] for a given active set.
pub fn sensitivity_for_active_set<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    active: &[ActiveBound; M],
) -> Result<TensionSensitivity<M>, NotDifferentiable> {
    let free = active.iter().filter(|a| **a == ActiveBound::Free).count();
    if free < 6 {
        return Err(NotDifferentiable::RankDeficient { free });
    }
    // Aᵀ: row j = column j of J_b for a free cable, zero otherwise.
    let mut at = SMatrix::<f64, M, 6>::zeros();
    let mut ones = SVector::<f64, M>::zeros();
    for j in 0..M {
        if active[j] == ActiveBound::Free {
            for i in 0..6 {
                at[(j, i)] = structure[(i, j)];
            }
            ones[j] = 1.0;
        }
    }
    let (q, r) = thin_qr(&at);
    // rank test: what Gram–Schmidt leaves of each row of J_Fr, relative to the row's norm
    let lost = (0..6).any(|k| {
        let d = r[(k, k)];
        d.is_nan() || d <= RANK_TOLERANCE * at.column(k).norm()
    });
    if lost {
        return Err(NotDifferentiable::RankDeficient { free });
    }
    // J_Fr⁺ = Q R⁻ᵀ: solve Rᵀ X = I column by column (forward substitution, R upper).
    let mut rinv_t = SMatrix::<f64, 6, 6>::zeros();
    for c in 0..6 {
        for i in 0..6 {
            let mut s = if i == c { 1.0 } else { 0.0 };
            for k in 0..i {
                s -= r[(k, i)] * rinv_t[(k, c)];
            }
            rinv_t[(i, c)] = s / r[(i, i)];
        }
    }
    let wrench = q * rinv_t;
    let proj = q * (q.transpose() * ones);
    let target = std::array::from_fn(|j| {
        if active[j] == ActiveBound::Free {
            ones[j] - proj[j]
        } else {
            0.0
        }
    });
    // exact zeros on the active rows (Q's rows there are zero up to round-off)
    let mut wrench = wrench;
    for j in 0..M {
        if active[j] != ActiveBound::Free {
            for i in 0..6 {
                wrench[(j, i)] = 0.0;
            }
        }
    }
    Ok(TensionSensitivity {
        wrench,
        target,
        active: *active,
    })
}

/// Thin QR `A = Q R` of an M × 6 matrix (Q: M × 6 orthonormal columns, R upper triangular)
/// by classical Gram–Schmidt with one re-orthogonalisation pass (CGS2, orthogonal to working
/// precision). A zero row of `A` gives a zero row of `Q`.
fn thin_qr<const M: usize>(a: &SMatrix<f64, M, 6>) -> (SMatrix<f64, M, 6>, SMatrix<f64, 6, 6>) {
    let mut q = SMatrix::<f64, M, 6>::zeros();
    let mut r = SMatrix::<f64, 6, 6>::zeros();
    for k in 0..6 {
        let mut v = a.column(k).into_owned();
        for _pass in 0..2 {
            for i in 0..k {
                let c = q.column(i).dot(&v);
                r[(i, k)] += c;
                v -= q.column(i) * c;
            }
        }
        let norm = v.norm();
        r[(k, k)] = norm;
        if norm > 0.0 {
            q.set_column(k, &(v / norm));
        }
    }
    (q, r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::tension::solve_exact;

    #[test]
    fn free_cables_reproduce_the_wrench_and_active_ones_stay() {
        // a regular 8-cable layout (cube corners to a smaller cube)
        let mut j = SMatrix::<f64, 6, 8>::zeros();
        for c in 0..8 {
            let s = |b: usize| if c >> b & 1 == 1 { 1.0 } else { -1.0 };
            let a = nalgebra::Vector3::new(2.0 * s(0), 2.0 * s(1), 2.0 * s(2));
            let b = nalgebra::Vector3::new(0.5 * s(1), 0.5 * s(2), 0.5 * s(0));
            let u = (a - b).normalize();
            let m = b.cross(&u);
            for i in 0..3 {
                j[(i, c)] = u[i];
                j[(i + 3, c)] = m[i];
            }
        }
        let bounds = TensionBounds {
            min: 1.0,
            target: 100.0,
            max: 1000.0,
        };
        let w = j * SVector::<f64, 8>::from_element(120.0);
        let (sol, _) = solve_exact(&j, &w, &bounds);
        let s = tension_sensitivity(&j, &sol, &bounds).unwrap();
        // J ∂F/∂W = I, J ∂F/∂F* = 0
        let jw = j * s.wrench;
        assert!((jw - SMatrix::<f64, 6, 6>::identity()).norm() < 1e-12);
        let t = SVector::<f64, 8>::from_column_slice(&s.target);
        assert!((j * t).norm() < 1e-12);
    }
}
