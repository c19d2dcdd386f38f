//! Model parameters and **the one parameter table** ([`PARAMETERS`]).
//!
//! Every parameter is declared once, in [`PARAMETERS`]: its FMI name, Rust field, config key
//! (unit in the name), SI unit and display unit, admissible range with open/closed ends,
//! default, fixed/tunable, and description. Everything else follows from that table:
//! - [`Parameters::default`] and [`Parameters::validate`] (the range checks, one place; the
//!   one cross-parameter rule, 0 < F_min ≤ F* ≤ F_max, is [`ParameterError::InconsistentTensionBounds`]);
//! - the FMU's parameter variables, their `min`/`max`/`start` in `modelDescription.xml`
//!   (`crate::fmi::variables`);
//! - the keys of the command line's config file (`crate::cli::config`);
//! - the parameter tables of docs/variables.md and the FMU documentation ([`markdown_table`]).
//!
//! Longer than 600 lines only because the table is: about 350 lines are the declarations of
//! the 25 parameters themselves.
//!
//! Adding a parameter: one [`ParameterSpec`] entry (plus its field in [`Parameters`] and its
//! use in the physics).
//!
//! Errors name the parameter in the caller's vocabulary: [`ParameterError::describe`] with
//! [`Vocabulary::Fmi`] (FMU variable names, SI values) or [`Vocabulary::Config`] (config keys,
//! values in the key's unit); `Display` uses the Rust field names.

use serde::{Deserialize, Serialize};

pub use super::table::{
    Bound, Choice, ChoiceEnum, Exposure, Influence, ParameterError, ParameterInfo, ParameterKind,
    Range, Value, Vocabulary, component_label, edge_value_text, tidy,
};
use super::table::{choice_enum, choice_parameter};
use super::units::{DEG_PER_RAD, DisplayUnit, EdgeUnit, Unit};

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

choice_enum! {
    /// Gravity model of SPEC §5 (`gravityModel`).
    pub enum GravityModel default Uniform {
        /// Uniform field: F_gi = M_i R̈_b, no gravity-gradient torque (reproduces the paper).
        Uniform = 1, "uniform", "uniform field, no gravity-gradient torque (the paper's case)";
        /// Point-mass gravity at each centre of mass plus the gravity-gradient torque.
        Gradient = 2, "gradient", "point-mass gravity and gravity-gradient torque";
    }
}

choice_enum! {
    /// Which tension allocator solves Eq. 29 (`allocator`, SPEC §6). Adding one: a variant
    /// here and its arm in the pipeline's `Allocator::new`.
    pub enum AllocatorKind default Exact {
        /// Exact 2-D null-space QP (default).
        Exact = 1, "exact", "exact 2-D null-space QP, minimum variance";
        /// Clarabel interior-point solver (independent reference of `Exact`).
        Clarabel = 2, "clarabel", "Clarabel interior-point QP, the reference solver of exact";
        /// Minimum 2-norm Σ F_j² (exact 2-D QP with target 0).
        MinNorm = 3, "min-norm", "minimum 2-norm sum F_j^2 (exact 2-D QP)";
        /// Area centroid of the feasible polygon (Gouttefarde et al. 2015).
        Centroid = 4, "centroid", "area centroid of the feasible polygon (exact)";
        /// Chebyshev centre of the feasible polygon (largest inscribed disc, LP).
        Chebyshev = 5, "chebyshev", "Chebyshev centre of the feasible polygon (exact LP)";
        /// Σ (F_j − F*)⁴ about the target (Gosselin & Grenier), Newton in 2-D.
        FourNorm = 6, "four-norm", "sum (F_j - F*)^4 about the target (2-D Newton, 1e-12)";
        /// Minimum variance with |F_j(t) − F_j(t_prev)| ≤ δ1·Δt/360 s (issue 14).
        RateLimited = 7, "rate-limited", "minimum variance with |dF_j| <= delta1 dt/360 s per step (exact)";
    }
}

