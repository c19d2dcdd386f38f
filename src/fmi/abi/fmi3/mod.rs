//! The exported FMI 3.0 C ABI: all 75 `fmi3*` functions of `fmi3Functions.h` over the shared
//! instance core. Split like the FMI 2.0 ABI: the one guard here (`guard3`: NULL and tag
//! check, the state check against [`crate::fmi::fmi3::state::FUNCTIONS`], the `logFmiCalls`
//! trace, `catch_unwind` → `fmi3Fatal`, escalation: failed work → Terminated, fatal → fatal);
//! `lifecycle` (version, logging, instantiation, initialization, terminate, reset, `fmi3DoStep`),
//! `values` (`fmi3Get/Set*` with `nValues` checks), `fmu_state`, `unsupported` (Model Exchange,
//! Scheduled Execution, clocks, derivatives, configuration mode) and `export` (the
//! [`crate::export_fmi3!`] macro).
//!
//! An FMI 3.0 instance carries its own tag (`instance_tag`), so an FMI 2.0 function given an
//! FMI 3.0 instance (or the reverse) refuses it.

use std::ffi::{CStr, c_char, c_int, c_void};

use super::guard::{Failure, run, tagged};
use crate::fmi::fmi3::state::{Function, Kind, State, is_allowed};
use crate::fmi::logging::MessageSink;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

mod derivatives;
mod export;
mod fmu_state;
mod lifecycle;
#[cfg(feature = "test-hooks")]
pub mod testing;
mod unsupported;
mod values;

/// The C ABI generic over the model: every `fmi3*` function as `fmi3X::<M>`, called by the
/// `extern "C"` functions that [`crate::export_fmi3!`] generates per cdylib.
pub mod generic {
    pub use super::derivatives::*;
    pub use super::fmu_state::*;
    pub use super::lifecycle::*;
    pub use super::unsupported::*;
    pub use super::values::*;
}

// OmegaCable's FMI 3.0 functions as Rust-callable `extern "C"` items (mangled, not exported:
// the `omega-cable-fmu3` cdylib exports them with `export_fmi3!`), for the tests.
crate::fmi3_functions!(crate::fmi::cable::CableFmu);

/// `fmi3Instance`.
pub type Fmi3Instance = *mut c_void;
/// `fmi3FMUState`.
pub type Fmi3FmuState = *mut c_void;
/// `fmi3ValueReference`.
pub type Fmi3ValueReference = u32;
/// `fmi3Boolean` (C `bool`, one byte; any nonzero byte reads as true).
pub type Fmi3Boolean = u8;

/// `fmi3LogMessageCallback`.
pub type LogMessageFn = unsafe extern "C" fn(
    instance_environment: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// The tag of a live FMI 3.0 instance of `M` (differs from the FMI 2.0 one).
pub const fn instance_tag<M: Fmu>() -> u64 {
    M::INSTANCE_TAG ^ 0x0000_0003_0000_0003
}

/// One FMI 3.0 instance: the one instance type of both standards ([`super::Instance`]),
/// tagged with [`instance_tag`], co-simulation, Terminated after failed work.
type Instance3<M> = super::Instance<M>;

impl<M: Fmu> Instance3<M> {
    /// The FMI 3.0 state: the one of the core's phase ([`State::of_core`]).
    fn state3(&self) -> State {
        State::of_core(self.data.state())
    }
    /// Enter FMI 3.0 state `s` (the core's transition, [`InstanceData::enter`]).
    fn set_state3(&mut self, s: State) {
        self.data.enter(s.core());
    }
}

/// The importer's `logMessage` and `instanceEnvironment`, copied at instantiation.
struct CLogger3 {
    callback: LogMessageFn,
    environment: *mut c_void,
}

impl MessageSink for CLogger3 {
    fn deliver(&self, _instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: the callback was supplied (non-NULL) by the importer at instantiation and
        // stays callable while the instance lives (FMI 3.0 §2.3.1); the strings are valid and
        // NUL-terminated for the duration of the call; the environment is passed back unchanged.
        unsafe {
            (self.callback)(
                self.environment,
                status as c_int,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// Where messages go when the importer passed no `logMessage`.
struct Discard;

impl MessageSink for Discard {
    fn deliver(&self, _: &CStr, _: Status, _: &CStr, _: &CStr) {}
}

/// The instance behind `c`, if non-NULL and tagged as a live FMI 3.0 instance of `M`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi3InstantiateCoSimulation` and not yet freed,
/// not used concurrently.
pub(super) unsafe fn instance3<'a, M: Fmu>(c: Fmi3Instance) -> Option<&'a mut Instance3<M>> {
    // SAFETY: forwarded caller contract.
    unsafe { tagged::<Instance3<M>>(c, instance_tag::<M>()) }
}

/// The FMI 3.0 guard: the refusal of the interfaces this FMU does not implement, then the
/// one guard [`run`].
///
/// # Safety
/// As [`instance3`].
pub(super) unsafe fn guard3<M: Fmu, F>(c: Fmi3Instance, f: Function, body: F) -> Status
where
    F: FnOnce(&mut Instance3<M>) -> Result<Status, Failure>,
{
    // SAFETY: forwarded caller contract.
    let Some(inst) = (unsafe { instance3::<M>(c) }) else {
        return Status::Error;
    };
    let name = f.name();
    match f.spec().kind {
        Kind::ModelExchange => {
            inst.log(
                Status::Error,
                &format!("{name}: Model Exchange is not supported; this FMU implements co-simulation only"),
            );
            return Status::Error;
        }
        Kind::ScheduledExecution => {
            inst.log(
                Status::Error,
                &format!("{name}: Scheduled Execution is not supported; this FMU implements co-simulation only"),
            );
            return Status::Error;
        }
        Kind::Implemented => {}
    }
    let state = inst.state3();
    run(inst, name, is_allowed(f, state), state.name(), body)
}
