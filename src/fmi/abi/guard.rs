//! The single entry-point guard every instance function goes through, and the checked
//! conversions of C arguments (arrays, value references) it hands to the function bodies.
//!
//! [`guard`]: NULL check, a tag check against foreign pointers, the interface check (a
//! co-simulation function on a Model Exchange instance and vice versa is refused), the
//! state check against [`crate::fmi::state::FUNCTIONS`], the `logFmiCalls` trace,
//! `catch_unwind` (a panic is logged and becomes `fmi2Fatal`; no panic crosses the C boundary)
//! and status escalation (a failed call moves the instance to `error`, `fmi2Fatal` to `fatal`).

use std::panic::{AssertUnwindSafe, catch_unwind};

use super::{Fmi2Component, Fmi2ValueReference, Instance};
use crate::fmi::logging::Category;
use crate::fmi::state::{Function, State, is_allowed, is_available};
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;
use crate::fmi::variables::Variable;

/// How an instance function ends when it does not succeed.
#[derive(Debug)]
pub(super) struct Failure {
    pub(super) status: Status,
    pub(super) message: String,
    /// Move the instance to the error (or fatal) state.
    pub(super) escalate: bool,
}

/// Rejected call: log, return Error, instance unchanged.
pub(super) fn reject(message: impl Into<String>) -> Failure {
    Failure {
        status: Status::Error,
        message: message.into(),
        escalate: false,
    }
}

/// Failed work: log, return Error, instance → error state.
pub(super) fn fail(message: impl Into<String>) -> Failure {
    Failure {
        status: Status::Error,
        message: message.into(),
        escalate: true,
    }
}

/// Not available (status queries): log, return Discard, instance unchanged.
pub(super) fn discard(message: impl Into<String>) -> Failure {
    Failure {
        status: Status::Discard,
        message: message.into(),
        escalate: false,
    }
}

pub(super) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The instance behind `c`, if `c` is non-NULL and carries the live-instance tag.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed, not used
/// concurrently from another thread (FMI 2.0: instance functions need not be thread-safe).
pub(super) unsafe fn instance<'a, M: Fmu>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per this function's contract `c` points to a live `Instance` created by
    // `Box::into_raw` in fmi2Instantiate, exclusively accessed during this call.
    // The tag is the first field of every `Instance<M>` (same offset for every model, it is
    // read before the model-specific part), so another model's instance is refused here.
    let tag = unsafe { *c.cast::<u64>() };
    if tag != M::INSTANCE_TAG {
        return None;
    }
    // SAFETY: as above; the tag says it is an `Instance<M>`.
    Some(unsafe { &mut *c.cast::<Instance<M>>() })
}

/// The single entry-point guard (see the module docs).
///
/// # Safety
/// As [`instance`]: `c` NULL or a live instance, not used concurrently.
pub(super) unsafe fn guard<M: Fmu, F>(c: Fmi2Component, f: Function, body: F) -> Status
where
    F: FnOnce(&mut Instance<M>) -> Result<Status, Failure>,
{
    // SAFETY: forwarded caller contract.
    let Some(instance) = (unsafe { instance::<M>(c) }) else {
        return Status::Error;
    };
    let name = f.name();
    if !is_available(f, instance.interface) {
        instance.log(
            Status::Error,
            &format!(
                "{name}: illegal call: a {} function, but the instance was instantiated for {}",
                f.spec().interface.name(),
                instance.interface.name()
            ),
        );
        return Status::Error;
    }
    let state = instance.data.state();
    if !is_allowed(f, state) {
        instance.log(
            Status::Error,
            &format!(
                "{name}: illegal call sequence: not allowed in state {}",
                state.name()
            ),
        );
        return Status::Error;
    }
    if instance.logger.enabled(Category::FmiCalls) {
        instance.logger.log(
            Status::Ok,
            Category::FmiCalls,
            &format!("{name} (state {})", state.name()),
        );
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            instance.log(failure.status, &format!("{name}: {}", failure.message));
            if failure.status == Status::Fatal {
                instance.data.enter(State::Fatal);
            } else if failure.escalate && failure.status == Status::Error {
                instance.data.enter(State::Error);
            }
            failure.status
        }
        Err(payload) => {
            let text = panic_text(payload.as_ref());
            instance.data.enter(State::Fatal);
            instance.log(
                Status::Fatal,
                &format!("{name}: internal error (panic: {text}); the instance is unusable"),
            );
            Status::Fatal
        }
    }
}

/// Borrow a C array of `n` elements; `n == 0` gives an empty slice whatever `p` is.
///
/// # Safety
/// If `n > 0` and `p` is non-NULL, `p` must point to `n` valid, initialised `T`s that stay
/// valid and unaliased by writers for `'a`.
pub(super) unsafe fn c_slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(reject(format!("{what} is NULL but its length is {n}")));
    }
    // SAFETY: non-NULL, and the caller guarantees `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable variant of [`c_slice`].
///
/// # Safety
/// If `n > 0` and `p` is non-NULL, `p` must point to `n` writable `T`s, exclusively ours for
/// `'a`.
pub(super) unsafe fn c_slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(reject(format!("{what} is NULL but its length is {n}")));
    }
    // SAFETY: non-NULL, and the caller guarantees `n` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Write `value` through an out pointer, rejecting NULL.
///
/// # Safety
/// `p` must be NULL or valid for a write of one `T`.
pub(super) unsafe fn write_out<T>(p: *mut T, value: T, what: &str) -> Result<(), Failure> {
    if p.is_null() {
        return Err(reject(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL and valid for writes (caller contract).
    unsafe { p.write(value) };
    Ok(())
}

/// The variable of a value reference.
pub(super) fn lookup<M: Fmu>(vr: Fmi2ValueReference) -> Result<&'static Variable<M>, Failure> {
    M::table()
        .by_vr(vr)
        .ok_or_else(|| reject(format!("unknown value reference {vr}")))
}