choice_enum! {
    /// What an FMI call returns when it meets a *condition* (`conditionStatus`): the tension
    /// problem is infeasible (`tensionFeasible = false`), or the capacity margin between
    /// communication points starts a pass below `marginWarningForce`
    /// (`intervalMinCapacityMargin`). The outputs say it in every case; this only chooses
    /// whether the master hears it through the status.
    ///
    /// The default is [`ConditionStatus::Ok`]: real masters differ on `fmi2Warning`
    /// (OMSimulator ends the run on any status but fmi2OK from `fmi2DoStep` or a get, Ecos'
    /// proxyfmu drops the values of a get that returns it), and an infeasible instant is a
    /// design finding the user reads from the outputs, not a reason to lose the rest of the
    /// run.
    pub enum ConditionStatus default Ok {
        /// `fmi2OK`/`fmi3OK`; the message goes to the `logConditions` category (with logging on).
        Ok = 1, "ok", "return OK; the message goes to logConditions (logging on)";
        /// `fmi2Warning`/`fmi3Warning`, the message in `logStatusWarning`.
        Warning = 2, "warning", "return Warning; the message goes to logStatusWarning";
        /// `fmi2Error`/`fmi3Error`; the instance goes to the error state.
        Error = 3, "error", "return Error; the instance goes to the error state";
    }
}

/// Every parameter of the model, SI throughout (angles in rad). The documentation of each
/// field (range, default, unit) is its [`PARAMETERS`] entry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameters {
    /// φ: antenna attachment angle from +Y_b (SPEC §3).
    pub phi: f64,
    /// θ: concentrator attachment azimuth (SPEC §3).
    pub theta: f64,
    /// λ: concentrator attachment latitude (SPEC §3).
    pub latitude: f64,
    /// R_1: concentrator sphere radius.
    pub concentrator_radius: f64,
    /// R_B: antenna disc radius.
    pub antenna_radius: f64,
    /// Concentrator mass properties (Table 1).
    pub concentrator: RigidBody,
    /// PV array mass properties (Table 1).
    pub pv: RigidBody,
    /// d2: offset of the PV centre of mass along −Z_2 (SPEC §5).
    pub pv_offset: f64,
    /// ω_E: orbit (= Earth rotation) rate (SPEC §1).
    pub orbit_rate: f64,
    /// ε: obliquity of the ecliptic (SPEC §1).
    pub obliquity: f64,
    /// t_0: model time at which X_b and X_1 lie on the equinox line (SPEC §1 time origin).
    pub time_origin: f64,
    /// μ: Earth's gravitational parameter.
    pub mu: f64,
    /// Gravity model (SPEC §5).
    pub gravity: GravityModel,
    /// Tension allocator (SPEC §6).
    pub allocator: AllocatorKind,
    /// FMU only: the status an FMI call returns when a condition is met (an infeasible
    /// tension problem, a capacity-margin pass below `marginWarningForce`).
    pub condition_status: ConditionStatus,
    /// F*: target tension (Eq. 29).
    pub tension_target: f64,
    /// F_min: minimum tension / pretension (Eq. 28).
    pub tension_min: f64,
    /// F_max: maximum tension (Eq. 28).
    pub tension_max: f64,
    /// δ1: bound on the tension step (Eq. 32).
    pub delta1: f64,
    /// δ2: bound on the tension second difference (Eq. 32).
    pub delta2: f64,
    /// EA: axial stiffness of every cable (SPEC §12), for the unstretched length
    /// L0_j = L_j / (1 + F_j/EA). The default, the largest finite double, is a rigid cable
    /// (L0 = L exactly).
    pub cable_stiffness: f64,
    /// α_T: thermal expansion coefficient of every cable (SPEC §12), for the thermal factor
    /// 1 + α_T (T_j − T_ref) of the unstretched length. Default 0: temperature has no effect.
    pub thermal_expansion: f64,
    /// T_ref: temperature at which the unstretched lengths are measured (SPEC §12).
    pub reference_temperature: f64,
    /// f_w: the FMU warns once per pass when the continuous-time capacity margin of an
    /// interval drops below this force (N, [`super::interval`]).
    pub margin_warning_force: f64,
}

/// One entry of [`PARAMETERS`].
pub type ParameterSpec = super::table::ParameterSpec<Parameters>;

/// Look a parameter up by its FMI (base) name.
pub fn by_fmi_name(name: &str) -> Option<&'static ParameterSpec> {
    PARAMETERS.iter().find(|s| s.fmi_name == name)
}

/// Look a parameter up by its config key.
pub fn by_config_key(key: &str) -> Option<&'static ParameterSpec> {
    PARAMETERS.iter().find(|s| s.config_key == key)
}

