//! [`DayRecord`]: the model's outputs at one communication point, with the running design
//! criteria — exactly what the FMU reports, and one row of a day run.

use serde::{Deserialize, Serialize};

use super::attitude::EulerMotion;
use super::criteria::CriteriaMonitor;
use super::{CABLE_COUNT, Sample};

/// One row of a run: what the FMU outputs at a communication point (SI units). The FMI layer
/// holds its outputs in one, the report module writes them as CSV, figures and plots.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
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

impl DayRecord {
    /// The record of `sample`, with the running criteria of `monitor` *after* `sample` was
    /// pushed into it (`monitor.push(&sample.tensions, &sample.lengths)`).
    /// `feasible` is [`Sample::is_feasible`].
    pub fn from_sample(sample: &Sample, monitor: &CriteriaMonitor) -> Self {
        let mut wrench = [0.0; 6];
        wrench.copy_from_slice(sample.wrench.as_slice());
        Self {
            time: sample.time,
            concentrator: sample.concentrator,
            pv: sample.pv,
            lengths: sample.lengths,
            length_rates: sample.length_rates,
            tensions: sample.tensions,
            wrench,
            feasible: sample.is_feasible(),
            residual: sample.residual,
            max_tension_step: monitor.max_tension_step(),
            max_tension_second_difference: monitor.max_tension_second_difference(),
            tension_continuous: monitor.is_continuous(),
            reserved_cable_length: monitor.reserved_cable_length(),
        }
    }
}
