//! `omega_cable._native`: the PyO3 bindings behind the `omega_cable` Python package.
//!
//! Thin by design: everything is the Rust core's own code path.
//! - Parameters come from the one parameter table
//!   ([`omega_cable::model::parameters::PARAMETERS`]) in the **config vocabulary** of the command
//!   line (`phi_deg`, `tension_max_n`, `concentrator_inertia_kg_m2`: the unit in the name, angles
//!   in degrees), converted to SI exactly as `omega-cable --config` converts them
//!   ([`EdgeUnit::from_edge`] of the key's unit), checked by [`ParameterSpec::check`] and
//!   [`Parameters::validate`]; messages are [`ParameterError::describe`] in
//!   [`Vocabulary::Config`].
//! - A day run is [`analysis::run_day`] (the `day` command's path); its columns are the day CSV's
//!   ([`csv_header`], values `edge_unit().to_edge(read(record, k))` as the CSV writes them).
//! - A sweep is [`analysis::run_sweep`] (the `sweep` command's path) or, per chunk of grid
//!   indices, [`analysis::evaluate_layout`] on the same [`SharedTimeline`]; its columns are
//!   `sweep.csv`'s (generated from the one column table [`SWEEP_COLUMNS`]), ranks from
//!   [`analysis::ranking`] and [`analysis::robust_ranking`].
//!
//! Columns cross into Python as numpy arrays that own the Rust `Vec` (no copy); the Python layer
//! wraps them into `pyarrow` arrays (no copy for numbers). Every computation runs with the GIL
//! released ([`Python::detach`]).
//!
//! Longer than 800 lines because it is the whole Python boundary in one file: argument
//! conversion and errors, the day and sweep column builders and the chunk/rank entry points of
//! the distributed sweep share private helpers; split it (arguments / columns / entry points)
//! when it grows further.

use std::str::FromStr;

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList, PyString};

use omega_cable::analysis::columns::places;
use omega_cable::analysis::{
    self, Cell, ColumnKind, DAY_S, GridAxis, LAYOUT_CLASSES, LayoutClass, LayoutFigures,
    LayoutSummary, MarginFigures, SWEEP_COLUMNS, SharedTimeline, SweepGrid, SweepRow,
    layout_parameters,
};
use omega_cable::model::parameters::{
    Bound as RangeBound, Exposure, ParameterKind, ParameterSpec, Value, by_config_key, by_fmi_name,
    tidy,
};
use omega_cable::model::record::{OutputKind, csv_order};
use omega_cable::model::units::{EdgeUnit, Unit};
use omega_cable::model::{DayRecord, Model, PARAMETERS, Parameters, Vocabulary};
use omega_cable::report::csv_header;

/// The parameters exposed to Python: those with a config key (the FMU-only `conditionStatus`
/// changes no result of a day run or a sweep).
fn exposed() -> impl Iterator<Item = &'static ParameterSpec> {
    PARAMETERS
        .iter()
        .filter(|s| s.exposure == Exposure::Everywhere)
}

/// Unit of a config key (degrees for angles, SI otherwise).
fn key_unit(spec: &ParameterSpec) -> Option<EdgeUnit> {
    spec.config_unit()
}

fn edge_unit_name(e: EdgeUnit) -> &'static str {
    match e.display {
        Some(d) => d.fmi_name(),
        None => e.unit.fmi_name().unwrap_or(""),
    }
}

/// A value of `spec` at the edge: the key's unit (degrees tidied as `omega-cable config`
/// prints them), choice label, bool.
fn edge_value<'py>(py: Python<'py>, spec: &ParameterSpec, v: Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match (spec.kind, v) {
        (ParameterKind::Real { .. }, Value::Real(x)) => {
            let shown = match key_unit(spec) {
                Some(u) if u.display.is_some() => tidy(u.to_edge(x)),
                _ => x,
            };
            shown.into_pyobject(py)?.into_any()
        }
        (ParameterKind::Choice(c), Value::Integer(code)) => c
            .iter()
            .find(|c| c.code == code)
            .map_or_else(|| code.to_string(), |c| c.label.to_string())
            .into_pyobject(py)?
            .into_any(),
        (_, Value::Boolean(b)) => PyBool::new(py, b).to_owned().into_any(),
        (_, Value::Integer(i)) => i.into_pyobject(py)?.into_any(),
        (_, Value::Real(x)) => x.into_pyobject(py)?.into_any(),
    })
}

