//! Shared support of omega-cable's tests and benchmarks (a dev-dependency only, never part of
//! the FMU): seeded random cable problems, an independent KKT check and exact-vs-Clarabel
//! comparison ([`tension_support`]), and brute-force references for the capacity margin
//! ([`capacity_support`]), the counting allocator of the no-allocation tests
//! ([`alloc_count`]) and the benches' timing loop ([`timing`]). A crate of its own so tests and benches depend on it through cargo.

pub mod alloc_count;
pub mod capacity_support;
pub mod tension_support;
pub mod timing;