impl Default for Parameters {
    /// Every parameter at its [`PARAMETERS`] default (the paper's Table 1 and SPEC §9).
    fn default() -> Self {
        let mut p = Parameters {
            phi: 0.0,
            theta: 0.0,
            latitude: 0.0,
            concentrator_radius: 0.0,
            antenna_radius: 0.0,
            concentrator: RigidBody {
                mass: 0.0,
                inertia: [0.0; 3],
            },
            pv: RigidBody {
                mass: 0.0,
                inertia: [0.0; 3],
            },
            pv_offset: 0.0,
            orbit_rate: 0.0,
            obliquity: 0.0,
            time_origin: 0.0,
            mu: 0.0,
            gravity: GravityModel::Uniform,
            allocator: AllocatorKind::Exact,
            condition_status: ConditionStatus::Ok,
            tension_target: 0.0,
            tension_min: 0.0,
            tension_max: 0.0,
            delta1: 0.0,
            delta2: 0.0,
            cable_stiffness: 0.0,
            thermal_expansion: 0.0,
            reference_temperature: 0.0,
            margin_warning_force: 0.0,
        };
        for spec in PARAMETERS.iter() {
            for (k, v) in spec.defaults.iter().enumerate() {
                spec.set(&mut p, k, *v);
            }
        }
        p
    }
}

impl Parameters {
    /// Check every parameter against its [`PARAMETERS`] entry (finite, in range, a known
    /// choice), then 0 < F_min ≤ F* ≤ F_max. The first violation is returned.
    pub fn validate(&self) -> Result<(), ParameterError> {
        for spec in PARAMETERS.iter() {
            for k in 0..spec.len() {
                spec.check(k, spec.get(self, k))?;
            }
        }
        self.tension_bounds_consistent()
    }

    /// 0 < F_min ≤ F* ≤ F_max (each value also checked against its table entry).
    pub fn tension_bounds_consistent(&self) -> Result<(), ParameterError> {
        for spec in [TENSION_MIN, TENSION_TARGET, TENSION_MAX] {
            spec.check(0, spec.get(self, 0))?;
        }
        let (min, target, max) = (self.tension_min, self.tension_target, self.tension_max);
        if min > 0.0 && min <= target && target <= max {
            Ok(())
        } else {
            Err(ParameterError::InconsistentTensionBounds {
                min,
                target,
                max,
                specs: [&TENSION_MIN.info, &TENSION_TARGET.info, &TENSION_MAX.info],
            })
        }
    }

    /// Check the tunable parameters only (what may change between communication points).
    pub fn validate_tunables(&self) -> Result<(), ParameterError> {
        for spec in PARAMETERS.iter().filter(|s| s.tunable) {
            for k in 0..spec.len() {
                spec.check(k, spec.get(self, k))?;
            }
        }
        self.tension_bounds_consistent()
    }
}

// ---------------------------------------------------------------------------------------------
// The table
// ---------------------------------------------------------------------------------------------

const DEG: f64 = 1.0 / DEG_PER_RAD;

const fn real(x: f64) -> Value {
    Value::Real(x)
}

fn as_real(v: Value) -> Option<f64> {
    match v {
        Value::Real(x) => Some(x),
        _ => None,
    }
}

/// A scalar Real parameter stored in one `f64` field.
macro_rules! real_parameter {
    (
        fmi: $fmi:literal, field: $field:ident, config: $key:literal, symbol: $sym:literal,
        unit: $unit:expr, display: $display:expr, range: $range:expr, default: $default:expr,
        tunable: $tunable:literal, influence: $influence:expr, vr: $vr:literal, $desc:literal
    ) => {
        ParameterSpec {
            info: ParameterInfo {
                fmi_name: $fmi,
                fields: &[stringify!($field)],
                config_key: $key,
                symbol: $sym,
                kind: ParameterKind::Real {
                    unit: $unit,
                    display: $display,
                    range: $range,
                },
                defaults: &[real($default)],
                tunable: $tunable,
                exposure: Exposure::Everywhere,
                influence: $influence,
                value_reference: $vr,
                description: $desc,
            },
            get: |p, _| Value::Real(p.$field),
            set: |p, _, v| {
                if let Some(x) = as_real(v) {
                    p.$field = x;
                }
            },
        }
    };
}

