//! Disturbance margins at one instant (SPEC §11, issue 10 item 4): the capacity margin of the
//! required wrench and the directional margins along the disturbances a designer asks about —
//! the solar-radiation pressure of the paper's fixed Sun and a constant force along each body
//! axis. A thin layer over [`super::capacity`] (which computes the zonotope and the margins).
//!
//! # Sign convention: margins are named by the *external* force they carry
//!
//! A disturbance force `f_ext = σ e` (|e| = 1, body frame) acting on the concentrator + PV is
//! an external wrench (SPEC §5, the FMU's `externalForce` input): the cables must then supply
//! `W − σ (e, 0)`. The **margin along e** is the largest σ ≥ 0 such that every
//! `W − σ' (e, 0)`, 0 ≤ σ' ≤ σ, is available, i.e. the zonotope's directional margin
//! ([`WrenchZonotope::margins`]) along `d = −e`. (SPEC §11 writes `W + σ (d, 0)` and says "use
//! d = −ŝ^b for the Sun-driven disturbance": read literally, that is an external force *toward*
//! the Sun. Solar pressure pushes *away* from the Sun, e = −ŝ^b, so the cables must supply
//! `+σ ŝ^b` more: d = +ŝ^b. Tested against the allocator with the force applied as an input.)
//!
//! - [`DisturbanceMargins::capacity`]: `s` of SPEC §11 (N, scaled wrench norm `(F, T/R_1)`):
//!   inside the available set the radius of the largest ball of extra wrenches — of any
//!   direction — the cables still carry; negative outside.
//! - [`DisturbanceMargins::solar_pressure`]: the margin along `e = −ŝ^b`, away from the Sun of
//!   the paper's case (SPEC §2, §10: λ_s = 90°, ŝ^b = (sC, −S, cC), the PV normal): the
//!   largest additional Sun-following SRP force the cables carry at this instant.
//! - [`DisturbanceMargins::axis_plus`], [`DisturbanceMargins::axis_minus`]: the margins along
//!   `e = +X_b, +Y_b, +Z_b` and `−X_b, −Y_b, −Z_b`.
//!
//! When `W` itself is not available every directional margin is 0 (and the capacity margin is
//! negative). All values are finite; bad input is a typed [`CapacityError`].
//!
//! # Carried all day (exact on the sampled instants)
//!
//! For a fixed direction e, the set of σ ≥ 0 with `W(t) − σ e ∈ Z(t)` is the interval
//! `[0, σ(t)]` whenever `W(t) ∈ Z(t)` (Z(t) is convex and closed, so it contains the segment
//! from `W(t)` to `W(t) − σ(t) e`), and empty otherwise. A *constant* force σ e is therefore
//! carried at every instant iff `σ ≤ min_t σ(t)` (and `W(t)` is available at every instant):
//! the running minimum of the directional margin **is** the largest constant disturbance
//! carried all day — no bisection needed, and bisection on the allocator's feasibility finds
//! the same number (tested, exact and Clarabel allocators). This is exact for the instants
//! evaluated; between samples the true minimum can be lower (near the singular instants of
//! the paper's layout it is 0).

use nalgebra::Vector3;

use super::capacity::{CapacityError, WrenchNorm, WrenchZonotope};
use super::kinematics::StructureMatrix;
use super::{CABLE_COUNT, Wrench};

/// Number of directional margins: solar pressure, then ±X_b, ±Y_b, ±Z_b.
pub const DIRECTIONS: usize = 7;

/// The margins of one instant (N). See the module documentation.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct DisturbanceMargins {
    /// SPEC §11 capacity margin `s` (N, scaled wrench norm; negative when W is not available).
    pub capacity: f64,
    /// Largest additional external force along −ŝ^b (away from the paper's Sun) carried (N).
    pub solar_pressure: f64,
    /// Largest additional external force along +X_b, +Y_b, +Z_b carried (N).
    pub axis_plus: [f64; 3],
    /// Largest additional external force along −X_b, −Y_b, −Z_b carried (N).
    pub axis_minus: [f64; 3],
}

impl DisturbanceMargins {
    /// Every margin NaN: the "no derivative" marker of a tangent record
    /// ([`super::tangent`]); never an output value.
    pub const NOT_PROVIDED: Self = Self {
        capacity: f64::NAN,
        solar_pressure: f64::NAN,
        axis_plus: [f64::NAN; 3],
        axis_minus: [f64::NAN; 3],
    };
    /// The seven directional margins in [`DIRECTIONS`] order (SRP, +X, −X, +Y, −Y, +Z, −Z).
    pub fn directional(&self) -> [f64; DIRECTIONS] {
        [
            self.solar_pressure,
            self.axis_plus[0],
            self.axis_minus[0],
            self.axis_plus[1],
            self.axis_minus[1],
            self.axis_plus[2],
            self.axis_minus[2],
        ]
    }

    /// Component-wise minimum.
    pub fn min(&self, other: &Self) -> Self {
        let m = |a: [f64; 3], b: [f64; 3]| std::array::from_fn(|k| a[k].min(b[k]));
        Self {
            capacity: self.capacity.min(other.capacity),
            solar_pressure: self.solar_pressure.min(other.solar_pressure),
            axis_plus: m(self.axis_plus, other.axis_plus),
            axis_minus: m(self.axis_minus, other.axis_minus),
        }
    }
}

/// The external-force directions e (body frame) of [`DisturbanceMargins::directional`] for the
/// Sun direction `sun` (ŝ^b, unit vector to the Sun): −ŝ, +X, −X, +Y, −Y, +Z, −Z.
pub fn disturbance_directions(sun: &Vector3<f64>) -> [Vector3<f64>; DIRECTIONS] {
    [
        -sun,
        Vector3::x(),
        -Vector3::x(),
        Vector3::y(),
        -Vector3::y(),
        Vector3::z(),
        -Vector3::z(),
    ]
}

/// The margins of the required wrench `wrench` for the structure matrix `structure`, tension
/// bounds `[min, max]` (N), torque length `length` (m, SPEC §11: R_1) and the Sun direction
/// `sun` (ŝ^b). One zonotope, one walk over its facets for all eight numbers; no heap
/// allocation.
pub fn disturbance_margins(
    structure: &StructureMatrix,
    wrench: &Wrench,
    min: f64,
    max: f64,
    length: f64,
    sun: &Vector3<f64>,
) -> Result<DisturbanceMargins, CapacityError> {
    let z = WrenchZonotope::<CABLE_COUNT>::new(structure, min, max, WrenchNorm::new(length)?)?;
    // The cables must supply −e more for an external force along e: ray direction d = −e.
    let d = disturbance_directions(sun).map(|e| -e);
    let (margin, dir) = z.margins(wrench, &d)?;
    let s: [f64; DIRECTIONS] = std::array::from_fn(|k| dir[k].sigma);
    Ok(DisturbanceMargins {
        capacity: margin.value,
        solar_pressure: s[0],
        axis_plus: [s[1], s[3], s[5]],
        axis_minus: [s[2], s[4], s[6]],
    })
}
