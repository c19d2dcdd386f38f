//! Model parameters with the paper's defaults (Table 1, Sec. 5.1; SPEC §1, §3, §6, §9).

use serde::{Deserialize, Serialize};

/// Mass properties of one rigid body: mass and principal inertia about its own centre of mass,
/// in its own frame (Table 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidBody {
    /// Mass M_i (kg).
    pub mass: f64,
    /// Principal moments of inertia (I_xx, I_yy, I_zz) in the body's own frame (kg·m²).
    pub inertia: [f64; 3],
}

/// Gravity model of SPEC §5.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum GravityModel {
    /// Uniform field: F_gi = M_i R̈_b, no gravity-gradient torque (reproduces the paper).
    #[default]
    Uniform,
    /// Point-mass gravity at each centre of mass plus the gravity-gradient torque.
    Gradient,
}

/// Which tension allocator solves Eq. 29.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum AllocatorKind {
    /// Exact 2-D null-space QP (default).
    #[default]
    Exact,
    /// Clarabel interior-point solver (independent reference).
    Clarabel,
}

/// Every parameter of the model. Angles in rad, lengths in m, SI throughout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Parameters {
    /// φ: antenna attachment angle from +Y_b (rad), in (0, π/2). Default 50°.
    pub phi: f64,
    /// θ: concentrator attachment azimuth (rad), in (0, π/2). Default 60°.
    pub theta: f64,
    /// λ: concentrator attachment latitude (rad), in (0, π/2). Default 60°.
    pub latitude: f64,
    /// R_1: concentrator sphere radius (m). Default 1500.
    pub concentrator_radius: f64,
    /// R_B: antenna disc radius (m). Default 500.
    pub antenna_radius: f64,
    /// Concentrator mass properties (Table 1).
    pub concentrator: RigidBody,
    /// PV array mass properties (Table 1).
    pub pv: RigidBody,
    /// d2: offset of the PV centre of mass along −Z_2 (m). Default 0.
    pub pv_offset: f64,
    /// ω_E: orbit (= Earth rotation) rate (rad/s). Default 2π/86400.
    pub orbit_rate: f64,
    /// ε: obliquity of the ecliptic (rad). Default 23°26′.
    pub obliquity: f64,
    /// t_0: model time (s) at which X_b and X_1 lie on the equinox line (SPEC §1 time origin);
    /// the attitude law is evaluated at t − t_0. Default 0. Any finite value.
    pub time_origin: f64,
    /// μ: Earth's gravitational parameter (m³/s²). Default 3.986004418e14.
    pub mu: f64,
    /// Gravity model (SPEC §5).
    pub gravity: GravityModel,
    /// Tension allocator (SPEC §6).
    pub allocator: AllocatorKind,
    /// F*: target tension (N). Default 200.
    pub tension_target: f64,
    /// F_min: minimum tension / pretension (N). Default 1.
    pub tension_min: f64,
    /// F_max: maximum tension (N). Default 1000.
    pub tension_max: f64,
    /// δ1: bound on the tension step, Eq. 32 (N). Default 2.
    pub delta1: f64,
    /// δ2: bound on the tension second difference, Eq. 32 (N). Default 2.
    pub delta2: f64,
}

impl Default for Parameters {
    fn default() -> Self {
        let deg = std::f64::consts::PI / 180.0;
        Self {
            phi: 50.0 * deg,
            theta: 60.0 * deg,
            latitude: 60.0 * deg,
            concentrator_radius: 1500.0,
            antenna_radius: 500.0,
            concentrator: RigidBody {
                mass: 3.53e6,
                inertia: [1.68e13, 1.96e13, 1.68e13],
            },
            pv: RigidBody {
                mass: 2.01e6,
                inertia: [8.61e6, 2.73e4, 8.61e6],
            },
            pv_offset: 0.0,
            orbit_rate: 2.0 * std::f64::consts::PI / 86400.0,
            obliquity: (23.0 + 26.0 / 60.0) * deg,
            time_origin: 0.0,
            mu: 3.986004418e14,
            gravity: GravityModel::Uniform,
            allocator: AllocatorKind::Exact,
            tension_target: 200.0,
            tension_min: 1.0,
            tension_max: 1000.0,
            delta1: 2.0,
            delta2: 2.0,
        }
    }
}

