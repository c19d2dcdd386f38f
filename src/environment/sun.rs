//! Sun direction in body coordinates (SPEC §1, §2, §10).

/// ŝ^b(Φ, λ_s) of SPEC §10, declared with the attitude it rotates by
/// ([`crate::model::attitude::sun_direction_body`]; dependencies point environment → model).
pub use crate::model::attitude::sun_direction_body;
