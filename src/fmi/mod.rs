//! FMI 2.0 co-simulation interface through our own C ABI. Translates between C and
//! [`crate::model`]; dependencies point fmi → model only.
//!
//! - [`variables`]: the variable table, single source of truth for value references, the XML
//!   and get/set dispatch.
//! - [`model_description`]: `modelDescription.xml` and the GUID generated from the table.
//! - [`state`]: the state machine and the one table of allowed calls.
//! - [`instance`]: instance data (what an FMU state captures) and co-simulation semantics.
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::todo,
    clippy::unimplemented
)]

pub mod instance;
pub mod model_description;
pub mod state;
pub mod variables;
