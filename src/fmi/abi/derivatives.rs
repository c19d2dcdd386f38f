//! `fmi2GetDirectionalDerivative`: the exact derivatives of the model
//! ([`crate::fmi::model::FmuModel::tangent`], via
//! [`crate::fmi::instance::InstanceData::directional_derivative`], which FMI 3.0 can share).
//! A model without them (`providesDirectionalDerivative="false"`) logs and returns
//! `fmi2Error`. Every argument is checked before the model is asked; a rejected call leaves
//! the instance unchanged.

use super::guard::{c_slice, c_slice_mut, guard, reject};
use super::values::refresh_for_get;
use super::{Fmi2Component, Fmi2ValueReference};
use crate::fmi::state::Function;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// `fmi2GetDirectionalDerivative`: `dvUnknown = (∂ unknowns / ∂ knowns) · dvKnown` at the
/// current point (outputs re-evaluated first when inputs changed, as a get would).
///
/// # Safety
/// `c` NULL or a live instance; `vUnknown_ref`/`dvUnknown` NULL or arrays of `nUnknown`,
/// `vKnown_ref`/`dvKnown` NULL or arrays of `nKnown` elements.
pub unsafe fn fmi2GetDirectionalDerivative<M: Fmu>(
    c: Fmi2Component,
    vUnknown_ref: *const Fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const Fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const f64,
    dvUnknown: *mut f64,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::GetDirectionalDerivative, |inst| {
            if !M::PROVIDES_DIRECTIONAL_DERIVATIVE {
                return Err(reject(
                    "directional derivatives are not provided (providesDirectionalDerivative = false)",
                ));
            }
            // SAFETY: caller contract on the arrays.
            let unknowns = c_slice(vUnknown_ref, nUnknown, "vUnknown_ref")?;
            let knowns = c_slice(vKnown_ref, nKnown, "vKnown_ref")?;
            let seed = c_slice(dvKnown, nKnown, "dvKnown")?;
            let out = c_slice_mut(dvUnknown, nUnknown, "dvUnknown")?;
            let status = refresh_for_get(inst, unknowns)?;
            inst.data
                .directional_derivative(unknowns, knowns, seed, out)
                .map_err(reject)?;
            Ok(status)
        })
    }
}
