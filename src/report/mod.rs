//! Records of a simulated day, the SPEC §8 figure table, CSV and plots.
//!
//! Shared by the `omega-cable` CLI, the main-job example that runs the day through the FMU, and
//! the tests. CONTRACT (skeleton): the CLI/report owner implements; keep these names/meanings.

use crate::model::CABLE_COUNT;
use crate::model::attitude::EulerMotion;

/// One row of a day run: what the FMU outputs at a communication point (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DayRecord {
    /// Time (s).
    pub time: f64,
    /// Concentrator Euler angles, rates, accelerations (rad, rad/s, rad/s²).
    pub concentrator: EulerMotion,
    /// PV Euler angles, rates, accelerations (rad, rad/s, rad/s²).
    pub pv: EulerMotion,
    /// Cable lengths (m).
    pub lengths: [f64; CABLE_COUNT],
    /// Cable length rates (m/s).
    pub length_rates: [f64; CABLE_COUNT],
    /// Cable tensions (N).
    pub tensions: [f64; CABLE_COUNT],
    /// Required wrench [F; T] (N, N·m).
    pub wrench: [f64; 6],
    /// Tension problem feasible.
    pub feasible: bool,
    /// |J_b F − W| (N).
    pub residual: f64,
    /// Running Eq. 30 figure at this point (N).
    pub max_tension_step: f64,
    /// Running Eq. 31 figure at this point (N).
    pub max_tension_second_difference: f64,
    /// Eq. 32 holds so far.
    pub tension_continuous: bool,
    /// Running Eq. 33 figure (m).
    pub reserved_cable_length: f64,
}

/// The SPEC §8 figures measured on a day of records (max |α̇1| etc., lengths, tensions,
/// continuity), printable next to the paper's and SPEC's values.
#[derive(Debug, Clone, PartialEq)]
pub struct DayFigures {
    _private: (),
}

impl DayFigures {
    /// Measure the figures of a run (records in time order).
    pub fn from_records(records: &[DayRecord]) -> Self {
        let _ = records;
        todo!()
    }
    /// A plain-text table: quantity | paper | SPEC exact | this run.
    pub fn table(&self) -> String {
        todo!()
    }
}

/// Write the records as CSV (header with units; angles in deg, rates in deg/h, …).
pub fn write_csv(path: &std::path::Path, records: &[DayRecord]) -> std::io::Result<()> {
    let _ = (path, records);
    todo!()
}

/// Write PNG plots reproducing the paper's Figs. 7–11 into `dir`; returns the files written.
pub fn plot_day(
    dir: &std::path::Path,
    records: &[DayRecord],
) -> Result<Vec<std::path::PathBuf>, Box<dyn std::error::Error>> {
    let _ = (dir, records);
    todo!()
}
