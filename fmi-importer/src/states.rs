//! What both standards' instances do the same way, written once: turning a returned status
//! into a [`Result`] with the last log messages ([`failure`]) and the FMU-state round trips
//! (get, serialize, deserialize: [`get`], [`serialize`]). `Instance` (FMI 2.0) and
//! `fmi3::Instance3` pass their own C calls (names, pointer types) as closures.

use std::ffi::{c_int, c_void};

use crate::{Error, LogSink, Result, Status};

/// The error of call `what` that returned `raw` (`returned` says it, e.g. `status 3` or
/// `3 (not fmi2OK)`), with the last three log messages.
pub(crate) fn failure(sink: &LogSink, what: &str, raw: c_int, returned: &str) -> Error {
    let last: Vec<String> = sink
        .records()
        .iter()
        .rev()
        .take(3)
        .map(|r| r.message.clone())
        .collect();
    Error {
        status: Status::from_raw(raw),
        message: format!("{what} returned {returned}; last log messages: {last:?}"),
    }
}

/// `Ok(status)` for OK/Warning, else the [`failure`] of `what`.
pub(crate) fn check(sink: &LogSink, what: &str, raw: c_int) -> Result<Status> {
    match Status::from_raw(raw) {
        Some(s @ (Status::Ok | Status::Warning)) => Ok(s),
        _ => Err(failure(sink, what, raw, &format!("status {raw}"))),
    }
}

/// A state the FMU allocates through `call(&mut state)` (get, deserialize), checked as
/// `what`.
pub(crate) fn get(
    sink: &LogSink,
    what: &str,
    call: impl FnOnce(*mut *mut c_void) -> c_int,
) -> Result<*mut c_void> {
    let mut state: *mut c_void = std::ptr::null_mut();
    check(sink, what, call(&mut state))?;
    Ok(state)
}

/// The serialized bytes of a state: `size(&mut n)` (checked as `names.0`), then
/// `write(buffer of n bytes)` (checked as `names.1`).
pub(crate) fn serialize(
    sink: &LogSink,
    names: (&str, &str),
    size: impl FnOnce(&mut usize) -> c_int,
    write: impl FnOnce(&mut [u8]) -> c_int,
) -> Result<Vec<u8>> {
    let mut n = 0usize;
    check(sink, names.0, size(&mut n))?;
    let mut bytes = vec![0u8; n];
    check(sink, names.1, write(&mut bytes))?;
    Ok(bytes)
}
