//! [`Sample`]: the model evaluated at one instant (steps 1–4 of [`super::pipeline`]), what
//! the running criteria ([`super::criteria`]) and the output record ([`super::record`]) are
//! built from. Its own module so that those depend on it and not on the pipeline that makes it.

use super::CABLE_COUNT;
use super::Wrench;
use super::attitude::EulerMotion;
use super::kinematics::StructureMatrix;
use super::tension::AllocationStatus;

/// The model evaluated at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time t (s).
    pub time: f64,
    /// Concentrator x-y-z Euler angles relative to b, with rates and accelerations.
    pub concentrator: EulerMotion,
    /// PV z-x-y Euler angles relative to b (γ2 unwrapped), with rates and accelerations.
    pub pv: EulerMotion,
    /// Cable lengths L_j (m), Eq. 17.
    pub lengths: [f64; CABLE_COUNT],
    /// Cable length rates L̇_j (m/s), Eq. 23 corrected.
    pub length_rates: [f64; CABLE_COUNT],
    /// Structure matrix J_b (Eq. 26).
    pub structure: StructureMatrix,
    /// Wrench the cables must supply, W = [F; T] − W_ext (N, N·m), body frame, about O_b.
    pub wrench: Wrench,
    /// Cable tensions F_j (N), Eq. 29.
    pub tensions: [f64; CABLE_COUNT],
    /// Allocation outcome.
    pub status: AllocationStatus,
    /// |J_b F − W| (N).
    pub residual: f64,
    /// Rate-limited allocator: `|F_j(t) − F_j(t_prev)| ≤ δ1·Δt/360 s` held at this instant
    /// (false: the limited polygon was empty and the unlimited optimum was returned). Always
    /// true for the other allocators.
    pub rate_limit_held: bool,
}

impl Sample {
    /// The tensions solve the problem: bounds respected and J_b F = W
    /// ([`super::tension::is_feasible`]: `Optimal`, or `Degenerate` with a consistent wrench).
    pub fn is_feasible(&self) -> bool {
        super::tension::is_feasible(
            self.status,
            self.residual,
            &self.tensions,
            &self.structure,
            &self.wrench,
        )
    }
}
