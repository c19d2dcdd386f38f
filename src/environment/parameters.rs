//! [`EnvironmentParameters`]: the environment model's parameters as data — defaults, units,
//! ranges and sources in one table per value type ([`REAL_PARAMETERS`],
//! [`INTEGER_PARAMETERS`], [`BOOLEAN_PARAMETERS`]), and [`EnvironmentParameters::validate`],
//! which applies exactly the rules of those tables plus the optics sums.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;

use serde::{Deserialize, Serialize};

use crate::model::ParameterError;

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

/// Earth-shadow model (SPEC §10). FMI Integer `shadowModel`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum ShadowModel {
    /// 1: cylinder of radius R_E along −ŝ; illuminated fraction 0 or 1 (default).
    #[default]
    Cylindrical = 1,
    /// 2: conical umbra and penumbra (Montenbruck & Gill §3.4.2); fraction in [0, 1].
    Conical = 2,
}

impl ShadowModel {
    /// Its FMI Integer code.
    pub const fn code(self) -> i32 {
        self as i32
    }
}

impl TryFrom<i32> for ShadowModel {
    type Error = EnvironmentParameterError;
    fn try_from(code: i32) -> Result<Self, Self::Error> {
        match code {
            1 => Ok(Self::Cylindrical),
            2 => Ok(Self::Conical),
            _ => Err(EnvironmentParameterError::InvalidCode {
                name: "shadow_model",
                value: code,
                expected: "1 (cylindrical) or 2 (conical)",
            }),
        }
    }
}

/// How the rest of the station reacts to its own solar pressure (SPEC §10). FMI Integer
/// `reactionMode`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ReactionMode {
    /// 1: free-flying station of mass m = m_a + m_antenna, accelerated as a whole by its total
    /// SRP: W_ext = F_assembly − (m_a/m)(F_assembly + F_antenna).
    FreeFlying = 1,
    /// 2: the antenna is held by its own station keeping: W_ext = F_assembly (default: the
    /// upper bound of what the cables carry, and no assumed antenna mass).
    #[default]
    AntennaStationKeeping = 2,
}

impl ReactionMode {
    /// Its FMI Integer code.
    pub const fn code(self) -> i32 {
        self as i32
    }
}

