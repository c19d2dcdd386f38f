//! CSV of a day run: one row per record, units in the column names.

use std::path::Path;

use super::{ACC_DEG_PER_H2, DEG, DayRecord, M_PER_H, RATE_DEG_PER_H};
use crate::model::CABLE_COUNT;

const BODIES: [&str; 2] = ["concentrator", "pv"];
const ANGLES: [&str; 3] = ["alpha", "beta", "gamma"];

/// The CSV header: `time_s`, `{concentrator,pv}_{alpha,beta,gamma}_deg`, `…_rate_deg_per_h`,
/// `…_acc_deg_per_h2`, `cable{j}_length_m`, `cable{j}_length_rate_m_per_h`,
/// `cable{j}_tension_N` (j = 1…8), `wrench_{fx,fy,fz}_N`, `wrench_{tx,ty,tz}_Nm`, `feasible`,
/// `residual_N`, `max_tension_step_N`, `max_tension_second_difference_N`,
/// `tension_continuous`, `reserved_cable_length_m`.
pub fn csv_header() -> Vec<String> {
    let mut h = vec!["time_s".to_string()];
    for (suffix, _) in [("deg", 0), ("rate_deg_per_h", 1), ("acc_deg_per_h2", 2)] {
        for body in BODIES {
            for angle in ANGLES {
                h.push(format!("{body}_{angle}_{suffix}"));
            }
        }
    }
    for (what, unit) in [
        ("length", "m"),
        ("length_rate", "m_per_h"),
        ("tension", "N"),
    ] {
        for j in 1..=CABLE_COUNT {
            h.push(format!("cable{j}_{what}_{unit}"));
        }
    }
    for c in ["fx", "fy", "fz"] {
        h.push(format!("wrench_{c}_N"));
    }
    for c in ["tx", "ty", "tz"] {
        h.push(format!("wrench_{c}_Nm"));
    }
    for c in [
        "feasible",
        "residual_N",
        "max_tension_step_N",
        "max_tension_second_difference_N",
        "tension_continuous",
        "reserved_cable_length_m",
    ] {
        h.push(c.to_string());
    }
    h
}

/// The values of one record in [`csv_header`] order (display units; booleans as
/// `true`/`false`; numbers in Rust's shortest round-trip form).
fn csv_row(r: &DayRecord) -> Vec<String> {
    let mut row = vec![r.time.to_string()];
    let motions = [r.concentrator, r.pv];
    for m in &motions {
        row.extend(m.angles.iter().map(|v| (v * DEG).to_string()));
    }
    for m in &motions {
        row.extend(m.rates.iter().map(|v| (v * RATE_DEG_PER_H).to_string()));
    }
    for m in &motions {
        row.extend(
            m.accelerations
                .iter()
                .map(|v| (v * ACC_DEG_PER_H2).to_string()),
        );
    }
    row.extend(r.lengths.iter().map(f64::to_string));
    row.extend(r.length_rates.iter().map(|v| (v * M_PER_H).to_string()));
    row.extend(r.tensions.iter().map(f64::to_string));
    row.extend(r.wrench.iter().map(f64::to_string));
    row.push(r.feasible.to_string());
    row.push(r.residual.to_string());
    row.push(r.max_tension_step.to_string());
    row.push(r.max_tension_second_difference.to_string());
    row.push(r.tension_continuous.to_string());
    row.push(r.reserved_cable_length.to_string());
    row
}

/// Write the records as CSV (header from [`csv_header`]; angles in deg, rates in deg/h,
/// accelerations in deg/h², length rates in m/h, everything else SI).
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
