//! Design criteria of Sec. 4.3 (Eqs. 30–33, SPEC §7) as an incremental monitor.
//!
//! CONTRACT (skeleton): implementation by the physics-core owner; keep these signatures.

use serde::{Deserialize, Serialize};

use super::CABLE_COUNT;

/// Running design criteria over the samples pushed so far (one per communication point).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CriteriaMonitor {
    _private: (),
}

impl CriteriaMonitor {
    /// A monitor with the continuity bounds δ1, δ2 of Eq. 32 (N).
    pub fn new(delta1: f64, delta2: f64) -> Self {
        let _ = (delta1, delta2, CABLE_COUNT);
        todo!()
    }
    /// Change δ1, δ2 (tunable); the running maxima are kept.
    pub fn set_thresholds(&mut self, delta1: f64, delta2: f64) {
        let _ = (delta1, delta2);
        todo!()
    }
    /// Push the sample of one time step.
    pub fn push(&mut self, tensions: &[f64; CABLE_COUNT], lengths: &[f64; CABLE_COUNT]) {
        let _ = (tensions, lengths);
        todo!()
    }
    /// Eq. 30: max over pushed samples of |F_j(t+Δt) − F_j(t)| (N); 0 before two samples.
    pub fn max_tension_step(&self) -> f64 {
        todo!()
    }
    /// Eq. 31 (plain second difference): max |F_j(t+Δt) − 2F_j(t) + F_j(t−Δt)| (N).
    pub fn max_tension_second_difference(&self) -> f64 {
        todo!()
    }
    /// Eq. 32 holds so far.
    pub fn is_continuous(&self) -> bool {
        todo!()
    }
    /// Eq. 33: Σ_j max_t L_j (m).
    pub fn reserved_cable_length(&self) -> f64 {
        todo!()
    }
}