impl TryFrom<i32> for ReactionMode {
    type Error = EnvironmentParameterError;
    fn try_from(code: i32) -> Result<Self, Self::Error> {
        match code {
            1 => Ok(Self::FreeFlying),
            2 => Ok(Self::AntennaStationKeeping),
            _ => Err(EnvironmentParameterError::InvalidCode {
                name: "reaction_mode",
                value: code,
                expected: "1 (free-flying) or 2 (antenna station keeping)",
            }),
        }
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
            shadow_model: ShadowModel::Cylindrical,
            earth_radius: EARTH_RADIUS,
            solar_pressure: SOLAR_PRESSURE_1AU,
            concentrator_area: DEFAULT_CONCENTRATOR_AREA,
            concentrator_optics: Optics::ABSORBING,
            pv_area: 0.0,
            pv_optics: Optics::ABSORBING,
            antenna_area: DEFAULT_ANTENNA_AREA,
            antenna_optics: Optics::ABSORBING,
            pressure_centre: [0.0; 3],
            reaction_mode: ReactionMode::AntennaStationKeeping,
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

    /// Check every parameter: each Real against its [`REAL_PARAMETERS`] range (finite first),
    /// then each surface's α + ρ_s + ρ_d = 1 within [`OPTICS_SUM_TOLERANCE`]. Integer and
    /// Boolean parameters are valid by construction (their codes are checked by
    /// [`ShadowModel::try_from`], [`ReactionMode::try_from`] and [`INTEGER_PARAMETERS`]'
    /// setters). The first violation found is returned, in table order.
    pub fn validate(&self) -> Result<(), EnvironmentParameterError> {
        for p in REAL_PARAMETERS {
            p.range.check(p.name, (p.get)(self))?;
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

const CONCENTRATOR_OPTICS_NAMES: [&str; 3] = [
    "concentrator_optics.absorbed",
    "concentrator_optics.specular",
    "concentrator_optics.diffuse",
];
const PV_OPTICS_NAMES: [&str; 3] = [
    "pv_optics.absorbed",
    "pv_optics.specular",
    "pv_optics.diffuse",
];
const ANTENNA_OPTICS_NAMES: [&str; 3] = [
    "antenna_optics.absorbed",
    "antenna_optics.specular",
    "antenna_optics.diffuse",
];

/// One end of a [`Range`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No bound on this side (the value must still be finite).
    Unbounded,
    /// The end value is admissible (`[` or `]`).
    Closed(f64),
    /// The end value is excluded (`(` or `)`).
    Open(f64),
}

/// Admissible values of a Real parameter: finite and between `min` and `max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower end.
    pub min: Bound,
    /// Upper end.
    pub max: Bound,
}

impl Range {
    /// Any finite value.
    pub const FINITE: Self = Self {
        min: Bound::Unbounded,
        max: Bound::Unbounded,
    };
    /// [0, ∞).
    pub const NON_NEGATIVE: Self = Self {
        min: Bound::Closed(0.0),
        max: Bound::Unbounded,
    };
    /// (0, ∞).
    pub const POSITIVE: Self = Self {
        min: Bound::Open(0.0),
        max: Bound::Unbounded,
    };
    /// [0, 1].
    pub const UNIT_INTERVAL: Self = Self {
        min: Bound::Closed(0.0),
        max: Bound::Closed(1.0),
    };

    /// Whether `value` is finite and inside the range.
    pub fn contains(&self, value: f64) -> bool {
        let above = match self.min {
            Bound::Unbounded => true,
            Bound::Closed(m) => value >= m,
            Bound::Open(m) => value > m,
        };
        let below = match self.max {
            Bound::Unbounded => true,
            Bound::Closed(m) => value <= m,
            Bound::Open(m) => value < m,
        };
        value.is_finite() && above && below
    }

    /// `Ok(value)` if admissible; else `NonFinite` (NaN, ±∞) or `OutOfRange` naming `name`.
    pub fn check(&self, name: &'static str, value: f64) -> Result<f64, EnvironmentParameterError> {
        if !value.is_finite() {
            Err(EnvironmentParameterError::NonFinite { name, value })
        } else if self.contains(value) {
            Ok(value)
        } else {
            Err(EnvironmentParameterError::OutOfRange {
                name,
                value,
                range: *self,
            })
        }
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.min {
            Bound::Unbounded => write!(f, "(-inf, ")?,
            Bound::Closed(m) => write!(f, "[{m}, ")?,
            Bound::Open(m) => write!(f, "({m}, ")?,
        }
        match self.max {
            Bound::Unbounded => write!(f, "inf)"),
            Bound::Closed(m) => write!(f, "{m}]"),
            Bound::Open(m) => write!(f, "{m})"),
        }
    }
}

/// Why an environment parameter set was rejected. `name`s are Rust field paths
/// (`solar_pressure`, `antenna_optics.specular`, `pressure_centre[1]`); the tables map them
/// to FMI names.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvironmentParameterError {
    /// A Real is NaN or infinite.
    #[error("parameter {name} must be finite but was {value}")]
    NonFinite { name: &'static str, value: f64 },
    /// A Real lies outside its range.
    #[error("parameter {name} must be in {range} but was {value}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        range: Range,
    },
    /// A surface's optical fractions do not sum to 1.
    #[error(
        "parameters {} + {} + {} must sum to 1 (tolerance {tolerance}) but sum to {sum}",
        names[0], names[1], names[2]
    )]
    OpticsSum {
        names: [&'static str; 3],
        sum: f64,
        tolerance: f64,
    },
    /// An Integer parameter has no meaning.
    #[error("parameter {name} must be {expected} but was {value}")]
    InvalidCode {
        name: &'static str,
        value: i32,
        expected: &'static str,
    },
    /// The Earth radius is not below the orbit radius R = (μ/ω_E²)^(1/3).
    #[error(
        "parameter earth_radius ({earth_radius} m) must be below the orbit radius {orbit_radius} m"
    )]
    EarthRadiusAboveOrbit {
        earth_radius: f64,
        orbit_radius: f64,
    },
    /// A shared cable-model parameter (orbit rate, obliquity, μ, masses, …) is invalid.
    #[error(transparent)]
    Model(#[from] ParameterError),
}

