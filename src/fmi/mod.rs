//! FMI 2.0 co-simulation interface through our own C ABI. Translates between C and
//! [`crate::model`]; dependencies point fmi → model only.
//!
//! - [`variables`]: the variable table, single source of truth for value references, the XML
//!   and get/set dispatch.
//! - [`model_description`]: `modelDescription.xml` and the GUID generated from the table.
//! - [`state`]: the state machine and the one table of allowed calls.
//! - [`instance`]: instance data (what an FMU state captures) and co-simulation semantics.
//! - [`abi`]: the exported `fmi2*` functions and the one guard every call goes through.
//! - [`fmu_state`]: FMU state snapshots and their versioned, checksummed serialization.
//! - [`logging`]: the logger callback, categories and message escaping.
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::todo,
    clippy::unimplemented
)]

pub mod abi;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model_description;
pub mod state;
pub mod variables;
