//! The FMI 2.0 Model Exchange functions (FMI 2.0 §3.2) for models without continuous states
//! or event indicators: the outputs are functions of time and inputs, evaluated at the time of
//! the last `fmi2SetTime` with the inputs current then (the same instance core as
//! co-simulation).
//!
//! - `fmi2SetTime`: moves the time (not before the last committed point, see
//!   `InstanceData::set_time`); outputs are re-evaluated when next read.
//! - **Commits** (the running criteria's samples, like the communication points of
//!   co-simulation): `fmi2CompletedIntegratorStep` (an accepted integrator step) and
//!   `fmi2NewDiscreteStates` (an event iteration; repeated at one time instant it replaces
//!   that instant's sample, it does not add one). The start sample of
//!   `fmi2ExitInitializationMode` is the first. So an importer that completes integrator steps
//!   at the communication points of a co-simulation run gets the co-simulation outputs there.
//! - `fmi2CompletedIntegratorStep` returns `enterEventMode = fmi2False`,
//!   `terminateSimulation = fmi2False`; `fmi2NewDiscreteStates` returns no new discrete states
//!   needed, no termination, no changed states/nominals and no next event time. Tunable
//!   parameters set in event mode take effect at `fmi2NewDiscreteStates` (validated there).
//! - The state-vector functions accept only `nx = 0` and `ni = 0` (other sizes are rejected
//!   naming expected and actual); `fmi2GetDerivatives`/`…Nominals…` with `nx = 0` write
//!   nothing.
//! - `stopTime` of `fmi2SetupExperiment` is not enforced in Model Exchange (integrators
//!   evaluate trial points beyond the end; CVode does).
//! - The running figures declared `discrete` (maxima, energies) change at the commits, which
//!   include accepted integrator steps that are not events: a documented departure from the
//!   strict FMI reading of discrete variables, needed to keep one sample per accepted point.

use std::ffi::{c_int, c_void};

use super::guard::{Failure, guard, reject, write_out};
use super::{Fmi2Component, Instance};
use crate::fmi::state::{Function, State};
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// `fmi2EventInfo` (FMI 2.0 §3.2.2).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate_simulation: c_int,
    pub nominals_of_continuous_states_changed: c_int,
    pub values_of_continuous_states_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}

/// Commit the current point (see the module docs) with the status of its evaluation.
fn commit<M: Fmu>(inst: &mut Instance<M>) -> Result<Status, Failure> {
    let outcome = inst
        .data
        .commit()
        .map_err(|e| reject(format!("{e} (not committed)")))?;
    match outcome {
        Some(o) => {
            let t = inst.data.time();
            super::lifecycle::evaluation_outcome(&inst.logger, o, t)
        }
        None => Ok(Status::Ok),
    }
}

/// A state vector of this model has `nx = 0` (or `ni = 0`) elements.
fn expect_empty(what: &str, n: usize) -> Result<(), Failure> {
    if n == 0 {
        Ok(())
    } else {
        Err(reject(format!(
            "expected {what} = 0 (no continuous states / event indicators) but was {n}"
        )))
    }
}

/// `fmi2EnterEventMode`.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2EnterEventMode<M: Fmu>(c: Fmi2Component) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::EnterEventMode, |inst| {
            inst.data.enter(State::EventMode);
            Ok(Status::Ok)
        })
    }
}

/// `fmi2NewDiscreteStates`: commits the current point; nothing else happens at events.
///
/// # Safety
/// `c` NULL or a live instance; `eventInfo` NULL or a writable `fmi2EventInfo`.
pub unsafe fn fmi2NewDiscreteStates<M: Fmu>(c: Fmi2Component, eventInfo: *mut c_void) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::NewDiscreteStates, |inst| {
            if eventInfo.is_null() {
                return Err(reject("eventInfo is NULL"));
            }
            let status = commit(inst)?;
            // SAFETY: non-NULL and writable per the caller contract.
            write_out(
                eventInfo.cast::<EventInfo>(),
                EventInfo::default(),
                "eventInfo",
            )?;
            Ok(status)
        })
    }
}

