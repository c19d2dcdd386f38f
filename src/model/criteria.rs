//! Design criteria of Sec. 4.3 (Eqs. 30–33, SPEC §7) as an incremental monitor.
//!
//! Samples are pushed one at a time, in time order, at the fixed design step Δt (360 s in the
//! paper; in the FMU the communication points). The monitor keeps only the last two tension
//! vectors and running maxima: constant size, no allocation, `serde`-serialisable (the FMU
//! stores it in its FMU state).
//!
//! - Eq. 30: max_t |F_j(t+Δt) − F_j(t)| over all cables j;
//! - Eq. 31, read as the plain second difference (SPEC §7):
//!   max_t |F_j(t+Δt) − 2F_j(t) + F_j(t−Δt)|;
//! - Eq. 32: both maxima ≤ δ1, δ2 (checked against the thresholds in force when asked);
//! - Eq. 33: reserved cable length Σ_j max_t L_j.
//!
//! It also keeps what the winch outputs need from earlier communication points (SPEC §12,
//! [`super::winch`]): the backward differences Ḟ_j, Ṫ_j of tensions and cable temperatures,
//! and the running winch energies ∫ Σ_j P_j dt (signed) and ∫ Σ_j max(P_j, 0) dt (drawn) by
//! the trapezoid rule over the actual times of the samples (variable spacing allowed). The
//! Eq. 30/31 figures are differences between consecutive samples whatever their spacing.
//!
//! And the SPEC §11 margins ([`super::margins`]): the margins of the last instant whose
//! margins could be computed, and their running minima since the start (the largest constant
//! disturbance carried at every instant so far).

use serde::{Deserialize, Serialize};

use super::CABLE_COUNT;
use super::capacity::CapacityError;
use super::interval::IntervalMinimum;
use super::margins::DisturbanceMargins;
use super::sample::Sample;

/// Running design criteria over the samples pushed so far (one per communication point).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriteriaMonitor {
    /// Number of samples pushed.
    samples: u64,
    /// F(t) of the last sample.
    last: [f64; CABLE_COUNT],
    /// F(t − Δt) of the sample before.
    before_last: [f64; CABLE_COUNT],
    max_step: f64,
    max_second_difference: f64,
    max_lengths: [f64; CABLE_COUNT],
    /// Time of the last sample (s).
    last_time: f64,
    /// T_j of the last sample (K).
    last_temperatures: [f64; CABLE_COUNT],
    /// Backward difference of F_j at the last sample (N/s); 0 at the first.
    tension_rates: [f64; CABLE_COUNT],
    /// Backward difference of T_j at the last sample (K/s); 0 at the first.
    temperature_rates: [f64; CABLE_COUNT],
    /// Σ_j P_j and Σ_j max(P_j, 0) at the last sample (W).
    last_power: (f64, f64),
    /// ∫ Σ_j P_j dt (J).
    energy: f64,
    /// ∫ Σ_j max(P_j, 0) dt (J).
    energy_drawn: f64,
    /// Margins of the last instant they were computed for (0 before any).
    margins: DisturbanceMargins,
    /// Running minima of the margins (0 before any).
    min_margins: DisturbanceMargins,
    /// Instants whose margins were computed.
    margin_samples: u64,
    /// Instants whose margins could not be computed (bad input; the last values were kept).
    margin_errors: u64,
    /// The continuous-time minimum of the capacity margin over the last communication
    /// interval and the warning passes ([`super::interval`]).
    interval: IntervalMinimum,
}

/// Directional derivative of the running figures of one push ([`CriteriaMonitor::push_tangent`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CriteriaTangent {
    /// Of [`CriteriaMonitor::max_tension_step`].
    pub max_step: f64,
    /// Of [`CriteriaMonitor::max_tension_second_difference`].
    pub max_second_difference: f64,
    /// Of [`CriteriaMonitor::tension_rates`].
    pub tension_rates: [f64; CABLE_COUNT],
    /// Of [`CriteriaMonitor::temperature_rates`].
    pub temperature_rates: [f64; CABLE_COUNT],
    /// Of [`CriteriaMonitor::winch_energy`].
    pub energy: f64,
    /// Of [`CriteriaMonitor::winch_energy_drawn`].
    pub energy_drawn: f64,
}

