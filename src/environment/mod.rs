//! Environment of the OMEGA station at GEO: Sun direction, Earth's shadow and the
//! solar-radiation-pressure (SRP) wrench on the concentrator–PV assembly (SPEC §10). Pure
//! physics, no FFI, no `unsafe`, no heap allocation per evaluation; the environment FMU
//! (`OmegaEnvironment`) only translates between FMI and [`EnvironmentModel`].
//!
//! # Frames and conventions
//! Those of [`crate::model`] (SPEC §1–2): every vector is in **body (b) coordinates**
//! (X_b along the orbital velocity, Z_b to the Earth's centre, Y_b = Z_b × X_b), moments about
//! O_b, SI units (angles in rad; degrees only at the edges). The orbit rate ω_E, the obliquity
//! ε, the time origin t_0 and μ are read from the cable model's [`Parameters`] (`orbit_rate`,
//! `obliquity`, `time_origin`, `mu`), as are the masses M_1, M_2, so that both FMUs agree; with
//! c = cos ω_E (t − t_0), s = sin ω_E (t − t_0), C = cos ε, S = sin ε.
//!
//! ŝ is the **unit vector from the Earth's centre toward the Sun**. The light travels along −ŝ.
//! The PV normal e_z^2 of SPEC §2 equals ŝ in the paper's case (λ_s = 90°, frozen): the PV's
//! Z_2 axis points *at* the Sun, anti-parallel to the light (tested against
//! [`crate::model::attitude`]). The parallax between the geocentric ŝ and the direction from
//! the station (≤ R/1 AU = 2.8e-4 rad) is neglected everywhere except in the conical shadow.
//!
//! # Formulas
//! 1. **Sun longitude** (SPEC §10, mean longitude, linear): λ_s(t) = λ_s0 + n_s (t − t_0),
//!    n_s = 2π/(365.2422·86 400 s), or λ_s ≡ λ_s0 with `annual_motion` false. λ_s0 = 90° is
//!    the June solstice and, frozen, the paper's fixed Sun. Day of year d (1 Jan = 1):
//!    λ_s0 ≈ 90° + 360°·(d − 172)/365.2422 ([`sun_longitude_from_day_of_year`]; mean Sun,
//!    equinoxes ≈ 1–2 days off the true ones).
//! 2. **Sun direction** (SPEC §10, frames S → E → b): ŝ^S = (cos λ_s, sin λ_s, 0),
//!    ŝ^b = A^(bE) A^(ES) ŝ^S = (c cos λ_s + s C sin λ_s, −S sin λ_s, −s cos λ_s + c C sin λ_s);
//!    at λ_s = 90°: ŝ^b = (sC, −S, cC) ([`sun::sun_direction_body`]).
//! 3. **Orbit radius** (SPEC §1): R = (μ/ω_E²)^(1/3) = 42 241 km at the defaults (ω_E is the
//!    solar-day rate of the paper, not the sidereal one); station at r^b = (0, 0, −R).
//! 4. **Cylindrical shadow** (SPEC §10, default): illuminated fraction ν = 0 iff ŝ_z > 0 and
//!    R √(ŝ_x² + ŝ_y²) < R_E, else 1 ([`shadow::cylindrical_fraction`]). Eclipses need
//!    |declination| = |asin(S sin λ_s)| < asin(R_E/R) = 8.68°, i.e. |λ_s − 0°| or
//!    |λ_s − 180°| < 22.3° (≈ ±22.6 days around the equinoxes); the longest lasts
//!    2 asin(R_E/R)/ω_E = 69.48 min with the Sun frozen, and 2 asin(R_E/R)/(ω_E − C n_s) =
//!    69.65 min with annual motion (the body frame turns at ω_E inertially while the Sun's
//!    right ascension advances at C n_s near the equinoxes); the eclipse then comes
//!    C·86 400 s/365.2422 ≈ 3.6 min later each day.
//! 5. **Conical shadow** (Montenbruck & Gill §3.4.2, optional): seen from the station, the Sun
//!    (radius R_☉ = 695 700 km at 1 AU = 149 597 870 700 m from the Earth, along ŝ) has
//!    apparent radius a = asin(R_☉/|d|), d = 1 AU·ŝ − r; the Earth b = asin(R_E/R); their
//!    separation c = ∠(−r, d). ν = 1 for c ≥ a + b, 0 for c ≤ b − a, else the visible part of
//!    the solar disc 1 − A/(π a²) with A the circle-overlap area of
//!    [`shadow::conical_fraction`]. Frozen equinox Sun: shadow 2(a + b)/ω_E = 71.61 min, umbra
//!    2(b − a)/ω_E = 67.34 min (+0.02 min each from the parallax R/1 AU); the penumbra takes
//!    2a/ω_E ≈ 128 s and ν = 0.5 (±0.02) where the cylinder switches. One factor for the whole
//!    station; no mutual shading.
//! 6. **Eclipse flag**: ν < 1 (cylinder: in shadow; cone: umbra or penumbra).
//! 7. **Sphere** (orb, SPEC §10): F_orb = −ν P A_1 (1 + 4ρ_d/9) ŝ ([`srp::sphere_force`]).
//! 8. **Flat plate** (SPEC §10, Montenbruck & Gill §3.4.1), unit normal n' on the face toward
//!    the Sun, cos θ = n'·ŝ ≥ 0: F = −ν P A cos θ [(1 − ρ_s) ŝ + 2(ρ_s cos θ + ρ_d/3) n']
//!    ([`srp::plate_force`]). Antenna: A_B, n = ±Z_b (zero edge-on). PV plate: A_PV (default
//!    0), n = ŝ (Sun-pointing), so F_PV = −ν P A_PV (1 + ρ_s + 2ρ_d/3) ŝ.
//! 9. **Assembly** (concentrator + PV): F_a = F_orb + F_PV, T_a = r_cp × F_a about O_b with
//!    r_cp = `pressure_centre` (default 0: orb centred, T_a = 0; an offset of a Sun-pointing
//!    PV plate along its normal would give no torque anyway, F_PV ∥ ŝ).
//! 10. **Reaction** (SPEC §10), m_a = M_1 + M_2, m = m_a + m_antenna:
//!     mode 1 (free-flying station, accelerated as a whole by its total SRP):
//!     W_ext = [F_a − (m_a/m)(F_a + F_antenna); T_a]; mode 2 (antenna held by its own station
//!     keeping): W_ext = [F_a; T_a]. In mode 1 the inertial force −m_a a_station acts at the
//!     assembly's centre of mass, which is O_b (PV offset d2 = 0, SPEC §5), so it adds no
//!     torque.
//! 11. **Output sign** (SPEC §5, §9): `external_force`/`external_torque` are W_ext, the external
//!     wrench *acting on* the concentrator + PV, body frame, about O_b — exactly OmegaCable's
//!     `externalForce`/`externalTorque` inputs (the cables then supply W = [F; T] − W_ext), so
//!     the two FMUs connect name to name. SRP pushes away from the Sun: F_a·ŝ ≤ 0.
//!
//! Default figures (absorbing optics, P = 4.56e-6 N/m²): mode 2 |W_ext| = P π R_1² = 32.23 N
//! whenever lit; mode 1 |W_ext| peaks at (m_antenna/m) P π R_1² = 4.93 N when the antenna is
//! edge-on (ŝ_z = 0: t = 6 h and 18 h at λ_s = 90°).
//!
//! # Parameters
//! As data in [`ENVIRONMENT_PARAMETERS`], the same [`crate::model::table::ParameterSpec`]
//! machinery as the cable model's (ranges: `[`/`]` closed, `(`/`)` open; every Real must be
//! finite; the FMI names are those of the environment FMU):
//!
//! | Rust name | FMI name | unit | range | default | description, source |
//! |---|---|---|---|---|---|
//! | `sun_longitude_epoch` | `sunLongitudeEpoch` | rad (display deg) | (−∞, ∞) | π/2 (90°) | λ_s0 at t = t_0; 90° = June solstice = paper (SPEC §10) |
//! | `annual_motion` | `annualMotion` | Boolean | — | true | λ_s advances at n_s; false = paper's fixed Sun |
//! | `shadow_model` | `shadowModel` | Integer | 1…2 | 1 | 1 cylindrical, 2 conical (M&G §3.4.2) |
//! | `earth_radius` | `earthRadius` | m | (0, ∞), < R | 6 378 137 | R_E, WGS-84 (SPEC §10) |
//! | `solar_pressure` | `solarPressure` | N/m² | [0, ∞) | 4.56e-6 | P at 1 AU = flux/c (SPEC §10, M&G §3.4) |
//! | `concentrator_area` | `concentratorArea` | m² | [0, ∞) | π·1500² = 7.0686e6 | orb projected area π R_1² (SPEC §9–10) |
//! | `concentrator_optics.{absorbed,specular,diffuse}` | `concentrator{Absorbed,Specular,Diffuse}` | 1 | [0, 1] each, sum 1 ± 1e-9 | 1, 0, 0 | orb optics (black, SPEC §10) |
//! | `pv_area` | `pvArea` | m² | [0, ∞) | 0 | Sun-pointing PV plate; inside the orb (SPEC §10) |
//! | `pv_optics.{…}` | `pv{Absorbed,Specular,Diffuse}` | 1 | as above | 1, 0, 0 | PV optics |
//! | `antenna_area` | `antennaArea` | m² | [0, ∞) | π·500² = 7.854e5 | antenna plate π R_B², normal ±Z_b (SPEC §9–10) |
//! | `antenna_optics.{…}` | `antenna{Absorbed,Specular,Diffuse}` | 1 | as above | 1, 0, 0 | antenna optics, both faces |
//! | `pressure_centre[k]` | `pressureCentre[k+1]` | m | (−∞, ∞) | 0 | assembly centre of pressure rel. O_b, b coordinates |
//! | `reaction_mode` | `reactionMode` | Integer | 1…2 | 2 | 1 free-flying, 2 antenna station keeping (SPEC §10) |
//! | `antenna_mass` | `antennaMass` | kg | [0, ∞) | 1.0e6 | mode 1 only; **an assumption**, not in the paper |
//!
//! Shared with the cable model (from [`Parameters`], validated by [`Parameters::validate`]):
//! `orbitRate` ω_E, `obliquity` ε, `mu` μ, `concentratorMass` M_1, `pvMass` M_2, and the time
//! origin t_0. Cross-check in [`EnvironmentModel::new`]: R_E < R. The area defaults are
//! numbers; [`EnvironmentParameters::for_model`] derives them from `concentratorRadius` and
//! `antennaRadius` instead.

