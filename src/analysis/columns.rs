//! The columns of a sweep table — **the one declaration of each per-layout column**. The
//! command line's `sweep.csv` ([`crate::report::write_sweep_csv`]) and the Python package's
//! sweep tables (`crates/omega-cable-py`, numpy/Arrow columns) are both generated from
//! [`SWEEP_COLUMNS`]; adding a figure to [`LayoutFigures`] and one entry here puts it in both.
//!
//! A column's name carries its unit suffix the way the day CSV does (`_N`, `_m`, `_deg`;
//! flags and counts have none). Missing values ([`Cell::Empty`]) are the figures of a rejected
//! layout, the margins of a sweep run without them, and the ranks of a partial (distributed)
//! sweep before the merge.

use super::continuous::ContinuousFigures;
use super::ranking::robust_score;
use super::sweep::{LayoutClass, LayoutFigures, LayoutSummary, MarginFigures};

/// Every class in the order of its code ([`LayoutClass::code`]).
pub const LAYOUT_CLASSES: [LayoutClass; 4] = [
    LayoutClass::MeetsEq32,
    LayoutClass::Feasible,
    LayoutClass::Infeasible,
    LayoutClass::Rejected,
];

impl LayoutClass {
    /// Position in [`LAYOUT_CLASSES`] (the code of the Python package's dictionary column).
    pub fn code(self) -> u8 {
        match self {
            LayoutClass::MeetsEq32 => 0,
            LayoutClass::Feasible => 1,
            LayoutClass::Infeasible => 2,
            LayoutClass::Rejected => 3,
        }
    }
    /// The class of `code`, if any.
    pub fn from_code(code: u8) -> Option<Self> {
        LAYOUT_CLASSES.get(usize::from(code)).copied()
    }
    /// The label written in `sweep.csv` and `sweep.json` (serde's name).
    pub fn label(self) -> &'static str {
        match self {
            LayoutClass::MeetsEq32 => "meets_eq32",
            LayoutClass::Feasible => "feasible",
            LayoutClass::Infeasible => "infeasible",
            LayoutClass::Rejected => "rejected",
        }
    }
}

/// The value type of a column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// Unsigned integer (indices, counts, ranks).
    Count,
    /// Real number in the unit of the name's suffix.
    Real,
    /// Boolean.
    Flag,
    /// The layout class ([`LAYOUT_CLASSES`]).
    Class,
    /// Free text.
    Text,
}

/// One cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell<'a> {
    Count(u64),
    Real(f64),
    Flag(bool),
    Class(LayoutClass),
    Text(&'a str),
    /// No value (see the module doc).
    Empty,
}

/// One layout with its place in the two rankings of its sweep (1 = best), if known.
#[derive(Debug, Clone, Copy)]
pub struct SweepRow<'a> {
    pub layout: &'a LayoutSummary,
    /// Place in the ranking in force ([`crate::analysis::SweepReport::ranking`]).
    pub rank: Option<usize>,
    /// Place in the robust ranking ([`crate::analysis::robust_ranking`]).
    pub robust_rank: Option<usize>,
}

/// One column of a sweep table.
#[derive(Debug, Clone, Copy)]
pub struct SweepColumn {
    /// Column name, with its unit suffix.
    pub name: &'static str,
    pub kind: ColumnKind,
    pub description: &'static str,
    /// The cell of a row.
    pub cell: for<'a> fn(&SweepRow<'a>) -> Cell<'a>,
}

impl SweepColumn {
    /// True for the columns that need the whole sweep (the ranks).
    pub fn is_rank(&self) -> bool {
        self.name == "rank" || self.name == "robust_rank"
    }
}

fn figure(row: &SweepRow<'_>, pick: fn(&LayoutFigures) -> Cell<'static>) -> Cell<'static> {
    row.layout.figures.as_ref().map_or(Cell::Empty, pick)
}

