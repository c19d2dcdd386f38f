//! Pure physics of the SSPS-OMEGA cable mechanism (no FFI, no `unsafe`).
//!
//! # Conventions (SPEC §1–§5)
//! - **Units**: SI throughout (m, s, rad, kg, N, N·m). Degrees appear only at the edges
//!   (FMI display units, CLI flags and CSV columns named `_deg`).
//! - **Frames**: E Earth equatorial inertial; S ecliptic ("heliocentric") axes; b body/orbit
//!   frame = antenna frame 3 (X_b along the orbital velocity, Z_b to Earth's centre,
//!   Y_b = Z_b × X_b); 1 concentrator; 2 PV array. Every vector a model function returns is in
//!   **body (b) coordinates** unless its doc says otherwise; moments are about O_b.
//! - **DCMs are passive**: `v^a = A^(ab) v^b`, the rows of `A^(ab)` are the axes of a written
//!   in b, `A^(ba) = A^(ab)ᵀ`.
//! - **Time**: t in s, t = 0 when X_b and X_1 lie on the equinox line; orbit rate ω_E
//!   (default 2π/86400 rad/s = 15°/h), obliquity ε (default 23°26′); the Sun's motion over
//!   the day is neglected (Φ = ω_E t).
//! - **Euler angles**: concentrator x-y-z `A^(1b) = R_z(γ1) R_y(β1) R_x(α1)`; PV z-x-y
//!   `A^(2b) = R_y(γ2) R_x(β2) R_z(α2)` with γ2 unwrapped (0 → 2π per day, growing on
//!   multi-day runs). Their "rates"/"accelerations" are the exact first/second time
//!   derivatives of the angles (SPEC §2); the true relative angular velocities are separate.
//! - **Cables**: index j = 1…8 of the paper is array index j − 1; 1–4 up, 5–8 down (point
//!   reflections of 1–4). Unit vectors point from the concentrator point to the antenna point;
//!   `J_b F` is the cable wrench on the concentrator; `L̇ = −J_bᵀ q̇`.
//! - **Wrench**: W = [F; T] − W_ext is what the cables must supply (SPEC §5); under the default
//!   uniform gravity W ≡ 0 and the tensions are pure internal-force redistribution.
//! - **Winches** (SPEC §12, [`winch`]): cable j's winch pays out the unstretched length
//!   L0_j = L_j / ((1 + F_j/EA)(1 + α_T (T_j − T_ref))); its power P_j = −F_j L̇_j is positive
//!   when it reels in against the tension. Temperatures T_j are inputs in K, one per cable.
//! - **Parameters and outputs are declared once**: [`parameters::PARAMETERS`] (name, unit,
//!   range, default, …) and [`record::OUTPUTS`] (name, CSV column, unit, …); validation, the
//!   FMU's variables, the config keys, the CSV and the documentation tables follow from them.
//!   Parameter errors name the parameter in the caller's vocabulary
//!   ([`ParameterError::describe`]).
//!
//! | module | paper | what |
//! |---|---|---|
//! | [`attitude`] | Sec. 3, Eqs. 1–16 | [`AttitudeModel`]: `A^(1b)(t)`, `A^(2b)(t)`, Euler angles and exact derivatives, relative rates |
//! | [`geometry`] | Sec. 4.3, Fig. 6 | [`CableGeometry`]: attachment points of the eight cables from φ, θ, λ, R_1, R_B |
//! | [`kinematics`] | Sec. 4.1, Eqs. 17–23, 26 | [`CableState`]: lengths, unit vectors, structure matrix `J_b`, `L̇` |
//! | [`dynamics`] | Sec. 4.2, Eqs. 24–26 | [`WrenchModel`]: the wrench the cables must supply |
//! | [`tension`] | Eqs. 27–29 | tension distribution (exact 2-D QP, Clarabel reference) |
//! | [`capacity`] | SPEC §11 | [`capacity::WrenchZonotope`]: capacity margin and directional margins of the available wrench set |
//! | [`interval`] | SPEC §11 | [`interval::IntervalMinimum`]: continuous-time minimum of the capacity margin over each communication interval, warning passes |
//! | [`margins`] | SPEC §11 | [`DisturbanceMargins`]: capacity margin, Sun-following SRP and body-axis margins, named by the external force they carry |
//! | [`criteria`] | Sec. 4.3, Eqs. 30–33 | [`CriteriaMonitor`]: force continuity and cable lightweight |
//! | [`pipeline`] | Secs. 3–4 | the one evaluation pipeline: [`Mechanism`] (steps 1–5 at time t: attitude → kinematics → wrench → allocation → criteria), [`Model`] (a parameter set + its mechanism), [`time_grid`] |
//! | [`parameters`] | Table 1, SPEC §9 | [`Parameters`] and the one parameter table [`PARAMETERS`] |
//! | [`record`] | SPEC §9 | [`DayRecord`] and the one output table [`OUTPUTS`] |
//! | [`inputs`] | SPEC §9, §12 | the one input table [`INPUTS`] (external wrench, cable temperatures) and [`Inputs`] |
//! | [`winch`] | SPEC §12 | winch commands and power: unstretched length L0_j and its rate, winch power P_j = −F_j L̇_j |
//! | [`units`] | — | SI units and the display units of the edges |

pub mod attitude;
pub mod capacity;
pub mod choice;
pub mod criteria;
pub mod dynamics;
pub mod geometry;
pub mod inputs;
pub mod interval;
pub mod kinematics;
pub mod margins;
pub mod parameters;
pub mod pipeline;
pub mod record;
pub mod sample;
pub mod table;
pub mod tangent;
pub mod tension;
pub mod units;
pub mod winch;

pub use attitude::{Attitude, AttitudeModel, EulerMotion};
pub use criteria::CriteriaMonitor;
pub use dynamics::WrenchModel;
pub use geometry::CableGeometry;
pub use inputs::{INPUT_COUNT, Inputs};
pub use kinematics::{CableState, StructureMatrix};
pub use margins::{DisturbanceMargins, disturbance_margins};
pub use parameters::{
    AllocatorKind, GravityModel, PARAMETERS, ParameterError, ParameterSpec, Parameters, RigidBody,
    Vocabulary,
};
pub use pipeline::{Mechanics, Mechanism, Model, Sample, SharedMechanics, TimeGrid, time_grid};
pub use record::{DayRecord, INPUTS, OUTPUTS, OutputSpec};

/// Number of cables of the OMEGA layout (four up, four down).
pub const CABLE_COUNT: usize = 8;

/// A wrench `[F; T]` in body coordinates, torque about O_b (SPEC §5).
pub type Wrench = nalgebra::Vector6<f64>;
