//! Parameters in the config vocabulary: the table Python sees ([`parameter_table`]), the
//! conversion of keyword arguments to SI [`Parameters`] ([`parse_parameters`]: one checked
//! value per table entry, then the whole set), the time arguments ([`check_time`]) and the FMI
//! start values of a parameter set ([`fmi_start_values`]).

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList, PyString};

use omega_cable::analysis::DAY_S;
use omega_cable::model::parameters::{
    Bound as RangeBound, Exposure, ParameterKind, ParameterSpec, Value, by_config_key, by_fmi_name,
    tidy,
};
use omega_cable::model::units::EdgeUnit;
use omega_cable::model::{PARAMETERS, Parameters, Vocabulary};

/// The parameters exposed to Python: those with a config key (the FMU-only `conditionStatus`
/// changes no result of a day run or a sweep).
pub(crate) fn exposed() -> impl Iterator<Item = &'static ParameterSpec> {
    PARAMETERS
        .iter()
        .filter(|s| s.exposure == Exposure::Everywhere)
}

/// Unit of a config key (degrees for angles, SI otherwise).
pub(crate) fn key_unit(spec: &ParameterSpec) -> Option<EdgeUnit> {
    spec.config_unit()
}

pub(crate) fn edge_unit_name(e: EdgeUnit) -> &'static str {
    match e.display {
        Some(d) => d.fmi_name(),
        None => e.unit.fmi_name().unwrap_or(""),
    }
}

/// A value of `spec` at the edge: the key's unit (degrees tidied as `omega-cable config`
/// prints them), choice label, bool.
pub(crate) fn edge_value<'py>(
    py: Python<'py>,
    spec: &ParameterSpec,
    v: Value,
) -> PyResult<Bound<'py, PyAny>> {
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
pub(crate) fn parameter_table(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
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

pub(crate) fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into())
}

pub(crate) fn is_boolish(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyBool>() || type_name(v) == "bool" || type_name(v) == "bool_"
}

/// One Real component in the key's unit → SI.
pub(crate) fn real_component(
    spec: &ParameterSpec,
    name: &str,
    v: &Bound<'_, PyAny>,
) -> PyResult<f64> {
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
pub(crate) fn values_of(
    spec: &'static ParameterSpec,
    v: &Bound<'_, PyAny>,
) -> PyResult<Vec<Value>> {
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
pub(crate) fn suggestion(name: &str) -> Option<&'static str> {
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
pub(crate) fn parse_parameters(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Parameters> {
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
pub(crate) fn check_time(step_s: f64, days: f64) -> PyResult<()> {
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
pub(crate) fn fmi_start_values<'py>(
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
