//! Records of a simulated day, the SPEC §8 figure table, CSV, plots and design sweeps.
//!
//! Shared by the `omega-cable` CLI, the main-job example that runs the day through the FMU, and
//! the tests. Everything in here is an *edge* of the crate: records are SI, but figures, CSV
//! columns and plots use the paper's display units (°, °/h, °/h², m/h), always named in the
//! field or column (`_deg`, `_deg_per_h`, `_m_per_h`, …).
//!
//! - [`DayRecord`]: one communication point of a day run ([`DayRecord::from_sample`]).
//! - [`DayFigures`]: every SPEC §8 figure measured on a run, [`DayFigures::table`] prints them
//!   next to the paper's and SPEC's values.
//! - [`write_csv`] / [`csv_header`]: the day as CSV.
//! - [`plot_day`]: PNGs reproducing the paper's Figs. 7–11.
//! - [`sweep`]: evaluation and ranking of layouts over (φ, θ, λ) grids, heat maps.

mod csv_out;
mod figures;
mod plot;
pub mod sweep;

pub use csv_out::{csv_header, write_csv};
pub use figures::{DayFigures, FigureRow};
pub use plot::{HeatCell, plot_day, plot_heat_map};

use crate::model::CABLE_COUNT;
use crate::model::Sample;
use crate::model::attitude::EulerMotion;
use crate::model::criteria::CriteriaMonitor;
use crate::model::tension::AllocationStatus;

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

impl DayRecord {
    /// The record of `sample`, with the running criteria of `monitor` *after* `sample` was
    /// pushed into it (`monitor.push(&sample.tensions, &sample.lengths)`).
    ///
    /// `feasible` is [`Sample::is_feasible`]: the allocation was `Optimal` (every bound
    /// respected and J_b F = W); `Infeasible` and `Degenerate` outcomes count as infeasible,
    /// like the FMU's `tensionFeasible`.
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

/// Whether an allocation outcome counts as feasible in records, CSV and sweeps (only
/// `Optimal`, as [`Sample::is_feasible`]).
pub fn is_feasible(status: AllocationStatus) -> bool {
    status == AllocationStatus::Optimal
}

/// Degrees per radian.
pub(crate) const DEG: f64 = 180.0 / std::f64::consts::PI;
/// rad/s → °/h.
pub(crate) const RATE_DEG_PER_H: f64 = DEG * 3600.0;
/// rad/s² → °/h².
pub(crate) const ACC_DEG_PER_H2: f64 = DEG * 3600.0 * 3600.0;
/// m/s → m/h.
pub(crate) const M_PER_H: f64 = 3600.0;