impl EnvironmentParameterError {
    /// The (first) offending parameter's Rust name.
    pub fn name(&self) -> &'static str {
        match self {
            Self::NonFinite { name, .. }
            | Self::OutOfRange { name, .. }
            | Self::InvalidCode { name, .. } => name,
            Self::OpticsSum { names, .. } => names[0],
            Self::EarthRadiusAboveOrbit { .. } => "earth_radius",
            Self::Model(e) => match e {
                ParameterError::NonFinite { name, .. }
                | ParameterError::OutOfRange { name, .. }
                | ParameterError::UnknownChoice { name, .. }
                | ParameterError::WrongKind { name, .. } => name,
                ParameterError::InconsistentTensionBounds { .. } => "tension_min",
            },
        }
    }
}

/// One Real parameter as data.
#[derive(Debug, Clone, Copy)]
pub struct RealParameter {
    /// Rust field path (used in [`EnvironmentParameterError`]).
    pub name: &'static str,
    /// Suggested FMI variable name (camelCase, SPEC §9 style).
    pub fmi_name: &'static str,
    /// SI unit ("1" for dimensionless).
    pub unit: &'static str,
    /// Suggested display unit ("" = the unit itself).
    pub display_unit: &'static str,
    /// Admissible values.
    pub range: Range,
    /// Default value (SI).
    pub default: f64,
    /// What it is and where the default comes from.
    pub description: &'static str,
    /// Read it from a parameter set.
    pub get: fn(&EnvironmentParameters) -> f64,
    /// Write it into a parameter set (no validation; call [`EnvironmentParameters::validate`]).
    pub set: fn(&mut EnvironmentParameters, f64),
}

/// One Integer parameter as data (values `min..=max`).
#[derive(Debug, Clone, Copy)]
pub struct IntegerParameter {
    /// Rust field name.
    pub name: &'static str,
    /// Suggested FMI variable name.
    pub fmi_name: &'static str,
    /// Smallest admissible code.
    pub min: i32,
    /// Largest admissible code.
    pub max: i32,
    /// Default code.
    pub default: i32,
    /// Meaning of the codes.
    pub description: &'static str,
    /// Read its code.
    pub get: fn(&EnvironmentParameters) -> i32,
    /// Write a code; `Err(InvalidCode)` outside `min..=max`.
    pub set: fn(&mut EnvironmentParameters, i32) -> Result<(), EnvironmentParameterError>,
}

/// One Boolean parameter as data.
#[derive(Debug, Clone, Copy)]
pub struct BooleanParameter {
    /// Rust field name.
    pub name: &'static str,
    /// Suggested FMI variable name.
    pub fmi_name: &'static str,
    /// Default value.
    pub default: bool,
    /// Meaning.
    pub description: &'static str,
    /// Read it.
    pub get: fn(&EnvironmentParameters) -> bool,
    /// Write it.
    pub set: fn(&mut EnvironmentParameters, bool),
}

