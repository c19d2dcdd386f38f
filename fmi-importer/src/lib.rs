//! # fmi_importer — a small FMI 2.0 co-simulation and Model Exchange importer (and FMI 3.0
//! co-simulation, [`fmi3`])
//!
//! Loads an FMU the way every importer does and knows nothing but the FMI 2.0 standard (it does
//! not depend on the FMU it loads, so it loads any co-simulation FMU):
//!
//! 1. [`Fmu::load`] unzips the `.fmu` into a temporary directory, parses `modelDescription.xml`
//!    ([`ModelDescription`]) and `dlopen`s `binaries/<platform>/<modelIdentifier>.<ext>`
//!    ([`Binary`]), resolving the FMI functions by name ([`Functions`]).
//! 2. [`Fmu::instantiate`] creates an [`Instance`] with this crate's logger callback, whose
//!    messages are collected in a [`LogSink`] (the `componentEnvironment`).
//! 3. [`Instance`] wraps the calls (`fmi2SetupExperiment` … `fmi2DoStep` …, FMU state and its
//!    serialization); value references are looked up by name in the XML, never hard-coded.
//! 4. [`OutputReader`] reads every output declared in the XML at a communication point as one
//!    [`Sample`]; [`run_fixed`] steps with a fixed communication step size.
//! 5. Model Exchange ([`Fmu::instantiate_model_exchange`]): [`Instance::initialize_model_exchange`]
//!    (initialization, the event iteration, continuous-time mode), [`Instance::me_step`]
//!    (`fmi2SetTime` + `fmi2CompletedIntegratorStep`, handling a requested step event) and
//!    [`run_model_exchange`] for models without continuous states (the standard's calling
//!    sequence of FMI 2.0 §3.2.4 with nx = 0: no integration, outputs at fixed points);
//!    [`Instance::directional_derivative`] for both interfaces.
//!
//! 6. [`strict`]: a fixed-step master as strict as OMSimulator 3.0 (any status but `fmi2OK`, or
//!    a non-finite value, ends the run), for FMUs alone and for SSP 1.0 systems.
//!
//! [`functions`] holds the one list of FMI 2.0 function names (also used by `fmu-build` to check
//! the exported symbols of a binary). Every failing call gives an [`Error`] that names the call,
//! the returned [`Status`] and the last log messages.
//!
//! Files: `log.rs` (sink and callback), `binary.rs` (`dlopen`, symbols), `fmu.rs` (archive),
//! `instance.rs` (the calls), `outputs.rs` (samples), `model_description.rs`, `functions.rs`;
//! everything public is re-exported at the crate root.
//!
//! The importer's side of the C ABI ([`CallbackFunctions`], [`LoggerFn`]) is declared here with
//! the layout of `fmi2FunctionTypes.h`. The logger is declared with the five fixed parameters of
//! `fmi2CallbackLogger` (stable Rust cannot define a C-variadic function); this is sound on
//! x86_64/aarch64 as long as the FMU passes no variadic arguments (it must preformat its
//! messages, as FMI logging rules require).
#![deny(unsafe_op_in_unsafe_fn)]

mod binary;
pub mod fmi3;
mod fmu;
pub mod functions;
mod instance;
mod log;
pub mod model_description;
mod outputs;
mod states;
pub mod strict;

use std::ffi::{c_char, c_int, c_void};

pub use binary::{Binary, FmuType, Functions, platform};
pub use fmu::{Fmu, packaged_fmu};
pub use instance::{FmuState, Instance};
pub use log::{LogRecord, LogSink, logger, logger3};
pub use model_description::{ModelDescription, ScalarVariable, VariableType};
pub use outputs::{OutputReader, Sample, run_fixed, run_model_exchange};

/// `fmi2Status` as the importer sees it (the FMU returns a C `int`; see [`Status::from_raw`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// `fmi2OK`
    Ok = 0,
    /// `fmi2Warning`
    Warning = 1,
    /// `fmi2Discard`
    Discard = 2,
    /// `fmi2Error`
    Error = 3,
    /// `fmi2Fatal`
    Fatal = 4,
    /// `fmi2Pending`
    Pending = 5,
}