pub mod parameters;
pub mod shadow;
pub mod srp;
pub mod sun;

use nalgebra::{Vector3, Vector6};

pub use parameters::{
    ASTRONOMICAL_UNIT, EARTH_RADIUS, ENVIRONMENT_PARAMETERS, EnvironmentParameterError,
    EnvironmentParameters, Optics, ReactionMode, SOLAR_PRESSURE_1AU, SUN_RADIUS, ShadowModel,
    TROPICAL_YEAR_DAYS, day_of_year_from_sun_longitude, sun_longitude_from_day_of_year,
};

use crate::model::{Parameters, Wrench};

/// Mean motion of the Sun along the ecliptic n_s = 2π/(365.2422·86 400 s) (rad/s).
pub const SUN_MEAN_MOTION: f64 = 2.0 * std::f64::consts::PI / (TROPICAL_YEAR_DAYS * 86_400.0);

/// The environment at one instant (body coordinates, SI). The record the environment FMU's
/// output table reads (`crate::fmi::environment::OUTPUTS`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EnvironmentSample {
    /// Time t (s).
    pub time: f64,
    /// Ecliptic longitude of the Sun λ_s(t) wrapped to [0, 2π) (rad).
    pub sun_longitude: f64,
    /// ŝ^b: unit vector from the Earth's centre to the Sun.
    pub sun_direction_b: Vector3<f64>,
    /// The station is (partly) shadowed: illuminated fraction < 1.
    pub eclipse: bool,
    /// ν: visible fraction of the solar disc, in [0, 1] (0 or 1 for the cylinder).
    pub illuminated_fraction: f64,
    /// F_a = F_orb + F_PV: SRP force on the concentrator–PV assembly (N).
    pub srp_force_assembly: Vector3<f64>,
    /// T_a = r_cp × F_a: SRP torque on the assembly about O_b (N·m).
    pub srp_torque_assembly: Vector3<f64>,
    /// F_antenna: SRP force on the antenna plate (N).
    pub srp_force_antenna: Vector3<f64>,
    /// Force part of W_ext for the reaction mode (N): OmegaCable's `externalForce`.
    pub external_force: Vector3<f64>,
    /// Torque part of W_ext about O_b (N·m): OmegaCable's `externalTorque`.
    pub external_torque: Vector3<f64>,
}

