//! Records of a simulated day, the SPEC §8 figure table, CSV, plots and design sweeps.
//!
//! Shared by the `omega-cable` CLI, the main-job example that runs the day through the FMU, and
//! the tests. Everything in here is an *edge* of the crate: records are SI, but figures, CSV
//! columns and plots use the paper's display units (°, °/h, °/h², m/h), always named in the
//! field or column (`_deg`, `_deg_per_h`, `_m_per_h`, …).
//!
//! - [`DayRecord`]: one communication point of a day run ([`DayRecord::from_sample`]).
//! - [`DayFigures`]: every SPEC §8 figure measured on a run, [`DayFigures::table`] prints them
//!   next to the paper's and SPEC's values.
//! - [`write_csv`] / [`csv_header`]: the day as CSV.
//! - [`plot_day`]: PNGs reproducing the paper's Figs. 7–11.
//! - [`sweep`]: evaluation and ranking of layouts over (φ, θ, λ) grids, heat maps.

mod csv_out;
mod figures;
mod plot;
pub mod sweep;

pub use csv_out::{csv_header, write_csv};
pub use figures::{DayFigures, FigureRow};
pub use plot::{HeatCell, plot_day, plot_heat_map};

pub use crate::model::record::DayRecord;

/// Degrees per radian.
pub(crate) const DEG: f64 = 180.0 / std::f64::consts::PI;
/// rad/s → °/h.
pub(crate) const RATE_DEG_PER_H: f64 = DEG * 3600.0;
/// rad/s² → °/h².
pub(crate) const ACC_DEG_PER_H2: f64 = DEG * 3600.0 * 3600.0;
/// m/s → m/h.
pub(crate) const M_PER_H: f64 = 3600.0;