impl Status {
    /// The status for a returned C `int` (`None` for a value outside the enum).
    pub fn from_raw(raw: c_int) -> Option<Status> {
        Some(match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }
}

/// `fmi2Type`: `fmi2CoSimulation`.
pub const FMI2_COSIMULATION: c_int = 1;
/// `fmi2Type`: `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;

/// `fmi2EventInfo` (FMI 2.0 §3.2.2, layout of `fmi2FunctionTypes.h`), returned by
/// `fmi2NewDiscreteStates`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventInfo {
    /// `newDiscreteStatesNeeded`.
    pub new_discrete_states_needed: c_int,
    /// `terminateSimulation`.
    pub terminate_simulation: c_int,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_of_continuous_states_changed: c_int,
    /// `valuesOfContinuousStatesChanged`.
    pub values_of_continuous_states_changed: c_int,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: c_int,
    /// `nextEventTime`.
    pub next_event_time: f64,
}

/// `fmi2Component`.
pub type Component = *mut c_void;

/// `fmi2CallbackLogger` with its five fixed parameters (see the crate docs).
pub type LoggerFn = unsafe extern "C" fn(
    component_environment: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// `fmi2CallbackFunctions` (field order of `fmi2FunctionTypes.h`), the importer's side.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: Option<LoggerFn>,
    /// `allocateMemory` (calloc semantics).
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// `freeMemory` (free semantics).
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// `stepFinished` (NULL: no asynchronous stepping).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    /// `componentEnvironment`.
    pub component_environment: *mut c_void,
}

unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// What went wrong: a message naming the call, and the FMI status if a call returned one.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// The status the FMU returned (`None` for loading/lookup errors).
    pub status: Option<Status>,
    /// What failed and why (with the last log messages for FMI calls).
    pub message: String,
}

impl Error {
    fn new(message: impl Into<String>) -> Error {
        Error {
            status: None,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// The result of an importer call.
pub type Result<T> = std::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M_id"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="y" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="ok" valueReference="4" causality="output" variability="discrete"><Boolean/></ScalarVariable>
    <ScalarVariable name="p" valueReference="5" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;

    #[test]
    fn model_description_lookups() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.model_identifier(), Some("M_id"));
        assert_eq!(md.guid(), "{g}");
        assert_eq!(md.value_reference("p"), Some(5));
        assert_eq!(md.value_reference("q"), None);
        let outputs: Vec<&str> = md.outputs().map(|v| v.name.as_str()).collect();
        assert_eq!(outputs, ["y", "ok"]);
    }

    #[test]
    fn logger_collects_into_the_sink() {
        let sink = LogSink::new(false);
        let cb = sink.callbacks();
        let log = cb.logger.unwrap();
        // SAFETY: the environment is the live sink; all strings are NUL-terminated.
        unsafe {
            log(
                cb.component_environment,
                c"inst".as_ptr(),
                3,
                c"logStatusError".as_ptr(),
                c"fmi2DoStep: bad".as_ptr(),
            )
        };
        let r = sink.last().unwrap();
        assert_eq!(r.environment, sink.env_ptr() as usize);
        assert_eq!(
            (r.instance_name.as_str(), r.status, r.category.as_str()),
            ("inst", 3, "logStatusError")
        );
        assert!(sink.contains("bad"));
        sink.clear();
        assert!(sink.messages().is_empty());
    }

    #[test]
    fn status_from_raw_maps_only_the_enum_values() {
        assert_eq!(Status::from_raw(0), Some(Status::Ok));
        assert_eq!(Status::from_raw(4), Some(Status::Fatal));
        assert_eq!(Status::from_raw(6), None);
        assert_eq!(Status::from_raw(-1), None);
    }

    #[test]
    fn every_fmi2_function_name_is_listed_once() {
        let names: Vec<&str> = functions::all().collect();
        assert_eq!(names.len(), 44);
        let unique: std::collections::BTreeSet<&str> = names.iter().copied().collect();
        assert_eq!(unique.len(), 44);
        assert!(names.iter().all(|n| n.starts_with("fmi2")));
    }
}