impl Default for EnvironmentSample {
    /// All zero (what an instance holds before its first evaluation).
    fn default() -> Self {
        Self {
            time: 0.0,
            sun_longitude: 0.0,
            sun_direction_b: Vector3::zeros(),
            eclipse: false,
            illuminated_fraction: 0.0,
            srp_force_assembly: Vector3::zeros(),
            srp_torque_assembly: Vector3::zeros(),
            srp_force_antenna: Vector3::zeros(),
            external_force: Vector3::zeros(),
            external_torque: Vector3::zeros(),
        }
    }
}

impl EnvironmentSample {
    /// W_ext = [external_force; external_torque], ready for [`crate::model::Model::evaluate`].
    pub fn external_wrench(&self) -> Wrench {
        Vector6::new(
            self.external_force.x,
            self.external_force.y,
            self.external_force.z,
            self.external_torque.x,
            self.external_torque.y,
            self.external_torque.z,
        )
    }
}

/// The environment for one validated parameter set. Cheap to copy; [`Self::evaluate`] is pure
/// (stateless in t) and allocation free.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvironmentModel {
    parameters: EnvironmentParameters,
    orbit_rate: f64,
    time_origin: f64,
    cos_obliquity: f64,
    sin_obliquity: f64,
    sun_rate: f64,
    orbit_radius: f64,
    earth_half_angle: f64,
    /// m_a/m of reaction mode 1.
    assembly_mass_share: f64,
}