/// The parameter table: one dict per parameter (see `omega_cable.Parameter`).
#[pyfunction]
fn parameter_table(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let out = PyList::empty(py);
    for spec in exposed() {
        let d = PyDict::new(py);
        d.set_item("name", spec.config_key)?;
        d.set_item("fmi_name", spec.fmi_name)?;
        d.set_item("symbol", spec.symbol)?;
        d.set_item("size", spec.len())?;
        d.set_item("tunable", spec.tunable)?;
        d.set_item("description", spec.description.replace('@', "xx/yy/zz"))?;
        let defaults: Vec<Bound<'_, PyAny>> = spec
            .defaults
            .iter()
            .map(|v| edge_value(py, spec, *v))
            .collect::<PyResult<_>>()?;
        if spec.len() == 1 {
            d.set_item("default", &defaults[0])?;
        } else {
            d.set_item("default", PyList::new(py, defaults)?)?;
        }
        match spec.kind {
            ParameterKind::Real { unit, range, .. } => {
                let e = key_unit(spec).unwrap_or(EdgeUnit {
                    unit,
                    display: None,
                });
                d.set_item("kind", "real")?;
                d.set_item("unit", edge_unit_name(e))?;
                d.set_item("si_unit", unit.fmi_name().unwrap_or(""))?;
                let shown = |x: f64| {
                    if e.display.is_some() {
                        tidy(e.to_edge(x))
                    } else {
                        x
                    }
                };
                let (min, min_inclusive) = match range.min {
                    RangeBound::Unbounded => (None, true),
                    RangeBound::Closed(a) => (Some(shown(a)), true),
                    RangeBound::Open(a) => (Some(shown(a)), false),
                };
                let (max, max_inclusive) = match range.max {
                    RangeBound::Unbounded => (None, true),
                    RangeBound::Closed(b) => (Some(shown(b)), true),
                    RangeBound::Open(b) => (Some(shown(b)), false),
                };
                d.set_item("min", min)?;
                d.set_item("min_inclusive", min_inclusive)?;
                d.set_item("max", max)?;
                d.set_item("max_inclusive", max_inclusive)?;
                d.set_item("range", range.text(e))?;
                d.set_item("choices", py.None())?;
            }
            ParameterKind::Choice(choices) => {
                let labels: Vec<&str> = choices.iter().map(|c| c.label).collect();
                d.set_item("kind", "choice")?;
                d.set_item("unit", "")?;
                d.set_item("si_unit", "")?;
                d.set_item("min", py.None())?;
                d.set_item("min_inclusive", true)?;
                d.set_item("max", py.None())?;
                d.set_item("max_inclusive", true)?;
                d.set_item(
                    "range",
                    format!(
                        "one of {}",
                        labels
                            .iter()
                            .map(|l| format!("{l:?}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )?;
                d.set_item("choices", labels)?;
            }
            ParameterKind::Flag => {
                d.set_item("kind", "flag")?;
                d.set_item("unit", "")?;
                d.set_item("si_unit", "")?;
                d.set_item("min", py.None())?;
                d.set_item("min_inclusive", true)?;
                d.set_item("max", py.None())?;
                d.set_item("max_inclusive", true)?;
                d.set_item("range", "True or False")?;
                d.set_item("choices", py.None())?;
            }
        }
        out.append(d)?;
    }
    Ok(out)
}

fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into())
}

fn is_boolish(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyBool>() || type_name(v) == "bool" || type_name(v) == "bool_"
}

/// One Real component in the key's unit → SI.
fn real_component(spec: &ParameterSpec, name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let unit = key_unit(spec).map(edge_unit_name).unwrap_or("");
    let wrong = || {
        PyTypeError::new_err(format!(
            "{name}: expected a number ({unit}) but got {} {}",
            type_name(v),
            v.repr().map(|r| r.to_string()).unwrap_or_default()
        ))
    };
    if is_boolish(v) || v.is_instance_of::<PyString>() {
        return Err(wrong());
    }
    let x: f64 = v.extract().map_err(|_| wrong())?;
    Ok(key_unit(spec).map_or(x, |u| u.from_edge(x)))
}

/// The component values of `spec` from a Python value (a number, a sequence of `size` numbers,
/// a choice label, a bool), SI.
fn values_of(spec: &'static ParameterSpec, v: &Bound<'_, PyAny>) -> PyResult<Vec<Value>> {
    let key = spec.config_key;
    match spec.kind {
        ParameterKind::Real { .. } if spec.len() == 1 => {
            Ok(vec![Value::Real(real_component(spec, key, v)?)])
        }
        ParameterKind::Real { .. } => {
            let n = spec.len();
            let wrong = || {
                PyTypeError::new_err(format!(
                    "{key}: expected a sequence of {n} numbers but got {} {}",
                    type_name(v),
                    v.repr().map(|r| r.to_string()).unwrap_or_default()
                ))
            };
            if v.is_instance_of::<PyString>() {
                return Err(wrong());
            }
            let items: Vec<Bound<'_, PyAny>> = v
                .try_iter()
                .map_err(|_| wrong())?
                .collect::<PyResult<_>>()
                .map_err(|_| wrong())?;
            if items.len() != n {
                return Err(PyValueError::new_err(format!(
                    "{key}: expected {n} values but got {}",
                    items.len()
                )));
            }
            items
                .iter()
                .enumerate()
                .map(|(k, x)| {
                    real_component(spec, &spec.config_component_name(k), x).map(Value::Real)
                })
                .collect()
        }
        ParameterKind::Choice(choices) => {
            let labels: Vec<String> = choices.iter().map(|c| format!("{:?}", c.label)).collect();
            let s: String = v
                .cast::<PyString>()
                .map_err(|_| {
                    PyTypeError::new_err(format!(
                        "{key}: expected one of {} (a str) but got {}",
                        labels.join(", "),
                        type_name(v)
                    ))
                })?
                .to_string();
            choices
                .iter()
                .find(|c| c.label == s)
                .map(|c| vec![Value::Integer(c.code)])
                .ok_or_else(|| {
                    PyValueError::new_err(format!(
                        "{key}: expected one of {} but got {s:?}",
                        labels.join(", ")
                    ))
                })
        }
        ParameterKind::Flag => {
            if !is_boolish(v) {
                return Err(PyTypeError::new_err(format!(
                    "{key}: expected True or False but got {}",
                    type_name(v)
                )));
            }
            Ok(vec![Value::Boolean(v.is_truthy()?)])
        }
    }
}

/// A hint for an unknown name: the config key of an FMI name or Rust field (`phi` → `phi_deg`).
fn suggestion(name: &str) -> Option<&'static str> {
    let lower = name.to_ascii_lowercase();
    by_fmi_name(name)
        .or_else(|| PARAMETERS.iter().find(|s| s.fields.contains(&name)))
        .or_else(|| {
            PARAMETERS
                .iter()
                .find(|s| s.config_key.starts_with(&lower) || lower.starts_with(s.config_key))
        })
        .filter(|s| s.exposure == Exposure::Everywhere)
        .map(|s| s.config_key)
}

/// Defaults ← `kwargs` (config vocabulary), each value checked against its table entry, then
/// the whole set ([`Parameters::validate`]). Errors name the argument.
fn parse_parameters(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Parameters> {
    let mut p = Parameters::default();
    if let Some(kwargs) = kwargs {
        for (k, v) in kwargs.iter() {
            let name: String = k
                .extract()
                .map_err(|_| PyTypeError::new_err("parameter names must be str"))?;
            let spec = by_config_key(&name)
                .filter(|s| s.exposure == Exposure::Everywhere)
                .ok_or_else(|| {
                    let hint = suggestion(&name)
                        .map(|s| format!(" (did you mean {s:?}?)"))
                        .unwrap_or_default();
                    PyTypeError::new_err(format!(
                        "unexpected parameter {name:?}{hint}: omega_cable.parameters() lists the names (units in the name, angles in degrees)"
                    ))
                })?;
            for (i, value) in values_of(spec, &v)?.into_iter().enumerate() {
                spec.check(i, value)
                    .map_err(|e| PyValueError::new_err(e.describe(Vocabulary::Config)))?;
                spec.set(&mut p, i, value);
            }
        }
    }
    p.validate()
        .map_err(|e| PyValueError::new_err(e.describe(Vocabulary::Config)))?;
    Ok(p)
}

/// The checks of the command line's `--step` / `--days`, named as the Python arguments.
fn check_time(step_s: f64, days: f64) -> PyResult<()> {
    if !(step_s.is_finite() && step_s > 0.0) {
        return Err(PyValueError::new_err(format!(
            "step_s: expected a time step > 0 s but was {step_s}"
        )));
    }
    if !(days.is_finite() && days > 0.0) {
        return Err(PyValueError::new_err(format!(
            "days: expected a duration > 0 days but was {days}"
        )));
    }
    if days * DAY_S / step_s > 1e7 {
        return Err(PyValueError::new_err(format!(
            "step_s: expected at most 1e7 steps per run but {step_s} s over {days} days has more"
        )));
    }
    Ok(())
}

/// Validate parameters without running anything; returns them in SI as `{fmi_name[k]: value}`
/// (what an FMU importer sets: `concentratorInertia[1]`, radians).
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn fmi_start_values<'py>(
    py: Python<'py>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let p = parse_parameters(kwargs)?;
    let out = PyDict::new(py);
    for spec in PARAMETERS.iter() {
        for k in 0..spec.len() {
            let name = spec.fmi_component_name(k);
            match spec.get(&p, k) {
                Value::Real(x) => out.set_item(name, x)?,
                Value::Integer(i) => out.set_item(name, i)?,
                Value::Boolean(b) => out.set_item(name, b)?,
            }
        }
    }
    Ok(out)
}

/// Per-column metadata: unit at the edge, SI unit, FMI name, description.
fn meta<'py>(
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
fn day<'py>(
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

use omega_cable::analysis::run_day;

// ---------------------------------------------------------------------------------------------
// Sweeps
// ---------------------------------------------------------------------------------------------

/// The ranking classes, by code (the `class` column is a dictionary of their labels).
/// The labels of [`LAYOUT_CLASSES`] (codes 0…3) as `sweep.csv` / `sweep.json` write them.
#[pyfunction]
fn class_labels() -> Vec<&'static str> {
    LAYOUT_CLASSES.iter().map(|c| c.label()).collect()
}

