//! Sweeps: the grid from Python ([`parse_grid`]), the whole sweep on this machine ([`sweep`]),
//! and the entry points of the distributed sweep ([`plan_sweep`], [`sweep_chunk`], [`rank`]).

use std::str::FromStr;

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use omega_cable::analysis::{
    self, GridAxis, LayoutClass, LayoutFigures, LayoutSummary, MarginFigures, SharedTimeline,
    SweepGrid, layout_parameters,
};
use omega_cable::model::parameters::tidy;
use omega_cable::model::{Model, Parameters};

use crate::columns::{ranks, sweep_arrays};
use crate::parameters::{check_time, is_boolish, parse_parameters, type_name};

/// One grid axis from Python: `"A:B:STEP"` or `"A"` (parsed as the command line parses
/// `--phi`), a number, or a sequence of values (degrees).
pub(crate) fn axis_values(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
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
pub(crate) fn parse_grid(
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
pub(crate) fn timeline_layout(base: &Parameters, grid: &SweepGrid) -> Option<usize> {
    (0..grid.len()).find(|&i| Model::new(layout_parameters(base, grid.layout(i))).is_ok())
}

/// Validate a sweep and describe it: `{"phi_deg", "theta_deg", "latitude_deg": value arrays,
/// "layouts": n, "timeline_layout": index or None}`. Nothing is evaluated beyond finding the
/// first layout the model accepts.
#[pyfunction]
#[pyo3(signature = (grid, step_s, days, **kwargs))]
pub(crate) fn plan_sweep<'py>(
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
pub(crate) fn sweep<'py>(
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
pub(crate) fn sweep_chunk<'py>(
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
pub(crate) fn rank<'py>(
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
pub(crate) fn sweep_threads() -> usize {
    rayon::current_num_threads()
}
