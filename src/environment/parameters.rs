//! [`EnvironmentParameters`]: the environment model's parameters as data — defaults, units,
//! ranges and sources in one table ([`ENVIRONMENT_PARAMETERS`]), and
//! [`EnvironmentParameters::validate`], which applies exactly the rules of that table plus the
//! optics sums.
//!
//! Longer than 600 lines only because the tables are: most of it is the declaration of each
//! environment parameter (unit, range, default, source, description).

use std::f64::consts::{FRAC_PI_2, PI};

use serde::{Deserialize, Serialize};

pub use crate::model::table::ChoiceEnum;
use crate::model::table::{
    Bound, Exposure, Influence, ParameterError, ParameterInfo, ParameterKind, ParameterSpec, Range,
    Value, Vocabulary, choice_enum, choice_parameter,
};
use crate::model::units::{DisplayUnit, Unit};

/// Solar radiation pressure at 1 AU (N/m²): total solar irradiance 1361 W/m² (Kopp & Lean
/// 2011, IAU 2015 B3 nominal) divided by c = 299 792 458 m/s gives 4.540e-6; the customary
/// rounded 4.56e-6 (Montenbruck & Gill, *Satellite Orbits*, §3.4, for 1367 W/m²) is SPEC §10's.
pub const SOLAR_PRESSURE_1AU: f64 = 4.56e-6;
/// Equatorial Earth radius R_E (m), WGS-84 (SPEC §10).
pub const EARTH_RADIUS: f64 = 6_378_137.0;
/// Nominal solar radius (m), IAU 2015 B3 (SPEC §10, used by the conical shadow).
pub const SUN_RADIUS: f64 = 695_700_000.0;
/// Astronomical unit (m), IAU 2012 B2 (Sun–Earth distance of the conical shadow).
pub const ASTRONOMICAL_UNIT: f64 = 149_597_870_700.0;
/// Tolerance on α + ρ_s + ρ_d = 1 (absolute).
pub const OPTICS_SUM_TOLERANCE: f64 = 1e-9;
/// Length of the tropical year in days of 86 400 s (mean Sun motion n_s = 2π/(365.2422 d)).
pub const TROPICAL_YEAR_DAYS: f64 = 365.2422;
/// Day of year (1 January = day 1) of the June solstice used by
/// [`sun_longitude_from_day_of_year`]: 21 June of a common year.
pub const JUNE_SOLSTICE_DAY: f64 = 172.0;

/// Default concentrator projected area π R_1² with R_1 = 1500 m (SPEC §9 `concentratorRadius`).
pub const DEFAULT_CONCENTRATOR_AREA: f64 = PI * 1500.0 * 1500.0;
/// Default antenna area π R_B² with R_B = 500 m (SPEC §9 `antennaRadius`).
pub const DEFAULT_ANTENNA_AREA: f64 = PI * 500.0 * 500.0;

/// Mean ecliptic longitude of the Sun λ_s0 (rad) for day of year `d` (1 January 00:00 = 1.0,
/// fractional days allowed): λ_s0 = π/2 + 2π (d − 172)/365.2422, i.e. the June solstice on
/// 21 June (d = 172) and the mean motion of SPEC §10. The result is not wrapped.
///
/// Accuracy: this is the *mean* longitude, without the equation of centre (≤ 1.9°, Earth's
/// orbital eccentricity), so the true equinoxes (≈ d = 79 and 265/266) come out ≈ 1–2 days off
/// (λ = 0 at d ≈ 80.7, λ = π at d ≈ 263.3); leap years shift d by one after February.
pub fn sun_longitude_from_day_of_year(day_of_year: f64) -> f64 {
    FRAC_PI_2 + 2.0 * PI * (day_of_year - JUNE_SOLSTICE_DAY) / TROPICAL_YEAR_DAYS
}

/// Inverse of [`sun_longitude_from_day_of_year`]: day of year of mean longitude λ (rad), in
/// [172 − 365.2422/4, 172 + 3·365.2422/4) for λ in [0, 2π) (the year is taken to start at
/// the March equinox's mean longitude 0).
pub fn day_of_year_from_sun_longitude(longitude: f64) -> f64 {
    let lambda = longitude.rem_euclid(2.0 * PI);
    JUNE_SOLSTICE_DAY + (lambda - FRAC_PI_2) / (2.0 * PI) * TROPICAL_YEAR_DAYS
}