macro_rules! optics_rows {
    ($field:ident, $rust:literal, $fmi:literal, $what:literal) => {
        [
            RealParameter {
                name: concat!($rust, ".absorbed"),
                fmi_name: concat!($fmi, "Absorbed"),
                unit: "1",
                display_unit: "",
                range: Range::UNIT_INTERVAL,
                default: 1.0,
                description: concat!(
                    "absorbed fraction alpha of the ",
                    $what,
                    "; alpha + rho_s + rho_d = 1 (default black: SPEC 10)"
                ),
                get: |p| p.$field.absorbed,
                set: |p, v| p.$field.absorbed = v,
            },
            RealParameter {
                name: concat!($rust, ".specular"),
                fmi_name: concat!($fmi, "Specular"),
                unit: "1",
                display_unit: "",
                range: Range::UNIT_INTERVAL,
                default: 0.0,
                description: concat!("specularly reflected fraction rho_s of the ", $what),
                get: |p| p.$field.specular,
                set: |p, v| p.$field.specular = v,
            },
            RealParameter {
                name: concat!($rust, ".diffuse"),
                fmi_name: concat!($fmi, "Diffuse"),
                unit: "1",
                display_unit: "",
                range: Range::UNIT_INTERVAL,
                default: 0.0,
                description: concat!(
                    "diffusely (Lambertian) reflected fraction rho_d of the ",
                    $what
                ),
                get: |p| p.$field.diffuse,
                set: |p, v| p.$field.diffuse = v,
            },
        ]
    };
}

const CONCENTRATOR_OPTICS_ROWS: [RealParameter; 3] = optics_rows!(
    concentrator_optics,
    "concentrator_optics",
    "concentrator",
    "concentrator orb"
);
const PV_OPTICS_ROWS: [RealParameter; 3] = optics_rows!(pv_optics, "pv_optics", "pv", "PV plate");
const ANTENNA_OPTICS_ROWS: [RealParameter; 3] =
    optics_rows!(antenna_optics, "antenna_optics", "antenna", "antenna plate");

/// Every Real parameter, in validation order. Defaults equal [`EnvironmentParameters::default`]
/// (tested).
pub const REAL_PARAMETERS: [RealParameter; 19] = [
    RealParameter {
        name: "sun_longitude_epoch",
        fmi_name: "sunLongitudeEpoch",
        unit: "rad",
        display_unit: "deg",
        range: Range::FINITE,
        default: FRAC_PI_2,
        description: "mean ecliptic longitude of the Sun lambda_s0 at t = t_0; 90 deg = June \
                      solstice = the paper's Sun (SPEC 10); day of year d gives \
                      90 deg + 360 deg (d - 172)/365.2422",
        get: |p| p.sun_longitude_epoch,
        set: |p, v| p.sun_longitude_epoch = v,
    },
    RealParameter {
        name: "earth_radius",
        fmi_name: "earthRadius",
        unit: "m",
        display_unit: "",
        range: Range::POSITIVE,
        default: EARTH_RADIUS,
        description: "Earth radius R_E of the shadow, WGS-84 equatorial (SPEC 10); must be \
                      below the orbit radius",
        get: |p| p.earth_radius,
        set: |p, v| p.earth_radius = v,
    },
    RealParameter {
        name: "solar_pressure",
        fmi_name: "solarPressure",
        unit: "N/m2",
        display_unit: "",
        range: Range::NON_NEGATIVE,
        default: SOLAR_PRESSURE_1AU,
        description: "solar radiation pressure P at 1 AU, flux / c (SPEC 10; Montenbruck & \
                      Gill 3.4)",
        get: |p| p.solar_pressure,
        set: |p, v| p.solar_pressure = v,
    },
    RealParameter {
        name: "concentrator_area",
        fmi_name: "concentratorArea",
        unit: "m2",
        display_unit: "",
        range: Range::NON_NEGATIVE,
        default: DEFAULT_CONCENTRATOR_AREA,
        description: "projected area of the concentrator orb, pi R_1^2 with R_1 = 1500 m \
                      (SPEC 9, 10)",
        get: |p| p.concentrator_area,
        set: |p, v| p.concentrator_area = v,
    },
    CONCENTRATOR_OPTICS_ROWS[0],
    CONCENTRATOR_OPTICS_ROWS[1],
    CONCENTRATOR_OPTICS_ROWS[2],
    RealParameter {
        name: "pv_area",
        fmi_name: "pvArea",
        unit: "m2",
        display_unit: "",
        range: Range::NON_NEGATIVE,
        default: 0.0,
        description: "area of the Sun-pointing PV plate; 0 because it sits inside the orb and \
                      shares its light (SPEC 10)",
        get: |p| p.pv_area,
        set: |p, v| p.pv_area = v,
    },
    PV_OPTICS_ROWS[0],
    PV_OPTICS_ROWS[1],
    PV_OPTICS_ROWS[2],
    RealParameter {
        name: "antenna_area",
        fmi_name: "antennaArea",
        unit: "m2",
        display_unit: "",
        range: Range::NON_NEGATIVE,
        default: DEFAULT_ANTENNA_AREA,
        description: "antenna plate area, pi R_B^2 with R_B = 500 m, normal +-Z_b (SPEC 9, 10)",
        get: |p| p.antenna_area,
        set: |p, v| p.antenna_area = v,
    },
    ANTENNA_OPTICS_ROWS[0],
    ANTENNA_OPTICS_ROWS[1],
    ANTENNA_OPTICS_ROWS[2],
    RealParameter {
        name: "pressure_centre[0]",
        fmi_name: "pressureCentre[1]",
        unit: "m",
        display_unit: "",
        range: Range::FINITE,
        default: 0.0,
        description: "X_b of the assembly's centre of pressure relative to O_b (0: orb centred, \
                      SPEC 10)",
        get: |p| p.pressure_centre[0],
        set: |p, v| p.pressure_centre[0] = v,
    },
    RealParameter {
        name: "pressure_centre[1]",
        fmi_name: "pressureCentre[2]",
        unit: "m",
        display_unit: "",
        range: Range::FINITE,
        default: 0.0,
        description: "Y_b of the assembly's centre of pressure relative to O_b",
        get: |p| p.pressure_centre[1],
        set: |p, v| p.pressure_centre[1] = v,
    },
    RealParameter {
        name: "pressure_centre[2]",
        fmi_name: "pressureCentre[3]",
        unit: "m",
        display_unit: "",
        range: Range::FINITE,
        default: 0.0,
        description: "Z_b of the assembly's centre of pressure relative to O_b",
        get: |p| p.pressure_centre[2],
        set: |p, v| p.pressure_centre[2] = v,
    },
    RealParameter {
        name: "antenna_mass",
        fmi_name: "antennaMass",
        unit: "kg",
        display_unit: "",
        range: Range::NON_NEGATIVE,
        default: 1.0e6,
        description: "antenna mass for reaction mode 1; 1.0e6 kg is an assumption (not in the \
                      paper, SPEC 10)",
        get: |p| p.antenna_mass,
        set: |p, v| p.antenna_mass = v,
    },
];