/// The columns of `sweep.csv` ([`SWEEP_COLUMNS`]): `(name, kind, description)`, kind one of
/// `count`, `real`, `flag`, `class`, `text`.
#[pyfunction]
fn sweep_columns() -> Vec<(&'static str, &'static str, &'static str)> {
    SWEEP_COLUMNS
        .iter()
        .map(|c| {
            let kind = match c.kind {
                ColumnKind::Count => "count",
                ColumnKind::Real => "real",
                ColumnKind::Flag => "flag",
                ColumnKind::Class => "class",
                ColumnKind::Text => "text",
            };
            (c.name, kind, c.description)
        })
        .collect()
}

/// The unit of a column named `…_<suffix>` (`phi_deg` → deg, `max_residual_N` → N): the unit
/// whose CSV suffix ends the name, longest suffix first. `(edge, SI)` FMI unit names.
#[pyfunction]
fn column_unit(name: &str) -> Option<(String, String)> {
    let mut best: Option<(usize, EdgeUnit)> = None;
    for unit in Unit::ALL {
        let mut candidates = vec![EdgeUnit {
            unit,
            display: None,
        }];
        candidates.extend(unit.display_units().iter().map(|d| EdgeUnit {
            unit,
            display: Some(*d),
        }));
        for e in candidates {
            let suffix = e.suffix();
            if !suffix.is_empty()
                && name.ends_with(&format!("_{suffix}"))
                && best.is_none_or(|(n, _)| suffix.len() > n)
            {
                best = Some((suffix.len(), e));
            }
        }
    }
    best.map(|(_, e)| {
        (
            edge_unit_name(e).to_string(),
            e.unit.fmi_name().unwrap_or("").to_string(),
        )
    })
}

