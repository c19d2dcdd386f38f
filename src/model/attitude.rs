//! Relative attitude of concentrator and PV array to the body frame (paper Sec. 3, SPEC §1–2).
//!
//! # Conventions
//! - Direction-cosine matrices are **passive**: `v^a = A^(ab) v^b`; the rows of `A^(ab)` are the
//!   axes of frame a written in frame b. The elementary rotations [`rot_x`], [`rot_y`], [`rot_z`]
//!   are passive too (`rot_x(α)` = `[[1,0,0],[0,cos α,sin α],[0,−sin α,cos α]]`).
//! - Time origin (SPEC §1): at t = t_0 (parameter `time_origin`, default 0), X_b and X_1 lie on
//!   the equinox line; below t stands for t − t_0. Then
//!   `A^(1b)(0) = A^(2b)(0) = R_x(ε)`; the Sun's motion over the day is neglected (Φ = ω_E t,
//!   Eq. 13).
//! - With c = cos ω_E t, s = sin ω_E t, C = cos ε, S = sin ε (SPEC §2):
//!   `A^(1b)` = `[[c²+Cs², −Ss, −(1−C)sc], [Ss, C, Sc], [−(1−C)sc, −Sc, s²+Cc²]]` (Eq. 3 solved with
//!   Eq. 1 `A^(1S)`, Eq. 2 (the base vectors of frame 1 in S), Eq. 4 `A^(ES)` and the corrected
//!   Eq. 5 `A^(bE)`), `A^(2b) = A^(21) A^(1b)` with `A^(12)` of Eq. 11 (Eq. 14).
//! - The PV rotation angle Φ = ω_E t (Eq. 13) is the solution of Eq. 12 (Z_2 anti-parallel to the
//!   sunlight of Eq. 8, carried into frame 1 by Eq. 9 and compared with e_z^2 of Eq. 10); the
//!   model uses Eq. 13 directly (the environment module evaluates the Sun direction itself).
//! - Concentrator Euler angles x-y-z: `A^(1b) = R_z(γ1) R_y(β1) R_x(α1)` (Eq. 6), extracted with
//!   α1 = atan2(−a32, a33), β1 = asin(a31), γ1 = atan2(−a21, a11) (Eq. 7).
//! - PV Euler angles z-x-y: `A^(2b) = R_y(γ2) R_x(β2) R_z(α2)` (Eq. 15 corrected), extracted with
//!   α2 = atan2(−b21, b22), β2 = asin(b23), γ2 = atan2(−b13, b33) (Eq. 16). γ2 is **unwrapped**:
//!   it is the branch closest to ω_E (t − t_0), so it runs continuously 0 → 2π per day and keeps
//!   growing on multi-day runs (stateless, so evaluation order does not matter).
//! - Euler-angle rates and accelerations are exact time derivatives, obtained by evaluating the
//!   closed-form DCMs and the extraction formulas on second-order dual numbers
//!   ([`num_dual::Dual2`]) — no finite differences.
//! - Relative angular velocities are given in **body (b) coordinates** (SPEC §2):
//!   ω_1/b = ω_E (−S s, 1 − C, −S c), ω_2/b = (0, ω_E, 0); their derivatives are body-frame
//!   derivatives. The body frame turns inertially at ω_b = (0, −ω_E, 0).

use nalgebra::{Matrix3, Vector3};
use num_dual::{Dual2, DualNum};
use serde::{Deserialize, Serialize};

use super::Parameters;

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

/// The attitude law of Sec. 3 for one orbit rate ω_E and obliquity ε (SPEC §1–2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AttitudeModel {
    orbit_rate: f64,
    obliquity: f64,
    time_origin: f64,
    cos_obliquity: f64,
    sin_obliquity: f64,
}

type D2 = Dual2<f64>;

/// A 3×3 matrix of generic scalars, row-major (`m[row][col]`).
type Mat3<T> = [[T; 3]; 3];

impl AttitudeModel {
    /// Attitude law for orbit rate ω_E (rad/s) and obliquity ε (rad), time origin t_0 = 0.
    /// Inputs are not validated here; [`Parameters::validate`] does that.
    pub fn new(orbit_rate: f64, obliquity: f64) -> Self {
        Self::with_time_origin(orbit_rate, obliquity, 0.0)
    }

    /// Attitude law with time origin t_0 (s): the law of SPEC §2 evaluated at t − t_0.
    pub fn with_time_origin(orbit_rate: f64, obliquity: f64, time_origin: f64) -> Self {
        Self {
            orbit_rate,
            obliquity,
            time_origin,
            cos_obliquity: obliquity.cos(),
            sin_obliquity: obliquity.sin(),
        }
    }

