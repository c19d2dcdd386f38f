//! `omega_cable._native`: the PyO3 bindings behind the `omega_cable` Python package.
//!
//! Thin by design: everything is the Rust core's own code path.
//! - Parameters come from the one parameter table
//!   ([`omega_cable::model::parameters::PARAMETERS`]) in the **config vocabulary** of the command
//!   line (`phi_deg`, `tension_max_n`, `concentrator_inertia_kg_m2`: the unit in the name, angles
//!   in degrees), converted to SI exactly as `omega-cable --config` converts them
//!   ([`EdgeUnit::from_edge`](omega_cable::model::units::EdgeUnit::from_edge) of the key's unit), checked by [`ParameterSpec::check`](omega_cable::model::parameters::ParameterSpec::check) and
//!   [`Parameters::validate`](omega_cable::model::Parameters::validate); messages are `ParameterError::describe` in
//!   [`Vocabulary::Config`](omega_cable::model::Vocabulary::Config).
//! - A day run is [`analysis::run_day`](omega_cable::analysis::run_day) (the `day` command's path); its columns are the day CSV's
//!   ([`csv_header`](omega_cable::report::csv_header), values `edge_unit().to_edge(read(record, k))` as the CSV writes them).
//! - A sweep is [`analysis::run_sweep`](omega_cable::analysis::run_sweep) (the `sweep` command's path) or, per chunk of grid
//!   indices, [`analysis::evaluate_layout`](omega_cable::analysis::evaluate_layout) on the same [`SharedTimeline`](omega_cable::analysis::SharedTimeline); its columns are
//!   `sweep.csv`'s (generated from the one column table [`SWEEP_COLUMNS`](omega_cable::analysis::SWEEP_COLUMNS)), ranks from
//!   [`analysis::ranking`](omega_cable::analysis::ranking) and [`analysis::robust_ranking`](omega_cable::analysis::robust_ranking).
//!
//! Columns cross into Python as numpy arrays that own the Rust `Vec` (no copy); the Python layer
//! wraps them into `pyarrow` arrays (no copy for numbers). Every computation runs with the GIL
//! released ([`Python::detach`]).
//!
//! Modules: [`parameters`] (arguments and their conversion), [`day`], [`columns`] (the sweep's
//! table) and [`sweep`] (grid and entry points of the local and the distributed sweep).

use pyo3::prelude::*;

mod columns;
mod day;
mod parameters;
mod sweep;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(parameters::parameter_table, m)?)?;
    m.add_function(wrap_pyfunction!(parameters::fmi_start_values, m)?)?;
    m.add_function(wrap_pyfunction!(day::day, m)?)?;
    m.add_function(wrap_pyfunction!(columns::class_labels, m)?)?;
    m.add_function(wrap_pyfunction!(columns::sweep_columns, m)?)?;
    m.add_function(wrap_pyfunction!(columns::column_unit, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::plan_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_chunk, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::rank, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_threads, m)?)?;
    Ok(())
}