/// One grid axis from Python: `"A:B:STEP"` or `"A"` (parsed as the command line parses
/// `--phi`), a number, or a sequence of values (degrees).
fn axis_values(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let values = if let Ok(s) = v.cast::<PyString>() {
        GridAxis::from_str(&s.to_string())
            .map_err(|e| PyValueError::new_err(format!("grid[{name:?}]: {e}")))?
            .values()
    } else if is_boolish(v) {
        return Err(PyTypeError::new_err(format!(
            "grid[{name:?}]: expected \"A:B:STEP\", a number or a sequence of numbers (deg) but got {}",
            type_name(v)
        )));
    } else if let Ok(x) = v.extract::<f64>() {
        vec![x]
    } else {
        let wrong = || {
            PyTypeError::new_err(format!(
                "grid[{name:?}]: expected \"A:B:STEP\", a number or a sequence of numbers (deg) but got {}",
                type_name(v)
            ))
        };
        let items: Vec<Bound<'_, PyAny>> = v
            .try_iter()
            .map_err(|_| wrong())?
            .collect::<PyResult<_>>()
            .map_err(|_| wrong())?;
        items
            .iter()
            .map(|x| {
                if is_boolish(x) || x.is_instance_of::<PyString>() {
                    Err(wrong())
                } else {
                    x.extract::<f64>().map_err(|_| wrong())
                }
            })
            .collect::<PyResult<Vec<f64>>>()?
    };
    if values.is_empty() {
        return Err(PyValueError::new_err(format!(
            "grid[{name:?}]: the axis is empty (no layout to evaluate)"
        )));
    }
    if let Some(x) = values.iter().find(|x| !x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "grid[{name:?}]: expected finite values (deg) but got {x}"
        )));
    }
    Ok(values)
}