/// Optical fractions of one surface: absorbed α, specularly reflected ρ_s, diffusely
/// (Lambertian) reflected ρ_d; each in [0, 1], α + ρ_s + ρ_d = 1 within
/// [`OPTICS_SUM_TOLERANCE`] (SPEC §10). Both faces of a plate share them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Optics {
    /// α: absorbed fraction.
    pub absorbed: f64,
    /// ρ_s: specular fraction.
    pub specular: f64,
    /// ρ_d: diffuse fraction.
    pub diffuse: f64,
}

impl Optics {
    /// A black surface: α = 1 (the default of every surface; SPEC §10).
    pub const ABSORBING: Self = Self {
        absorbed: 1.0,
        specular: 0.0,
        diffuse: 0.0,
    };
}

impl Default for Optics {
    fn default() -> Self {
        Self::ABSORBING
    }
}

choice_enum! {
    /// Earth-shadow model (SPEC §10). FMI Integer `shadowModel`.
    pub enum ShadowModel default Cylindrical {
        /// Cylinder of radius R_E along −ŝ; illuminated fraction 0 or 1 (default).
        Cylindrical = 1, "cylindrical", "cylinder of radius R_E, factor 0 or 1";
        /// Conical umbra and penumbra (Montenbruck & Gill §3.4.2); fraction in [0, 1].
        Conical = 2, "conical", "umbra and penumbra (Montenbruck & Gill 3.4.2)";
    }
}

choice_enum! {
    /// How the rest of the station reacts to its own solar pressure (SPEC §10). FMI Integer
    /// `reactionMode`.
    pub enum ReactionMode default AntennaStationKeeping {
        /// Free-flying station of mass m = m_a + m_antenna, accelerated as a whole by its total
        /// SRP: W_ext = F_assembly − (m_a/m)(F_assembly + F_antenna).
        FreeFlying = 1, "free-flying", "free-flying station: W_ext = F_a - (m_a/m)(F_a + F_antenna)";
        /// The antenna is held by its own station keeping: W_ext = F_assembly (default: the
        /// upper bound of what the cables carry, and no assumed antenna mass).
        AntennaStationKeeping = 2, "antenna-station-keeping", "antenna held by its own station keeping: W_ext = F_a";
    }
}

/// Every parameter of the environment model, SI (angles in rad). The orbit rate ω_E, the
/// obliquity ε, the time origin t_0, μ and the masses M_1, M_2 are **not** here: they come
/// from the cable model's [`crate::model::Parameters`] so both FMUs share one value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EnvironmentParameters {
    /// λ_s0: mean ecliptic longitude of the Sun at t = t_0 (rad). Default π/2 (June solstice,
    /// the paper's Sun of SPEC §2).
    pub sun_longitude_epoch: f64,
    /// Whether λ_s advances at n_s = 2π/(365.2422·86400 s); false freezes it at λ_s0
    /// (the paper's fixed Sun). Default true.
    pub annual_motion: bool,
    /// Earth-shadow model. Default cylindrical.
    pub shadow_model: ShadowModel,
    /// R_E: Earth radius of the shadow (m). Default 6 378 137 (WGS-84).
    pub earth_radius: f64,
    /// P: solar radiation pressure at the station (N/m²). Default 4.56e-6 (1 AU).
    pub solar_pressure: f64,
    /// A_1: projected area of the concentrator orb (m²). Default π·1500².
    pub concentrator_area: f64,
    /// Optics of the orb.
    pub concentrator_optics: Optics,
    /// A_PV: area of the Sun-pointing PV plate (m²). Default 0 (it sits inside the orb).
    pub pv_area: f64,
    /// Optics of the PV plate.
    pub pv_optics: Optics,
    /// A_B: antenna plate area (m²). Default π·500².
    pub antenna_area: f64,
    /// Optics of the antenna plate (both faces).
    pub antenna_optics: Optics,
    /// r_cp: centre of pressure of the concentrator–PV assembly relative to O_b, body
    /// coordinates (m). Default 0 (orb centred at O_b, SPEC §10).
    pub pressure_centre: [f64; 3],
    /// Reaction of the rest of the station. Default 2 (antenna station keeping).
    pub reaction_mode: ReactionMode,
    /// m_antenna: antenna mass (kg), used by reaction mode 1. Default 1.0e6 — an assumption,
    /// the paper gives no antenna mass.
    pub antenna_mass: f64,
}