impl EnvironmentModel {
    /// Validate both parameter sets ([`Parameters::validate`], then
    /// [`EnvironmentParameters::validate`], then R_E < R) and precompute the constants.
    pub fn new(
        model: &Parameters,
        environment: &EnvironmentParameters,
    ) -> Result<Self, EnvironmentParameterError> {
        model.validate()?;
        environment.validate()?;
        let orbit_radius = (model.mu / (model.orbit_rate * model.orbit_rate)).cbrt();
        // written so that NaN is refused too
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(environment.earth_radius < orbit_radius) {
            return Err(EnvironmentParameterError::EarthRadiusAboveOrbit {
                earth_radius: environment.earth_radius,
                orbit_radius,
            });
        }
        let assembly_mass = model.concentrator.mass + model.pv.mass;
        Ok(Self {
            parameters: *environment,
            orbit_rate: model.orbit_rate,
            time_origin: model.time_origin,
            cos_obliquity: model.obliquity.cos(),
            sin_obliquity: model.obliquity.sin(),
            sun_rate: if environment.annual_motion {
                SUN_MEAN_MOTION
            } else {
                0.0
            },
            orbit_radius,
            earth_half_angle: (environment.earth_radius / orbit_radius).asin(),
            assembly_mass_share: assembly_mass / (assembly_mass + environment.antenna_mass),
        })
    }

    /// Its parameters.
    pub fn parameters(&self) -> &EnvironmentParameters {
        &self.parameters
    }

    /// R = (μ/ω_E²)^(1/3) (m).
    pub fn orbit_radius(&self) -> f64 {
        self.orbit_radius
    }

    /// m_a/m, the assembly's share of the station mass (reaction mode 1).
    pub fn assembly_mass_share(&self) -> f64 {
        self.assembly_mass_share
    }

    /// λ_s(t) = λ_s0 + n_s (t − t_0), or λ_s0 when frozen (rad, not wrapped).
    pub fn sun_longitude(&self, t: f64) -> f64 {
        self.parameters.sun_longitude_epoch + self.sun_rate * (t - self.time_origin)
    }

    /// ŝ^b(t), the unit vector to the Sun in body coordinates.
    pub fn sun_direction(&self, t: f64) -> Vector3<f64> {
        sun::sun_direction_body(
            self.orbit_rate * (t - self.time_origin),
            self.sun_longitude(t),
            self.cos_obliquity,
            self.sin_obliquity,
        )
    }

    /// Illuminated fraction ν for the Sun direction `sun` (body coordinates) under the
    /// selected shadow model.
    pub fn illuminated_fraction(&self, sun: &Vector3<f64>) -> f64 {
        match self.parameters.shadow_model {
            ShadowModel::Cylindrical => {
                shadow::cylindrical_fraction(sun, self.orbit_radius, self.parameters.earth_radius)
            }
            ShadowModel::Conical => shadow::conical_fraction(
                sun,
                self.orbit_radius,
                self.earth_half_angle,
                SUN_RADIUS,
                ASTRONOMICAL_UNIT,
            ),
        }
    }

    /// Everything at time `t` (s, finite; the FMI layer checks its inputs). No heap
    /// allocation; every output is finite for finite `t`.
    pub fn evaluate(&self, t: f64) -> EnvironmentSample {
        let p = &self.parameters;
        let longitude = self.sun_longitude(t);
        let sun = sun::sun_direction_body(
            self.orbit_rate * (t - self.time_origin),
            longitude,
            self.cos_obliquity,
            self.sin_obliquity,
        );
        let fraction = self.illuminated_fraction(&sun);
        let pressure = fraction * p.solar_pressure;

        let orb = srp::sphere_force(pressure, p.concentrator_area, &p.concentrator_optics, &sun);
        let pv = srp::plate_force(pressure, p.pv_area, &p.pv_optics, &sun, &sun);
        let antenna = srp::plate_force(
            pressure,
            p.antenna_area,
            &p.antenna_optics,
            &Vector3::z(),
            &sun,
        );
        let assembly = orb + pv;
        let torque = Vector3::from(p.pressure_centre).cross(&assembly);
        let external_force = match p.reaction_mode {
            ReactionMode::FreeFlying => assembly - self.assembly_mass_share * (assembly + antenna),
            ReactionMode::AntennaStationKeeping => assembly,
        };
        EnvironmentSample {
            time: t,
            sun_longitude: longitude.rem_euclid(std::f64::consts::TAU),
            sun_direction_b: sun,
            eclipse: fraction < 1.0,
            illuminated_fraction: fraction,
            srp_force_assembly: assembly,
            srp_torque_assembly: torque,
            srp_force_antenna: antenna,
            external_force,
            external_torque: torque,
        }
    }
}