/// The mass and inertia entries of a rigid body field.
macro_rules! body_parameters {
    ($body:ident, $name:literal, $key:literal, $sym:literal, $who:literal, $mass:expr, $inertia:expr, $vr:literal) => {
        [
            ParameterSpec {
                info: ParameterInfo {
                    fmi_name: concat!($name, "Mass"),
                    fields: &[concat!(stringify!($body), ".mass")],
                    config_key: concat!($key, "_mass_kg"),
                    symbol: concat!("M_", $sym),
                    kind: ParameterKind::Real {
                        unit: Unit::Kilogram,
                        display: None,
                        range: Range::POSITIVE,
                    },
                    defaults: &[real($mass)],
                    tunable: false,
                    exposure: Exposure::Everywhere,
                    influence: Influence::Wrench,
                    value_reference: $vr,
                    description: concat!($who, " mass M_", $sym, " (Table 1)"),
                },
                get: |p, _| Value::Real(p.$body.mass),
                set: |p, _, v| {
                    if let Some(x) = as_real(v) {
                        p.$body.mass = x;
                    }
                },
            },
            ParameterSpec {
                info: ParameterInfo {
                    fmi_name: concat!($name, "Inertia"),
                    fields: &[
                        concat!(stringify!($body), ".inertia[0]"),
                        concat!(stringify!($body), ".inertia[1]"),
                        concat!(stringify!($body), ".inertia[2]"),
                    ],
                    config_key: concat!($key, "_inertia_kg_m2"),
                    symbol: concat!("I_", $sym),
                    kind: ParameterKind::Real {
                        unit: Unit::KilogramMetre2,
                        display: None,
                        range: Range::POSITIVE,
                    },
                    defaults: &[real($inertia[0]), real($inertia[1]), real($inertia[2])],
                    tunable: false,
                    exposure: Exposure::Everywhere,
                    influence: Influence::Wrench,
                    value_reference: $vr + 1,
                    description: concat!($who, " principal inertia I_@ in frame ", $sym),
                },
                get: |p, k| Value::Real(p.$body.inertia.get(k).copied().unwrap_or(f64::NAN)),
                set: |p, k, v| {
                    if let (Some(x), Some(slot)) = (as_real(v), p.$body.inertia.get_mut(k)) {
                        *slot = x;
                    }
                },
            },
        ]
    };
}

const CONCENTRATOR_BODY: [ParameterSpec; 2] = body_parameters!(
    concentrator,
    "concentrator",
    "concentrator",
    "1",
    "Concentrator",
    3.53e6,
    [1.68e13, 1.96e13, 1.68e13],
    6
);
const PV_BODY: [ParameterSpec; 2] = body_parameters!(
    pv,
    "pv",
    "pv",
    "2",
    "PV array",
    2.01e6,
    [8.61e6, 2.73e4, 8.61e6],
    10
);

