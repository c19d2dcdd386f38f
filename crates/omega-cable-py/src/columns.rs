//! The sweep's table: `sweep.csv`'s columns ([`SWEEP_COLUMNS`]) and ranking classes as Python
//! sees them, a column's unit from its name, and the column arrays of evaluated layouts
//! ([`sweep_arrays`]) with their places in the two rankings ([`ranks`]).

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use omega_cable::analysis::columns::places;
use omega_cable::analysis::{
    self, Cell, ColumnKind, LAYOUT_CLASSES, LayoutClass, LayoutSummary, SWEEP_COLUMNS, SweepRow,
};
use omega_cable::model::units::{EdgeUnit, Unit};

use crate::parameters::edge_unit_name;

/// The ranking classes, by code (the `class` column is a dictionary of their labels).
/// The labels of [`LAYOUT_CLASSES`] (codes 0…3) as `sweep.csv` / `sweep.json` write them.
#[pyfunction]
pub(crate) fn class_labels() -> Vec<&'static str> {
    LAYOUT_CLASSES.iter().map(|c| c.label()).collect()
}

/// The columns of `sweep.csv` ([`SWEEP_COLUMNS`]): `(name, kind, description)`, kind one of
/// `count`, `real`, `flag`, `class`, `text`.
#[pyfunction]
pub(crate) fn sweep_columns() -> Vec<(&'static str, &'static str, &'static str)> {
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
pub(crate) fn column_unit(name: &str) -> Option<(String, String)> {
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

/// Places (1 = best) of each layout in the ranking in force and in the robust ranking.
pub(crate) type Places<'a> = (&'a [Option<usize>], &'a [Option<usize>]);

/// The columns of [`SWEEP_COLUMNS`] for `layouts`, with their places in the two rankings when
/// known: `{"columns": {name: numpy array (u64, f64, bool, class code u8) or, for text, a list
/// of str/None}, "missing": {name: bool array} for the columns with an empty cell, "rows": n}`.
/// Empty cells hold 0 / NaN / false in the value array.
pub(crate) fn sweep_arrays<'py>(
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
pub(crate) fn ranks(layouts: &[LayoutSummary]) -> (Vec<Option<usize>>, Vec<Option<usize>>) {
    (
        places(&analysis::ranking(layouts), layouts.len()),
        places(&analysis::robust_ranking(layouts), layouts.len()),
    )
}