impl Default for EnvironmentParameters {
    fn default() -> Self {
        Self {
            sun_longitude_epoch: FRAC_PI_2,
            annual_motion: true,
            shadow_model: ShadowModel::DEFAULT,
            earth_radius: EARTH_RADIUS,
            solar_pressure: SOLAR_PRESSURE_1AU,
            concentrator_area: DEFAULT_CONCENTRATOR_AREA,
            concentrator_optics: Optics::ABSORBING,
            pv_area: 0.0,
            pv_optics: Optics::ABSORBING,
            antenna_area: DEFAULT_ANTENNA_AREA,
            antenna_optics: Optics::ABSORBING,
            pressure_centre: [0.0; 3],
            reaction_mode: ReactionMode::DEFAULT,
            antenna_mass: 1.0e6,
        }
    }
}

impl EnvironmentParameters {
    /// The defaults with the areas derived from a cable-model parameter set:
    /// A_1 = π R_1² (`concentrator_radius`) and A_B = π R_B² (`antenna_radius`).
    pub fn for_model(model: &crate::model::Parameters) -> Self {
        Self {
            concentrator_area: PI * model.concentrator_radius * model.concentrator_radius,
            antenna_area: PI * model.antenna_radius * model.antenna_radius,
            ..Self::default()
        }
    }

    /// Check every parameter against its [`ENVIRONMENT_PARAMETERS`] entry (finite first,
    /// then range or choice), then each surface's α + ρ_s + ρ_d = 1 within
    /// [`OPTICS_SUM_TOLERANCE`] (the cross rule the table cannot express). The first
    /// violation found is returned, in table order.
    pub fn validate(&self) -> Result<(), EnvironmentParameterError> {
        for spec in &ENVIRONMENT_PARAMETERS {
            spec.check_all(self)?;
        }
        for (optics, names) in [
            (&self.concentrator_optics, CONCENTRATOR_OPTICS_NAMES),
            (&self.pv_optics, PV_OPTICS_NAMES),
            (&self.antenna_optics, ANTENNA_OPTICS_NAMES),
        ] {
            let sum = optics.absorbed + optics.specular + optics.diffuse;
            if (sum - 1.0).abs() > OPTICS_SUM_TOLERANCE {
                return Err(EnvironmentParameterError::OpticsSum {
                    names,
                    sum,
                    tolerance: OPTICS_SUM_TOLERANCE,
                });
            }
        }
        Ok(())
    }
}

/// [0, ∞).
pub const NON_NEGATIVE: Range = Range {
    min: Bound::Closed(0.0),
    max: Bound::Unbounded,
};
/// [0, 1].
pub const UNIT_INTERVAL: Range = Range {
    min: Bound::Closed(0.0),
    max: Bound::Closed(1.0),
};

/// Why an environment parameter set was rejected: a table rule (range, finiteness, choice;
/// [`ParameterError`] names the variable in each vocabulary), or one of the cross rules the
/// table cannot express.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvironmentParameterError {
    /// A value breaks its table entry, or a shared cable-model parameter (orbit rate,
    /// obliquity, μ, masses, …) is invalid.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// A surface's optical fractions do not sum to 1. `names` are the FMI names.
    #[error(
        "parameters {} + {} + {} must sum to 1 (tolerance {tolerance}) but sum to {sum}",
        names[0], names[1], names[2]
    )]
    OpticsSum {
        names: [&'static str; 3],
        sum: f64,
        tolerance: f64,
    },
    /// The Earth radius is not below the orbit radius R = (μ/ω_E²)^(1/3).
    #[error(
        "parameter earthRadius ({earth_radius} m) must be below the orbit radius {orbit_radius} m \
         = (mu/orbitRate^2)^(1/3)"
    )]
    EarthRadiusAboveOrbit {
        earth_radius: f64,
        orbit_radius: f64,
    },
}

impl EnvironmentParameterError {
    /// The FMI variable name(s) of the offending parameter(s).
    pub fn fmi_variables(&self) -> String {
        match self {
            Self::Parameter(e) => e.fmi_variables(),
            Self::OpticsSum { names, .. } => names.join(", "),
            Self::EarthRadiusAboveOrbit { .. } => "earthRadius".to_string(),
        }
    }

    /// The message naming the FMI variable(s).
    pub fn fmi_message(&self) -> String {
        match self {
            Self::Parameter(e) => e.describe(Vocabulary::Fmi),
            other => other.to_string(),
        }
    }
}

fn as_real(v: Value) -> Option<f64> {
    match v {
        Value::Real(x) => Some(x),
        _ => None,
    }
}

