//! The exported C ABI: every FMI 2.0 common (25), co-simulation (9) and Model Exchange (10)
//! function. The only place of the FMI layer with `unsafe` code; every other module is
//! `#[forbid(unsafe_code)]`.
//!
//! Split by concern:
//! - `guard`: the one entry-point guard (NULL check, tag check against foreign pointers, the
//!   state check against [`super::state::FUNCTIONS`], `catch_unwind` → `fmi2Fatal`, status
//!   escalation) and the checked conversions of C arrays;
//! - `callbacks`: `fmi2CallbackFunctions` and the one call of the importer's logger;
//! - `lifecycle`: version/platform, debug logging, instantiate/free, setup, initialization,
//!   terminate, reset and `fmi2DoStep`;
//! - `values`: `fmi2Get/Set{Real,Integer,Boolean,String}` through one generic helper;
//! - `fmu_state`: `fmi2Get/Set/FreeFMUstate` and (de)serialization;
//! - `status`: `fmi2Get*Status` and `fmi2CancelStep`;
//! - `derivatives`: `fmi2GetDirectionalDerivative` (the model's [`super::model::FmuModel::tangent`]);
//! - `model_exchange`: the Model Exchange functions (zero continuous states, zero event
//!   indicators; the running criteria commit at `fmi2CompletedIntegratorStep` and
//!   `fmi2NewDiscreteStates`);
//! - `unsupported`: what this FMU does not provide (co-simulation input/output derivatives);
//! - `testing` (cargo feature `test-hooks`, never enabled by `fmu-build`): Rust-only hooks for
//!   the tests (panic injection, forced states).
//!
//! Error handling policy (documented choice): a call that is *rejected* — wrong state, NULL
//! or invalid arguments, unknown value references, wrong types, values that may not be set —
//! logs, returns `fmi2Error` and leaves the instance unchanged (so an importer may correct the
//! call). A call that *fails* while doing its work (invalid parameters at
//! `fmi2ExitInitializationMode`, a condition with `conditionStatus = 3`, a
//! state that cannot be rebuilt) moves the instance to the `error` state, from which only
//! `fmi2Reset`, `fmi2SetFMUstate`, the getters "for debugging" and `fmi2FreeInstance` lead on.
//! A panic moves it to `fatal`.

#![allow(non_snake_case)]

use std::ffi::{CString, c_void};

use super::instance::InstanceData;
use super::logging::{Category, Logger};
use super::model::Outcome;
use super::state::{Interface, State};
use super::tables::Fmu;
use guard::{Failure, fail, reject};

mod callbacks;
mod derivatives;
mod export;
mod fmu_state;
mod guard;
mod lifecycle;
mod model_exchange;
mod snapshot;
mod status;
#[cfg(feature = "test-hooks")]
pub mod testing;
mod unsupported;
mod values;

pub use super::status::{FmuType, Status, StatusKind};
pub use callbacks::{CallbackFunctions, LoggerFn};

/// The C ABI generic over the model: every `fmi2*` function as `fmi2X::<M>`, called by the
/// `extern "C"` functions that [`crate::export_fmi2!`] generates per cdylib.
pub mod generic {
    pub use super::derivatives::*;
    pub use super::fmu_state::*;
    pub use super::lifecycle::*;
    pub use super::model_exchange::*;
    pub use super::status::*;
    pub use super::unsupported::*;
    pub use super::values::*;
}

// OmegaCable's functions as Rust-callable `extern "C"` items (mangled, not exported: the
// `omega-cable-fmu` cdylib exports them with `export_fmi2!`), for the tests.
crate::fmi2_functions!(crate::fmi::cable::CableFmu);

/// `fmi2Component`.
pub type Fmi2Component = *mut c_void;
/// `fmi2FMUstate`.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = u32;

/// Text present in a binary built with the cargo feature `test-hooks` (the message of the
/// injected panic, see `testing`); `fmu-build` refuses to package a binary that contains it.
pub const TEST_HOOKS_MARKER: &str = "omega-cable test-hooks: panic requested in fmi2DoStep";