/// The sweep grid from a Python mapping `{"phi_deg": …, "theta_deg": …, "latitude_deg": …}`;
/// a missing axis is the single value of the parameters (as `omega-cable sweep` does for λ).
fn parse_grid(
    grid: &Bound<'_, PyAny>,
    kwargs: Option<&Bound<'_, PyDict>>,
    base: &Parameters,
) -> PyResult<SweepGrid> {
    const AXES: [&str; 3] = ["phi_deg", "theta_deg", "latitude_deg"];
    let mapping = grid.cast::<pyo3::types::PyMapping>().map_err(|_| {
        PyTypeError::new_err(format!(
            "grid: expected a mapping such as {{\"phi_deg\": \"1:89:1\", \"theta_deg\": \"1:89:1\"}} but got {}",
            type_name(grid)
        ))
    })?;
    for key in mapping.keys()?.iter() {
        let k: String = key.extract().unwrap_or_else(|_| type_name(&key));
        if !AXES.contains(&k.as_str()) {
            return Err(PyValueError::new_err(format!(
                "grid: unknown axis {k:?} (expected phi_deg, theta_deg, latitude_deg)"
            )));
        }
    }
    let mut axes: Vec<Vec<f64>> = Vec::new();
    for (name, si) in AXES.iter().zip([base.phi, base.theta, base.latitude]) {
        let given = kwargs
            .map(|k| k.contains(name))
            .transpose()?
            .unwrap_or(false);
        if mapping.contains(name)? {
            if given {
                return Err(PyTypeError::new_err(format!(
                    "{name} given both in the grid and as a keyword argument"
                )));
            }
            axes.push(axis_values(name, &mapping.get_item(name)?)?);
        } else {
            axes.push(GridAxis::single(tidy(si.to_degrees())).values());
        }
    }
    let [phi_deg, theta_deg, latitude_deg]: [Vec<f64>; 3] =
        axes.try_into().map_err(|_| PyValueError::new_err("grid"))?;
    phi_deg
        .len()
        .checked_mul(theta_deg.len())
        .and_then(|n| n.checked_mul(latitude_deg.len()))
        .ok_or_else(|| PyValueError::new_err("grid: too many layouts"))?;
    Ok(SweepGrid {
        phi_deg,
        theta_deg,
        latitude_deg,
    })
}

