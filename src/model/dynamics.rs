//! Required wrench (Sec. 4.2, Eqs. 24–26 corrected as SPEC §5: Eq. 24 the force balance, Eq. 25
//! the moment balance about O_b, Eq. 26 their right-hand side [F; T] = J_b F_l).
//!
//! Bodies i = 1 (concentrator, centre r_1 = 0 at O_b) and 2 (PV array, centre
//! r_2 = −d2 e_z^2 with the offset d2 = `pv_offset`). Everything in body (b) coordinates, time
//! derivatives taken in b, moments about O_b; the body frame turns inertially at the constant
//! ω_b = (0, −ω_E, 0) and its origin is at R_b = (0, 0, −R) from Earth's centre, with the circular
//! orbit radius R = (μ/ω_E²)^(1/3), so R̈_b = ω_b × (ω_b × R_b).
//!
//! - a_i = R̈_b + r̈_i + 2 ω_b × ṙ_i + ω_b × (ω_b × r_i) (inertial acceleration of the centre)
//! - ω_i = ω_b + ω_i/b; ω̇_i = d/dt|_b ω_i/b + ω_b × ω_i/b; I_i^b = A^(bi) I_i A^(ib)
//! - F = Σ_i (M_i a_i − F_gi); T = Σ_i [r_i × (M_i a_i − F_gi) + I_i^b ω̇_i + ω_i × I_i^b ω_i − T_gg,i]
//! - the cables must supply W = [F; T] − W_ext.
//!
//! Gravity ([`GravityModel`]): `Uniform` F_gi = M_i R̈_b, T_gg = 0 (then W ≡ 0 to round-off for
//! the default mass properties, SPEC §5); `Gradient` F_gi = −μ M_i ρ_i/|ρ_i|³ at
//! ρ_i = R_b + r_i and T_gg,i = 3μ/|ρ_i|⁵ ρ_i × (I_i^b ρ_i) (first-order gravity-gradient torque
//! about each body's centre).
//!
//! The PV centre moves in b because the PV turns relative to b: with r_2 fixed in frame 2,
//! ṙ_2 = ω_2/b × r_2 and r̈_2 = ω̇_2/b × r_2 + ω_2/b × ṙ_2.

use nalgebra::{Matrix3, Vector3};

use super::attitude::Attitude;
use super::{GravityModel, Parameters, RigidBody, Wrench};

/// The multibody equations of SPEC §5 for one parameter set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchModel {
    concentrator: RigidBody,
    pv: RigidBody,
    pv_offset: f64,
    mu: f64,
    gravity: GravityModel,
    body_rate: Vector3<f64>,
    orbit_position: Vector3<f64>,
    orbit_acceleration: Vector3<f64>,
}

/// Kinematics of one body's centre and attitude relative to b (body coordinates).
struct BodyState<'a> {
    body: &'a RigidBody,
    /// A^(ib).
    dcm: &'a Matrix3<f64>,
    r: Vector3<f64>,
    r_dot: Vector3<f64>,
    r_ddot: Vector3<f64>,
    rel_rate: Vector3<f64>,
    rel_rate_dot: Vector3<f64>,
}

impl WrenchModel {
    /// The equations for `parameters` (mass properties, `pv_offset`, `orbit_rate`, `mu`,
    /// `gravity`).
    pub fn from_parameters(parameters: &Parameters) -> Self {
        let w = parameters.orbit_rate;
        let radius = (parameters.mu / (w * w)).cbrt();
        let body_rate = Vector3::new(0.0, -w, 0.0);
        let orbit_position = Vector3::new(0.0, 0.0, -radius);
        Self {
            concentrator: parameters.concentrator,
            pv: parameters.pv,
            pv_offset: parameters.pv_offset,
            mu: parameters.mu,
            gravity: parameters.gravity,
            body_rate,
            orbit_position,
            orbit_acceleration: body_rate.cross(&body_rate.cross(&orbit_position)),
        }
    }