/// Why a parameter set was rejected. `name` is the parameter's Rust field name
/// (the FMI layer maps it to its variable name).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    /// A value is NaN or infinite.
    #[error("parameter {name} must be finite but was {value}")]
    NonFinite { name: &'static str, value: f64 },
    /// A value lies outside its admissible range.
    #[error("parameter {name} must be {expected} but was {value}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        expected: &'static str,
    },
    /// The tension bounds are inconsistent (need 0 < F_min ≤ F* ≤ F_max).
    #[error(
        "tension bounds must satisfy 0 < tension_min <= tension_target <= tension_max but were {min} <= {target} <= {max}"
    )]
    InconsistentTensionBounds { min: f64, target: f64, max: f64 },
}

/// Names used in [`ParameterError`] for the nested mass properties: `"<body>.mass"` and
/// `"<body>.inertia[k]"` (k = 0, 1, 2 for I_xx, I_yy, I_zz), body = `concentrator` or `pv`.
const INERTIA_NAMES: [[&str; 3]; 2] = [
    [
        "concentrator.inertia[0]",
        "concentrator.inertia[1]",
        "concentrator.inertia[2]",
    ],
    ["pv.inertia[0]", "pv.inertia[1]", "pv.inertia[2]"],
];

/// `Err(NonFinite)` unless `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParameterError::NonFinite { name, value })
    }
}

/// `Err` unless `value` is finite and > 0.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    if finite(name, value)? > 0.0 {
        Ok(value)
    } else {
        Err(ParameterError::OutOfRange {
            name,
            value,
            expected: "> 0",
        })
    }
}

/// `Err` unless `value` is finite and in the open interval (0, π/2) rad.
pub(crate) fn open_quarter_turn(name: &'static str, value: f64) -> Result<f64, ParameterError> {
    if finite(name, value)? > 0.0 && value < std::f64::consts::FRAC_PI_2 {
        Ok(value)
    } else {
        Err(ParameterError::OutOfRange {
            name,
            value,
            expected: "in (0, pi/2) rad",
        })
    }
}

/// Check 0 < F_min ≤ F* ≤ F_max, all finite (names `tension_min`, `tension_target`,
/// `tension_max` for non-finite values).
pub(crate) fn validate_tension_bounds(
    min: f64,
    target: f64,
    max: f64,
) -> Result<(), ParameterError> {
    finite("tension_min", min)?;
    finite("tension_target", target)?;
    finite("tension_max", max)?;
    if min > 0.0 && min <= target && target <= max {
        Ok(())
    } else {
        Err(ParameterError::InconsistentTensionBounds { min, target, max })
    }
}

impl Parameters {
    /// Check every parameter (finite, in range, consistent tension bounds).
    ///
    /// Rules: φ, θ, λ in the open interval (0, π/2) rad; radii, masses, inertias, ω_E, μ, δ1, δ2
    /// finite and > 0; 0 ≤ ε < π/2; d2 (`pv_offset`) finite, **any sign** (negative values put
    /// the PV centre of mass on +Z_2); t_0 (`time_origin`) finite; 0 < F_min ≤ F* ≤ F_max.
    /// Principal inertias are only required to be > 0 (the triangle inequality of a physical
    /// body is not enforced). The first violation found is
    /// returned; its `name` is the Rust field name, `"concentrator.mass"`,
    /// `"concentrator.inertia[k]"` (k = 0, 1, 2) style for the nested mass properties.
    pub fn validate(&self) -> Result<(), ParameterError> {
        open_quarter_turn("phi", self.phi)?;
        open_quarter_turn("theta", self.theta)?;
        open_quarter_turn("latitude", self.latitude)?;
        positive("concentrator_radius", self.concentrator_radius)?;
        positive("antenna_radius", self.antenna_radius)?;
        positive("concentrator.mass", self.concentrator.mass)?;
        positive("pv.mass", self.pv.mass)?;
        for (body, names) in [&self.concentrator, &self.pv].iter().zip(INERTIA_NAMES) {
            for (value, name) in body.inertia.iter().zip(names) {
                positive(name, *value)?;
            }
        }
        finite("pv_offset", self.pv_offset)?;
        positive("orbit_rate", self.orbit_rate)?;
        if !(finite("obliquity", self.obliquity)? >= 0.0
            && self.obliquity < std::f64::consts::FRAC_PI_2)
        {
            return Err(ParameterError::OutOfRange {
                name: "obliquity",
                value: self.obliquity,
                expected: "in [0, pi/2) rad",
            });
        }
        finite("time_origin", self.time_origin)?;
        positive("mu", self.mu)?;
        validate_tension_bounds(self.tension_min, self.tension_target, self.tension_max)?;
        positive("delta1", self.delta1)?;
        positive("delta2", self.delta2)?;
        Ok(())
    }
}
