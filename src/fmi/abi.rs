//! The exported C ABI: every FMI 2.0 common (25) and co-simulation (9) function, plus the
//! Model Exchange functions as stubs that log and return `fmi2Error`.
//!
//! Every instance function goes through `guard`: NULL check, a tag check against foreign
//! pointers, the state check against [`super::state::FUNCTIONS`], `catch_unwind` (a panic is
//! logged and becomes `fmi2Fatal`; no panic crosses the C boundary) and status escalation.
//!
//! Error handling policy (documented choice): a call that is *rejected* — wrong state, NULL
//! or invalid arguments, unknown value references, wrong types, values that may not be set —
//! logs, returns `fmi2Error` and leaves the instance unchanged (so an importer may correct the
//! call). A call that *fails* while doing its work (invalid parameters at
//! `fmi2ExitInitializationMode`, an infeasible tension problem with `failOnInfeasible`, a
//! state that cannot be rebuilt) moves the instance to the `error` state, from which only
//! `fmi2Reset`, `fmi2SetFMUstate`, the getters "for debugging" and `fmi2FreeInstance` lead on.
//! A panic moves it to `fatal`.
//!
//! Time bookkeeping of `fmi2DoStep`: `currentCommunicationPoint` must equal the FMU's time
//! within 1e-9 s + 1e-9·|t| (absolute + relative); the step ends exactly at `tc + h` (the
//! master's time), snapped to `stopTime` when within the same tolerance of it.

#![allow(non_snake_case)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::fmu_state::{SNAPSHOT_TAG, Snapshot, decode, encode};
use super::instance::InstanceData;
use super::logging::{Category, Logger, LoggerFn, Status};
use super::model_description::guid;
use super::state::{Function, State, is_allowed};
use super::variables::{Variable, by_vr};
use crate::model::tension::AllocationStatus;

/// `fmi2Component`.
pub type Fmi2Component = *mut c_void;
/// `fmi2FMUstate`.
pub type Fmi2FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type Fmi2ValueReference = u32;

/// `fmi2Status` as C int.
pub const FMI2_OK: c_int = 0;
pub const FMI2_WARNING: c_int = 1;
pub const FMI2_DISCARD: c_int = 2;
pub const FMI2_ERROR: c_int = 3;
pub const FMI2_FATAL: c_int = 4;
pub const FMI2_PENDING: c_int = 5;
/// `fmi2Type`.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;
pub const FMI2_CO_SIMULATION: c_int = 1;
/// `fmi2StatusKind`.
pub const FMI2_DO_STEP_STATUS: c_int = 0;
pub const FMI2_PENDING_STATUS: c_int = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
pub const FMI2_TERMINATED: c_int = 3;

/// `fmi2CallbackFunctions` (C layout).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Option<LoggerFn>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

/// Tag of a live instance (best-effort detection of foreign or freed pointers).
const INSTANCE_TAG: u64 = 0x4f4d_4547_4143_4142; // "OMEGACAB"

/// Absolute and relative tolerance of the communication-point check.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// One FMU instance (what `fmi2Component` points to).
pub struct Instance {
    tag: u64,
    pub(crate) data: InstanceData,
    logger: Logger,
    resource_location: Option<CString>,
    /// Test hook: panic in the next `fmi2DoStep` (see [`testing`]).
    panic_in_next_step: bool,
}

impl Instance {
    fn log(&self, status: Status, message: &str) {
        self.logger
            .log(status, Category::for_status(status), message);
    }
}

/// How an instance function ends when it does not succeed.
#[derive(Debug)]
struct Failure {
    status: Status,
    message: String,
    /// Move the instance to the error (or fatal) state.
    escalate: bool,
}

/// Rejected call: log, return Error, instance unchanged.
fn reject(message: impl Into<String>) -> Failure {
    Failure {
        status: Status::Error,
        message: message.into(),
        escalate: false,
    }
}

/// Failed work: log, return Error, instance → error state.
fn fail(message: impl Into<String>) -> Failure {
    Failure {
        status: Status::Error,
        message: message.into(),
        escalate: true,
    }
}

