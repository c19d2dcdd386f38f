//! Relative attitude of concentrator and PV array to the body frame (paper Sec. 3, SPEC §1–2).
//!
//! CONTRACT (skeleton): the physics-core owner fills in the implementation and may add items,
//! but keeps these public names and meanings.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Euler angles of one body relative to b and their first and second time derivatives
/// (SPEC §2: "angular velocity / acceleration about X_b…" means these derivatives).
/// Order of the components: (α, β, γ) as defined for the body's rotation sequence.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EulerMotion {
    /// (α, β, γ) in rad.
    pub angles: Vector3<f64>,
    /// (α̇, β̇, γ̇) in rad/s.
    pub rates: Vector3<f64>,
    /// (α̈, β̈, γ̈) in rad/s².
    pub accelerations: Vector3<f64>,
}

/// Everything about the attitudes at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attitude {
    /// `A^(1b)` (Eq. 3 solved, SPEC §2).
    pub concentrator_dcm: Matrix3<f64>,
    /// `A^(2b)` (Eq. 14).
    pub pv_dcm: Matrix3<f64>,
    /// Concentrator x-y-z Euler angles (Eq. 6–7) and derivatives.
    pub concentrator: EulerMotion,
    /// PV z-x-y Euler angles (Eq. 15–16, γ2 unwrapped) and derivatives.
    pub pv: EulerMotion,
    /// True angular velocity of 1 relative to b, body coordinates (rad/s).
    pub concentrator_rate: Vector3<f64>,
    /// Its body-frame time derivative (rad/s²).
    pub concentrator_rate_derivative: Vector3<f64>,
    /// True angular velocity of 2 relative to b, body coordinates (rad/s).
    pub pv_rate: Vector3<f64>,
    /// Its body-frame time derivative (rad/s²).
    pub pv_rate_derivative: Vector3<f64>,
}