/// Every parameter, in FMI `ModelVariables` order. **The one declaration of each parameter.**
pub static PARAMETERS: [ParameterSpec; 26] = [
    real_parameter!(fmi: "phi", field: phi, config: "phi_deg", symbol: "φ",
        unit: Unit::Radian, display: Some(DisplayUnit::Degree), range: Range::OPEN_QUARTER_TURN,
        default: 50.0 * DEG, tunable: false, influence: Influence::Geometry, vr: 1,
        "Antenna attachment angle phi from +Y_b (SPEC 3)"),
    real_parameter!(fmi: "theta", field: theta, config: "theta_deg", symbol: "θ",
        unit: Unit::Radian, display: Some(DisplayUnit::Degree), range: Range::OPEN_QUARTER_TURN,
        default: 60.0 * DEG, tunable: false, influence: Influence::Geometry, vr: 2,
        "Concentrator attachment azimuth theta (SPEC 3)"),
    real_parameter!(fmi: "latitude", field: latitude, config: "latitude_deg", symbol: "λ",
        unit: Unit::Radian, display: Some(DisplayUnit::Degree), range: Range::OPEN_QUARTER_TURN,
        default: 60.0 * DEG, tunable: false, influence: Influence::Geometry, vr: 3,
        "Concentrator attachment latitude lambda (SPEC 3)"),
    real_parameter!(fmi: "concentratorRadius", field: concentrator_radius,
        config: "concentrator_radius_m", symbol: "R_1",
        unit: Unit::Metre, display: None, range: Range::POSITIVE,
        default: 1500.0, tunable: false, influence: Influence::Geometry, vr: 4,
        "Concentrator sphere radius R_1"),
    real_parameter!(fmi: "antennaRadius", field: antenna_radius,
        config: "antenna_radius_m", symbol: "R_B",
        unit: Unit::Metre, display: None, range: Range::POSITIVE,
        default: 500.0, tunable: false, influence: Influence::Geometry, vr: 5,
        "Antenna disc radius R_B"),
    CONCENTRATOR_BODY[0],
    CONCENTRATOR_BODY[1],
    PV_BODY[0],
    PV_BODY[1],
    real_parameter!(fmi: "pvOffset", field: pv_offset, config: "pv_offset_m", symbol: "d_2",
        unit: Unit::Metre, display: None, range: Range::ANY,
        default: 0.0, tunable: false, influence: Influence::Wrench, vr: 14,
        "Offset d2 of the PV centre of mass along -Z_2"),
    real_parameter!(fmi: "orbitRate", field: orbit_rate, config: "orbit_rate_rad_per_s",
        symbol: "ω_E",
        unit: Unit::RadianPerSecond, display: Some(DisplayUnit::DegreePerHour), range: Range::POSITIVE,
        default: 2.0 * std::f64::consts::PI / 86400.0, tunable: false,
        influence: Influence::Attitude, vr: 15,
        "Orbit (= Earth rotation) rate omega_E"),
    real_parameter!(fmi: "obliquity", field: obliquity, config: "obliquity_deg", symbol: "ε",
        unit: Unit::Radian, display: Some(DisplayUnit::Degree),
        range: Range { min: Bound::Closed(0.0), max: Bound::Open(std::f64::consts::FRAC_PI_2) },
        default: (23.0 + 26.0 / 60.0) * DEG, tunable: false,
        influence: Influence::Attitude, vr: 16,
        "Obliquity of the ecliptic epsilon"),
    real_parameter!(fmi: "mu", field: mu, config: "mu_m3_per_s2", symbol: "μ",
        unit: Unit::Metre3PerSecond2, display: None, range: Range::POSITIVE,
        default: 3.986004418e14, tunable: false, influence: Influence::Wrench, vr: 17,
        "Gravitational parameter mu of the Earth"),
    choice_parameter!(fmi: "gravityModel", field: gravity, choice: GravityModel, config: "gravity",
        exposure: Exposure::Everywhere, influence: Influence::Wrench, vr: 18,
        "Gravity model (SPEC 5)"),
    choice_parameter!(fmi: "allocator", field: allocator, choice: AllocatorKind, config: "allocator",
        exposure: Exposure::Everywhere, influence: Influence::Wrench, vr: 19,
        "Tension allocator (SPEC 6, issue 14)"),
    choice_parameter!(fmi: "conditionStatus", field: condition_status, choice: ConditionStatus,
        config: "condition_status", exposure: Exposure::FmuOnly, influence: Influence::Nothing, vr: 20,
        "FMI status of a call that meets a condition (tension problem infeasible, capacity margin below marginWarningForce; the outputs tensionFeasible, tensionResidual and intervalMinCapacityMargin show it whatever the status)"),
    real_parameter!(fmi: "tensionTarget", field: tension_target, config: "tension_target_n",
        symbol: "F*",
        unit: Unit::Newton, display: None, range: Range::POSITIVE,
        default: 200.0, tunable: true, influence: Influence::Wrench, vr: 21,
        "Target tension F* (Eq. 29)"),
    real_parameter!(fmi: "tensionMin", field: tension_min, config: "tension_min_n",
        symbol: "F_min",
        unit: Unit::Newton, display: None, range: Range::POSITIVE,
        default: 1.0, tunable: true, influence: Influence::Wrench, vr: 22,
        "Minimum tension F_min (pretension, Eq. 28)"),
    real_parameter!(fmi: "tensionMax", field: tension_max, config: "tension_max_n",
        symbol: "F_max",
        unit: Unit::Newton, display: None, range: Range::POSITIVE,
        default: 1000.0, tunable: true, influence: Influence::Wrench, vr: 23,
        "Maximum tension F_max (Eq. 28)"),
    real_parameter!(fmi: "delta1", field: delta1, config: "delta1_n", symbol: "δ1",
        unit: Unit::Newton, display: None, range: Range::POSITIVE,
        default: 2.0, tunable: true, influence: Influence::Wrench, vr: 24,
        "Bound delta1 on the tension step (Eq. 32)"),
    real_parameter!(fmi: "delta2", field: delta2, config: "delta2_n", symbol: "δ2",
        unit: Unit::Newton, display: None, range: Range::POSITIVE,
        default: 2.0, tunable: true, influence: Influence::Wrench, vr: 25,
        "Bound delta2 on the tension second difference (Eq. 32)"),
    real_parameter!(fmi: "timeOrigin", field: time_origin, config: "time_origin_s", symbol: "t_0",
        unit: Unit::Second, display: Some(DisplayUnit::Hour), range: Range::ANY,
        default: 0.0, tunable: false, influence: Influence::Attitude, vr: 26,
        "Time t_0 at which X_b and X_1 lie on the equinox line; the attitude law is evaluated at t - t_0 (SPEC 1)"),
    real_parameter!(fmi: "cableStiffness", field: cable_stiffness, config: "cable_stiffness_n",
        symbol: "EA",
        unit: Unit::Newton, display: None, range: Range::POSITIVE,
        default: f64::MAX, tunable: false, influence: Influence::Temperature, vr: 27,
        "Axial stiffness EA of each cable for the unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T - T_ref))); the default (largest double) is a rigid cable (SPEC 12)"),
    real_parameter!(fmi: "thermalExpansion", field: thermal_expansion,
        config: "thermal_expansion_per_k", symbol: "α_T",
        unit: Unit::PerKelvin, display: None, range: THERMAL_EXPANSION_RANGE,
        default: 0.0, tunable: false, influence: Influence::Temperature, vr: 28,
        "Thermal expansion coefficient alpha_T of each cable (negative for aramid, UHMWPE, carbon fibre); |alpha_T| < 1e-3 1/K and T, T_ref <= 1000 K keep 1 + alpha_T (T - T_ref) > 0; 0 = no thermal strain (SPEC 12)"),
    real_parameter!(fmi: "referenceTemperature", field: reference_temperature,
        config: "reference_temperature_k", symbol: "T_ref",
        unit: Unit::Kelvin, display: None, range: TEMPERATURE_RANGE,
        default: 293.15, tunable: false, influence: Influence::Temperature, vr: 29,
        "Reference temperature T_ref at which the unstretched lengths are measured (20 degC, the usual metrology reference; SPEC 12)"),
    real_parameter!(fmi: "marginWarningForce", field: margin_warning_force,
        config: "margin_warning_force_n", symbol: "f_w",
        unit: Unit::Newton, display: None, range: NON_NEGATIVE,
        default: 0.0, tunable: true, influence: Influence::Nothing, vr: 30,
        "Disturbance force (any direction) the design must carry: when > 0, each pass of intervalMinCapacityMargin below it is reported once, with the status conditionStatus chooses (0, the default: never)"),
];

