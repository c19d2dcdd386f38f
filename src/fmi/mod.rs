//! FMI 2.0 co-simulation interface through our own C ABI. Translates between C and
//! [`crate::model`]; dependencies point fmi → model only.
//!
//! CONTRACT (skeleton): the FMI owner implements. Public Rust items used by `fmu-build`:
//! [`model_description::render`] and [`model_description::guid`].
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::todo,
    clippy::unimplemented
)]

pub mod model_description;
