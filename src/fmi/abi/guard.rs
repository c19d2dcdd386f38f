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
use crate::fmi::logging::{Category, Logger};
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

/// What the one guard ([`run`]) needs from an instance of either standard.
pub(super) trait Guarded {
    /// The instance's logger.
    fn logger(&self) -> &Logger;
    /// The state after a call that ended with `status`: `fatal` after a fatal status,
    /// the standard's state after failed work (`escalate`: FMI 2.0 error, FMI 3.0
    /// Terminated), unchanged after a rejected call.
    fn escalate(&mut self, status: Status, escalate: bool);
}

/// The value of type `T` behind `c`, if `c` is non-NULL and starts with `tag` (every
/// instance and FMU state of this crate is `#[repr(C)]` with its tag as first field).
///
/// # Safety
/// `c` must be NULL or a pointer this crate handed out for a value whose first field is a
/// `u64` tag (a live one of type `T` when the tag is `tag`), not freed, not used
/// concurrently from another thread (instance functions need not be thread-safe).
pub(super) unsafe fn tagged<'a, T>(c: *mut std::ffi::c_void, tag: u64) -> Option<&'a mut T> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the contract `c` points to a live value whose first field is the tag
    // (same offset for every model and standard, read before the type-specific part), so
    // another model's or standard's instance is refused here.
    let found = unsafe { *c.cast::<u64>() };
    if found != tag {
        return None;
    }
    // SAFETY: as above; the tag says it is a `T`, exclusively accessed during this call.
    Some(unsafe { &mut *c.cast::<T>() })
}

/// The instance behind `c`, if `c` is non-NULL and carries the live-instance tag.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed, not used
/// concurrently from another thread (FMI 2.0: instance functions need not be thread-safe).
pub(super) unsafe fn instance<'a, M: Fmu>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    // SAFETY: forwarded caller contract.
    unsafe { tagged::<Instance<M>>(c, M::INSTANCE_TAG) }
}

/// The one guard of both standards, after the standard's own refusals (interface, unsupported
/// kinds): the state check (`allowed`, `state` its name), the `logFmiCalls` trace,
/// `catch_unwind` (a panic is logged and becomes Fatal; no panic crosses the C boundary) and
/// the escalation of failures ([`Guarded::escalate`]).
pub(super) fn run<I: Guarded, F>(
    inst: &mut I,
    name: &str,
    allowed: bool,
    state: &str,
    body: F,
) -> Status
where
    F: FnOnce(&mut I) -> Result<Status, Failure>,
{
    if !allowed {
        log(
            inst,
            Status::Error,
            &format!("{name}: illegal call sequence: not allowed in state {state}"),
        );
        return Status::Error;
    }
    if inst.logger().enabled(Category::FmiCalls) {
        inst.logger().log(
            Status::Ok,
            Category::FmiCalls,
            &format!("{name} (state {state})"),
        );
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => {
            log(
                inst,
                failure.status,
                &format!("{name}: {}", failure.message),
            );
            inst.escalate(failure.status, failure.escalate);
            failure.status
        }
        Err(payload) => {
            let text = panic_text(payload.as_ref());
            inst.escalate(Status::Fatal, true);
            log(
                inst,
                Status::Fatal,
                &format!("{name}: internal error (panic: {text}); the instance is unusable"),
            );
            Status::Fatal
        }
    }
}

/// Log `message` in the category of `status`.
pub(super) fn log<I: Guarded>(inst: &I, status: Status, message: &str) {
    inst.logger()
        .log(status, Category::for_status(status), message);
}

/// The FMI 2.0 guard (see the module docs): the interface check, then [`run`].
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
    run(instance, name, is_allowed(f, state), state.name(), body)
}

impl<M: Fmu> Guarded for Instance<M> {
    fn logger(&self) -> &Logger {
        &self.logger
    }
    fn escalate(&mut self, status: Status, escalate: bool) {
        if status == Status::Fatal {
            self.data.enter(State::Fatal);
        } else if escalate && status == Status::Error {
            self.data.enter(self.failed);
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