/// `fmi2EnterContinuousTimeMode`.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2EnterContinuousTimeMode<M: Fmu>(c: Fmi2Component) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::EnterContinuousTimeMode, |inst| {
            inst.data.enter(State::ContinuousTimeMode);
            Ok(Status::Ok)
        })
    }
}

/// `fmi2CompletedIntegratorStep`: commits the current point; never asks for an event or
/// termination.
///
/// # Safety
/// `c` NULL or a live instance; `enterEventMode`, `terminateSimulation` NULL or writable.
pub unsafe fn fmi2CompletedIntegratorStep<M: Fmu>(
    c: Fmi2Component,
    noSetFMUStatePriorToCurrentPoint: c_int,
    enterEventMode: *mut c_int,
    terminateSimulation: *mut c_int,
) -> Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::CompletedIntegratorStep, |inst| {
            if enterEventMode.is_null() {
                return Err(reject("enterEventMode is NULL"));
            }
            if terminateSimulation.is_null() {
                return Err(reject("terminateSimulation is NULL"));
            }
            let status = commit(inst)?;
            // SAFETY: non-NULL and writable per the caller contract.
            write_out(enterEventMode, 0, "enterEventMode")?;
            // SAFETY: as above.
            write_out(terminateSimulation, 0, "terminateSimulation")?;
            Ok(status)
        })
    }
}

/// `fmi2SetTime`.
///
/// # Safety
/// `c` NULL or a live instance.
pub unsafe fn fmi2SetTime<M: Fmu>(c: Fmi2Component, time: f64) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::SetTime, |inst| {
            inst.data.set_time(time).map_err(reject)?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2SetContinuousStates`: only `nx = 0`.
///
/// # Safety
/// `c` NULL or a live instance (`x` is not read).
pub unsafe fn fmi2SetContinuousStates<M: Fmu>(
    c: Fmi2Component,
    x: *const f64,
    nx: usize,
) -> Status {
    let _ = x;
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::SetContinuousStates, |_| {
            expect_empty("nx", nx)?;
            Ok(Status::Ok)
        })
    }
}

/// One state-vector getter with nothing to write (`n = 0` only).
///
/// # Safety
/// `c` NULL or a live instance (the array is not written).
unsafe fn empty_vector<M: Fmu>(
    c: Fmi2Component,
    f: Function,
    what: &'static str,
    n: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, f, |_| {
            expect_empty(what, n)?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetDerivatives`: only `nx = 0`.
///
/// # Safety
/// `c` NULL or a live instance (`derivatives` is not written).
pub unsafe fn fmi2GetDerivatives<M: Fmu>(
    c: Fmi2Component,
    derivatives: *mut f64,
    nx: usize,
) -> Status {
    let _ = derivatives;
    // SAFETY: forwarded caller contract.
    unsafe { empty_vector::<M>(c, Function::GetDerivatives, "nx", nx) }
}

/// `fmi2GetEventIndicators`: only `ni = 0`.
///
/// # Safety
/// `c` NULL or a live instance (`eventIndicators` is not written).
pub unsafe fn fmi2GetEventIndicators<M: Fmu>(
    c: Fmi2Component,
    eventIndicators: *mut f64,
    ni: usize,
) -> Status {
    let _ = eventIndicators;
    // SAFETY: forwarded caller contract.
    unsafe { empty_vector::<M>(c, Function::GetEventIndicators, "ni", ni) }
}

/// `fmi2GetContinuousStates`: only `nx = 0`.
///
/// # Safety
/// `c` NULL or a live instance (`x` is not written).
pub unsafe fn fmi2GetContinuousStates<M: Fmu>(c: Fmi2Component, x: *mut f64, nx: usize) -> Status {
    let _ = x;
    // SAFETY: forwarded caller contract.
    unsafe { empty_vector::<M>(c, Function::GetContinuousStates, "nx", nx) }
}

/// `fmi2GetNominalsOfContinuousStates`: only `nx = 0`.
///
/// # Safety
/// `c` NULL or a live instance (`x_nominal` is not written).
pub unsafe fn fmi2GetNominalsOfContinuousStates<M: Fmu>(
    c: Fmi2Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Status {
    let _ = x_nominal;
    // SAFETY: forwarded caller contract.
    unsafe { empty_vector::<M>(c, Function::GetNominalsOfContinuousStates, "nx", nx) }
}
