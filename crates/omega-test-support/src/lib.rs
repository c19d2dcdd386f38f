//! Shared support of omega-cable's tests and benchmarks (a dev-dependency only, never part of
//! the FMU): seeded random cable problems, an independent KKT check and exact-vs-Clarabel
//! comparison ([`tension_support`]), and brute-force references for the capacity margin
//! ([`capacity_support`]). A crate of its own so tests and benches share it without `#[path]`.

pub mod capacity_support;
pub mod tension_support;
