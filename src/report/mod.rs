//! Formats for what the analyses produce: CSV, JSON-ready records, tables, plots, heat maps.
//!
//! Shared by the `omega-cable` CLI, the main-job example that runs the day through the FMU, and
//! the tests. Everything in here is an *edge* of the crate: records are SI, but figures, CSV
//! columns and plots use the paper's display units (°, °/h, °/h², m/h), always named in the
//! field or column (`_deg`, `_deg_per_h`, `_m_per_h`, …). Nothing here computes a result: day
//! runs, figures, sweeps and rankings come from [`crate::analysis`].
//!
//! - [`write_csv`] / [`csv_header`]: a day as CSV ([`DayRecord`] per row).
//! - [`DayFigures::table`]: the SPEC §8 figures of a run next to the paper's and SPEC's values
//!   (from `reference/spec8.toml`); [`reference_markdown_table`]: those values as the table of
//!   docs/figures.md.
//! - [`plot_day`]: PNGs reproducing the paper's Figs. 7–11; [`plot_heat_map`]: one criterion
//!   over a (φ, θ) grid.
//! - [`sweep`]: a finished sweep as `sweep.csv`, heat maps and the printed summary.

pub mod compare;
mod continuous;
mod csv_out;
mod figures;
mod plot;
pub mod sweep;

pub use sweep::{
    SOLAR_PRESSURE_MODE2_N, describe_layout, describe_tension_max_needs, sweep_heat_maps,
    sweep_summary, write_sweep_csv,
};

pub use continuous::{DipProfile, continuous_summary, plot_dip};
pub use csv_out::{csv_header, write_csv};
pub use figures::{FigureRow, reference_markdown_table};
pub use plot::{HeatCell, plot_day, plot_heat_map, plot_strategy_tensions, plot_system_tensions};

/// Re-exported for the callers of [`DayFigures::table`] (defined in this module).
pub use crate::analysis::DayFigures;
pub use crate::model::record::DayRecord;

/// The display-unit factors (°, °/h, °/h², m/h), shared with the analysis that measures in them.
pub(crate) use crate::analysis::figures::{ACC_DEG_PER_H2, DEG, M_PER_H, RATE_DEG_PER_H};