/// Not available (status queries): log, return Discard, instance unchanged.
fn discard(message: impl Into<String>) -> Failure {
    Failure {
        status: Status::Discard,
        message: message.into(),
        escalate: false,
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The single entry-point guard (see the module docs).
///
/// # Safety
/// `c` must be NULL or a pointer returned by [`fmi2Instantiate`] and not yet freed, not used
/// concurrently from another thread (FMI 2.0: instance functions need not be thread-safe).
unsafe fn guard<F>(c: Fmi2Component, f: Function, body: F) -> c_int
where
    F: FnOnce(&mut Instance) -> Result<Status, Failure>,
{
    if c.is_null() {
        return FMI2_ERROR;
    }
    // SAFETY: per this function's contract `c` points to a live `Instance` created by
    // `Box::into_raw` in fmi2Instantiate, exclusively accessed during this call.
    let instance = unsafe { &mut *c.cast::<Instance>() };
    if instance.tag != INSTANCE_TAG {
        return FMI2_ERROR;
    }
    let name = f.name();
    if f.spec().model_exchange {
        instance.log(
            Status::Error,
            &format!(
                "{name}: Model Exchange is not supported; this FMU implements co-simulation only"
            ),
        );
        return FMI2_ERROR;
    }
    let state = instance.data.state;
    if !is_allowed(f, state) {
        instance.log(
            Status::Error,
            &format!(
                "{name}: illegal call sequence: not allowed in state {}",
                state.name()
            ),
        );
        return FMI2_ERROR;
    }
    if instance.logger.enabled(Category::FmiCalls) {
        instance.logger.log(
            Status::Ok,
            Category::FmiCalls,
            &format!("{name} (state {})", state.name()),
        );
    }
    let result = catch_unwind(AssertUnwindSafe(|| body(&mut *instance)));
    match result {
        Ok(Ok(status)) => status as c_int,
        Ok(Err(failure)) => {
            instance.log(failure.status, &format!("{name}: {}", failure.message));
            if failure.status == Status::Fatal {
                instance.data.state = State::Fatal;
            } else if failure.escalate && failure.status == Status::Error {
                instance.data.state = State::Error;
            }
            failure.status as c_int
        }
        Err(payload) => {
            let text = panic_text(payload.as_ref());
            instance.data.state = State::Fatal;
            instance.log(
                Status::Fatal,
                &format!("{name}: internal error (panic: {text}); the instance is unusable"),
            );
            FMI2_FATAL
        }
    }
}

/// Borrow a C array of `n` elements; `n == 0` gives an empty slice whatever `p` is.
///
/// # Safety
/// If `n > 0` and `p` is non-NULL, `p` must point to `n` valid, initialised `T`s that stay
/// valid and unaliased by writers for `'a`.
unsafe fn c_slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Failure> {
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
unsafe fn c_slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(reject(format!("{what} is NULL but its length is {n}")));
    }
    // SAFETY: non-NULL, and the caller guarantees `n` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

fn lookup(vr: Fmi2ValueReference) -> Result<&'static Variable, Failure> {
    by_vr(vr).ok_or_else(|| reject(format!("unknown value reference {vr}")))
}

// ---------------------------------------------------------------------------------------------
// Inquire platform and version

/// `fmi2GetTypesPlatform`: `"default"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` as for every instance function (NULL or a live instance); `categories` NULL or
/// `nCategories` valid pointers to NUL-terminated strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    loggingOn: c_int,
    nCategories: usize,
    categories: *const *const c_char,
) -> c_int {
    // SAFETY: forwarded caller contract (see `guard`).
    unsafe {
        guard(c, Function::SetDebugLogging, |inst| {
            // SAFETY: caller contract on `categories`.
            let names = c_slice(categories, nCategories, "categories")?;
            let mut indices = Vec::with_capacity(names.len());
            for &p in names {
                if p.is_null() {
                    return Err(reject("a category name is NULL"));
                }
                // SAFETY: non-NULL, NUL-terminated per the caller contract.
                let name = CStr::from_ptr(p);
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
                inst.logger.set_all(loggingOn != 0);
            } else {
                inst.logger.set_categories(&indices, loggingOn != 0);
            }
            Ok(Status::Ok)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Creation and destruction

fn is_blank(s: &CStr) -> bool {
    s.to_bytes().iter().all(|b| b.is_ascii_whitespace())
}

/// `fmi2Instantiate`: returns NULL (after logging when a logger exists) for a NULL/empty
/// name, a NULL or wrong GUID, NULL callbacks or logger, or a Model Exchange request.
///
/// # Safety
/// String arguments NULL or NUL-terminated; `functions` NULL or a valid
/// `fmi2CallbackFunctions` whose logger stays callable while the instance lives. All are
/// copied; none is kept after the call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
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
        let env = callbacks.component_environment;
        // SAFETY: NULL or NUL-terminated per the caller contract.
        let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
        let name_copy = name.map(CStr::to_owned).unwrap_or_default();
        let logger = Logger::new(callback, env, name_copy.clone(), loggingOn != 0);
        let refuse = |message: String| {
            logger.log(
                Status::Error,
                Category::StatusError,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        match name {
            None => return refuse("instanceName is NULL".to_string()),
            Some(n) if is_blank(n) => {
                return refuse("expected a non-empty instanceName but was empty".to_string());
            }
            Some(_) => {}
        }
        match fmuType {
            FMI2_CO_SIMULATION => {}
            FMI2_MODEL_EXCHANGE => {
                return refuse(
                    "fmuType fmi2ModelExchange requested but this FMU implements co-simulation only"
                        .to_string(),
                );
            }
            other => {
                return refuse(format!(
                    "unknown fmuType {other} (expected 1 = fmi2CoSimulation)"
                ));
            }
        }
        if fmuGUID.is_null() {
            return refuse("fmuGUID is NULL".to_string());
        }
        // SAFETY: non-NULL, NUL-terminated per the caller contract.
        let given = unsafe { CStr::from_ptr(fmuGUID) };
        if given.to_bytes() != guid().as_bytes() {
            return refuse(format!(
                "expected fmuGUID = {} but was {}",
                guid(),
                given.to_string_lossy()
            ));
        }
        let resource_location = (!fmuResourceLocation.is_null())
            // SAFETY: non-NULL, NUL-terminated per the caller contract.
            .then(|| unsafe { CStr::from_ptr(fmuResourceLocation) }.to_owned());
        let instance = Box::new(Instance {
            tag: INSTANCE_TAG,
            data: InstanceData::instantiated(),
            logger,
            resource_location,
            panic_in_next_step: false,
        });
        Box::into_raw(instance).cast::<c_void>()
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: releases everything; NULL is a no-op.
///
/// # Safety
/// `c` NULL or a live instance; it must not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let ptr = c.cast::<Instance>();
    // SAFETY: a live instance from fmi2Instantiate (caller contract).
    if unsafe { (*ptr).tag } != INSTANCE_TAG {
        return;
    }
    // SAFETY: as above; we own it from here and clear the tag before dropping.
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe {
        (*ptr).tag = 0;
        drop(Box::from_raw(ptr));
    }));
}

// ---------------------------------------------------------------------------------------------
// Initialization, termination, reset

/// `fmi2SetupExperiment` (instantiated only).
///
/// # Safety
/// `c` NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    toleranceDefined: c_int,
    tolerance: f64,
    startTime: f64,
    stopTimeDefined: c_int,
    stopTime: f64,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::SetupExperiment, |inst| {
            if !startTime.is_finite() {
                return Err(reject(format!(
                    "expected a finite startTime but was {startTime}"
                )));
            }
            if toleranceDefined != 0 && !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(reject(format!(
                    "expected tolerance > 0 but was {tolerance}"
                )));
            }
            let stop = if stopTimeDefined != 0 {
                if !stopTime.is_finite() || stopTime < startTime {
                    return Err(reject(format!(
                        "expected stopTime >= startTime = {startTime} but was {stopTime}"
                    )));
                }
                Some(stopTime)
            } else {
                None
            };
            let d = &mut inst.data;
            d.start_time = startTime;
            d.time = startTime;
            d.last_successful_time = startTime;
            d.stop_time = stop;
            d.tolerance = (toleranceDefined != 0).then_some(tolerance);
            d.outputs_valid = false;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::EnterInitializationMode, |inst| {
            inst.data.state = State::InitializationMode;
            Ok(Status::Ok)
        })
    }
}