/// Absolute and relative tolerance of the communication-point check.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// One FMU instance of either standard (what `fmi2Component` and `fmi3Instance` point to);
/// `tag` is the standard's live-instance tag of the model while it lives (`M::INSTANCE_TAG`,
/// `fmi3::instance_tag`: best-effort detection of foreign or freed pointers, and an FMI 2.0
/// function refuses an FMI 3.0 instance and the reverse).
#[repr(C)]
struct Instance<M: Fmu> {
    tag: u64,
    data: InstanceData<M>,
    /// Co-simulation or Model Exchange (`fmuType` of `fmi2Instantiate`; FMI 3.0:
    /// co-simulation), fixed for its life.
    interface: Interface,
    /// The state after failed work (FMI 2.0: error; FMI 3.0: Terminated, §2.3).
    failed: State,
    logger: Logger,
    /// The copied resource location (`fmuResourceLocation`, fmi2-rules I2; FMI 3.0
    /// `resourcePath`); this FMU ships no resources.
    #[cfg_attr(not(feature = "test-hooks"), allow(dead_code))]
    resource_location: Option<CString>,
    /// Test hook: panic in the next `fmi2DoStep` (see `testing`).
    #[cfg(feature = "test-hooks")]
    panic_in_next_step: bool,
}

impl<M: Fmu> Instance<M> {
    /// A freshly instantiated instance (boxed: its address is the C handle).
    fn new(
        tag: u64,
        interface: Interface,
        failed: State,
        logger: Logger,
        resource_location: Option<CString>,
    ) -> Box<Self> {
        Box::new(Self {
            tag,
            data: InstanceData::<M>::instantiated(),
            interface,
            failed,
            logger,
            resource_location,
            #[cfg(feature = "test-hooks")]
            panic_in_next_step: false,
        })
    }

    fn log(&self, status: Status, message: &str) {
        self.logger
            .log(status, Category::for_status(status), message);
    }

    /// `fmi2Reset` / `fmi3Reset`: back to the data right after instantiation.
    fn reset(&mut self) {
        self.data = InstanceData::<M>::instantiated();
        #[cfg(feature = "test-hooks")]
        {
            self.panic_in_next_step = false;
        }
    }

    /// The work of `fmi2DoStep` / `fmi3DoStep`: the step's end checked (rejected: nothing
    /// changes), pending tunables applied, the model advanced to it. The outcome and the end.
    fn step(&mut self, tc: f64, h: f64) -> Result<(Outcome, f64), Failure> {
        let t_end = lifecycle::step_end(&self.data, tc, h)?;
        self.data.apply_tunables().map_err(|e| {
            reject(format!(
                "{e} (tunable parameters not applied, step not taken)"
            ))
        })?;
        #[cfg(feature = "test-hooks")]
        testing::panic_if_armed(self);
        let outcome = self.data.advance(t_end).map_err(|e| fail(e.to_string()))?;
        Ok((outcome, t_end))
    }
}

/// Release the instance at `c` if it carries `tag` (the tag is cleared first); NULL and
/// foreign pointers are no-ops.
///
/// # Safety
/// `c` NULL or a live instance handed out by this crate; it must not be used afterwards.
unsafe fn free_instance<M: Fmu>(c: *mut c_void, tag: u64) {
    // SAFETY: forwarded caller contract (NULL and foreign pointers give None).
    let Some(instance) = (unsafe { guard::tagged::<Instance<M>>(c, tag) }) else {
        return;
    };
    instance.tag = 0;
    // SAFETY: a live instance allocated by Box::into_raw at instantiation; we own it from
    // here (tag cleared) and nobody uses it afterwards (caller contract).
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| unsafe {
        drop(Box::from_raw(c.cast::<Instance<M>>()));
    }));
}

/// The FMI 3.0 C ABI over the same instance core (see [`crate::fmi::fmi3`]).
pub mod fmi3;