/// [0, ∞).
pub const NON_NEGATIVE: Range = Range {
    min: Bound::Closed(0.0),
    max: Bound::Unbounded,
};

/// Admissible α_T (1/K): |α_T| < 1e-3 — every structural cable material is well inside
/// (steel 1.2e-5, aramid −2e-6, UHMWPE −1.2e-5 1/K) — so that with temperatures in
/// [`TEMPERATURE_RANGE`] the thermal factor 1 + α_T (T − T_ref) stays above 0.
pub const THERMAL_EXPANSION_RANGE: Range = Range {
    min: Bound::Open(-1e-3),
    max: Bound::Open(1e-3),
};

/// Admissible absolute temperatures, T_ref and the `cableTemperature` inputs (K): (0, 1000].
pub const TEMPERATURE_RANGE: Range = Range {
    min: Bound::Open(0.0),
    max: Bound::Closed(1000.0),
};

/// The entry of [`PARAMETERS`] named `fmi_name`, found at compile time (a name that is not
/// in the table does not compile).
const fn parameter(fmi_name: &str) -> &'static ParameterSpec {
    let wanted = fmi_name.as_bytes();
    let mut i = 0;
    while i < PARAMETERS.len() {
        let name = PARAMETERS[i].info.fmi_name.as_bytes();
        let mut same = name.len() == wanted.len();
        let mut k = 0;
        while same && k < name.len() {
            same = name[k] == wanted[k];
            k += 1;
        }
        if same {
            return &PARAMETERS[i];
        }
        i += 1;
    }
    panic!("no parameter of that name in PARAMETERS")
}