fn margin(row: &SweepRow<'_>, pick: fn(&MarginFigures) -> f64) -> Cell<'static> {
    row.layout
        .figures
        .and_then(|f| f.margins)
        .map_or(Cell::Empty, |m| Cell::Real(pick(&m)))
}

fn continuous(row: &SweepRow<'_>, pick: fn(&ContinuousFigures) -> f64) -> Cell<'static> {
    row.layout
        .figures
        .and_then(|f| f.margins)
        .and_then(|m| m.continuous)
        .map_or(Cell::Empty, |c| Cell::Real(pick(&c)))
}

fn count(n: usize) -> Cell<'static> {
    Cell::Count(n as u64)
}

fn rank(r: Option<usize>) -> Cell<'static> {
    r.map_or(Cell::Empty, count)
}

/// Every column of a sweep table, in order.
#[rustfmt::skip]
pub static SWEEP_COLUMNS: [SweepColumn; 31] = [
    SweepColumn { name: "index", kind: ColumnKind::Count, description: "grid index (phi-major, then theta, then latitude)",
        cell: |r| count(r.layout.index) },
    SweepColumn { name: "phi_deg", kind: ColumnKind::Real, description: "attachment angle phi",
        cell: |r| Cell::Real(r.layout.phi_deg) },
    SweepColumn { name: "theta_deg", kind: ColumnKind::Real, description: "attachment angle theta",
        cell: |r| Cell::Real(r.layout.theta_deg) },
    SweepColumn { name: "latitude_deg", kind: ColumnKind::Real, description: "anchor latitude lambda",
        cell: |r| Cell::Real(r.layout.latitude_deg) },
    SweepColumn { name: "rank", kind: ColumnKind::Count, description: "1 = best in the ranking in force (default: meets Eq. 32, then feasible, infeasible, rejected; lightest first)",
        cell: |r| rank(r.rank) },
    SweepColumn { name: "class", kind: ColumnKind::Class, description: "meets_eq32, feasible (all day), infeasible (at some step) or rejected",
        cell: |r| Cell::Class(r.layout.class) },
    SweepColumn { name: "steps", kind: ColumnKind::Count, description: "instants evaluated",
        cell: |r| figure(r, |f| count(f.steps)) },
    SweepColumn { name: "infeasible_steps", kind: ColumnKind::Count, description: "instants without a tension within the bounds",
        cell: |r| figure(r, |f| count(f.infeasible_steps)) },
    SweepColumn { name: "feasible", kind: ColumnKind::Flag, description: "feasible at every instant",
        cell: |r| figure(r, |f| Cell::Flag(f.feasible)) },
    SweepColumn { name: "max_residual_N", kind: ColumnKind::Real, description: "largest equality residual |J_b F - W|",
        cell: |r| figure(r, |f| Cell::Real(f.max_residual_n)) },
    SweepColumn { name: "max_tension_step_N", kind: ColumnKind::Real, description: "Eq. 30: max |F_j(t+dt) - F_j(t)|",
        cell: |r| figure(r, |f| Cell::Real(f.max_tension_step_n)) },
    SweepColumn { name: "max_tension_second_difference_N", kind: ColumnKind::Real, description: "Eq. 31: max |F_j(t+dt) - 2F_j(t) + F_j(t-dt)|",
        cell: |r| figure(r, |f| Cell::Real(f.max_tension_second_difference_n)) },
    SweepColumn { name: "meets_eq32", kind: ColumnKind::Flag, description: "Eq. 32 holds (delta1, delta2)",
        cell: |r| figure(r, |f| Cell::Flag(f.continuous)) },
    SweepColumn { name: "reserved_cable_length_m", kind: ColumnKind::Real, description: "Eq. 33: sum_j max_t L_j",
        cell: |r| figure(r, |f| Cell::Real(f.reserved_cable_length_m)) },
    SweepColumn { name: "min_tension_N", kind: ColumnKind::Real, description: "smallest tension of the day",
        cell: |r| figure(r, |f| Cell::Real(f.min_tension_n)) },
    SweepColumn { name: "max_tension_N", kind: ColumnKind::Real, description: "largest tension of the day",
        cell: |r| figure(r, |f| Cell::Real(f.max_tension_n)) },
    SweepColumn { name: "min_capacity_margin_N", kind: ColumnKind::Real, description: "SPEC 11: worst capacity margin of the day (negative: infeasible)",
        cell: |r| margin(r, |m| m.min_capacity_margin_n) },
    SweepColumn { name: "min_solar_pressure_margin_N", kind: ColumnKind::Real, description: "largest constant force along -s (Sun-following SRP) carried at every instant",
        cell: |r| margin(r, |m| m.min_solar_pressure_margin_n) },
    SweepColumn { name: "min_axis_margin_positive_x_N", kind: ColumnKind::Real, description: "largest constant force along +X_b carried at every instant",
        cell: |r| margin(r, |m| m.min_axis_margin_positive_n[0]) },
    SweepColumn { name: "min_axis_margin_positive_y_N", kind: ColumnKind::Real, description: "largest constant force along +Y_b carried at every instant",
        cell: |r| margin(r, |m| m.min_axis_margin_positive_n[1]) },
    SweepColumn { name: "min_axis_margin_positive_z_N", kind: ColumnKind::Real, description: "largest constant force along +Z_b carried at every instant",
        cell: |r| margin(r, |m| m.min_axis_margin_positive_n[2]) },
    SweepColumn { name: "min_axis_margin_negative_x_N", kind: ColumnKind::Real, description: "largest constant force along -X_b carried at every instant",
        cell: |r| margin(r, |m| m.min_axis_margin_negative_n[0]) },
    SweepColumn { name: "min_axis_margin_negative_y_N", kind: ColumnKind::Real, description: "largest constant force along -Y_b carried at every instant",
        cell: |r| margin(r, |m| m.min_axis_margin_negative_n[1]) },
    SweepColumn { name: "min_axis_margin_negative_z_N", kind: ColumnKind::Real, description: "largest constant force along -Z_b carried at every instant",
        cell: |r| margin(r, |m| m.min_axis_margin_negative_n[2]) },
    SweepColumn { name: "continuous_min_capacity_margin_N", kind: ColumnKind::Real, description: "worst capacity margin located between the samples (Brent to 1 ms; the robust ranking uses it)",
        cell: |r| continuous(r, |c| c.min_capacity_margin_n) },
    SweepColumn { name: "continuous_min_capacity_margin_time_s", kind: ColumnKind::Real, description: "instant of the continuous worst capacity margin",
        cell: |r| continuous(r, |c| c.min_capacity_margin_time_s) },
    SweepColumn { name: "continuous_min_solar_pressure_margin_N", kind: ColumnKind::Real, description: "largest constant Sun-following force carried at every instant, between the samples too",
        cell: |r| continuous(r, |c| c.min_solar_pressure_margin_n) },
    SweepColumn { name: "singular_passes", kind: ColumnKind::Count, description: "instants of the day where the scaled J_b loses rank (sigma_min/sigma_max < 1e-6)",
        cell: |r| r.layout.figures.and_then(|f| f.margins).and_then(|m| m.continuous).map_or(Cell::Empty, |c| count(c.singular_passes)) },
    SweepColumn { name: "robust_score_N_per_m", kind: ColumnKind::Real, description: "robust score: worst capacity margin per metre of reserved cable (--rank robust)",
        cell: |r| robust_score(r.layout).map_or(Cell::Empty, Cell::Real) },
    SweepColumn { name: "robust_rank", kind: ColumnKind::Count, description: "1 = best by the robust score",
        cell: |r| if r.layout.figures.and_then(|f| f.margins).is_some() { rank(r.robust_rank) } else { Cell::Empty } },
    SweepColumn { name: "rejected", kind: ColumnKind::Text, description: "why the model rejected the layout (empty if evaluated)",
        cell: |r| r.layout.rejected.as_deref().map_or(Cell::Empty, Cell::Text) },
];