/// A scalar Real environment parameter.
macro_rules! env_real {
    ($fmi:expr, $($field:ident).+, $unit:expr, $display:expr, $range:expr, $default:expr,
     $influence:expr, $vr:expr, $desc:expr) => {
        ParameterSpec {
            info: ParameterInfo {
                fmi_name: $fmi,
                fields: &[stringify!($($field).+)],
                config_key: stringify!($($field).+),
                symbol: "",
                kind: ParameterKind::Real {
                    unit: $unit,
                    display: $display,
                    range: $range,
                },
                defaults: &[Value::Real($default)],
                tunable: false,
                exposure: Exposure::FmuOnly,
                influence: $influence,
                value_reference: $vr,
                description: $desc,
            },
            get: |p, _| Value::Real(p.$($field).+),
            set: |p, _, v| {
                if let Some(x) = as_real(v) {
                    p.$($field).+ = x;
                }
            },
        }
    };
}

/// The three optical fractions of a surface.
macro_rules! env_optics {
    ($field:ident, $fmi:literal, $what:literal, $vr:literal) => {
        [
            env_real!(
                concat!($fmi, "Absorbed"),
                $field.absorbed,
                Unit::One,
                None,
                UNIT_INTERVAL,
                1.0,
                Influence::Wrench,
                $vr,
                concat!(
                    "Absorbed fraction alpha of the ",
                    $what,
                    "; alpha + rho_s + rho_d = 1 (default black, SPEC 10)"
                )
            ),
            env_real!(
                concat!($fmi, "Specular"),
                $field.specular,
                Unit::One,
                None,
                UNIT_INTERVAL,
                0.0,
                Influence::Wrench,
                $vr + 1,
                concat!("Specularly reflected fraction rho_s of the ", $what)
            ),
            env_real!(
                concat!($fmi, "Diffuse"),
                $field.diffuse,
                Unit::One,
                None,
                UNIT_INTERVAL,
                0.0,
                Influence::Wrench,
                $vr + 2,
                concat!(
                    "Diffusely (Lambertian) reflected fraction rho_d of the ",
                    $what
                )
            ),
        ]
    };
}

const CONCENTRATOR_OPTICS_ROWS: [ParameterSpec<EnvironmentParameters>; 3] =
    env_optics!(concentrator_optics, "concentrator", "concentrator orb", 46);
const PV_OPTICS_ROWS: [ParameterSpec<EnvironmentParameters>; 3] =
    env_optics!(pv_optics, "pv", "PV plate", 50);
const ANTENNA_OPTICS_ROWS: [ParameterSpec<EnvironmentParameters>; 3] =
    env_optics!(antenna_optics, "antenna", "antenna plate", 54);

/// The FMI names of each surface's optical fractions (absorbed, specular, diffuse).
const CONCENTRATOR_OPTICS_NAMES: [&str; 3] = [
    "concentratorAbsorbed",
    "concentratorSpecular",
    "concentratorDiffuse",
];
const PV_OPTICS_NAMES: [&str; 3] = ["pvAbsorbed", "pvSpecular", "pvDiffuse"];
const ANTENNA_OPTICS_NAMES: [&str; 3] = ["antennaAbsorbed", "antennaSpecular", "antennaDiffuse"];