/// The grid index of the first layout the model accepts ([`analysis::run_sweep`] builds the
/// shared timeline from it), if any.
fn timeline_layout(base: &Parameters, grid: &SweepGrid) -> Option<usize> {
    (0..grid.len()).find(|&i| Model::new(layout_parameters(base, grid.layout(i))).is_ok())
}

/// Places (1 = best) of each layout in the ranking in force and in the robust ranking.
type Places<'a> = (&'a [Option<usize>], &'a [Option<usize>]);

/// The columns of [`SWEEP_COLUMNS`] for `layouts`, with their places in the two rankings when
/// known: `{"columns": {name: numpy array (u64, f64, bool, class code u8) or, for text, a list
/// of str/None}, "missing": {name: bool array} for the columns with an empty cell, "rows": n}`.
/// Empty cells hold 0 / NaN / false in the value array.
fn sweep_arrays<'py>(
    py: Python<'py>,
    layouts: &[LayoutSummary],
    ranks: Option<Places<'_>>,
) -> PyResult<Bound<'py, PyDict>> {
    let n = layouts.len();
    let rows: Vec<SweepRow<'_>> = layouts
        .iter()
        .enumerate()
        .map(|(i, layout)| SweepRow {
            layout,
            rank: ranks.and_then(|r| r.0[i]),
            robust_rank: ranks.and_then(|r| r.1[i]),
        })
        .collect();
    let columns = PyDict::new(py);
    let missing = PyDict::new(py);
    for c in &SWEEP_COLUMNS {
        let cells: Vec<Cell<'_>> = rows.iter().map(|r| (c.cell)(r)).collect();
        let empty: Vec<bool> = cells.iter().map(|x| *x == Cell::Empty).collect();
        match c.kind {
            ColumnKind::Count => columns.set_item(
                c.name,
                PyArray1::from_vec(
                    py,
                    cells
                        .iter()
                        .map(|x| match x {
                            Cell::Count(v) => *v,
                            _ => 0,
                        })
                        .collect(),
                ),
            )?,
            ColumnKind::Real => columns.set_item(
                c.name,
                PyArray1::from_vec(
                    py,
                    cells
                        .iter()
                        .map(|x| match x {
                            Cell::Real(v) => *v,
                            _ => f64::NAN,
                        })
                        .collect(),
                ),
            )?,
            ColumnKind::Flag => columns.set_item(
                c.name,
                PyArray1::from_vec(
                    py,
                    cells
                        .iter()
                        .map(|x| matches!(x, Cell::Flag(true)))
                        .collect(),
                ),
            )?,
            ColumnKind::Class => columns.set_item(
                c.name,
                PyArray1::from_vec(
                    py,
                    cells
                        .iter()
                        .map(|x| match x {
                            Cell::Class(k) => k.code(),
                            _ => LayoutClass::Rejected.code(),
                        })
                        .collect(),
                ),
            )?,
            ColumnKind::Text => columns.set_item(
                c.name,
                cells
                    .iter()
                    .map(|x| match x {
                        Cell::Text(t) => Some(t.to_string()),
                        _ => None,
                    })
                    .collect::<Vec<_>>(),
            )?,
        }
        if c.kind != ColumnKind::Text && empty.iter().any(|&e| e) {
            missing.set_item(c.name, PyArray1::from_vec(py, empty))?;
        }
    }
    let d = PyDict::new(py);
    d.set_item("columns", columns)?;
    d.set_item("missing", missing)?;
    d.set_item("rows", n)?;
    Ok(d)
}

/// Places (1 = best) of every layout in [`analysis::ranking`] and
/// [`analysis::robust_ranking`].
fn ranks(layouts: &[LayoutSummary]) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
    (
        places(&analysis::ranking(layouts), layouts.len()),
        places(&analysis::robust_ranking(layouts), layouts.len()),
    )
}