/// Status of a finished evaluation (start sample or step): Warning / Error when the tensions do
/// not solve the problem (`tensionFeasible = false`, [`crate::model::tension::is_feasible`]).
fn allocation_outcome(
    inst: &mut Instance,
    status: AllocationStatus,
    t: f64,
) -> Result<Status, Failure> {
    if inst.data.outputs.feasible {
        if status == AllocationStatus::Degenerate && inst.logger.enabled(Category::Tension) {
            inst.logger.log(
                Status::Ok,
                Category::Tension,
                &format!("degenerate tension problem at t = {t} s (fallback solution used)"),
            );
        }
        return Ok(Status::Ok);
    }
    let residual = inst.data.outputs.residual;
    let msg = format!(
        "tension distribution infeasible at t = {t} s: no tension within \
         [tensionMin, tensionMax] supplies the required wrench; residual |J_b F - W| = {residual} N"
    );
    if inst.data.fail_on_infeasible {
        Err(fail(format!("{msg} (failOnInfeasible = true)")))
    } else {
        inst.log(Status::Warning, &msg);
        Ok(Status::Warning)
    }
}

/// `fmi2ExitInitializationMode`: validates the parameters (errors name the FMI variable),
/// evaluates the start sample and starts the running criteria.
///
/// # Safety
/// `c` NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::ExitInitializationMode, |inst| {
            inst.data.model = None;
            inst.data.tunables_pending = false;
            let status = inst
                .data
                .compute_initial_outputs()
                .map_err(|e| fail(e.to_string()))?;
            inst.data.state = State::StepComplete;
            inst.data.last_successful_time = inst.data.time;
            let t = inst.data.time;
            allocation_outcome(inst, status, t)
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::Terminate, |inst| {
            inst.data.state = State::Terminated;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2Reset`: back to the state right after instantiation (start values restored).
///
/// # Safety
/// `c` NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::Reset, |inst| {
            inst.data = InstanceData::instantiated();
            inst.panic_in_next_step = false;
            Ok(Status::Ok)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Getting and setting variable values

fn refresh_for_get(inst: &mut Instance, vrs: &[Fmi2ValueReference]) -> Result<(), Failure> {
    if matches!(
        inst.data.state,
        State::InitializationMode | State::Instantiated
    ) && !inst.data.outputs_valid
        && vrs.iter().any(|&vr| {
            by_vr(vr).is_some_and(|v| v.causality == super::variables::Causality::Output)
        })
    {
        inst.data
            .refresh_initial_outputs()
            .map_err(|e| reject(format!("cannot compute the outputs: {e}")))?;
    }
    Ok(())
}

macro_rules! getter {
    ($fname:ident, $func:expr, $cty:ty, $get:ident, $conv:expr) => {
        /// Get values by value reference (see the module docs for errors).
        ///
        /// # Safety
        /// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut $cty,
        ) -> c_int {
            // SAFETY: forwarded caller contract.
            unsafe {
                guard(c, $func, |inst| {
                    // SAFETY: caller contract on the arrays.
                    let vrs = c_slice(vr, nvr, "vr")?;
                    let values = c_slice_mut(value, nvr, "value")?;
                    refresh_for_get(inst, vrs)?;
                    for (r, out) in vrs.iter().zip(values.iter_mut()) {
                        let v = lookup(*r)?;
                        let x = inst.data.$get(v).map_err(reject)?;
                        *out = $conv(x);
                    }
                    Ok(Status::Ok)
                })
            }
        }
    };
}

getter!(fmi2GetReal, Function::GetReal, f64, get_real, |x: f64| x);
getter!(
    fmi2GetInteger,
    Function::GetInteger,
    c_int,
    get_integer,
    |x: i32| x
);
getter!(
    fmi2GetBoolean,
    Function::GetBoolean,
    c_int,
    get_boolean,
    |x: bool| c_int::from(x)
);

/// `fmi2GetString`: this FMU has no String variables, so every reference is an error.
///
/// # Safety
/// `c` NULL or a live instance; arrays NULL or of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut *const c_char,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetString, |_inst| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "vr")?;
            let _ = c_slice_mut(value, nvr, "value")?;
            match vrs.first() {
                None => Ok(Status::Ok),
                Some(&r) => {
                    let v = lookup(r)?;
                    Err(reject(super::instance::wrong_type_name(v, "String")))
                }
            }
        })
    }
}

macro_rules! setter {
    ($fname:ident, $func:expr, $cty:ty, $check:expr, $set:expr) => {
        /// Set values by value reference; all values are checked before any is stored.
        ///
        /// # Safety
        /// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *const $cty,
        ) -> c_int {
            // SAFETY: forwarded caller contract.
            unsafe {
                guard(c, $func, |inst| {
                    // SAFETY: caller contract on the arrays.
                    let vrs = c_slice(vr, nvr, "vr")?;
                    let values = c_slice(value, nvr, "value")?;
                    for (r, x) in vrs.iter().zip(values) {
                        let v = lookup(*r)?;
                        $check(&inst.data, v, *x).map_err(reject)?;
                    }
                    for (r, x) in vrs.iter().zip(values) {
                        let v = lookup(*r)?;
                        $set(&mut inst.data, v, *x).map_err(fail)?;
                    }
                    Ok(Status::Ok)
                })
            }
        }
    };
}

setter!(
    fmi2SetReal,
    Function::SetReal,
    f64,
    |d: &InstanceData, v, x| d.check_real(v, x),
    |d: &mut InstanceData, v, x| d.set_real(v, x)
);
setter!(
    fmi2SetInteger,
    Function::SetInteger,
    c_int,
    |d: &InstanceData, v, x| d.check_integer(v, x),
    |d: &mut InstanceData, v, x| d.set_integer(v, x)
);
setter!(
    fmi2SetBoolean,
    Function::SetBoolean,
    c_int,
    |d: &InstanceData, v, _x: c_int| d.check_boolean(v),
    |d: &mut InstanceData, v, x: c_int| d.set_boolean(v, x != 0)
);

/// `fmi2SetString`: no String variables.
///
/// # Safety
/// `c` NULL or a live instance; arrays NULL or of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const *const c_char,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::SetString, |_inst| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "vr")?;
            let _ = c_slice(value, nvr, "value")?;
            match vrs.first() {
                None => Ok(Status::Ok),
                Some(&r) => {
                    let v = lookup(r)?;
                    Err(reject(super::instance::wrong_type_name(v, "String")))
                }
            }
        })
    }
}

// ---------------------------------------------------------------------------------------------
// FMU state

/// Check a state pointer's tag.
///
/// # Safety
/// `s` NULL or a pointer from fmi2GetFMUstate/fmi2DeSerializeFMUstate not yet freed.
unsafe fn snapshot<'a>(s: Fmi2FmuState) -> Result<&'a mut Snapshot, Failure> {
    if s.is_null() {
        return Err(reject("FMUstate is NULL"));
    }
    // SAFETY: caller contract: a live Snapshot allocated by Box::into_raw.
    let snap = unsafe { &mut *s.cast::<Snapshot>() };
    if snap.tag != SNAPSHOT_TAG {
        return Err(reject("FMUstate is not a state of this FMU (or was freed)"));
    }
    Ok(snap)
}

/// Store `data` into `*out`: reuse the state it points to, or allocate one.
///
/// # Safety
/// `out` non-NULL (checked by the caller); `*out` NULL or a live state of this FMU.
unsafe fn store_state(out: *mut Fmi2FmuState, data: InstanceData) -> Result<(), Failure> {
    // SAFETY: `out` is valid for reads and writes (caller contract).
    let existing = unsafe { *out };
    if existing.is_null() {
        let snap = Box::new(Snapshot {
            tag: SNAPSHOT_TAG,
            data,
        });
        // SAFETY: as above.
        unsafe { *out = Box::into_raw(snap).cast::<c_void>() };
    } else {
        // SAFETY: `existing` is a live state (caller contract), checked by tag.
        let snap = unsafe { snapshot(existing)? };
        snap.data = data;
    }
    Ok(())
}

/// `fmi2GetFMUstate`: a deep copy; `*FMUstate` non-NULL is reused.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or valid, `*FMUstate` NULL or a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, FMUstate: *mut Fmi2FmuState) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetFMUstate, |inst| {
            if FMUstate.is_null() {
                return Err(reject("FMUstate is NULL"));
            }
            // SAFETY: non-NULL, caller contract on `*FMUstate`.
            store_state(FMUstate, inst.data.clone())?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2SetFMUstate`: restores everything incl. state-machine state and time (also on a
/// freshly instantiated instance).
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, FMUstate: Fmi2FmuState) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::SetFMUstate, |inst| {
            // SAFETY: caller contract.
            let snap = snapshot(FMUstate)?;
            inst.data = snap.data.clone();
            Ok(Status::Ok)
        })
    }
}

