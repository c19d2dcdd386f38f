//! Directional derivatives of the output record ([`DayRecord`]) with respect to the inputs
//! (external wrench, cable temperatures) and the tunable target tension F*, exact.
//!
//! [`Mechanism::linearize`] evaluates the model at one instant with the exact allocator and
//! the derivatives of its tensions ([`super::tension::sensitivity`]: the tension allocation is
//! piecewise linear in the wrench; the derivative of the active set at the solution, one-sided
//! at kinks). [`Linearization::tangent`] then returns, for a direction [`Seed`] in input /
//! target space, the record of the directional derivatives of **every** output: read it with
//! the output table's own accessors ([`super::record::OUTPUTS`]), so no output is named twice.
//!
//! Chain rule, per output (W_req = W_dyn − W_ext, so dW = −dW_ext):
//! - `cable[j].tension`: dF = (∂F/∂W) dW + (∂F/∂F*) dF*; `wrench.*`: dW; `tensionResidual`: 0
//!   (J_b F = W holds on the branch);
//! - `cable[j].unstretchedLength` L0 = L/(s_E s_T): dL0 = −L0 (dF/(EA s_E) + α_T dT/s_T)
//!   (for a rigid cable, 1/EA below the smallest normal double as with the default, the
//!   elastic terms are 0, as the outputs themselves do not move: L0 = L bit for bit);
//! - `cable[j].unstretchedLengthRate`: the derivative of its formula ([`super::winch`]) with the
//!   backward differences' derivatives dḞ = dF/Δt, dṪ = dT/Δt (0 at the first point);
//! - `cable[j].winchPower` P = −F L̇: dP = −L̇ dF; `winchPower` Σ dP; `winchPowerDrawn`
//!   Σ over P_j > 0 of dP_j (one-sided where P_j = 0);
//! - the running figures (`maxTensionStep`, `maxTensionSecondDifference`, the winch energies)
//!   through [`CriteriaMonitor::push_tangent`]: the derivative of the current point's sample;
//! - attitude, length, length-rate outputs, `reservedCableLength` and the Booleans: 0;
//! - the SPEC §11 margins, their running minima and `intervalMinCapacityMargin`: **not
//!   provided** (NaN in the tangent
//!   record; the FMI layer refuses them by name). They are piecewise linear in W too (the
//!   distance to the active facet), but that derivative is not implemented.
//!
//! Only the minimum-variance allocators (`exact`, and `clarabel`, which solves the same QP)
//! are differentiated; the linearisation uses the exact solution. The other strategies of
//! [`super::tension::strategies`] have other derivatives (or none: the rate-limited one
//! depends on the previous point) and are refused ([`NotDifferentiable::Allocator`]).

use super::criteria::CriteriaMonitor;
use super::pipeline::{Mechanism, tension_bounds};
use super::record::DayRecord;
use super::sample::Sample;
use super::tension::sensitivity::{NotDifferentiable, TensionSensitivity, sensitivity_at};
use super::tension::solve_exact;
use super::{AllocatorKind, CABLE_COUNT, INPUT_COUNT, Inputs, Parameters, winch};

/// A direction in input and target space.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Seed {
    /// Along the flat input vector (layout of [`super::INPUTS`]: W_ext, then T_1 … T_8).
    pub inputs: [f64; INPUT_COUNT],
    /// Along the target tension F* (N).
    pub tension_target: f64,
}

/// The model at one instant (exact allocation) with the derivatives of its tensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearization {
    /// The sample (tensions from the exact allocator).
    pub sample: Sample,
    /// ∂F/∂W and ∂F/∂F* at the sample.
    pub sensitivity: TensionSensitivity<CABLE_COUNT>,
}

impl Mechanism {
    /// The model at `t` with `inputs` and its tension derivatives (see the module docs).
    /// Allocation free.
    pub fn linearize(
        &self,
        parameters: &Parameters,
        t: f64,
        inputs: &Inputs,
    ) -> Result<Linearization, NotDifferentiable> {
        if !matches!(
            parameters.allocator,
            AllocatorKind::Exact | AllocatorKind::Clarabel
        ) {
            return Err(NotDifferentiable::Allocator(parameters.allocator));
        }
        let m = self.mechanics(t, &inputs.external);
        let bounds = tension_bounds(parameters);
        let (solution, _) = solve_exact(&m.cables.structure, &m.wrench, &bounds);
        let sensitivity = sensitivity_at(
            &m.cables.structure,
            &solution.tensions,
            solution.status,
            &bounds,
        )?;
        let sample = Sample {
            time: t,
            concentrator: m.attitude.concentrator,
            pv: m.attitude.pv,
            lengths: m.cables.lengths,
            length_rates: m.length_rates,
            structure: m.cables.structure,
            wrench: m.wrench,
            tensions: solution.tensions,
            status: solution.status,
            residual: solution.residual,
            rate_limit_held: true,
        };
        Ok(Linearization {
            sample,
            sensitivity,
        })
    }
}