/// Validate a sweep and describe it: `{"phi_deg", "theta_deg", "latitude_deg": value arrays,
/// "layouts": n, "timeline_layout": index or None}`. Nothing is evaluated beyond finding the
/// first layout the model accepts.
#[pyfunction]
#[pyo3(signature = (grid, step_s, days, **kwargs))]
fn plan_sweep<'py>(
    py: Python<'py>,
    grid: &Bound<'py, PyAny>,
    step_s: f64,
    days: f64,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    check_time(step_s, days)?;
    let base = parse_parameters(kwargs)?;
    let grid = parse_grid(grid, kwargs, &base)?;
    let d = PyDict::new(py);
    d.set_item("layouts", grid.len())?;
    let g = grid.clone();
    let first = py.detach(move || timeline_layout(&base, &g));
    d.set_item("timeline_layout", first)?;
    d.set_item("phi_deg", PyArray1::from_vec(py, grid.phi_deg))?;
    d.set_item("theta_deg", PyArray1::from_vec(py, grid.theta_deg))?;
    d.set_item("latitude_deg", PyArray1::from_vec(py, grid.latitude_deg))?;
    Ok(d)
}

/// The whole sweep on this machine ([`analysis::run_sweep`], rayon, all cores), ranked.
#[pyfunction]
#[pyo3(signature = (grid, step_s, days, **kwargs))]
fn sweep<'py>(
    py: Python<'py>,
    grid: &Bound<'py, PyAny>,
    step_s: f64,
    days: f64,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    check_time(step_s, days)?;
    let base = parse_parameters(kwargs)?;
    let grid = parse_grid(grid, kwargs, &base)?;
    if grid.is_empty() {
        return Err(PyValueError::new_err("grid: no layout to evaluate"));
    }
    let (layouts, (rank, robust_rank)) = py.detach(move || {
        let layouts = analysis::run_sweep(&base, &grid, step_s, days, &|| {});
        let rank = ranks(&layouts);
        (layouts, rank)
    });
    sweep_arrays(py, &layouts, Some((&rank, &robust_rank)))
}

/// Layouts `start..stop` of the grid given by its axis values, single-threaded (one chunk of a
/// distributed sweep): [`analysis::evaluate_layout`] on the [`SharedTimeline`] built from layout
/// `timeline_layout` — exactly what [`analysis::run_sweep`] computes for these layouts. No rank
/// column (the rank needs every layout: [`rank`]).
#[pyfunction]
#[pyo3(signature = (phi_deg, theta_deg, latitude_deg, timeline_layout, start, stop, step_s, days, **kwargs))]
#[allow(clippy::too_many_arguments)]
fn sweep_chunk<'py>(
    py: Python<'py>,
    phi_deg: Vec<f64>,
    theta_deg: Vec<f64>,
    latitude_deg: Vec<f64>,
    timeline_layout: Option<usize>,
    start: usize,
    stop: usize,
    step_s: f64,
    days: f64,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    check_time(step_s, days)?;
    let base = parse_parameters(kwargs)?;
    let grid = SweepGrid {
        phi_deg,
        theta_deg,
        latitude_deg,
    };
    if start > stop || stop > grid.len() {
        return Err(PyValueError::new_err(format!(
            "chunk {start}..{stop} outside the grid of {} layouts",
            grid.len()
        )));
    }
    let layouts = py.detach(move || -> Result<Vec<LayoutSummary>, String> {
        let timeline = match timeline_layout {
            Some(i) => {
                let model = Model::new(layout_parameters(&base, grid.layout(i)))
                    .map_err(|e| format!("timeline layout {i}: {e}"))?;
                SharedTimeline::new(&model, step_s, days)
            }
            None => SharedTimeline::empty(),
        };
        Ok((start..stop)
            .map(|i| analysis::evaluate_layout(&timeline, &base, i, grid.layout(i)))
            .collect())
    });
    sweep_arrays(py, &layouts.map_err(PyValueError::new_err)?, None)
}