/// `fmi2FreeFMUstate`: NULL or `*FMUstate == NULL` are no-ops; sets `*FMUstate = NULL`.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or valid; `*FMUstate` NULL or a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, FMUstate: *mut Fmi2FmuState) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::FreeFMUstate, |_inst| {
            if FMUstate.is_null() || (*FMUstate).is_null() {
                return Ok(Status::Ok);
            }
            // SAFETY: caller contract: a live state.
            let snap = snapshot(*FMUstate)?;
            snap.tag = 0;
            // SAFETY: allocated by Box::into_raw in store_state; not used after this.
            drop(Box::from_raw((*FMUstate).cast::<Snapshot>()));
            *FMUstate = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or a live state; `size` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    size: *mut usize,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::SerializedFMUstateSize, |_inst| {
            // SAFETY: caller contract.
            let snap = snapshot(FMUstate)?;
            if size.is_null() {
                return Err(reject("size is NULL"));
            }
            let bytes = encode(&snap.data).map_err(reject)?;
            *size = bytes.len();
            Ok(Status::Ok)
        })
    }
}

/// `fmi2SerializeFMUstate`: `size` must be the value of `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or a live state; `serializedState` NULL or
/// `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    serializedState: *mut u8,
    size: usize,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::SerializeFMUstate, |_inst| {
            // SAFETY: caller contract.
            let snap = snapshot(FMUstate)?;
            let bytes = encode(&snap.data).map_err(reject)?;
            if size != bytes.len() {
                return Err(reject(format!(
                    "expected size = {} (fmi2SerializedFMUstateSize) but was {size}",
                    bytes.len()
                )));
            }
            // SAFETY: caller contract on the buffer.
            let out = c_slice_mut(serializedState, size, "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: validates magic, version, GUID, length and checksum.
///
/// # Safety
/// `c` NULL or a live instance; `serializedState` NULL or `size` readable bytes; `FMUstate`
/// NULL or valid, `*FMUstate` NULL or a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    serializedState: *const u8,
    size: usize,
    FMUstate: *mut Fmi2FmuState,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::DeSerializeFMUstate, |_inst| {
            if FMUstate.is_null() {
                return Err(reject("FMUstate is NULL"));
            }
            if serializedState.is_null() {
                return Err(reject("serializedState is NULL"));
            }
            // SAFETY: caller contract on the buffer.
            let bytes = c_slice(serializedState, size, "serializedState")?;
            let data = decode(bytes).map_err(reject)?;
            // SAFETY: non-NULL, caller contract on `*FMUstate`.
            store_state(FMUstate, data)?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative="false"`).
///
/// # Safety
/// `c` NULL or a live instance (the arrays are not read).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    vUnknown_ref: *const Fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const Fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const f64,
    dvUnknown: *mut f64,
) -> c_int {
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
        guard(c, Function::GetDirectionalDerivative, |_inst| {
            Err(reject(
                "directional derivatives are not provided (providesDirectionalDerivative = false)",
            ))
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs="false"`).
///
/// # Safety
/// `c` NULL or a live instance (the arrays are not read).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *const f64,
) -> c_int {
    let _ = (vr, nvr, order, value);
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::SetRealInputDerivatives, |_inst| {
            Err(reject(
                "input derivatives are not supported (canInterpolateInputs = false)",
            ))
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder="0"`).
///
/// # Safety
/// `c` NULL or a live instance (the arrays are not read).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *mut f64,
) -> c_int {
    let _ = (vr, nvr, order, value);
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetRealOutputDerivatives, |_inst| {
            Err(reject(
                "output derivatives are not supported (maxOutputDerivativeOrder = 0)",
            ))
        })
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_TOLERANCE + TIME_TOLERANCE * a.abs().max(b.abs())
}

/// `fmi2DoStep`: evaluate the model at `tc + h` with the current inputs, update the running
/// criteria. No heap allocation on the feasible path.
///
/// # Safety
/// `c` NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    currentCommunicationPoint: f64,
    communicationStepSize: f64,
    noSetFMUStatePriorToCurrentPoint: c_int,
) -> c_int {
    let _ = noSetFMUStatePriorToCurrentPoint;
    let (tc, h) = (currentCommunicationPoint, communicationStepSize);
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::DoStep, |inst| {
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
            let now = inst.data.time;
            if !close(tc, now) {
                return Err(reject(format!(
                    "expected currentCommunicationPoint = {now} but was {tc}"
                )));
            }
            let mut t_end = tc + h;
            if !t_end.is_finite() {
                return Err(reject(format!(
                    "expected a finite currentCommunicationPoint + communicationStepSize but was {t_end}"
                )));
            }
            if let Some(stop) = inst.data.stop_time {
                if close(t_end, stop) {
                    t_end = stop;
                } else if t_end > stop {
                    return Err(reject(format!(
                        "expected currentCommunicationPoint + communicationStepSize <= stopTime = {stop} but was {t_end}"
                    )));
                }
            }
            inst.data.apply_tunables().map_err(|e| {
                reject(format!(
                    "{e} (tunable parameters not applied, step not taken)"
                ))
            })?;
            if inst.panic_in_next_step {
                inst.panic_in_next_step = false;
                #[allow(clippy::panic)]
                {
                    panic!("test hook: panic requested in fmi2DoStep");
                }
            }
            let status = inst.data.advance(t_end).map_err(|e| fail(e.to_string()))?;
            allocation_outcome(inst, status, t_end)
        })
    }
}

/// `fmi2CancelStep`: only legal in stepInProgress, which this synchronous FMU never enters.
///
/// # Safety
/// `c` NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::CancelStep, |_inst| {
            Err(reject(
                "fmi2DoStep is synchronous; there is no step to cancel",
            ))
        })
    }
}

fn status_kind_name(kind: c_int) -> Result<&'static str, Failure> {
    match kind {
        FMI2_DO_STEP_STATUS => Ok("fmi2DoStepStatus"),
        FMI2_PENDING_STATUS => Ok("fmi2PendingStatus"),
        FMI2_LAST_SUCCESSFUL_TIME => Ok("fmi2LastSuccessfulTime"),
        FMI2_TERMINATED => Ok("fmi2Terminated"),
        other => Err(reject(format!("unknown fmi2StatusKind {other}"))),
    }
}

/// `fmi2GetStatus`: this FMU never returns fmi2Pending, so no status kind is available
/// (fmi2Discard with a log, FMI 2.0 §4.2.3).
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, s: c_int, value: *mut c_int) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetStatus, |_inst| {
            let kind = status_kind_name(s)?;
            if value.is_null() {
                return Err(reject("value is NULL"));
            }
            Err(discard(format!(
                "{kind} is not available as fmi2Status: fmi2DoStep is synchronous"
            )))
        })
    }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is available.
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, s: c_int, value: *mut f64) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetRealStatus, |inst| {
            let kind = status_kind_name(s)?;
            if value.is_null() {
                return Err(reject("value is NULL"));
            }
            if s == FMI2_LAST_SUCCESSFUL_TIME {
                *value = inst.data.last_successful_time;
                Ok(Status::Ok)
            } else {
                Err(discard(format!("{kind} is not available as fmi2Real")))
            }
        })
    }
}

/// `fmi2GetIntegerStatus`: no integer status exists.
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    s: c_int,
    value: *mut c_int,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetIntegerStatus, |_inst| {
            let kind = status_kind_name(s)?;
            if value.is_null() {
                return Err(reject("value is NULL"));
            }
            Err(discard(format!("{kind} is not available as fmi2Integer")))
        })
    }
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is available (this FMU never asks to stop).
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    s: c_int,
    value: *mut c_int,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetBooleanStatus, |inst| {
            let kind = status_kind_name(s)?;
            if value.is_null() {
                return Err(reject("value is NULL"));
            }
            if s == FMI2_TERMINATED {
                *value = c_int::from(inst.data.terminated);
                Ok(Status::Ok)
            } else {
                Err(discard(format!("{kind} is not available as fmi2Boolean")))
            }
        })
    }
}

/// `fmi2GetStringStatus`: no string status exists (fmi2PendingStatus needs fmi2Pending).
///
/// # Safety
/// `c` NULL or a live instance; `value` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    s: c_int,
    value: *mut *const c_char,
) -> c_int {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, Function::GetStringStatus, |_inst| {
            let kind = status_kind_name(s)?;
            if value.is_null() {
                return Err(reject("value is NULL"));
            }
            Err(discard(format!("{kind} is not available as fmi2String")))
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Model Exchange stubs (this FMU is co-simulation only): log and return fmi2Error.

macro_rules! me_stub {
    ($fname:ident, $func:expr $(, $arg:ident : $ty:ty)*) => {
        /// Model Exchange stub: logs and returns `fmi2Error`.
        ///
        /// # Safety
        /// `c` NULL or a live instance (other arguments are not read).
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(c: Fmi2Component $(, $arg: $ty)*) -> c_int {
            $(let _ = $arg;)*
            // SAFETY: forwarded caller contract.
            unsafe { guard(c, $func, |_inst| Ok(Status::Error)) }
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

/// Rust-only helpers for tests (not exported from the shared library: no `no_mangle`).
#[doc(hidden)]
pub mod testing {
    use super::{Fmi2Component, INSTANCE_TAG, Instance, State};

    /// Make the next `fmi2DoStep` of `c` panic inside the guard (proves panic containment).
    ///
    /// # Safety
    /// `c` must be a live instance from `fmi2Instantiate`, not used concurrently.
    pub unsafe fn arm_panic_in_next_step(c: Fmi2Component) -> bool {
        if c.is_null() {
            return false;
        }
        // SAFETY: caller contract.
        let inst = unsafe { &mut *c.cast::<Instance>() };
        if inst.tag != INSTANCE_TAG {
            return false;
        }
        inst.panic_in_next_step = true;
        true
    }

    /// The state-machine state of `c` (or `None` for NULL / foreign pointers).
    ///
    /// # Safety
    /// `c` must be NULL or a live instance.
    pub unsafe fn state(c: Fmi2Component) -> Option<State> {
        if c.is_null() {
            return None;
        }
        // SAFETY: caller contract.
        let inst = unsafe { &*c.cast::<Instance>() };
        (inst.tag == INSTANCE_TAG).then_some(inst.data.state)
    }

    /// Force the state-machine state (to test the call table in states this synchronous FMU
    /// never enters by itself: stepInProgress, stepFailed, stepCanceled).
    ///
    /// # Safety
    /// `c` must be a live instance, not used concurrently.
    pub unsafe fn force_state(c: Fmi2Component, state: State) {
        // SAFETY: caller contract.
        let inst = unsafe { &mut *c.cast::<Instance>() };
        if inst.tag == INSTANCE_TAG {
            inst.data.state = state;
        }
    }

    /// Size in bytes of one instance (bounded, no growth with simulated time).
    pub fn instance_size() -> usize {
        std::mem::size_of::<Instance>()
    }

    /// The resource location copied at instantiation.
    ///
    /// # Safety
    /// `c` must be a live instance.
    pub unsafe fn resource_location(c: Fmi2Component) -> Option<String> {
        // SAFETY: caller contract.
        let inst = unsafe { &*c.cast::<Instance>() };
        inst.resource_location
            .as_ref()
            .map(|s| s.to_string_lossy().into_owned())
    }
}