    /// The attitude law of a parameter set (`orbit_rate`, `obliquity`, `time_origin`).
    pub fn from_parameters(parameters: &Parameters) -> Self {
        Self::with_time_origin(
            parameters.orbit_rate,
            parameters.obliquity,
            parameters.time_origin,
        )
    }

    /// t_0 (s).
    pub fn time_origin(&self) -> f64 {
        self.time_origin
    }

    /// Orbit phase ω_E (t − t_0) (rad).
    fn phase(&self, t: f64) -> f64 {
        self.orbit_rate * (t - self.time_origin)
    }

    /// ω_E (rad/s).
    pub fn orbit_rate(&self) -> f64 {
        self.orbit_rate
    }

    /// ε (rad).
    pub fn obliquity(&self) -> f64 {
        self.obliquity
    }

    /// `A^(1b)(t)` of SPEC §2 with generic scalar c = cos ω_E t, s = sin ω_E t.
    fn concentrator_dcm_generic<T: DualNum<Primitive = f64> + Copy>(&self, c: T, s: T) -> Mat3<T> {
        let big_c = self.cos_obliquity;
        let big_s = self.sin_obliquity;
        let one_minus_c = 1.0 - big_c;
        let sc = s * c;
        let zero = T::zero();
        [
            [c * c + s * s * big_c, -s * big_s, -sc * one_minus_c],
            [s * big_s, zero + big_c, c * big_s],
            [-sc * one_minus_c, -c * big_s, s * s + c * c * big_c],
        ]
    }

    /// `A^(2b) = A^(21) A^(1b)` (Eq. 14) with `A^(21) = A^(12)ᵀ` of Eq. 11 and Φ = ω_E t (Eq. 13).
    fn pv_dcm_generic<T: DualNum<Primitive = f64> + Copy>(&self, c: T, s: T) -> Mat3<T> {
        let a = self.concentrator_dcm_generic(c, s);
        // A^(21) = `[[cΦ, 0, −sΦ], [0, 1, 0], [sΦ, 0, cΦ]]` with Φ = ω_E t.
        let mut b = a;
        for k in 0..3 {
            b[0][k] = c * a[0][k] - s * a[2][k];
            b[2][k] = s * a[0][k] + c * a[2][k];
        }
        b
    }

    /// `A^(1b)(t)`: concentrator frame relative to the body frame (Eq. 3 solved, SPEC §2).
    pub fn concentrator_dcm(&self, t: f64) -> Matrix3<f64> {
        let (s, c) = self.phase(t).sin_cos();
        to_matrix(&self.concentrator_dcm_generic(c, s))
    }

    /// `A^(2b)(t)`: PV frame relative to the body frame (Eq. 14).
    pub fn pv_dcm(&self, t: f64) -> Matrix3<f64> {
        let (s, c) = self.phase(t).sin_cos();
        to_matrix(&self.pv_dcm_generic(c, s))
    }

    /// True angular velocity of the concentrator relative to b, body coordinates (SPEC §2):
    /// ω_1/b = ω_E (−S s, 1 − C, −S c), and its body-frame derivative ω_E² (−S c, 0, S s).
    pub fn concentrator_relative_rate(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let w = self.orbit_rate;
        let (s, c) = self.phase(t).sin_cos();
        let big_s = self.sin_obliquity;
        (
            w * Vector3::new(-big_s * s, 1.0 - self.cos_obliquity, -big_s * c),
            w * w * Vector3::new(-big_s * c, 0.0, big_s * s),
        )
    }

    /// True angular velocity of the PV relative to b, body coordinates: (0, ω_E, 0), constant
    /// (the PV is inertially non-rotating, SPEC §2).
    pub fn pv_relative_rate(&self) -> Vector3<f64> {
        Vector3::new(0.0, self.orbit_rate, 0.0)
    }

    /// Inertial angular velocity of the body frame, body coordinates: ω_b = (0, −ω_E, 0).
    pub fn body_rate(&self) -> Vector3<f64> {
        Vector3::new(0.0, -self.orbit_rate, 0.0)
    }