/// Places (1 = best) of every layout in the two rankings of the command line
/// ([`analysis::ranking`], [`analysis::robust_ranking`]), on layouts rebuilt from the only
/// columns they read: class code, Eq. 33, Eq. 30 and the worst capacity margin — the
/// continuous-time one, `continuous_min_capacity_margin_N`, which the robust ranking uses (NaN: no
/// margins). Returns `{"rank": u64 array, "robust_rank": u64 array, "robust_rank_missing": bool
/// array}`.
#[pyfunction]
fn rank<'py>(
    py: Python<'py>,
    class: PyReadonlyArray1<'py, u8>,
    reserved_cable_length_m: PyReadonlyArray1<'py, f64>,
    max_tension_step_n: PyReadonlyArray1<'py, f64>,
    min_capacity_margin_n: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let class = class.as_slice()?.to_vec();
    let length = reserved_cable_length_m.as_slice()?.to_vec();
    let step = max_tension_step_n.as_slice()?.to_vec();
    let margin = min_capacity_margin_n.as_slice()?.to_vec();
    let n = class.len();
    if length.len() != n || step.len() != n || margin.len() != n {
        return Err(PyValueError::new_err("rank: columns of different lengths"));
    }
    let classes = class
        .iter()
        .map(|&c| {
            LayoutClass::from_code(c)
                .ok_or_else(|| PyValueError::new_err(format!("rank: unknown class code {c}")))
        })
        .collect::<PyResult<Vec<_>>>()?;
    let (rank, robust) = py.detach(move || {
        let layouts: Vec<LayoutSummary> = (0..n)
            .map(|i| {
                let c = classes[i];
                LayoutSummary {
                    index: i,
                    phi_deg: 0.0,
                    theta_deg: 0.0,
                    latitude_deg: 0.0,
                    class: c,
                    figures: (c != LayoutClass::Rejected).then_some(LayoutFigures {
                        steps: 0,
                        infeasible_steps: 0,
                        feasible: false,
                        max_residual_n: 0.0,
                        max_tension_step_n: step[i],
                        max_tension_second_difference_n: 0.0,
                        continuous: false,
                        reserved_cable_length_m: length[i],
                        min_tension_n: 0.0,
                        max_tension_n: 0.0,
                        margins: (!margin[i].is_nan()).then_some(MarginFigures {
                            min_capacity_margin_n: margin[i],
                            min_solar_pressure_margin_n: 0.0,
                            min_axis_margin_positive_n: [0.0; 3],
                            min_axis_margin_negative_n: [0.0; 3],
                            margin_errors: 0,
                            continuous: None,
                        }),
                    }),
                    rejected: None,
                }
            })
            .collect();
        let has_margins: Vec<bool> = layouts
            .iter()
            .map(|l| l.figures.and_then(|f| f.margins).is_some())
            .collect();
        let (rank, robust) = ranks(&layouts);
        let robust: Vec<Option<usize>> = robust
            .into_iter()
            .zip(has_margins)
            .map(|(r, m)| r.filter(|_| m))
            .collect();
        (rank, robust)
    });
    let d = PyDict::new(py);
    let count = |v: &[Option<usize>]| {
        v.iter()
            .map(|r| r.map_or(0, |x| x as u64))
            .collect::<Vec<_>>()
    };
    d.set_item("rank", PyArray1::from_vec(py, count(&rank)))?;
    d.set_item("robust_rank", PyArray1::from_vec(py, count(&robust)))?;
    d.set_item(
        "robust_rank_missing",
        PyArray1::from_vec(py, robust.iter().map(|r| r.is_none()).collect::<Vec<_>>()),
    )?;
    Ok(d)
}

/// Threads of the pool that `sweep` runs on (rayon's global pool; `RAYON_NUM_THREADS`).
#[pyfunction]
fn sweep_threads() -> usize {
    rayon::current_num_threads()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(parameter_table, m)?)?;
    m.add_function(wrap_pyfunction!(fmi_start_values, m)?)?;
    m.add_function(wrap_pyfunction!(day, m)?)?;
    m.add_function(wrap_pyfunction!(class_labels, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_columns, m)?)?;
    m.add_function(wrap_pyfunction!(column_unit, m)?)?;
    m.add_function(wrap_pyfunction!(plan_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_chunk, m)?)?;
    m.add_function(wrap_pyfunction!(rank, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_threads, m)?)?;
    Ok(())
}
