//! Inquiry of version and platform, debug logging, creation and destruction, setup,
//! initialization, termination, reset, and the co-simulation step.
//!
//! Time bookkeeping of `fmi2DoStep`: `currentCommunicationPoint` must equal the FMU's time
//! within 1e-9 s + 1e-9·|t| (absolute + relative, [`TIME_TOLERANCE`]); the end `tc + h` must
//! be finite; the step ends exactly at `tc + h` (the master's time), snapped to `stopTime` when
//! within the same tolerance of it.

use crate::fmi::tables::Fmu;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::catch_unwind;

use super::callbacks::{CLogger, CallbackFunctions};
use super::guard::{Failure, c_slice, fail, guard, reject};
use super::{Fmi2Component, Instance, TIME_TOLERANCE};
use crate::fmi::instance::InstanceData;
use crate::fmi::logging::{Category, Logger};
use crate::fmi::model::{Condition, ConditionStatus, Outcome};
use crate::fmi::model_description::guid_of;
use crate::fmi::state::{Function, Interface, State};
use crate::fmi::status::{FmuType, Status};

/// `fmi2GetTypesPlatform`: `"default"`.
pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`: `nCategories = 0` switches every category.
///
/// # Safety
/// `c` NULL or a live instance; `categories` NULL or `nCategories` valid pointers to
/// NUL-terminated strings.
pub unsafe fn fmi2SetDebugLogging<M: Fmu>(
    c: Fmi2Component,
    loggingOn: c_int,
    nCategories: usize,
    categories: *const *const c_char,
) -> Status {
    // SAFETY: forwarded caller contract (see `guard`).
    unsafe {
        guard::<M, _>(c, Function::SetDebugLogging, |inst| {
            set_debug_logging(&mut inst.logger, loggingOn != 0, nCategories, categories)
        })
    }
}

/// The body of `fmi2SetDebugLogging` / `fmi3SetDebugLogging`.
///
/// # Safety
/// `categories` NULL or `nCategories` valid pointers to NUL-terminated strings.
pub(super) unsafe fn set_debug_logging(
    logger: &mut Logger,
    on: bool,
    nCategories: usize,
    categories: *const *const c_char,
) -> Result<Status, Failure> {
    // SAFETY: caller contract on `categories`.
    let names = unsafe { c_slice(categories, nCategories, "categories")? };
    let mut indices = Vec::with_capacity(names.len());
    for &p in names {
        if p.is_null() {
            return Err(reject("a category name is NULL"));
        }
        // SAFETY: non-NULL, NUL-terminated per the caller contract.
        let name = unsafe { CStr::from_ptr(p) };
        match Category::from_name(name.to_bytes()) {
            Some(i) => indices.push(i),
            None => {
                return Err(reject(format!(
                    "unknown log category \"{}\"",
                    name.to_string_lossy()
                )));
            }
        }
    }
    if indices.is_empty() {
        logger.set_all(on);
    } else {
        logger.set_categories(&indices, on);
    }
    Ok(Status::Ok)
}

/// The instance name of an instantiation (both standards): non-NULL and not blank.
pub(super) fn check_instance_name(name: Option<&CStr>) -> Result<(), String> {
    match name {
        None => Err("instanceName is NULL".to_string()),
        Some(n) if n.to_bytes().iter().all(|b| b.is_ascii_whitespace()) => {
            Err("expected a non-empty instanceName but was empty".to_string())
        }
        Some(_) => Ok(()),
    }
}

/// The identity argument of an instantiation (`fmuGUID`, `instantiationToken`, named `arg`):
/// non-NULL and equal to `expected`.
///
/// # Safety
/// `given` NULL or NUL-terminated.
pub(super) unsafe fn check_identity(
    given: *const c_char,
    arg: &str,
    expected: &str,
) -> Result<(), String> {
    if given.is_null() {
        return Err(format!("{arg} is NULL"));
    }
    // SAFETY: non-NULL, NUL-terminated per the caller contract.
    let given = unsafe { CStr::from_ptr(given) };
    if given.to_bytes() != expected.as_bytes() {
        return Err(format!(
            "expected {arg} = {expected} but was {}",
            given.to_string_lossy()
        ));
    }
    Ok(())
}

/// A copy of the C string `p` (NULL: none).
///
/// # Safety
/// `p` NULL or NUL-terminated.
pub(super) unsafe fn copy_c_string(p: *const c_char) -> Option<CString> {
    // SAFETY: non-NULL, NUL-terminated per the caller contract.
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_owned())
}

/// `fmi2Instantiate`: returns NULL (after logging when a logger exists) for a NULL/empty
/// name, a NULL or wrong GUID, NULL callbacks or logger, or an unknown `fmuType`. Both
/// interfaces (`fmi2ModelExchange`, `fmi2CoSimulation`) share the binary and the instance core.
///
/// # Safety
/// String arguments NULL or NUL-terminated; `functions` NULL or a valid
/// `fmi2CallbackFunctions` whose logger stays callable while the instance lives. All are
/// copied; none is kept after the call.
pub unsafe fn fmi2Instantiate<M: Fmu>(
    instanceName: *const c_char,
    fmuType: c_int,
    fmuGUID: *const c_char,
    fmuResourceLocation: *const c_char,
    functions: *const CallbackFunctions,
    visible: c_int,
    loggingOn: c_int,
) -> Fmi2Component {
    let _ = visible;
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL and valid per the caller contract; copied.
        let callbacks = unsafe { *functions };
        let Some(callback) = callbacks.logger else {
            return std::ptr::null_mut();
        };
        let sink = CLogger {
            callback,
            environment: callbacks.component_environment,
        };
        // SAFETY: NULL or NUL-terminated per the caller contract.
        let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
        let name_copy = name.map(CStr::to_owned).unwrap_or_default();
        let logger = Logger::new(Box::new(sink), name_copy, loggingOn != 0);
        let refuse = |message: String| {
            logger.log(
                Status::Error,
                Category::StatusError,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        if let Err(message) = check_instance_name(name) {
            return refuse(message);
        }
        let interface = match FmuType::from_raw(fmuType) {
            Some(FmuType::CoSimulation) => Interface::CoSimulation,
            Some(FmuType::ModelExchange) => Interface::ModelExchange,
            None => {
                return refuse(format!(
                    "expected fmuType 0 = fmi2ModelExchange or 1 = fmi2CoSimulation but was {fmuType}"
                ));
            }
        };
        // SAFETY: NULL or NUL-terminated per the caller contract.
        if let Err(message) = unsafe { check_identity(fmuGUID, "fmuGUID", guid_of::<M>()) } {
            return refuse(message);
        }
        // SAFETY: NULL or NUL-terminated per the caller contract.
        let resource_location = unsafe { copy_c_string(fmuResourceLocation) };
        let instance = Instance::<M>::new(
            M::INSTANCE_TAG,
            interface,
            State::Error,
            logger,
            resource_location,
        );
        Box::into_raw(instance).cast::<c_void>()
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: releases everything; NULL is a no-op.
///
/// # Safety
/// `c` NULL or a live instance; it must not be used afterwards.
pub unsafe fn fmi2FreeInstance<M: Fmu>(c: Fmi2Component) {
    // SAFETY: forwarded caller contract.
    unsafe { super::free_instance::<M>(c, M::INSTANCE_TAG) }
}

/// `fmi2SetupExperiment` (instantiated only).
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2SetupExperiment<M: Fmu>(
    c: Fmi2Component,
    toleranceDefined: c_int,
    tolerance: f64,
    startTime: f64,
    stopTimeDefined: c_int,
    stopTime: f64,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::SetupExperiment, |inst| {
            inst.data
                .setup_experiment(
                    (toleranceDefined != 0).then_some(tolerance),
                    startTime,
                    (stopTimeDefined != 0).then_some(stopTime),
                )
                .map_err(reject)?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2EnterInitializationMode<M: Fmu>(c: Fmi2Component) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::EnterInitializationMode, |inst| {
            inst.data.enter(State::InitializationMode);
            Ok(Status::Ok)
        })
    }
}

/// Status of a finished evaluation (start sample, step or feedthrough re-evaluation). A
/// [`Condition`] (infeasible tensions, a low capacity margin) returns the status the user chose
/// with `conditionStatus`: OK with the message in `logConditions` (the default), Warning with
/// it in `logStatusWarning`, or Error (the caller moves the instance to the error state).
pub(super) fn evaluation_outcome(
    logger: &Logger,
    outcome: Outcome,
    t: f64,
) -> Result<Status, Failure> {
    let (condition, chosen) = match outcome {
        Outcome::Ok => return Ok(Status::Ok),
        Outcome::Degenerate => {
            if logger.enabled(Category::Tension) {
                logger.log(
                    Status::Ok,
                    Category::Tension,
                    &format!("degenerate tension problem at t = {t} s (fallback solution used)"),
                );
            }
            return Ok(Status::Ok);
        }
        Outcome::Condition { condition, status } => (condition, status),
    };
    let message = || match condition {
        Condition::Infeasible { residual } => format!(
            "tension distribution infeasible at t = {t} s: no tension within \
             [tensionMin, tensionMax] supplies the required wrench; residual |J_b F - W| = {residual} N"
        ),
        Condition::LowMargin {
            margin,
            at,
            threshold,
        } => format!(
            "capacity margin {margin:.3e} N at t = {at:.3} s (between communication points, \
             intervalMinCapacityMargin) is below marginWarningForce = {threshold} N: a \
             disturbance of that size is not carried"
        ),
    };
    match chosen {
        ConditionStatus::Ok => {
            if logger.enabled(Category::Conditions) {
                logger.log(Status::Ok, Category::Conditions, &message());
            }
            Ok(Status::Ok)
        }
        ConditionStatus::Warning => {
            logger.log(
                Status::Warning,
                Category::for_status(Status::Warning),
                &message(),
            );
            Ok(Status::Warning)
        }
        ConditionStatus::Error => Err(fail(format!("{} (conditionStatus = error)", message()))),
    }
}

/// `fmi2ExitInitializationMode`: validates the parameters (errors name the FMI variable),
/// evaluates the start sample and starts the running criteria.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2ExitInitializationMode<M: Fmu>(c: Fmi2Component) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::ExitInitializationMode, |inst| {
            // Model Exchange: event mode (the start sample is the first committed point)
            let to = match inst.interface {
                Interface::ModelExchange => State::EventMode,
                _ => State::StepComplete,
            };
            let outcome = inst
                .data
                .exit_initialization(to)
                .map_err(|e| fail(e.to_string()))?;
            let t = inst.data.time();
            evaluation_outcome(&inst.logger, outcome, t)
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2Terminate<M: Fmu>(c: Fmi2Component) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::Terminate, |inst| {
            inst.data.enter(State::Terminated);
            Ok(Status::Ok)
        })
    }
}

/// `fmi2Reset`: back to the state right after instantiation (start values restored).
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2Reset<M: Fmu>(c: Fmi2Component) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::Reset, |inst| {
            inst.reset();
            Ok(Status::Ok)
        })
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_TOLERANCE + TIME_TOLERANCE * a.abs().max(b.abs())
}

/// The end of a step `tc + h`, or why the step is rejected (instance unchanged).
pub(super) fn step_end<M: Fmu>(data: &InstanceData<M>, tc: f64, h: f64) -> Result<f64, Failure> {
    if !tc.is_finite() {
        return Err(reject(format!(
            "expected a finite currentCommunicationPoint but was {tc}"
        )));
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(reject(format!(
            "expected communicationStepSize > 0 (finite) but was {h}"
        )));
    }
    let now = data.time();
    if !close(tc, now) {
        return Err(reject(format!(
            "expected currentCommunicationPoint = {now} but was {tc}"
        )));
    }
    let t_end = tc + h;
    if !t_end.is_finite() {
        return Err(reject(format!(
            "expected a finite currentCommunicationPoint + communicationStepSize but was {t_end}"
        )));
    }
    match data.stop_time() {
        Some(stop) if close(t_end, stop) => Ok(stop),
        Some(stop) if t_end > stop => Err(reject(format!(
            "expected currentCommunicationPoint + communicationStepSize <= stopTime = {stop} but was {t_end}"
        ))),
        _ => Ok(t_end),
    }
}

/// `fmi2DoStep`: evaluate the model at `tc + h` with the current inputs, update the running
/// criteria. No heap allocation on the feasible path.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2DoStep<M: Fmu>(
    c: Fmi2Component,
    currentCommunicationPoint: f64,
    communicationStepSize: f64,
    noSetFMUStatePriorToCurrentPoint: c_int,
) -> Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::DoStep, |inst| {
            let (outcome, t_end) = inst.step(currentCommunicationPoint, communicationStepSize)?;
            evaluation_outcome(&inst.logger, outcome, t_end)
        })
    }
}