/// `tensionMin` (used by the cross-parameter rule).
pub static TENSION_MIN: &ParameterSpec = parameter("tensionMin");
/// `tensionTarget`.
pub static TENSION_TARGET: &ParameterSpec = parameter("tensionTarget");
/// `tensionMax`.
pub static TENSION_MAX: &ParameterSpec = parameter("tensionMax");

/// Check one Real parameter, by Rust field name, against its table entry (for the model's
/// constructors that take raw values, e.g. `CableGeometry::new`).
pub fn check_field(field: &str, value: f64) -> Result<(), ParameterError> {
    for spec in PARAMETERS.iter() {
        if let Some(k) = spec.fields.iter().position(|f| *f == field) {
            return spec.check(k, Value::Real(value));
        }
    }
    Ok(())
}

/// The parameter table as Markdown (docs/variables.md and the FMU documentation): FMI name, config key,
/// symbol, unit (display), range, default, fixed/tunable, description. Generated, never edited
/// by hand: a test compares docs/variables.md's copy with this text.
pub fn markdown_table() -> String {
    let mut out = String::from(
        "| FMI name | config key | symbol | unit (display) | range (display) | default (display) | variability | description |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for spec in PARAMETERS.iter() {
        let (unit, range) = match spec.kind {
            ParameterKind::Real {
                unit,
                display,
                range,
            } => {
                let u = match display {
                    Some(d) => format!("{} ({})", unit.symbol(), d.symbol()),
                    None => unit.symbol().to_string(),
                };
                (u, range.text(EdgeUnit { unit, display }))
            }
            ParameterKind::Choice(c) => (
                "Integer".to_string(),
                c.iter()
                    .map(|c| format!("{} {}", c.code, c.label))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            ParameterKind::Flag => ("Boolean".to_string(), "true, false".to_string()),
        };
        let name = if spec.len() == 1 {
            format!("`{}`", spec.fmi_name)
        } else {
            format!("`{}[1..{}]`", spec.fmi_name, spec.len())
        };
        let key = match spec.exposure {
            Exposure::Everywhere => format!("`{}`", spec.config_key),
            Exposure::FmuOnly => "(FMU only)".to_string(),
        };
        let defaults: Vec<String> = spec
            .defaults
            .iter()
            .map(|v| edge_value_text(spec, *v))
            .collect();
        let range = range.replace("in ", "").replace('|', "\\|");
        out.push_str(&format!(
            "| {name} | {key} | {} | {unit} | {range} | {} | {} | {} |\n",
            spec.symbol,
            defaults.join(", "),
            if spec.tunable { "tunable" } else { "fixed" },
            spec.description
                .replace('@', "xx/yy/zz")
                .replace('|', "\\|"),
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_consecutive_and_unique() {
        let mut vrs = Vec::new();
        for s in PARAMETERS.iter() {
            for k in 0..s.len() {
                vrs.push(s.value_reference + k as u32);
            }
        }
        let n = vrs.len() as u32;
        assert_eq!(vrs, (1..=n).collect::<Vec<_>>());
    }

    #[test]
    fn tension_entries_point_at_the_right_rows() {
        assert_eq!(TENSION_MIN.fmi_name, "tensionMin");
        assert_eq!(TENSION_TARGET.fmi_name, "tensionTarget");
        assert_eq!(TENSION_MAX.fmi_name, "tensionMax");
    }

    #[test]
    fn every_default_is_admissible_and_round_trips() {
        let p = Parameters::default();
        assert!(p.validate().is_ok());
        for s in PARAMETERS.iter() {
            for (k, d) in s.defaults.iter().enumerate() {
                assert_eq!(s.get(&p, k), *d, "{}", s.fmi_name);
            }
        }
    }

    #[test]
    fn config_keys_carry_their_unit() {
        for s in PARAMETERS.iter() {
            if let Some(u) = s.config_unit() {
                let suffix = u.suffix().to_ascii_lowercase();
                assert!(
                    s.config_key.ends_with(&format!("_{suffix}")),
                    "{}",
                    s.config_key
                );
            }
        }
    }

    #[test]
    fn open_ends_map_to_the_adjacent_double() {
        let r = Range::OPEN_QUARTER_TURN;
        let lo = r.inclusive_min().unwrap();
        let hi = r.inclusive_max().unwrap();
        assert!(r.contains(lo) && r.contains(hi));
        assert!(!r.contains(0.0) && !r.contains(std::f64::consts::FRAC_PI_2));
        assert!(!r.contains(lo.next_down()) && !r.contains(hi.next_up()));
    }
}
