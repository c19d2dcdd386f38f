//! CSV of a day run: one row per record, columns from the output table
//! ([`crate::model::OUTPUTS`]), units in the column names (display units: °, °/h, °/h², m/h).

use std::path::Path;

use super::DayRecord;
use crate::model::record::{OutputKind, csv_order};

/// The CSV header: `time_s`, then every output component in table order, named by its
/// [`crate::model::OutputSpec::csv_component_column`] (`concentrator_alpha_deg`,
/// `cable3_tension_N`, `feasible`, …).
pub fn csv_header() -> Vec<String> {
    std::iter::once("time_s".to_string())
        .chain(csv_order().map(|c| c.spec.csv_component_column(c.index)))
        .collect()
}

/// The values of one record in [`csv_header`] order (display units; booleans as
/// `true`/`false`; numbers in Rust's shortest round-trip form).
fn csv_row(r: &DayRecord) -> Vec<String> {
    std::iter::once(r.time.to_string())
        .chain(csv_order().map(|c| {
            let x = c.spec.read(r, c.index);
            match c.spec.kind {
                OutputKind::Boolean => (x != 0.0).to_string(),
                OutputKind::Real => c.spec.edge_unit().to_edge(x).to_string(),
            }
        }))
        .collect()
}

/// Write the records as CSV (header from [`csv_header`]).
pub fn write_csv(path: &Path, records: &[DayRecord]) -> std::io::Result<()> {
    let mut w = csv::Writer::from_path(path).map_err(csv_to_io)?;
    w.write_record(csv_header()).map_err(csv_to_io)?;
    for r in records {
        w.write_record(csv_row(r)).map_err(csv_to_io)?;
    }
    w.flush()
}

fn csv_to_io(e: csv::Error) -> std::io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(io) => io,
        other => std::io::Error::other(format!("{other:?}")),
    }
}
