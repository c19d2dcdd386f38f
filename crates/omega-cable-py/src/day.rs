//! One day run ([`day`]): the day CSV's columns as numpy arrays with their metadata.

use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use omega_cable::analysis::run_day;
use omega_cable::model::record::{OutputKind, csv_order};
use omega_cable::model::{DayRecord, Model, Vocabulary};
use omega_cable::report::csv_header;

use crate::parameters::{check_time, edge_unit_name, parse_parameters};

/// Per-column metadata: unit at the edge, SI unit, FMI name, description.
pub(crate) fn meta<'py>(
    py: Python<'py>,
    unit: &str,
    si_unit: &str,
    fmi_name: &str,
    description: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("unit", unit)?;
    d.set_item("si_unit", si_unit)?;
    d.set_item("fmi_name", fmi_name)?;
    d.set_item("description", description)?;
    Ok(d)
}

enum Column {
    Real(Vec<f64>),
    Boolean(Vec<bool>),
}

/// One day: `(names, arrays, metadata)` in the day CSV's column order.
#[pyfunction]
#[pyo3(signature = (step_s, days, **kwargs))]
pub(crate) fn day<'py>(
    py: Python<'py>,
    step_s: f64,
    days: f64,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<(Vec<String>, Bound<'py, PyList>, Bound<'py, PyList>)> {
    check_time(step_s, days)?;
    let p = parse_parameters(kwargs)?;
    let mut model =
        Model::new(p).map_err(|e| PyValueError::new_err(e.describe(Vocabulary::Config)))?;
    let components: Vec<_> = csv_order().collect();
    let columns: Vec<Column> = py.detach(move || {
        let mut records: Vec<DayRecord> = Vec::new();
        run_day(&mut model, step_s, days, |r| records.push(r));
        let mut cols = Vec::with_capacity(components.len() + 1);
        cols.push(Column::Real(records.iter().map(|r| r.time).collect()));
        for c in &components {
            cols.push(match c.spec.kind {
                OutputKind::Boolean => Column::Boolean(
                    records
                        .iter()
                        .map(|r| c.spec.read(r, c.index) != 0.0)
                        .collect(),
                ),
                OutputKind::Real => {
                    let e = c.spec.edge_unit();
                    Column::Real(
                        records
                            .iter()
                            .map(|r| e.to_edge(c.spec.read(r, c.index)))
                            .collect(),
                    )
                }
            });
        }
        cols
    });
    let names = csv_header();
    let arrays = PyList::empty(py);
    for col in columns {
        match col {
            Column::Real(v) => arrays.append(PyArray1::from_vec(py, v))?,
            Column::Boolean(v) => arrays.append(PyArray1::from_vec(py, v))?,
        }
    }
    let metas = PyList::empty(py);
    metas.append(meta(
        py,
        "s",
        "s",
        "time",
        "Time of the communication point",
    )?)?;
    for c in csv_order() {
        let (unit, si) = match c.spec.kind {
            OutputKind::Boolean => ("", ""),
            OutputKind::Real => (
                edge_unit_name(c.spec.edge_unit()),
                c.spec.unit.fmi_name().unwrap_or(""),
            ),
        };
        metas.append(meta(
            py,
            unit,
            si,
            &c.spec.fmi_component_name(c.index),
            &c.spec.component_description(c.index),
        )?)?;
    }
    Ok((names, arrays, metas))
}
