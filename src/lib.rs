//! # omega-cable — the SSPS-OMEGA parallel cable mechanism
//!
//! Reference open implementation of the eight-cable mechanism that ties the spherical
//! concentrator (frame 1) and the PV array (frame 2) of the OMEGA space solar power station to
//! its Earth-pointing transmitting antenna (body frame b). Conventions and corrected equations:
//! `SPEC.md` (shared with the paper); equation numbers in doc comments are the paper's.
//!
//! Layering (dependencies point down only):
//! - [`model`] — pure physics: attitude, cable geometry and kinematics, required wrench,
//!   tension distribution, design criteria. No FFI, no `unsafe`.
//! - [`analysis`] — day runs, the figures measured on them, design sweeps, ranking and Pareto
//!   front, the SPEC §8 reference figures (`reference/spec8.toml`); runs the model's own
//!   pipeline, never re-implements it (uses `model`).
//! - [`report`] — formats only: CSV, the figure table, plots, heat maps, the sweep summary
//!   (uses `analysis` and `model`).
//! - [`fmi`] — the FMI 2.0 co-simulation C ABI; only translates between C and [`model`].
//! - [`cli`] — the `omega-cable` command line (uses `model`, `analysis` and `report`).
//!
//! `analysis` and `report` sit behind the feature `report` (enabled by the default feature `cli`, which adds
//! `cli`); the main job (`paper-day`) uses `report` only; the FMU is built without either
//! (`fmu-build` passes `--no-default-features`), so the shared library links only the
//! physics and FMI dependencies.
#![deny(unsafe_op_in_unsafe_fn)]

#[forbid(unsafe_code)]
pub mod model;

#[forbid(unsafe_code)]
pub mod environment;

#[cfg(feature = "report")]
#[forbid(unsafe_code)]
pub mod analysis;

#[cfg(feature = "report")]
#[forbid(unsafe_code)]
pub mod report;

pub mod fmi;

#[cfg(feature = "cli")]
#[forbid(unsafe_code)]
pub mod cli;
