//! Pure physics of the SSPS-OMEGA cable mechanism (no FFI, no `unsafe`).
//!
//! All quantities are SI (m, s, rad, kg, N, N·m). Frames and conventions are those of SPEC §1:
//! direction-cosine matrices are passive (`v^a = A^(ab) v^b`), b is the body/orbit frame
//! (= antenna frame 3), 1 the concentrator, 2 the PV array.
//!
//! | module | paper | what |
//! |---|---|---|
//! | [`attitude`] | Sec. 3, Eqs. 1–16 | `A^(1b)(t)`, `A^(2b)(t)`, Euler angles and their derivatives |
//! | [`geometry`] | Sec. 4.3, Fig. 6 | attachment points of the eight cables from φ, θ, λ |
//! | [`kinematics`] | Sec. 4.1, Eqs. 17–23, 26 | lengths, unit vectors, structure matrix `J_b`, `L̇` |
//! | [`dynamics`] | Sec. 4.2, Eqs. 24–26 | the wrench the cables must supply |
//! | [`tension`] | Eqs. 27–29 | tension distribution (exact 2-D QP, Clarabel reference) |
//! | [`criteria`] | Sec. 4.3, Eqs. 30–33 | force continuity and cable lightweight monitors |
//! | [`scenario`] | — | [`Model`]: everything at time t for one [`Parameters`] set |

pub mod attitude;
pub mod criteria;
pub mod dynamics;
pub mod geometry;
pub mod kinematics;
pub mod parameters;
pub mod scenario;
pub mod tension;

pub use parameters::{AllocatorKind, GravityModel, ParameterError, Parameters, RigidBody};
pub use scenario::{Model, Sample};

/// Number of cables of the OMEGA layout (four up, four down).
pub const CABLE_COUNT: usize = 8;

/// A wrench `[F; T]` in body coordinates, torque about O_b (SPEC §5).
pub type Wrench = nalgebra::Vector6<f64>;