    /// Everything about the attitudes at time `t` (s). Allocation free.
    pub fn evaluate(&self, t: f64) -> Attitude {
        let w = self.orbit_rate;
        // Φ = ω_E (t − t_0) as a second-order dual number in t: dΦ/dt = ω_E, d²Φ/dt² = 0.
        let phase = Dual2::new(self.phase(t), w, 0.0);
        let (s, c) = phase.sin_cos();
        let a1 = self.concentrator_dcm_generic(c, s);
        let a2 = self.pv_dcm_generic(c, s);

        let concentrator = motion(concentrator_euler_generic(&a1));
        let mut pv_angles = pv_euler_generic(&a2);
        pv_angles[2].re = unwrap_near(pv_angles[2].re, phase.re);
        let pv = motion(pv_angles);

        let (concentrator_rate, concentrator_rate_derivative) = self.concentrator_relative_rate(t);
        Attitude {
            concentrator_dcm: re_matrix(&a1),
            pv_dcm: re_matrix(&a2),
            concentrator,
            pv,
            concentrator_rate,
            concentrator_rate_derivative,
            pv_rate: self.pv_relative_rate(),
            pv_rate_derivative: Vector3::zeros(),
        }
    }
}

/// The branch `angle + 2πk` closest to `reference` (used to unwrap γ2 around ω_E t).
fn unwrap_near(angle: f64, reference: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    angle + tau * ((reference - angle) / tau).round()
}

fn to_matrix(m: &Mat3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    )
}

fn re_matrix(m: &Mat3<D2>) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| m[i][j].re)
}

fn motion(angles: [D2; 3]) -> EulerMotion {
    EulerMotion {
        angles: Vector3::new(angles[0].re, angles[1].re, angles[2].re),
        rates: Vector3::new(angles[0].v1, angles[1].v1, angles[2].v1),
        accelerations: Vector3::new(angles[0].v2, angles[1].v2, angles[2].v2),
    }
}

/// atan2(y, x) on second-order dual numbers, from θ' = n/r², n = x y' − y x', r² = x² + y²,
/// θ'' = (n' r² − n (r²)')/r⁴ with n' = x y'' − y x''. Unlike num-dual's `atan2` (which goes
/// through atan(y/x)) it stays finite when x = 0 exactly; only x = y = 0 is singular.
fn atan2_d2(y: D2, x: D2) -> D2 {
    let r2 = x.re * x.re + y.re * y.re;
    let n = x.re * y.v1 - y.re * x.v1;
    let n_dot = x.re * y.v2 - y.re * x.v2;
    let r2_dot = 2.0 * (x.re * x.v1 + y.re * y.v1);
    Dual2::new(
        y.re.atan2(x.re),
        n / r2,
        (n_dot * r2 - n * r2_dot) / (r2 * r2),
    )
}

/// Eq. 7 on dual numbers: (α1, β1, γ1) = (atan2(−a32, a33), asin(a31), atan2(−a21, a11)).
fn concentrator_euler_generic(a: &Mat3<D2>) -> [D2; 3] {
    [
        atan2_d2(-a[2][1], a[2][2]),
        a[2][0].asin(),
        atan2_d2(-a[1][0], a[0][0]),
    ]
}

/// Eq. 16 on dual numbers: (α2, β2, γ2) = (atan2(−b21, b22), asin(b23), atan2(−b13, b33)),
/// γ2 wrapped to (−π, π].
fn pv_euler_generic(b: &Mat3<D2>) -> [D2; 3] {
    [
        atan2_d2(-b[1][0], b[1][1]),
        b[1][2].asin(),
        atan2_d2(-b[0][2], b[2][2]),
    ]
}

/// Passive elementary rotation about x: `[[1,0,0],[0,c,s],[0,−s,c]]`.
pub fn rot_x(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}

/// Passive elementary rotation about y: `[[c,0,−s],[0,1,0],[s,0,c]]`.
pub fn rot_y(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

/// Passive elementary rotation about z: `[[c,s,0],[−s,c,0],[0,0,1]]`.
pub fn rot_z(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Eq. 6: `A^(1b) = R_z(γ1) R_y(β1) R_x(α1)` from (α1, β1, γ1).
pub fn concentrator_dcm_from_euler(angles: &Vector3<f64>) -> Matrix3<f64> {
    rot_z(angles[2]) * rot_y(angles[1]) * rot_x(angles[0])
}

/// Eq. 15 (corrected): `A^(2b) = R_y(γ2) R_x(β2) R_z(α2)` from (α2, β2, γ2).
pub fn pv_dcm_from_euler(angles: &Vector3<f64>) -> Matrix3<f64> {
    rot_y(angles[2]) * rot_x(angles[1]) * rot_z(angles[0])
}

/// Eq. 7: concentrator x-y-z Euler angles (α1, β1, γ1) of a DCM `A^(1b)`
/// (β1 in [−π/2, π/2], α1, γ1 in (−π, π]).
pub fn concentrator_euler_angles(dcm: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        (-dcm[(2, 1)]).atan2(dcm[(2, 2)]),
        dcm[(2, 0)].clamp(-1.0, 1.0).asin(),
        (-dcm[(1, 0)]).atan2(dcm[(0, 0)]),
    )
}

/// Eq. 16: PV z-x-y Euler angles (α2, β2, γ2) of a DCM `A^(2b)`, γ2 wrapped to (−π, π]
/// (the time-dependent [`AttitudeModel::evaluate`] unwraps it).
pub fn pv_euler_angles(dcm: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        (-dcm[(1, 0)]).atan2(dcm[(1, 1)]),
        dcm[(1, 2)].clamp(-1.0, 1.0).asin(),
        (-dcm[(0, 2)]).atan2(dcm[(2, 2)]),
    )
}