/// Every environment parameter, in FMI `ModelVariables` order: **the one declaration** of
/// each (name, unit, range, default, source), in the same table machinery as the cable
/// model's [`crate::model::PARAMETERS`] ([`ParameterSpec`]). Value references 40…; the
/// defaults equal [`EnvironmentParameters::default`] (tested). Validation
/// ([`EnvironmentParameters::validate`]) checks every entry, then the optics sums.
pub static ENVIRONMENT_PARAMETERS: [ParameterSpec<EnvironmentParameters>; 20] = [
    env_real!(
        "sunLongitudeEpoch",
        sun_longitude_epoch,
        Unit::Radian,
        Some(DisplayUnit::Degree),
        Range::ANY,
        FRAC_PI_2,
        Influence::Attitude,
        40,
        "Mean ecliptic longitude of the Sun lambda_s0 at t = t_0; 90 deg = June solstice = the \
         paper's Sun (SPEC 10); day of year d gives 90 deg + 360 deg (d - 172)/365.2422"
    ),
    ParameterSpec {
        info: ParameterInfo {
            fmi_name: "annualMotion",
            fields: &["annual_motion"],
            config_key: "annual_motion",
            symbol: "",
            kind: ParameterKind::Flag,
            defaults: &[Value::Boolean(true)],
            tunable: false,
            exposure: Exposure::FmuOnly,
            influence: Influence::Attitude,
            value_reference: 41,
            description: "The Sun advances along the ecliptic at n_s = 2 pi/(365.2422 d); false \
                          freezes it at lambda_s0 (the paper's fixed Sun)",
        },
        get: |p, _| Value::Boolean(p.annual_motion),
        set: |p, _, v| {
            if let Value::Boolean(b) = v {
                p.annual_motion = b;
            }
        },
    },
    choice_parameter!(fmi: "shadowModel", field: shadow_model, choice: ShadowModel,
        config: "shadow_model", exposure: Exposure::FmuOnly, influence: Influence::Geometry, vr: 42,
        "Earth shadow model (SPEC 10)"),
    env_real!(
        "earthRadius",
        earth_radius,
        Unit::Metre,
        None,
        Range::POSITIVE,
        EARTH_RADIUS,
        Influence::Geometry,
        43,
        "Earth radius R_E of the shadow, WGS-84 equatorial (SPEC 10); must be below the orbit \
         radius"
    ),
    env_real!(
        "solarPressure",
        solar_pressure,
        Unit::NewtonPerMetre2,
        None,
        NON_NEGATIVE,
        SOLAR_PRESSURE_1AU,
        Influence::Wrench,
        44,
        "Solar radiation pressure P at 1 AU, flux / c (SPEC 10; Montenbruck & Gill 3.4)"
    ),
    env_real!(
        "concentratorArea",
        concentrator_area,
        Unit::Metre2,
        None,
        NON_NEGATIVE,
        DEFAULT_CONCENTRATOR_AREA,
        Influence::Wrench,
        45,
        "Projected area of the concentrator orb, pi R_1^2 with R_1 = 1500 m (SPEC 9, 10)"
    ),
    CONCENTRATOR_OPTICS_ROWS[0],
    CONCENTRATOR_OPTICS_ROWS[1],
    CONCENTRATOR_OPTICS_ROWS[2],
    env_real!(
        "pvArea",
        pv_area,
        Unit::Metre2,
        None,
        NON_NEGATIVE,
        0.0,
        Influence::Wrench,
        49,
        "Area of the Sun-pointing PV plate; 0 because it sits inside the orb and shares its \
         light (SPEC 10)"
    ),
    PV_OPTICS_ROWS[0],
    PV_OPTICS_ROWS[1],
    PV_OPTICS_ROWS[2],
    env_real!(
        "antennaArea",
        antenna_area,
        Unit::Metre2,
        None,
        NON_NEGATIVE,
        DEFAULT_ANTENNA_AREA,
        Influence::Wrench,
        53,
        "Antenna plate area, pi R_B^2 with R_B = 500 m, normal +-Z_b (SPEC 9, 10)"
    ),
    ANTENNA_OPTICS_ROWS[0],
    ANTENNA_OPTICS_ROWS[1],
    ANTENNA_OPTICS_ROWS[2],
    ParameterSpec {
        info: ParameterInfo {
            fmi_name: "pressureCentre",
            fields: &[
                "pressure_centre[0]",
                "pressure_centre[1]",
                "pressure_centre[2]",
            ],
            config_key: "pressure_centre_m",
            symbol: "r_cp",
            kind: ParameterKind::Real {
                unit: Unit::Metre,
                display: None,
                range: Range::ANY,
            },
            defaults: &[Value::Real(0.0), Value::Real(0.0), Value::Real(0.0)],
            tunable: false,
            exposure: Exposure::FmuOnly,
            influence: Influence::Wrench,
            value_reference: 57,
            description: "Centre of pressure of the concentrator-PV assembly relative to O_b, \
                          body frame (0: orb centred, SPEC 10)",
        },
        get: |p, k| Value::Real(p.pressure_centre.get(k).copied().unwrap_or(f64::NAN)),
        set: |p, k, v| {
            if let (Some(x), Some(slot)) = (as_real(v), p.pressure_centre.get_mut(k)) {
                *slot = x;
            }
        },
    },
    choice_parameter!(fmi: "reactionMode", field: reaction_mode, choice: ReactionMode,
        config: "reaction_mode", exposure: Exposure::FmuOnly, influence: Influence::Wrench, vr: 60,
        "How the rest of the station reacts to its own solar pressure (SPEC 10)"),
    env_real!(
        "antennaMass",
        antenna_mass,
        Unit::Kilogram,
        None,
        NON_NEGATIVE,
        1.0e6,
        Influence::Wrench,
        61,
        "Antenna mass for reaction mode 1; 1.0e6 kg is an assumption (not in the paper, \
         SPEC 10)"
    ),
];

/// The entry of an environment parameter by FMI name.
pub fn by_fmi_name(name: &str) -> Option<&'static ParameterSpec<EnvironmentParameters>> {
    ENVIRONMENT_PARAMETERS.iter().find(|s| s.fmi_name == name)
}