/// Every Integer parameter.
pub const INTEGER_PARAMETERS: [IntegerParameter; 2] = [
    IntegerParameter {
        name: "shadow_model",
        fmi_name: "shadowModel",
        min: 1,
        max: 2,
        default: 1,
        description: "Earth shadow: 1 cylindrical (factor 0/1), 2 conical umbra + penumbra \
                      (Montenbruck & Gill 3.4.2)",
        get: |p| p.shadow_model.code(),
        set: |p, v| {
            p.shadow_model = ShadowModel::try_from(v)?;
            Ok(())
        },
    },
    IntegerParameter {
        name: "reaction_mode",
        fmi_name: "reactionMode",
        min: 1,
        max: 2,
        default: 2,
        description: "1 free-flying station: W_ext = F_a - (m_a/m)(F_a + F_antenna); 2 antenna \
                      held by its own station keeping: W_ext = F_a (SPEC 10)",
        get: |p| p.reaction_mode.code(),
        set: |p, v| {
            p.reaction_mode = ReactionMode::try_from(v)?;
            Ok(())
        },
    },
];

/// Every Boolean parameter.
pub const BOOLEAN_PARAMETERS: [BooleanParameter; 1] = [BooleanParameter {
    name: "annual_motion",
    fmi_name: "annualMotion",
    default: true,
    description: "the Sun advances along the ecliptic at n_s = 2 pi/(365.2422 d); false \
                  freezes it at lambda_s0 (the paper's fixed Sun)",
    get: |p| p.annual_motion,
    set: |p, v| p.annual_motion = v,
}];