/// Unit vector from the Earth's centre to the Sun in body coordinates,
/// ŝ^b = A^(bE) A^(ES) ŝ^S with ŝ^S = (cos λ_s, sin λ_s, 0) (SPEC §10):
///
/// ŝ^b = (c cos λ_s + s C sin λ_s, −S sin λ_s, −s cos λ_s + c C sin λ_s),
///
/// c = cos Φ, s = sin Φ of the orbit phase Φ = ω_E (t − t_0), C = cos ε, S = sin ε.
/// It has unit length for any finite inputs (to round-off).
pub fn sun_direction_body(
    orbit_phase: f64,
    sun_longitude: f64,
    cos_obliquity: f64,
    sin_obliquity: f64,
) -> nalgebra::Vector3<f64> {
    let (s, c) = orbit_phase.sin_cos();
    let (sl, cl) = sun_longitude.sin_cos();
    nalgebra::Vector3::new(
        c * cl + s * cos_obliquity * sl,
        -sin_obliquity * sl,
        -s * cl + c * cos_obliquity * sl,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_origin_is_rotation_by_obliquity_about_x_b() {
        let p = Parameters::default();
        let a = AttitudeModel::from_parameters(&p).evaluate(0.0);
        assert!((a.concentrator_dcm - rot_x(p.obliquity)).norm() < 1e-15);
        assert!((a.pv_dcm - rot_x(p.obliquity)).norm() < 1e-15);
        assert!((a.concentrator.angles - Vector3::new(p.obliquity, 0.0, 0.0)).norm() < 1e-15);
        assert!((a.pv.angles - Vector3::new(0.0, p.obliquity, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn dual_atan2_matches_num_dual_and_survives_x_zero() {
        let cases = [
            (0.3, -0.2, 0.05, 1.2, 0.4, -0.1),
            (-2.0, 0.7, 0.3, -0.5, -1.1, 0.2),
        ];
        for (y0, y1, y2, x0, x1, x2) in cases {
            let (y, x) = (Dual2::new(y0, y1, y2), Dual2::new(x0, x1, x2));
            let ours = atan2_d2(y, x);
            let theirs = y.atan2(x);
            assert!((ours.re - theirs.re).abs() < 1e-15);
            assert!((ours.v1 - theirs.v1).abs() < 1e-14);
            assert!((ours.v2 - theirs.v2).abs() < 1e-14);
        }
        // x = 0 exactly (e.g. b33 = 0 at γ2 = 90°): θ = atan2(y, x) with y = 1 + ..., x = 0 + t.
        // Then θ = π/2 − t + ..., θ' = −x'/y = −1, θ'' = 2 x' y'/y² − x''/y.
        let (y, x) = (Dual2::new(1.0, 0.5, 0.0), Dual2::new(0.0, 1.0, 0.0));
        let r = atan2_d2(y, x);
        assert_eq!(r.re, std::f64::consts::FRAC_PI_2);
        assert!((r.v1 + 1.0).abs() < 1e-15);
        assert!((r.v2 - 1.0).abs() < 1e-15);
        assert!(
            y.atan2(x).v1.is_nan(),
            "num-dual's atan2 is NaN here (why we have our own)"
        );
    }

    #[test]
    fn unwrap_picks_nearest_branch() {
        let tau = std::f64::consts::TAU;
        assert!((unwrap_near(0.1, tau + 0.05) - (tau + 0.1)).abs() < 1e-15);
        assert!((unwrap_near(-3.0, 3.2) - (tau - 3.0)).abs() < 1e-15);
    }
}
