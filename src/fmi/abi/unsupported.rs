//! What this FMU does not provide: the Model Exchange functions (stubs exported so that
//! importers resolving every symbol load the binary; the guard logs and returns `fmi2Error`)
//! and the derivative functions (`providesDirectionalDerivative="false"`,
//! `canInterpolateInputs="false"`, `maxOutputDerivativeOrder="0"`). None reads its array
//! arguments.

use crate::fmi::model::FmuModel;
use std::ffi::{c_int, c_void};

use super::guard::{guard, reject};
use super::{Fmi2Component, Fmi2ValueReference};
use crate::fmi::state::Function;
use crate::fmi::status::Status;

/// Log `reason` (prefixed with the function name) and return `fmi2Error`, unless the guard
/// refuses the call first.
///
/// # Safety
/// `c` NULL or a live instance.
unsafe fn not_provided<M: FmuModel>(c: Fmi2Component, f: Function, reason: &'static str) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { guard::<M, _>(c, f, |_inst| Err(reject(reason))) }
}

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative="false"`).
///
/// # Safety
/// `c` NULL or a live instance (the arrays are not read).
pub unsafe fn fmi2GetDirectionalDerivative<M: FmuModel>(
    c: Fmi2Component,
    vUnknown_ref: *const Fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const Fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const f64,
    dvUnknown: *mut f64,
) -> Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    // SAFETY: forwarded caller contract.
    unsafe {
        not_provided::<M>(
            c,
            Function::GetDirectionalDerivative,
            "directional derivatives are not provided (providesDirectionalDerivative = false)",
        )
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs="false"`).
///
/// # Safety
/// `c` NULL or a live instance (the arrays are not read).
pub unsafe fn fmi2SetRealInputDerivatives<M: FmuModel>(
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
pub unsafe fn fmi2GetRealOutputDerivatives<M: FmuModel>(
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

/// One exported Model Exchange stub; the guard refuses every ME function of this CS-only FMU
/// with a logged `fmi2Error` (the body is never reached).
macro_rules! me_stub {
    ($fname:ident, $func:expr $(, $arg:ident : $ty:ty)*) => {
        /// Model Exchange stub: logs and returns `fmi2Error`.
        ///
        /// # Safety
        /// `c` NULL or a live instance (other arguments are not read).
        pub unsafe fn $fname<M: FmuModel>(c: Fmi2Component $(, $arg: $ty)*) -> Status {
            $(let _ = $arg;)*
            // SAFETY: forwarded caller contract.
            unsafe { not_provided::<M>(c, $func, "Model Exchange is not supported") }
        }
    };
}

me_stub!(fmi2EnterEventMode, Function::EnterEventMode);
me_stub!(fmi2NewDiscreteStates, Function::NewDiscreteStates, eventInfo: *mut c_void);
me_stub!(
    fmi2EnterContinuousTimeMode,
    Function::EnterContinuousTimeMode
);
me_stub!(
    fmi2CompletedIntegratorStep,
    Function::CompletedIntegratorStep,
    noSetFMUStatePriorToCurrentPoint: c_int,
    enterEventMode: *mut c_int,
    terminateSimulation: *mut c_int
);
me_stub!(fmi2SetTime, Function::SetTime, time: f64);
me_stub!(fmi2SetContinuousStates, Function::SetContinuousStates, x: *const f64, nx: usize);
me_stub!(fmi2GetDerivatives, Function::GetDerivatives, derivatives: *mut f64, nx: usize);
me_stub!(fmi2GetEventIndicators, Function::GetEventIndicators, eventIndicators: *mut f64, ni: usize);
me_stub!(fmi2GetContinuousStates, Function::GetContinuousStates, x: *mut f64, nx: usize);
me_stub!(
    fmi2GetNominalsOfContinuousStates,
    Function::GetNominalsOfContinuousStates,
    x_nominal: *mut f64,
    nx: usize
);