/// Place (1 = best) of every layout in `order` (indices best first), by layout position.
pub fn places(order: &[usize], len: usize) -> Vec<Option<usize>> {
    let mut place = vec![None; len];
    for (r, &i) in order.iter().enumerate() {
        if let Some(p) = place.get_mut(i) {
            *p = Some(r + 1);
        }
    }
    place
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_codes_round_trip_and_labels_are_serdes() {
        for (i, c) in LAYOUT_CLASSES.iter().enumerate() {
            assert_eq!(usize::from(c.code()), i);
            assert_eq!(LayoutClass::from_code(c.code()), Some(*c));
            assert_eq!(
                serde_json::to_value(c).unwrap(),
                serde_json::Value::String(c.label().to_string())
            );
        }
        assert_eq!(LayoutClass::from_code(4), None);
    }

    #[test]
    fn column_names_are_unique_and_every_margin_figure_has_a_column() {
        let mut names: Vec<_> = SWEEP_COLUMNS.iter().map(|c| c.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), SWEEP_COLUMNS.len());
        // A layout whose every figure is distinct: each Real column reads a different value.
        let m = MarginFigures {
            min_capacity_margin_n: 1.0,
            min_solar_pressure_margin_n: 2.0,
            min_axis_margin_positive_n: [3.0, 4.0, 5.0],
            min_axis_margin_negative_n: [6.0, 7.0, 8.0],
            margin_errors: 0,
            continuous: Some(ContinuousFigures {
                min_capacity_margin_n: 0.5,
                min_capacity_margin_time_s: 100.0,
                min_solar_pressure_margin_n: 1.5,
                singular_passes: 4,
                evaluations: 0,
            }),
        };
        let f = LayoutFigures {
            steps: 10,
            infeasible_steps: 0,
            feasible: true,
            max_residual_n: 9.0,
            max_tension_step_n: 10.0,
            max_tension_second_difference_n: 11.0,
            continuous: false,
            reserved_cable_length_m: 12.5,
            min_tension_n: 13.0,
            max_tension_n: 14.0,
            margins: Some(m),
        };
        let layout = LayoutSummary {
            index: 0,
            phi_deg: 15.0,
            theta_deg: 16.0,
            latitude_deg: 17.0,
            class: LayoutClass::Feasible,
            figures: Some(f),
            rejected: None,
        };
        let row = SweepRow {
            layout: &layout,
            rank: Some(1),
            robust_rank: Some(2),
        };
        let mut reals: Vec<f64> = SWEEP_COLUMNS
            .iter()
            .filter_map(|c| match (c.cell)(&row) {
                Cell::Real(x) => Some(x),
                _ => None,
            })
            .collect();
        let n = reals.len();
        reals.sort_by(f64::total_cmp);
        reals.dedup();
        assert_eq!(reals.len(), n, "two Real columns read the same figure");
        assert_eq!(
            n,
            SWEEP_COLUMNS
                .iter()
                .filter(|c| c.kind == ColumnKind::Real)
                .count()
        );
        // Kinds match cells.
        for c in &SWEEP_COLUMNS {
            let ok = matches!(
                ((c.cell)(&row), c.kind),
                (Cell::Count(_), ColumnKind::Count)
                    | (Cell::Real(_), ColumnKind::Real)
                    | (Cell::Flag(_), ColumnKind::Flag)
                    | (Cell::Class(_), ColumnKind::Class)
                    | (Cell::Text(_) | Cell::Empty, ColumnKind::Text)
            );
            assert!(ok, "{}: cell kind", c.name);
        }
        // A rejected layout has only its angles, class, rank and reason.
        let rejected = LayoutSummary {
            class: LayoutClass::Rejected,
            figures: None,
            rejected: Some("phi".into()),
            ..layout
        };
        let row = SweepRow {
            layout: &rejected,
            rank: Some(3),
            robust_rank: Some(3),
        };
        let filled: Vec<_> = SWEEP_COLUMNS
            .iter()
            .filter(|c| (c.cell)(&row) != Cell::Empty)
            .map(|c| c.name)
            .collect();
        assert_eq!(
            filled,
            [
                "index",
                "phi_deg",
                "theta_deg",
                "latitude_deg",
                "rank",
                "class",
                "rejected"
            ]
        );
    }

    #[test]
    fn places_invert_an_order() {
        assert_eq!(places(&[2, 0, 1], 3), [Some(2), Some(3), Some(1)]);
        assert_eq!(places(&[1], 2), [None, Some(1)]);
    }
}
