//! What this FMU does not provide: the input/output derivative functions of co-simulation (`canInterpolateInputs="false"`,
//! `maxOutputDerivativeOrder="0"`). None reads its array arguments.

use crate::fmi::tables::Fmu;
use std::ffi::c_int;

use super::guard::{guard, reject};
use super::{Fmi2Component, Fmi2ValueReference};
use crate::fmi::state::Function;
use crate::fmi::status::Status;

/// Log `reason` (prefixed with the function name) and return `fmi2Error`, unless the guard
/// refuses the call first.
///
/// # Safety
/// `c` NULL or a live instance.
unsafe fn not_provided<M: Fmu>(c: Fmi2Component, f: Function, reason: &'static str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { guard::<M, _>(c, f, |_inst| Err(reject(reason))) }
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs="false"`).
///
/// # Safety
/// `c` NULL or a live instance (the arrays are not read).
pub unsafe fn fmi2SetRealInputDerivatives<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *const f64,
) -> Status {
    let _ = (vr, nvr, order, value);
    // SAFETY: forwarded caller contract.
    unsafe {
        not_provided::<M>(
            c,
            Function::SetRealInputDerivatives,
            "input derivatives are not supported (canInterpolateInputs = false)",
        )
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder="0"`).
///
/// # Safety
/// `c` NULL or a live instance (the arrays are not read).
pub unsafe fn fmi2GetRealOutputDerivatives<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *mut f64,
) -> Status {
    let _ = (vr, nvr, order, value);
    // SAFETY: forwarded caller contract.
    unsafe {
        not_provided::<M>(
            c,
            Function::GetRealOutputDerivatives,
            "output derivatives are not supported (maxOutputDerivativeOrder = 0)",
        )
    }
}
