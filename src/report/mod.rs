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
}
