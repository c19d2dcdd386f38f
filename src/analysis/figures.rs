//! The figures of a day run (SPEC §8 quantities and the design criteria, Eqs. 30–33) measured
//! on its records; [`DayFigures::value`] picks the one a [`FigureId`] of the reference data
//! names.

use serde::{Deserialize, Serialize};

use super::reference::FigureId;
use crate::model::{CABLE_COUNT, DayRecord};

/// Degrees per radian.
pub(crate) const DEG: f64 = 180.0 / std::f64::consts::PI;
/// rad/s → °/h.
pub(crate) const RATE_DEG_PER_H: f64 = DEG * 3600.0;
/// rad/s² → °/h².
pub(crate) const ACC_DEG_PER_H2: f64 = DEG * 3600.0 * 3600.0;
/// m/s → m/h.
pub(crate) const M_PER_H: f64 = 3600.0;

/// Every SPEC §8 figure measured on a run, in the paper's display units (named in each field).
///
/// Rates and accelerations are measured twice where SPEC §8 lists both: from the analytic
/// derivatives in the records (`*_deg_per_h`, `*_deg_per_h2`), and from forward differences of
/// the recorded angles over the record spacing (`*_fd_*`; at 360 s steps this is SPEC's
/// "360 s forward difference" column). Maxima are taken over the recorded instants only.
/// Amplitudes are half the peak-to-peak excursion. Tension figures are recomputed from the
/// recorded tensions (independently of the running criteria carried in the records).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DayFigures {
    /// Number of records measured.
    pub samples: usize,
    /// Time span covered (h).
    pub duration_h: f64,
    /// α1 amplitude (°).
    pub concentrator_alpha_amplitude_deg: f64,
    /// β1 amplitude (°).
    pub concentrator_beta_amplitude_deg: f64,
    /// γ1 amplitude (°).
    pub concentrator_gamma_amplitude_deg: f64,
    /// Time of the α1 maximum minus time of the γ1 maximum, modulo 24 h (h); SPEC: 6 h.
    pub alpha1_lag_behind_gamma1_h: f64,
    /// max |α̇1|, |β̇1|, |γ̇1| from the analytic rates (°/h).
    pub concentrator_max_rate_deg_per_h: [f64; 3],
    /// The same from forward differences of the angles (°/h).
    pub concentrator_max_rate_fd_deg_per_h: [f64; 3],
    /// max |α̈1|, |β̈1|, |γ̈1| from the analytic accelerations (°/h²).
    pub concentrator_max_acc_deg_per_h2: [f64; 3],
    /// The same from second forward differences of the angles (°/h²).
    pub concentrator_max_acc_fd_deg_per_h2: [f64; 3],
    /// max |α̇2| (Z_b), |β̇2| (X_b), |γ̇2| (Y_b) from the analytic rates (°/h).
    pub pv_max_rate_deg_per_h: [f64; 3],
    /// The same from forward differences (°/h).
    pub pv_max_rate_fd_deg_per_h: [f64; 3],
    /// max |α̈2|, |β̈2|, |γ̈2| from the analytic accelerations (°/h²).
    pub pv_max_acc_deg_per_h2: [f64; 3],
    /// The same from second forward differences (°/h²).
    pub pv_max_acc_fd_deg_per_h2: [f64; 3],
    /// min and max of γ̇2 (°/h).
    pub pv_gamma_rate_range_deg_per_h: [f64; 2],
    /// Longest cable length over all cables and times (m).
    pub max_cable_length_m: f64,
    /// Shortest cable length over all cables and times (m).
    pub min_cable_length_m: f64,
    /// max over cables of (max_t L_j − min_t L_j) (m).
    pub max_length_change_m: f64,
    /// max |L̇_j| over cables and times (m/h).
    pub max_length_rate_m_per_h: f64,
    /// Smallest tension over cables and times (N).
    pub min_tension_n: f64,
    /// Largest tension over cables and times (N).
    pub max_tension_n: f64,
    /// Eq. 30: max |F_j(t+Δt) − F_j(t)| (N).
    pub max_tension_step_n: f64,
    /// Eq. 31: max |F_j(t+Δt) − 2F_j(t) + F_j(t−Δt)| (N).
    pub max_tension_second_difference_n: f64,
    /// Eq. 33: Σ_j max_t L_j (m).
    pub reserved_cable_length_m: f64,
    /// Records whose tension problem was infeasible.
    pub infeasible_samples: usize,
    /// Largest |J_b F − W| (N).
    pub max_residual_n: f64,
    /// Eq. 32 as carried by the last record's running criteria (false for no records).
    pub tension_continuous: bool,
    /// max_t |Σ_j P_j|, total winch power P_j = −F_j L̇_j (W, SPEC §12).
    pub peak_winch_power_w: f64,
    /// max_t Σ_j max(P_j, 0): peak power drawn by motors without regeneration (W).
    pub peak_winch_power_drawn_w: f64,
    /// max over cables and times of |P_j| (W).
    pub peak_cable_winch_power_w: f64,
    /// Signed winch energy ∫ Σ_j P_j dt over the run, as carried by the last record (J).
    pub winch_energy_j: f64,
    /// Drawn winch energy ∫ Σ_j max(P_j, 0) dt over the run, as carried by the last record (J).
    pub winch_energy_drawn_j: f64,
}

