//! Status inquiry (`fmi2GetStatus`, `fmi2Get{Real,Integer,Boolean,String}Status`) and
//! `fmi2CancelStep`. `fmi2DoStep` is synchronous (never `fmi2Pending`), so only
//! `fmi2LastSuccessfulTime` (Real) and `fmi2Terminated` (Boolean) are available; other kinds
//! return `fmi2Discard` with a log message (FMI 2.0 §4.2.3).

use crate::fmi::tables::Fmu;
use std::ffi::{c_char, c_int};

use super::Fmi2Component;
use super::guard::{Failure, discard, guard, reject, write_out};
use crate::fmi::state::Function;
use crate::fmi::status::{Status, StatusKind};

fn kind(raw: c_int) -> Result<StatusKind, Failure> {
    StatusKind::from_raw(raw).ok_or_else(|| reject(format!("unknown fmi2StatusKind {raw}")))
}

/// The common body of the status queries: the kind, a non-NULL `value`, then `read`.
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid for a write.
unsafe fn status_query<M: Fmu, T>(
    c: Fmi2Component,
    f: Function,
    s: c_int,
    value: *mut T,
    type_name: &str,
    read: impl FnOnce(StatusKind, &super::Instance<M>) -> Option<T>,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, f, |inst| {
            let kind = kind(s)?;
            if value.is_null() {
                return Err(reject("value is NULL"));
            }
            match read(kind, inst) {
                Some(x) => {
                    // SAFETY: non-NULL, valid per the caller contract.
                    write_out(value, x, "value")?;
                    Ok(Status::Ok)
                }
                None => Err(discard(format!(
                    "{} is not available as {type_name}",
                    kind.name()
                ))),
            }
        })
    }
}

/// `fmi2GetStatus`: no status kind is available as `fmi2Status`.
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
pub unsafe fn fmi2GetStatus<M: Fmu>(c: Fmi2Component, s: c_int, value: *mut c_int) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        status_query::<M, _>(
            c,
            Function::GetStatus,
            s,
            value,
            "fmi2Status: fmi2DoStep is synchronous",
            |_, _| None,
        )
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is available.
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
pub unsafe fn fmi2GetRealStatus<M: Fmu>(c: Fmi2Component, s: c_int, value: *mut f64) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        status_query::<M, _>(
            c,
            Function::GetRealStatus,
            s,
            value,
            "fmi2Real",
            |k, inst| {
                (k == StatusKind::LastSuccessfulTime).then_some(inst.data.last_successful_time())
            },
        )
    }
}

/// `fmi2GetIntegerStatus`: no integer status exists.
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
pub unsafe fn fmi2GetIntegerStatus<M: Fmu>(
    c: Fmi2Component,
    s: c_int,
    value: *mut c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        status_query::<M, _>(
            c,
            Function::GetIntegerStatus,
            s,
            value,
            "fmi2Integer",
            |_, _| None,
        )
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is available (this FMU never asks to stop).
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
pub unsafe fn fmi2GetBooleanStatus<M: Fmu>(
    c: Fmi2Component,
    s: c_int,
    value: *mut c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        status_query::<M, _>(
            c,
            Function::GetBooleanStatus,
            s,
            value,
            "fmi2Boolean",
            // the FMU never asks the master to stop the simulation
            |k, _inst| (k == StatusKind::Terminated).then_some(0),
        )
    }
}

/// `fmi2GetStringStatus`: no string status exists (fmi2PendingStatus needs fmi2Pending).
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
pub unsafe fn fmi2GetStringStatus<M: Fmu>(
    c: Fmi2Component,
    s: c_int,
    value: *mut *const c_char,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        status_query::<M, _>(
            c,
            Function::GetStringStatus,
            s,
            value,
            "fmi2String",
            |_, _| None,
        )
    }
}

/// `fmi2CancelStep`: only legal in stepInProgress, which this synchronous FMU never enters.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2CancelStep<M: Fmu>(c: Fmi2Component) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::CancelStep, |_inst| {
            Err(reject(
                "fmi2DoStep is synchronous; there is no step to cancel",
            ))
        })
    }
}
