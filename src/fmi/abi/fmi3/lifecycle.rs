//! `fmi3GetVersion`, `fmi3SetDebugLogging`, the three instantiation functions,
//! `fmi3FreeInstance`, `fmi3EnterInitializationMode` (which carries the experiment in FMI 3.0),
//! `fmi3ExitInitializationMode`, `fmi3Terminate`, `fmi3Reset` and `fmi3DoStep` (never returns
//! early; time bookkeeping as `fmi2DoStep`, see `abi::lifecycle`).

use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::catch_unwind;

use super::{
    CLogger3, Discard, Fmi3Boolean, Fmi3Instance, Fmi3ValueReference, Instance3, LogMessageFn,
    guard3, instance_tag,
};
use crate::fmi::abi::guard::{fail, reject, write_out};
use crate::fmi::abi::lifecycle::{
    check_identity, check_instance_name, copy_c_string, evaluation_outcome, set_debug_logging,
};
use crate::fmi::fmi3::model_description::token_of;
use crate::fmi::fmi3::state::{Function, State};
use crate::fmi::logging::{Category, Logger, MessageSink};
use crate::fmi::state::Interface;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// `fmi3GetVersion`: `"3.0"`.
pub fn fmi3GetVersion<M: Fmu>() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`: `nCategories = 0` switches every category.
///
/// # Safety
/// `instance` NULL or live; `categories` NULL or `nCategories` NUL-terminated strings.
pub unsafe fn fmi3SetDebugLogging<M: Fmu>(
    instance: Fmi3Instance,
    loggingOn: Fmi3Boolean,
    nCategories: usize,
    categories: *const *const c_char,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::SetDebugLogging, |inst| {
            set_debug_logging(&mut inst.logger, loggingOn != 0, nCategories, categories)
        })
    }
}

fn logger_for(
    name: Option<&CStr>,
    environment: *mut c_void,
    logMessage: Option<LogMessageFn>,
    logging_on: bool,
) -> Logger {
    let sink: Box<dyn MessageSink> = match logMessage {
        Some(callback) => Box::new(CLogger3 {
            callback,
            environment,
        }),
        None => Box::new(Discard),
    };
    let name = name.map(CStr::to_owned).unwrap_or_default();
    fmi3_logger(sink, name, logging_on)
}

/// The FMI 3.0 logging policy at instantiation.
///
/// FMI 3.0.3 §2.2.4 "Status Returned by Functions and Logging Mechanism": "If `loggingOn` is
/// `false`, or debug logging has been disabled in a call to fmi3SetDebugLogging, the FMU must
/// not call logMessage, except for fmi3Error and fmi3Fatal return statuses and equivalent error
/// situations" (a NULL instance from an instantiation function counts as fmi3Error); fmi3Warning
/// and fmi3Discard are logged "respecting the current logging settings". So, unlike FMI 2.0's
/// defaults, `loggingOn = false` switches off the status-warning and status-discard categories
/// too; errors and fatal errors stay on (`Logger::set_all`, also what `fmi3SetDebugLogging`
/// with `loggingOn = false` keeps).
fn fmi3_logger(sink: Box<dyn MessageSink>, name: CString, logging_on: bool) -> Logger {
    let mut logger = Logger::new(sink, name, logging_on).plain_percent();
    if !logging_on {
        logger.set_all(false);
    }
    logger
}

/// `fmi3InstantiateCoSimulation`: NULL (after logging) for a NULL/blank name, a NULL or wrong
/// instantiation token, `eventModeUsed = true` (`hasEventMode="false"`) or required
/// intermediate variables (`providesIntermediateUpdate="false"`). `earlyReturnAllowed` is
/// accepted and never used. A NULL `logMessage` means no messages.
///
/// # Safety
/// Strings NULL or NUL-terminated; `logMessage` NULL or callable while the instance lives.
#[allow(clippy::too_many_arguments)] // the signature of fmi3FunctionTypes.h
pub unsafe fn fmi3InstantiateCoSimulation<M: Fmu>(
    instanceName: *const c_char,
    instantiationToken: *const c_char,
    resourcePath: *const c_char,
    visible: Fmi3Boolean,
    loggingOn: Fmi3Boolean,
    eventModeUsed: Fmi3Boolean,
    earlyReturnAllowed: Fmi3Boolean,
    requiredIntermediateVariables: *const Fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: *mut c_void,
    logMessage: Option<LogMessageFn>,
    intermediateUpdate: *mut c_void,
) -> Fmi3Instance {
    let _ = (
        visible,
        earlyReturnAllowed,
        requiredIntermediateVariables,
        intermediateUpdate,
    );
    let result = catch_unwind(|| {
        // SAFETY: NULL or NUL-terminated per the caller contract.
        let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
        let logger = logger_for(name, instanceEnvironment, logMessage, loggingOn != 0);
        let refuse = |message: String| {
            logger.log(
                Status::Error,
                Category::StatusError,
                &format!("fmi3InstantiateCoSimulation: {message}"),
            );
            std::ptr::null_mut()
        };
        if let Err(message) = check_instance_name(name) {
            return refuse(message);
        }
        if eventModeUsed != 0 {
            return refuse(
                "expected eventModeUsed = false (hasEventMode = false) but was true".to_string(),
            );
        }
        if nRequiredIntermediateVariables != 0 {
            return refuse(format!(
                "expected nRequiredIntermediateVariables = 0 (providesIntermediateUpdate = false) but was {nRequiredIntermediateVariables}"
            ));
        }
        // SAFETY: NULL or NUL-terminated per the caller contract.
        let token =
            unsafe { check_identity(instantiationToken, "instantiationToken", token_of::<M>()) };
        if let Err(message) = token {
            return refuse(message);
        }
        // SAFETY: NULL or NUL-terminated per the caller contract.
        let resource_path = unsafe { copy_c_string(resourcePath) };
        let instance = Instance3::<M>::new(
            instance_tag::<M>(),
            Interface::CoSimulation,
            State::Terminated.core(),
            logger,
            resource_path,
        );
        Box::into_raw(instance).cast::<c_void>()
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// Log a refused instantiation of an interface this FMU does not provide; returns NULL.
fn refuse_interface(
    function: &str,
    what: &str,
    instanceName: *const c_char,
    instanceEnvironment: *mut c_void,
    logMessage: Option<LogMessageFn>,
) -> Fmi3Instance {
    let _ = catch_unwind(|| {
        // SAFETY: NULL or NUL-terminated per the caller contract of the instantiate functions.
        let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
        let logger = logger_for(name, instanceEnvironment, logMessage, false);
        logger.log(
            Status::Error,
            Category::StatusError,
            &format!("{function}: {what} is not supported; this FMU implements co-simulation only"),
        );
    });
    std::ptr::null_mut()
}

/// `fmi3InstantiateModelExchange`: logs and returns NULL (no `<ModelExchange>`).
///
/// # Safety
/// `instanceName` NULL or NUL-terminated; `logMessage` NULL or callable.
pub unsafe fn fmi3InstantiateModelExchange<M: Fmu>(
    instanceName: *const c_char,
    instantiationToken: *const c_char,
    resourcePath: *const c_char,
    visible: Fmi3Boolean,
    loggingOn: Fmi3Boolean,
    instanceEnvironment: *mut c_void,
    logMessage: Option<LogMessageFn>,
) -> Fmi3Instance {
    let _ = (instantiationToken, resourcePath, visible, loggingOn);
    refuse_interface(
        "fmi3InstantiateModelExchange",
        "Model Exchange",
        instanceName,
        instanceEnvironment,
        logMessage,
    )
}

/// `fmi3InstantiateScheduledExecution`: logs and returns NULL (no `<ScheduledExecution>`).
///
/// # Safety
/// `instanceName` NULL or NUL-terminated; `logMessage` NULL or callable.
#[allow(clippy::too_many_arguments)] // the signature of fmi3FunctionTypes.h
pub unsafe fn fmi3InstantiateScheduledExecution<M: Fmu>(
    instanceName: *const c_char,
    instantiationToken: *const c_char,
    resourcePath: *const c_char,
    visible: Fmi3Boolean,
    loggingOn: Fmi3Boolean,
    instanceEnvironment: *mut c_void,
    logMessage: Option<LogMessageFn>,
    clockUpdate: *mut c_void,
    lockPreemption: *mut c_void,
    unlockPreemption: *mut c_void,
) -> Fmi3Instance {
    let _ = (
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    refuse_interface(
        "fmi3InstantiateScheduledExecution",
        "Scheduled Execution",
        instanceName,
        instanceEnvironment,
        logMessage,
    )
}

/// `fmi3FreeInstance`: releases everything (in every state); NULL is a no-op.
///
/// # Safety
/// `instance` NULL or live; not used afterwards.
pub unsafe fn fmi3FreeInstance<M: Fmu>(instance: Fmi3Instance) {
    // SAFETY: forwarded caller contract.
    unsafe { crate::fmi::abi::free_instance::<M>(instance, instance_tag::<M>()) }
}

/// `fmi3EnterInitializationMode`: the experiment (start, stop, tolerance) and the state change.
///
/// # Safety
/// `instance` NULL or live.
pub unsafe fn fmi3EnterInitializationMode<M: Fmu>(
    instance: Fmi3Instance,
    toleranceDefined: Fmi3Boolean,
    tolerance: f64,
    startTime: f64,
    stopTimeDefined: Fmi3Boolean,
    stopTime: f64,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::EnterInitializationMode, |inst| {
            inst.data
                .setup_experiment(
                    (toleranceDefined != 0).then_some(tolerance),
                    startTime,
                    (stopTimeDefined != 0).then_some(stopTime),
                )
                .map_err(reject)?;
            inst.set_state3(State::InitializationMode);
            Ok(Status::Ok)
        })
    }
}

/// `fmi3ExitInitializationMode`: validates the parameters, evaluates the start sample, starts
/// the running criteria and enters Step Mode (`eventModeUsed = false`).
///
/// # Safety
/// `instance` NULL or live.
pub unsafe fn fmi3ExitInitializationMode<M: Fmu>(instance: Fmi3Instance) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::ExitInitializationMode, |inst| {
            let outcome = inst
                .data
                .exit_initialization(State::StepMode.core())
                .map_err(|e| fail(e.to_string()))?;
            inst.set_state3(State::StepMode);
            let t = inst.data.time();
            evaluation_outcome(&inst.logger, outcome, t)
        })
    }
}

/// `fmi3Terminate`.
///
/// # Safety
/// `instance` NULL or live.
pub unsafe fn fmi3Terminate<M: Fmu>(instance: Fmi3Instance) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::Terminate, |inst| {
            inst.set_state3(State::Terminated);
            Ok(Status::Ok)
        })
    }
}

/// `fmi3Reset`: back to the state right after instantiation.
///
/// # Safety
/// `instance` NULL or live.
pub unsafe fn fmi3Reset<M: Fmu>(instance: Fmi3Instance) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::Reset, |inst| {
            inst.reset();
            Ok(Status::Ok)
        })
    }
}

/// `fmi3DoStep`: the model at `tc + h` with the current inputs; never returns early. The out
/// arguments must be non-NULL; they are written on every call that passes that check
/// (`lastSuccessfulTime` = the FMU's time after the call).
///
/// # Safety
/// `instance` NULL or live; the out pointers NULL or valid for one write.
#[allow(clippy::too_many_arguments)] // the signature of fmi3FunctionTypes.h
pub unsafe fn fmi3DoStep<M: Fmu>(
    instance: Fmi3Instance,
    currentCommunicationPoint: f64,
    communicationStepSize: f64,
    noSetFMUStatePriorToCurrentPoint: Fmi3Boolean,
    eventHandlingNeeded: *mut Fmi3Boolean,
    terminateSimulation: *mut Fmi3Boolean,
    earlyReturn: *mut Fmi3Boolean,
    lastSuccessfulTime: *mut f64,
) -> Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::DoStep, |inst| {
            for (p, what) in [
                (eventHandlingNeeded, "eventHandlingNeeded"),
                (terminateSimulation, "terminateSimulation"),
                (earlyReturn, "earlyReturn"),
            ] {
                write_out(p, 0, what)?;
            }
            write_out(lastSuccessfulTime, inst.data.time(), "lastSuccessfulTime")?;
            let (outcome, t_end) = inst.step(currentCommunicationPoint, communicationStepSize)?;
            write_out(lastSuccessfulTime, inst.data.time(), "lastSuccessfulTime")?;
            evaluation_outcome(&inst.logger, outcome, t_end)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use std::sync::{Arc, Mutex};

    /// Records the statuses of delivered messages.
    struct Recorder(Arc<Mutex<Vec<Status>>>);

    impl MessageSink for Recorder {
        fn deliver(&self, _: &CStr, status: Status, _: &CStr, _: &CStr) {
            self.0
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .push(status);
        }
    }

    fn logged(logging_on: bool) -> Vec<Status> {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let logger = fmi3_logger(
            Box::new(Recorder(Arc::clone(&seen))),
            c"x".to_owned(),
            logging_on,
        );
        for status in [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
        ] {
            logger.log(status, Category::for_status(status), "m");
        }
        logger.log(Status::Ok, Category::Tension, "debug");
        seen.lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clone()
    }

    #[test]
    fn logging_off_delivers_only_errors_and_fatal_errors() {
        assert_eq!(logged(false), [Status::Error, Status::Fatal]);
        assert_eq!(
            logged(true),
            [
                Status::Ok,
                Status::Warning,
                Status::Discard,
                Status::Error,
                Status::Fatal,
                Status::Ok
            ]
        );
    }
}