impl Linearization {
    /// The directional derivative along `seed` of the record [`Mechanism::step`] returns at
    /// this instant with `inputs`, given the running criteria `before` *before* this instant's
    /// sample. Allocation free.
    pub fn tangent(
        &self,
        parameters: &Parameters,
        inputs: &Inputs,
        before: &CriteriaMonitor,
        seed: &Seed,
    ) -> DayRecord {
        let s = &self.sample;
        let mut dw = [0.0; 6];
        for (d, x) in dw.iter_mut().zip(&seed.inputs[..6]) {
            *d = -x;
        }
        let mut d_temp = [0.0; CABLE_COUNT];
        d_temp.copy_from_slice(&seed.inputs[6..]);
        let df = self.sensitivity.apply(&dw, seed.tension_target);

        let (f_rates, t_rates) =
            before.rates_after(s.time, &s.tensions, &inputs.cable_temperatures);

        // 1/EA; a rigid cable (the default EA = f64::MAX: 1/EA is subnormal) has no elastic
        // terms, exactly as its outputs (L0 = L bit for bit) — and subnormal arithmetic would
        // cost ~100 cycles per operation
        let inv_ea = 1.0 / parameters.cable_stiffness;
        let inv_ea = if inv_ea < f64::MIN_POSITIVE {
            0.0
        } else {
            inv_ea
        };
        let alpha = parameters.thermal_expansion;
        // every Real output starts as "no derivative" (NaN) unless it depends on no input
        // (0): an output the lines below do not write is refused, never a silent 0
        let mut r = DayRecord {
            tensions: df,
            wrench: dw,
            ..*DayRecord::tangent_template()
        };
        let powers = winch::winch_powers(&s.tensions, &s.length_rates);
        for ((p, l), d) in r.winch_powers.iter_mut().zip(&s.length_rates).zip(&df) {
            *p = -l * d;
        }
        let d_power = (
            r.winch_powers.iter().sum::<f64>(),
            powers
                .iter()
                .zip(&r.winch_powers)
                .filter(|(p, _)| **p > 0.0)
                .map(|(_, d)| d)
                .sum::<f64>(),
        );
        r.winch_power = d_power.0;
        r.winch_power_drawn = d_power.1;
        let c = before.push_tangent(s.time, &s.tensions, &df, &d_temp, d_power);
        for j in 0..CABLE_COUNT {
            // = 1 exactly for a rigid cable (F/EA is below half an ulp of 1)
            let s_e = if inv_ea == 0.0 {
                1.0
            } else {
                winch::elastic_factor(parameters, s.tensions[j])
            };
            let s_t = winch::thermal_factor(parameters, inputs.cable_temperatures[j]);
            let l0 = s.lengths[j] / (s_e * s_t);
            let ds_e = df[j] * inv_ea;
            let ds_t = alpha * d_temp[j];
            let rel = ds_e / s_e + ds_t / s_t;
            let dl0 = -l0 * rel;
            r.unstretched_lengths[j] = dl0;
            // rate = L̇/(s_E s_T) − L0 [(Ḟ/EA)/s_E + α_T Ṫ/s_T]
            let (f_rate, t_rate) = (f_rates[j], t_rates[j]);
            let bracket = (f_rate * inv_ea) / s_e + alpha * t_rate / s_t;
            let d_bracket = (c.tension_rates[j] * inv_ea) / s_e
                - (f_rate * inv_ea) * ds_e / (s_e * s_e)
                + alpha * c.temperature_rates[j] / s_t
                - alpha * t_rate * ds_t / (s_t * s_t);
            r.unstretched_length_rates[j] =
                -s.length_rates[j] / (s_e * s_t) * rel - dl0 * bracket - l0 * d_bracket;
        }
        // the linearisation exists only where the allocation solves J_b F = W (feasible, on
        // its active set): the residual stays 0 to first order
        r.residual = 0.0;
        r.max_tension_step = c.max_step;
        r.max_tension_second_difference = c.max_second_difference;
        r.winch_energy = c.energy;
        r.winch_energy_drawn = c.energy_drawn;
        r
    }
}