fn max_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, v| m.max(v.abs()))
}

fn min_max(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// Difference of two angles wrapped to (−π, π] (angles from atan2 may jump by 2π).
fn angle_difference(to: f64, from: f64) -> f64 {
    let d = to - from;
    d.sin().atan2(d.cos())
}

/// The angle `pick` differenced between consecutive records: first differences per unit time
/// (each wrapped to (−π, π]) and the second differences of those over the mean spacing.
fn forward_differences(
    records: &[DayRecord],
    pick: impl Fn(&DayRecord) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    let first: Vec<f64> = records
        .windows(2)
        .map(|w| angle_difference(pick(&w[1]), pick(&w[0])) / (w[1].time - w[0].time))
        .collect();
    let second: Vec<f64> = records
        .windows(3)
        .zip(first.windows(2))
        .map(|(w, d)| (d[1] - d[0]) / (0.5 * (w[2].time - w[0].time)))
        .collect();
    (first, second)
}

impl DayFigures {
    /// Measure the figures of a run (records in time order).
    pub fn from_records(records: &[DayRecord]) -> Self {
        let amplitude = |pick: &dyn Fn(&DayRecord) -> f64| {
            let (lo, hi) = min_max(records.iter().map(pick));
            if records.is_empty() {
                0.0
            } else {
                0.5 * (hi - lo) * DEG
            }
        };
        let argmax_time = |pick: &dyn Fn(&DayRecord) -> f64| {
            records
                .iter()
                .fold((f64::NEG_INFINITY, 0.0), |(best, t), r| {
                    let v = pick(r);
                    if v > best { (v, r.time) } else { (best, t) }
                })
                .1
        };
        let lag_s =
            argmax_time(&|r| r.concentrator.angles[0]) - argmax_time(&|r| r.concentrator.angles[2]);
        let alpha1_lag_behind_gamma1_h = (lag_s / 3600.0).rem_euclid(24.0);

        let mut c_rate = [0.0; 3];
        let mut c_rate_fd = [0.0; 3];
        let mut c_acc = [0.0; 3];
        let mut c_acc_fd = [0.0; 3];
        let mut p_rate = [0.0; 3];
        let mut p_rate_fd = [0.0; 3];
        let mut p_acc = [0.0; 3];
        let mut p_acc_fd = [0.0; 3];
        for k in 0..3 {
            c_rate[k] = max_abs(records.iter().map(|r| r.concentrator.rates[k])) * RATE_DEG_PER_H;
            c_acc[k] =
                max_abs(records.iter().map(|r| r.concentrator.accelerations[k])) * ACC_DEG_PER_H2;
            p_rate[k] = max_abs(records.iter().map(|r| r.pv.rates[k])) * RATE_DEG_PER_H;
            p_acc[k] = max_abs(records.iter().map(|r| r.pv.accelerations[k])) * ACC_DEG_PER_H2;
            let (d1, d2) = forward_differences(records, |r| r.concentrator.angles[k]);
            c_rate_fd[k] = max_abs(d1.into_iter()) * RATE_DEG_PER_H;
            c_acc_fd[k] = max_abs(d2.into_iter()) * ACC_DEG_PER_H2;
            let (d1, d2) = forward_differences(records, |r| r.pv.angles[k]);
            p_rate_fd[k] = max_abs(d1.into_iter()) * RATE_DEG_PER_H;
            p_acc_fd[k] = max_abs(d2.into_iter()) * ACC_DEG_PER_H2;
        }
        let (g2_lo, g2_hi) = min_max(records.iter().map(|r| r.pv.rates[2]));

        let (min_len, max_len) = min_max(records.iter().flat_map(|r| r.lengths));
        let mut per_cable_max = [0.0f64; CABLE_COUNT];
        let mut max_length_change = 0.0f64;
        for (j, cable_max) in per_cable_max.iter_mut().enumerate() {
            let (lo, hi) = min_max(records.iter().map(|r| r.lengths[j]));
            if !records.is_empty() {
                *cable_max = hi;
                max_length_change = max_length_change.max(hi - lo);
            }
        }
        let (min_tension, max_tension) = min_max(records.iter().flat_map(|r| r.tensions));
        let mut max_step = 0.0f64;
        for w in records.windows(2) {
            for j in 0..CABLE_COUNT {
                max_step = max_step.max((w[1].tensions[j] - w[0].tensions[j]).abs());
            }
        }
        let mut max_second = 0.0f64;
        for w in records.windows(3) {
            for j in 0..CABLE_COUNT {
                let d = w[2].tensions[j] - 2.0 * w[1].tensions[j] + w[0].tensions[j];
                max_second = max_second.max(d.abs());
            }
        }
        let finite_or_zero = |v: f64| if v.is_finite() { v } else { 0.0 };
        Self {
            samples: records.len(),
            duration_h: match (records.first(), records.last()) {
                (Some(a), Some(b)) => (b.time - a.time) / 3600.0,
                _ => 0.0,
            },
            concentrator_alpha_amplitude_deg: amplitude(&|r| r.concentrator.angles[0]),
            concentrator_beta_amplitude_deg: amplitude(&|r| r.concentrator.angles[1]),
            concentrator_gamma_amplitude_deg: amplitude(&|r| r.concentrator.angles[2]),
            alpha1_lag_behind_gamma1_h,
            concentrator_max_rate_deg_per_h: c_rate,
            concentrator_max_rate_fd_deg_per_h: c_rate_fd,
            concentrator_max_acc_deg_per_h2: c_acc,
            concentrator_max_acc_fd_deg_per_h2: c_acc_fd,
            pv_max_rate_deg_per_h: p_rate,
            pv_max_rate_fd_deg_per_h: p_rate_fd,
            pv_max_acc_deg_per_h2: p_acc,
            pv_max_acc_fd_deg_per_h2: p_acc_fd,
            pv_gamma_rate_range_deg_per_h: [
                finite_or_zero(g2_lo * RATE_DEG_PER_H),
                finite_or_zero(g2_hi * RATE_DEG_PER_H),
            ],
            max_cable_length_m: finite_or_zero(max_len),
            min_cable_length_m: finite_or_zero(min_len),
            max_length_change_m: max_length_change,
            max_length_rate_m_per_h: max_abs(records.iter().flat_map(|r| r.length_rates)) * M_PER_H,
            min_tension_n: finite_or_zero(min_tension),
            max_tension_n: finite_or_zero(max_tension),
            max_tension_step_n: max_step,
            max_tension_second_difference_n: max_second,
            reserved_cable_length_m: per_cable_max.iter().sum(),
            infeasible_samples: records.iter().filter(|r| !r.feasible).count(),
            max_residual_n: max_abs(records.iter().map(|r| r.residual)),
            tension_continuous: records.last().is_some_and(|r| r.tension_continuous),
            peak_winch_power_w: max_abs(records.iter().map(|r| r.winch_power)),
            peak_winch_power_drawn_w: max_abs(records.iter().map(|r| r.winch_power_drawn)),
            peak_cable_winch_power_w: max_abs(records.iter().flat_map(|r| r.winch_powers)),
            winch_energy_j: records.last().map_or(0.0, |r| r.winch_energy),
            winch_energy_drawn_j: records.last().map_or(0.0, |r| r.winch_energy_drawn),
        }
    }

    /// The measured value of figure `id`, in the unit of its reference (analytic derivatives
    /// for rates and accelerations).
    pub fn value(&self, id: FigureId) -> f64 {
        use FigureId as F;
        match id {
            F::ConcentratorAlphaAmplitude => self.concentrator_alpha_amplitude_deg,
            F::ConcentratorGammaAmplitude => self.concentrator_gamma_amplitude_deg,
            F::Alpha1LagBehindGamma1 => self.alpha1_lag_behind_gamma1_h,
            F::ConcentratorBetaAmplitude => self.concentrator_beta_amplitude_deg,
            F::ConcentratorMaxRateAlpha => self.concentrator_max_rate_deg_per_h[0],
            F::ConcentratorMaxRateBeta => self.concentrator_max_rate_deg_per_h[1],
            F::ConcentratorMaxRateGamma => self.concentrator_max_rate_deg_per_h[2],
            F::ConcentratorMaxAccAlpha => self.concentrator_max_acc_deg_per_h2[0],
            F::ConcentratorMaxAccBeta => self.concentrator_max_acc_deg_per_h2[1],
            F::ConcentratorMaxAccGamma => self.concentrator_max_acc_deg_per_h2[2],
            F::PvMaxRateAlpha => self.pv_max_rate_deg_per_h[0],
            F::PvMaxRateBeta => self.pv_max_rate_deg_per_h[1],
            F::PvMaxAccAlpha => self.pv_max_acc_deg_per_h2[0],
            F::PvMaxAccBeta => self.pv_max_acc_deg_per_h2[1],
            F::PvMaxAccGamma => self.pv_max_acc_deg_per_h2[2],
            F::PvMinRateGamma => self.pv_gamma_rate_range_deg_per_h[0],
            F::PvMaxRateGamma => self.pv_gamma_rate_range_deg_per_h[1],
            F::MaxCableLength => self.max_cable_length_m,
            F::MinCableLength => self.min_cable_length_m,
            F::MaxLengthChange => self.max_length_change_m,
            F::MaxLengthRate => self.max_length_rate_m_per_h,
            F::MinTension => self.min_tension_n,
            F::MaxTension => self.max_tension_n,
            F::MaxTensionStep => self.max_tension_step_n,
            F::MaxTensionSecondDifference => self.max_tension_second_difference_n,
        }
    }

    /// The forward-difference reading of figure `id` (rates and accelerations of the angles;
    /// `None` for the other figures).
    pub fn forward_difference(&self, id: FigureId) -> Option<f64> {
        use FigureId as F;
        Some(match id {
            F::ConcentratorMaxRateAlpha => self.concentrator_max_rate_fd_deg_per_h[0],
            F::ConcentratorMaxRateBeta => self.concentrator_max_rate_fd_deg_per_h[1],
            F::ConcentratorMaxRateGamma => self.concentrator_max_rate_fd_deg_per_h[2],
            F::ConcentratorMaxAccAlpha => self.concentrator_max_acc_fd_deg_per_h2[0],
            F::ConcentratorMaxAccBeta => self.concentrator_max_acc_fd_deg_per_h2[1],
            F::ConcentratorMaxAccGamma => self.concentrator_max_acc_fd_deg_per_h2[2],
            F::PvMaxRateAlpha => self.pv_max_rate_fd_deg_per_h[0],
            F::PvMaxRateBeta => self.pv_max_rate_fd_deg_per_h[1],
            F::PvMaxAccAlpha => self.pv_max_acc_fd_deg_per_h2[0],
            F::PvMaxAccBeta => self.pv_max_acc_fd_deg_per_h2[1],
            F::PvMaxAccGamma => self.pv_max_acc_fd_deg_per_h2[2],
            _ => return None,
        })
    }
}
