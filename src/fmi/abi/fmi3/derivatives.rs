//! `fmi3GetDirectionalDerivative`: the FMI 2.0 implementation
//! ([`crate::fmi::instance::InstanceData::directional_derivative`], the model's exact
//! [`crate::fmi::model::FmuModel::tangent`]) on the scalar elements of the FMI 3.0 variables:
//! each unknown and known value reference stands for all its elements in order, `nSeed` must
//! equal the element count of the knowns and `nSensitivity` that of the unknowns. Every
//! argument is checked before the model is asked; a rejected call leaves the instance
//! unchanged. The element lists are collected on the heap (at most the 126 scalars).

use super::{Fmi3Instance, Fmi3ValueReference, Instance3, guard3};
use crate::fmi::abi::guard::{Failure, c_slice, c_slice_mut, reject};
use crate::fmi::abi::values::refresh_outputs;
use crate::fmi::fmi3::state::Function;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// The FMI 2.0 scalar value references of the elements of `vrs`, in order.
fn elements<M: Fmu>(vrs: &[Fmi3ValueReference], what: &str) -> Result<Vec<u32>, Failure> {
    let mut out = Vec::new();
    for &vr in vrs {
        let v = M::table3()
            .by_vr(vr)
            .ok_or_else(|| reject(format!("unknown value reference {vr} ({what})")))?;
        out.extend(v.elements.iter().map(|e| e.vr));
    }
    Ok(out)
}

/// `fmi3GetDirectionalDerivative`: `sensitivity = (∂ unknowns / ∂ knowns) · seed` at the
/// current point (outputs re-evaluated first when inputs changed, as a get would).
///
/// # Safety
/// `instance` NULL or live; `unknowns` NULL or `nUnknowns` elements, `knowns` NULL or
/// `nKnowns`, `seed` NULL or `nSeed`, `sensitivity` NULL or `nSensitivity` elements.
#[allow(clippy::too_many_arguments)] // the signature of fmi3FunctionTypes.h
pub unsafe fn fmi3GetDirectionalDerivative<M: Fmu>(
    instance: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const Fmi3ValueReference,
    nKnowns: usize,
    seed: *const f64,
    nSeed: usize,
    sensitivity: *mut f64,
    nSensitivity: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(
            instance,
            Function::GetDirectionalDerivative,
            |inst: &mut Instance3<M>| {
                if !M::PROVIDES_DIRECTIONAL_DERIVATIVE {
                    return Err(reject(
                        "directional derivatives are not provided (providesDirectionalDerivatives = false)",
                    ));
                }
                // SAFETY: caller contract on the arrays.
                let unknown_vrs = c_slice(unknowns, nUnknowns, "unknowns")?;
                let known_vrs = c_slice(knowns, nKnowns, "knowns")?;
                let u = elements::<M>(unknown_vrs, "unknowns")?;
                let k = elements::<M>(known_vrs, "knowns")?;
                if nSeed != k.len() {
                    return Err(reject(format!(
                        "expected nSeed = {} (the element count of the {nKnowns} knowns) but was {nSeed}",
                        k.len()
                    )));
                }
                if nSensitivity != u.len() {
                    return Err(reject(format!(
                        "expected nSensitivity = {} (the element count of the {nUnknowns} unknowns) but was {nSensitivity}",
                        u.len()
                    )));
                }
                // SAFETY: caller contract on the arrays.
                let seed = c_slice(seed, nSeed, "seed")?;
                let out = c_slice_mut(sensitivity, nSensitivity, "sensitivity")?;
                let status = refresh_outputs(&mut inst.data, &inst.logger, true)?;
                inst.data
                    .directional_derivative(&u, &k, seed, out)
                    .map_err(|e| reject(e.replace("fmi2", "fmi3")))?;
                Ok(status)
            },
        )
    }
}