    /// Orbit radius R = (μ/ω_E²)^(1/3) (m).
    pub fn orbit_radius(&self) -> f64 {
        -self.orbit_position.z
    }

    /// R_b = (0, 0, −R): position of O_b relative to Earth's centre, b frame (m).
    pub fn orbit_position(&self) -> Vector3<f64> {
        self.orbit_position
    }

    /// R̈_b = ω_b × (ω_b × R_b), b frame (m/s²).
    pub fn orbit_acceleration(&self) -> Vector3<f64> {
        self.orbit_acceleration
    }

    /// Gravity model in use.
    pub fn gravity(&self) -> GravityModel {
        self.gravity
    }

    /// r_2^b = −d2 e_z^2 written in b (the third row of `A^(2b)` times −d2), m.
    pub fn pv_centre(&self, attitude: &Attitude) -> Vector3<f64> {
        -self.pv_offset * attitude.pv_dcm.row(2).transpose()
    }

    /// [F; T] of SPEC §5 (N, N·m), body frame, about O_b, before the external wrench is
    /// subtracted: what the cables must supply when W_ext = 0.
    pub fn system_wrench(&self, attitude: &Attitude) -> Wrench {
        let concentrator = BodyState {
            body: &self.concentrator,
            dcm: &attitude.concentrator_dcm,
            r: Vector3::zeros(),
            r_dot: Vector3::zeros(),
            r_ddot: Vector3::zeros(),
            rel_rate: attitude.concentrator_rate,
            rel_rate_dot: attitude.concentrator_rate_derivative,
        };
        let r2 = self.pv_centre(attitude);
        let r2_dot = attitude.pv_rate.cross(&r2);
        let r2_ddot = attitude.pv_rate_derivative.cross(&r2) + attitude.pv_rate.cross(&r2_dot);
        let pv = BodyState {
            body: &self.pv,
            dcm: &attitude.pv_dcm,
            r: r2,
            r_dot: r2_dot,
            r_ddot: r2_ddot,
            rel_rate: attitude.pv_rate,
            rel_rate_dot: attitude.pv_rate_derivative,
        };
        self.body_wrench(&concentrator) + self.body_wrench(&pv)
    }

    /// W = [F; T] − W_ext (SPEC §5): the wrench the cables must supply on the concentrator,
    /// body frame, about O_b (N, N·m).
    pub fn required_wrench(&self, attitude: &Attitude, external: &Wrench) -> Wrench {
        self.system_wrench(attitude) - external
    }

    /// One body's share [M a − F_g ; r × (M a − F_g) + I ω̇ + ω × I ω − T_gg].
    fn body_wrench(&self, b: &BodyState<'_>) -> Wrench {
        let wb = self.body_rate;
        let mass = b.body.mass;
        let accel = self.orbit_acceleration
            + b.r_ddot
            + 2.0 * wb.cross(&b.r_dot)
            + wb.cross(&wb.cross(&b.r));
        let principal = Matrix3::from_diagonal(&Vector3::from(b.body.inertia));
        // I_i^b = A^(bi) I_i A^(ib), A^(bi) = A^(ib)ᵀ.
        let inertia = b.dcm.transpose() * principal * b.dcm;
        let omega = wb + b.rel_rate;
        let omega_dot = b.rel_rate_dot + wb.cross(&b.rel_rate);
        let (gravity_force, gravity_torque) = match self.gravity {
            GravityModel::Uniform => (mass * self.orbit_acceleration, Vector3::zeros()),
            GravityModel::Gradient => {
                let rho = self.orbit_position + b.r;
                let dist = rho.norm();
                let force = -self.mu * mass / (dist * dist * dist) * rho;
                let torque = 3.0 * self.mu / dist.powi(5) * rho.cross(&(inertia * rho));
                (force, torque)
            }
        };
        let force = mass * accel - gravity_force;
        let torque = b.r.cross(&force) + inertia * omega_dot + omega.cross(&(inertia * omega))
            - gravity_torque;
        Wrench::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
    }
}
