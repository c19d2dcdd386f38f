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

use serde::{Deserialize, Serialize};

use super::CABLE_COUNT;
use super::pipeline::Sample;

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
    /// Time of the last sample (s), when pushed with [`Self::push_sample`]: with `last`, the
    /// previous tensions of the rate-limited allocator (part of the FMU state).
    last_time: Option<f64>,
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
            last_time: None,
        }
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
        self.last_time = None;
    }
    /// Push a model [`Sample`] (its tensions and lengths).
    pub fn push_sample(&mut self, sample: &Sample) {
        self.push(&sample.tensions, &sample.lengths);
        self.last_time = Some(sample.time);
    }
    /// Time and tensions of the last sample pushed with [`Self::push_sample`] (the previous
    /// communication point of the rate-limited allocator); `None` before the first sample.
    pub fn previous(&self) -> Option<(f64, [f64; CABLE_COUNT])> {
        self.last_time.map(|t| (t, self.last))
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