impl Default for CriteriaMonitor {
    fn default() -> Self {
        Self::new()
    }
}

impl CriteriaMonitor {
    /// An empty monitor. The bounds δ1, δ2 of Eq. 32 are not stored here: they are tunable
    /// parameters and are passed to [`Self::is_continuous`] when asked.
    pub fn new() -> Self {
        Self {
            samples: 0,
            last: [0.0; CABLE_COUNT],
            before_last: [0.0; CABLE_COUNT],
            max_step: 0.0,
            max_second_difference: 0.0,
            max_lengths: [0.0; CABLE_COUNT],
            last_time: 0.0,
            last_temperatures: [0.0; CABLE_COUNT],
            tension_rates: [0.0; CABLE_COUNT],
            temperature_rates: [0.0; CABLE_COUNT],
            last_power: (0.0, 0.0),
            energy: 0.0,
            energy_drawn: 0.0,
            margins: DisturbanceMargins::default(),
            min_margins: DisturbanceMargins::default(),
            margin_samples: 0,
            margin_errors: 0,
            interval: IntervalMinimum::default(),
        }
    }
    /// The continuous-time minimum of the capacity margin over the last interval.
    pub fn interval(&self) -> &IntervalMinimum {
        &self.interval
    }
    /// The interval state, to push the capacity margin of a new sample
    /// ([`IntervalMinimum::push`]).
    pub fn interval_mut(&mut self) -> &mut IntervalMinimum {
        &mut self.interval
    }
    /// Push the sample of one time step.
    pub fn push(&mut self, tensions: &[f64; CABLE_COUNT], lengths: &[f64; CABLE_COUNT]) {
        for j in 0..CABLE_COUNT {
            let f = tensions[j];
            if self.samples >= 1 {
                self.max_step = self.max_step.max((f - self.last[j]).abs());
            }
            if self.samples >= 2 {
                let second = f - 2.0 * self.last[j] + self.before_last[j];
                self.max_second_difference = self.max_second_difference.max(second.abs());
            }
            self.max_lengths[j] = if self.samples == 0 {
                lengths[j]
            } else {
                self.max_lengths[j].max(lengths[j])
            };
        }
        self.before_last = self.last;
        self.last = *tensions;
        self.samples = self.samples.saturating_add(1);
    }
    /// Push a model [`Sample`] with the cable temperatures unchanged since the last sample
    /// (Ṫ = 0).
    pub fn push_sample(&mut self, sample: &Sample) {
        let temperatures = self.last_temperatures;
        self.push_point(sample, &temperatures);
    }
    /// Push a model [`Sample`] and the cable temperatures T_j (K) at its time: the design
    /// criteria, the backward differences Ḟ_j, Ṫ_j and the trapezoid step of the winch
    /// energies (SPEC §12). Samples must come in time order; a sample at the time of the last
    /// one (or earlier) adds no energy and keeps the previous rates.
    pub fn push_point(&mut self, sample: &Sample, temperatures: &[f64; CABLE_COUNT]) {
        let powers = super::winch::winch_powers(&sample.tensions, &sample.length_rates);
        let power = super::winch::power_totals(&powers);
        (self.tension_rates, self.temperature_rates) =
            self.rates_after(sample.time, &sample.tensions, temperatures);
        if self.samples >= 1 {
            let dt = sample.time - self.last_time;
            if dt > 0.0 {
                self.energy += 0.5 * dt * (self.last_power.0 + power.0);
                self.energy_drawn += 0.5 * dt * (self.last_power.1 + power.1);
            }
        }
        self.last_time = sample.time;
        self.last_temperatures = *temperatures;
        self.last_power = power;
        self.push(&sample.tensions, &sample.lengths);
    }
    /// Time and tensions of the last sample pushed with [`Self::push_point`] /
    /// [`Self::push_sample`] (the previous communication point of the rate-limited allocator,
    /// part of the FMU state); `None` before the first sample.
    pub fn previous(&self) -> Option<(f64, [f64; CABLE_COUNT])> {
        (self.samples >= 1).then_some((self.last_time, self.last))
    }
    /// The backward differences (Ḟ_j, Ṫ_j) [`Self::push_point`] leaves after pushing `tensions`
    /// and `temperatures` at `time` (the previous ones when there is no earlier sample or no
    /// time has passed).
    pub fn rates_after(
        &self,
        time: f64,
        tensions: &[f64; CABLE_COUNT],
        temperatures: &[f64; CABLE_COUNT],
    ) -> ([f64; CABLE_COUNT], [f64; CABLE_COUNT]) {
        let dt = time - self.last_time;
        if self.samples >= 1 && dt > 0.0 {
            (
                std::array::from_fn(|j| (tensions[j] - self.last[j]) / dt),
                std::array::from_fn(|j| (temperatures[j] - self.last_temperatures[j]) / dt),
            )
        } else {
            (self.tension_rates, self.temperature_rates)
        }
    }
    /// The directional derivative of the running figures [`Self::push_point`] would leave
    /// after pushing the sample with `tensions` at `time`, along the tension direction
    /// `d_tensions`, temperature direction `d_temperatures` and total-power direction
    /// `d_power` (Σ dP_j, Σ_{P_j > 0} dP_j). `self` is the monitor *before* the push. The
    /// running maxima are piecewise: their derivative is that of the current sample's term
    /// when it is strictly the largest (ties: the current term's, one-sided), else 0.
    pub fn push_tangent(
        &self,
        time: f64,
        tensions: &[f64; CABLE_COUNT],
        d_tensions: &[f64; CABLE_COUNT],
        d_temperatures: &[f64; CABLE_COUNT],
        d_power: (f64, f64),
    ) -> CriteriaTangent {
        let mut t = CriteriaTangent::default();
        if self.samples >= 1 {
            let dt = time - self.last_time;
            if dt > 0.0 {
                t.tension_rates = std::array::from_fn(|j| d_tensions[j] / dt);
                t.temperature_rates = std::array::from_fn(|j| d_temperatures[j] / dt);
                t.energy = 0.5 * dt * d_power.0;
                t.energy_drawn = 0.5 * dt * d_power.1;
            }
            let (mut best, mut d_best) = (self.max_step, 0.0);
            for j in 0..CABLE_COUNT {
                let step = tensions[j] - self.last[j];
                if step.abs() >= best && step.abs() > 0.0 {
                    best = step.abs();
                    d_best = step.signum() * d_tensions[j];
                }
            }
            t.max_step = d_best;
        }
        if self.samples >= 2 {
            let (mut best, mut d_best) = (self.max_second_difference, 0.0);
            for j in 0..CABLE_COUNT {
                let second = tensions[j] - 2.0 * self.last[j] + self.before_last[j];
                if second.abs() >= best && second.abs() > 0.0 {
                    best = second.abs();
                    d_best = second.signum() * d_tensions[j];
                }
            }
            t.max_second_difference = d_best;
        }
        t
    }
    /// Ḟ_j at the last sample: (F_j(t_k) − F_j(t_{k−1}))/(t_k − t_{k−1}) (N/s); 0 after one
    /// sample.
    pub fn tension_rates(&self) -> &[f64; CABLE_COUNT] {
        &self.tension_rates
    }
    /// Ṫ_j at the last sample, backward difference like [`Self::tension_rates`] (K/s).
    pub fn temperature_rates(&self) -> &[f64; CABLE_COUNT] {
        &self.temperature_rates
    }
    /// ∫ Σ_j P_j dt since the first sample, trapezoid rule (J); positive = net work done by
    /// the winches on the cables.
    pub fn winch_energy(&self) -> f64 {
        self.energy
    }
    /// ∫ Σ_j max(P_j, 0) dt since the first sample, trapezoid rule (J): what motors without
    /// regeneration draw.
    pub fn winch_energy_drawn(&self) -> f64 {
        self.energy_drawn
    }
    /// Push the margins of one instant: on success they become the current margins and enter
    /// the running minima; on error the last valid values are kept and the error is counted
    /// (the caller reports it). Returns the error back.
    pub fn push_margins(
        &mut self,
        margins: Result<DisturbanceMargins, CapacityError>,
    ) -> Result<(), CapacityError> {
        match margins {
            Ok(m) => {
                self.min_margins = if self.margin_samples == 0 {
                    m
                } else {
                    self.min_margins.min(&m)
                };
                self.margins = m;
                self.margin_samples = self.margin_samples.saturating_add(1);
                Ok(())
            }
            Err(e) => {
                self.margin_errors = self.margin_errors.saturating_add(1);
                Err(e)
            }
        }
    }
    /// The margins of the last instant they could be computed for (all 0 before any).
    pub fn margins(&self) -> &DisturbanceMargins {
        &self.margins
    }
    /// Running minima of the margins since the start (all 0 before any): the smallest capacity
    /// margin, and the largest constant disturbance along each direction carried at every
    /// instant so far.
    pub fn min_margins(&self) -> &DisturbanceMargins {
        &self.min_margins
    }
    /// Instants whose margins were computed / could not be computed.
    pub fn margin_counts(&self) -> (u64, u64) {
        (self.margin_samples, self.margin_errors)
    }
    /// Number of samples pushed so far.
    pub fn sample_count(&self) -> u64 {
        self.samples
    }
    /// Eq. 30: max over pushed samples of |F_j(t+Δt) − F_j(t)| (N); 0 before two samples.
    pub fn max_tension_step(&self) -> f64 {
        self.max_step
    }
    /// Eq. 31 (plain second difference): max |F_j(t+Δt) − 2F_j(t) + F_j(t−Δt)| (N);
    /// 0 before three samples.
    pub fn max_tension_second_difference(&self) -> f64 {
        self.max_second_difference
    }
    /// Eq. 32 holds so far: max step ≤ δ1 and max second difference ≤ δ2 (N).
    pub fn is_continuous(&self, delta1: f64, delta2: f64) -> bool {
        self.max_step <= delta1 && self.max_second_difference <= delta2
    }
    /// Eq. 33: Σ_j max_t L_j (m); 0 before the first sample.
    pub fn reserved_cable_length(&self) -> f64 {
        self.max_lengths.iter().sum()
    }
    /// max_t L_j of each cable so far (m).
    pub fn max_lengths(&self) -> &[f64; CABLE_COUNT] {
        &self.max_lengths
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_and_second_differences_by_hand() {
        let mut m = CriteriaMonitor::new();
        let lengths = |x: f64| [x; CABLE_COUNT];
        let mut f = [10.0; CABLE_COUNT];
        m.push(&f, &lengths(1.0));
        assert_eq!(m.max_tension_step(), 0.0);
        f[3] = 11.0; // step 1
        m.push(&f, &lengths(3.0));
        assert_eq!(m.max_tension_step(), 1.0);
        assert_eq!(m.max_tension_second_difference(), 0.0);
        f[3] = 13.0; // step 2, second difference 1
        m.push(&f, &lengths(2.0));
        assert_eq!(m.max_tension_step(), 2.0);
        assert_eq!(m.max_tension_second_difference(), 1.0);
        assert!(!m.is_continuous(2.0, 0.5));
        assert!(m.is_continuous(2.0, 1.0));
        f[3] = 10.0; // step 3, second difference −5
        m.push(&f, &lengths(0.5));
        assert_eq!(m.max_tension_step(), 3.0);
        assert_eq!(m.max_tension_second_difference(), 5.0);
        assert_eq!(m.reserved_cable_length(), 3.0 * CABLE_COUNT as f64);
        assert_eq!(m.sample_count(), 4);
    }
}
