//! Directional derivatives of the outputs ([`InstanceData::directional_derivative`]): the
//! argument checks and the mapping of value references to the model's knowns and unknowns.

use super::super::model::{DerivativeError, Known};
use super::super::tables::Fmu;
use super::super::variables::{Accessor, Causality, VarType, Variable};
use super::InstanceData;
use crate::model::table::Derivative;

impl<M: Fmu> InstanceData<M> {
    /// Directional derivatives of the outputs at the current point (FMI 2.0
    /// `fmi2GetDirectionalDerivative`; FMI 3.0 `fmi3GetDirectionalDerivative` can call the same):
    /// `sensitivity[i] = Σ_k ∂unknown_i/∂known_k · seed[k]`. Unknowns are Real outputs, knowns
    /// inputs (or the parameters the model accepts, [`crate::fmi::model::FmuModel::tangent`]); the outputs must be
    /// current ([`Self::refresh_outputs`] first). Nothing changes but the model cache; every
    /// argument is checked before the model is asked. Errors name the variable.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), String> {
        if unknowns.len() != sensitivity.len() || knowns.len() != seed.len() {
            return Err(format!(
                "expected as many sensitivities as unknowns ({}) and seeds as knowns ({}) but \
                 were {} and {}",
                unknowns.len(),
                knowns.len(),
                sensitivity.len(),
                seed.len()
            ));
        }
        let table = M::table();
        for &vr in unknowns {
            let v = table
                .by_vr(vr)
                .ok_or_else(|| format!("unknown value reference {vr} (vUnknown_ref)"))?;
            if v.causality != Causality::Output || v.var_type != VarType::Real {
                return Err(format!(
                    "unknown {} (vr = {vr}) must be a Real output but is a {} {}",
                    v.name,
                    v.var_type.xml_name(),
                    v.causality.xml_name()
                ));
            }
        }
        for (&vr, &x) in knowns.iter().zip(seed) {
            let v = table
                .by_vr(vr)
                .ok_or_else(|| format!("unknown value reference {vr} (vKnown_ref)"))?;
            if known_of(v).is_none() {
                return Err(format!(
                    "known {} (vr = {vr}) must be a Real input or parameter but is a {} {}",
                    v.name,
                    v.var_type.xml_name(),
                    v.causality.xml_name()
                ));
            }
            if !x.is_finite() {
                return Err(format!(
                    "seed of {} (vr = {vr}) must be finite but was {x}",
                    v.name
                ));
            }
        }
        if self.tunables_pending {
            return Err(
                "tunable parameters changed since the outputs were computed; derivatives are \
                 available again after the next step"
                    .to_string(),
            );
        }
        if !self.outputs_valid {
            return Err("the outputs are not computed yet".to_string());
        }
        self.ensure_model().map_err(|e| e.to_string())?;
        let Self {
            model,
            parameters,
            criteria_before,
            inputs,
            time,
            ..
        } = self;
        let Some(cache) = model.as_mut() else {
            return Err("internal: model missing".to_string());
        };
        let mut pairs = knowns.iter().zip(seed).filter_map(|(&vr, &x)| {
            let v = table.by_vr(vr)?;
            Some((known_of(v)?, x))
        });
        let tangent = M::tangent(
            cache,
            parameters,
            *time,
            inputs,
            criteria_before,
            &mut pairs,
        )
        .map_err(|e| match e {
            DerivativeError::NotProvided => "directional derivatives are not provided \
                     (providesDirectionalDerivative = false)"
                .to_string(),
            DerivativeError::Known(what) => {
                format!("no derivative with respect to {what}")
            }
            DerivativeError::NotDifferentiable(why) => {
                format!("no derivative at t = {}: {why}", self.time)
            }
        })?;
        // every unknown first (a refused one leaves `sensitivity` untouched), then write
        let read = |vr: u32| match table.by_vr(vr) {
            Some(v) => match v.accessor {
                Accessor::Output(spec, k) => {
                    let x = spec.read(&tangent, k);
                    if x.is_nan() {
                        let why = match spec.derivative {
                            Derivative::Refused(reason) => reason,
                            Derivative::Exact => "not provided at this point",
                        };
                        Err(format!("no derivative of {} (vr = {vr}): {why}", v.name))
                    } else {
                        Ok(x)
                    }
                }
                _ => Err(format!("unknown value reference {vr} (vUnknown_ref)")),
            },
            None => Err(format!("unknown value reference {vr} (vUnknown_ref)")),
        };
        for &vr in unknowns {
            read(vr)?;
        }
        for (&vr, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            *out = read(vr)?;
        }
        Ok(())
    }
}

/// The known of a directional derivative behind a Real input or parameter.
fn known_of<M: Fmu>(v: &Variable<M>) -> Option<Known<M>> {
    if v.var_type != VarType::Real {
        return None;
    }
    match v.accessor {
        Accessor::Input(i) => Some(Known::Input(i)),
        Accessor::Parameter(spec, k) => Some(Known::Parameter(spec, k)),
        _ => None,
    }
}
