//! `fmi2Get/Set{Real,Integer,Boolean,String}`: one generic getter and one generic setter over
//! the base type ([`BaseType`]); the exported functions only pick the type.
//!
//! Getters: in instantiated/initialization mode the outputs are computed on demand when an
//! output is requested. Setters check every value before any is stored (a rejected call leaves
//! the instance unchanged).

use crate::fmi::tables::Fmu;
use std::ffi::{c_char, c_int};

use super::guard::{Failure, c_slice, c_slice_mut, fail, guard, lookup, reject};
use super::{Fmi2Component, Fmi2ValueReference, Instance};
use crate::fmi::instance::{InstanceData, wrong_type_name};
use crate::fmi::logging::Logger;
use crate::fmi::state::{Function, State};
use crate::fmi::status::Status;
use crate::fmi::variables::{Causality, Variable};

/// An FMI base type as it crosses the C ABI: its C representation and how it is read, checked
/// and written on the instance data.
trait BaseType {
    /// The C type of one value.
    type C: Copy;
    const GET: Function;
    const SET: Function;
    /// Whether a get may need the outputs (false for a type without variables).
    const HAS_VARIABLES: bool = true;
    fn get<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>) -> Result<Self::C, String>;
    fn check<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>, x: Self::C) -> Result<(), String>;
    fn set<M: Fmu>(d: &mut InstanceData<M>, v: &Variable<M>, x: Self::C) -> Result<(), String>;
}

/// `fmi2Real`.
struct Real;
/// `fmi2Integer`.
struct Integer;
/// `fmi2Boolean` (a C `int`, nonzero = true).
struct Boolean;
/// `fmi2String`: this FMU has no String variables, every reference is a type error.
struct Text;

impl BaseType for Real {
    type C = f64;
    const GET: Function = Function::GetReal;
    const SET: Function = Function::SetReal;
    fn get<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>) -> Result<f64, String> {
        d.get_real(v)
    }
    fn check<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>, x: f64) -> Result<(), String> {
        d.check_real(v, x)
    }
    fn set<M: Fmu>(d: &mut InstanceData<M>, v: &Variable<M>, x: f64) -> Result<(), String> {
        d.set_real(v, x)
    }
}

impl BaseType for Integer {
    type C = c_int;
    const GET: Function = Function::GetInteger;
    const SET: Function = Function::SetInteger;
    fn get<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>) -> Result<c_int, String> {
        d.get_integer(v)
    }
    fn check<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>, x: c_int) -> Result<(), String> {
        d.check_integer(v, x)
    }
    fn set<M: Fmu>(d: &mut InstanceData<M>, v: &Variable<M>, x: c_int) -> Result<(), String> {
        d.set_integer(v, x)
    }
}

impl BaseType for Boolean {
    type C = c_int;
    const GET: Function = Function::GetBoolean;
    const SET: Function = Function::SetBoolean;
    fn get<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>) -> Result<c_int, String> {
        d.get_boolean(v).map(c_int::from)
    }
    fn check<M: Fmu>(d: &InstanceData<M>, v: &Variable<M>, _x: c_int) -> Result<(), String> {
        d.check_boolean(v)
    }
    fn set<M: Fmu>(d: &mut InstanceData<M>, v: &Variable<M>, x: c_int) -> Result<(), String> {
        d.set_boolean(v, x != 0)
    }
}

impl BaseType for Text {
    type C = *const c_char;
    const GET: Function = Function::GetString;
    const SET: Function = Function::SetString;
    const HAS_VARIABLES: bool = false;
    fn get<M: Fmu>(_d: &InstanceData<M>, v: &Variable<M>) -> Result<*const c_char, String> {
        Err(wrong_type_name(v, "String"))
    }
    fn check<M: Fmu>(
        _d: &InstanceData<M>,
        v: &Variable<M>,
        _x: *const c_char,
    ) -> Result<(), String> {
        Err(wrong_type_name(v, "String"))
    }
    fn set<M: Fmu>(
        _d: &mut InstanceData<M>,
        v: &Variable<M>,
        _x: *const c_char,
    ) -> Result<(), String> {
        Err(wrong_type_name(v, "String"))
    }
}

/// Before outputs are read: recompute them once if inputs or parameters changed since they
/// were computed (initialization: lazily, G4; at a communication point: direct feedthrough
/// of the inputs, see `instance`). Returns the status of that evaluation (OK when none).
pub(super) fn refresh_for_get<M: Fmu>(
    inst: &mut Instance<M>,
    vrs: &[Fmi2ValueReference],
) -> Result<Status, Failure> {
    let wants_output = vrs.iter().any(|&vr| {
        M::table()
            .by_vr(vr)
            .is_some_and(|v| v.causality == Causality::Output)
    });
    refresh_outputs(&mut inst.data, &inst.logger, wants_output)
}

/// The refresh before a get of outputs (`wants_output`), shared by FMI 2.0 and 3.0: a no-op
/// when the outputs are valid or the state computes none.
pub(super) fn refresh_outputs<M: Fmu>(
    data: &mut InstanceData<M>,
    logger: &Logger,
    wants_output: bool,
) -> Result<Status, Failure> {
    if data.outputs_valid()
        || !wants_output
        || !matches!(
            data.state(),
            State::InitializationMode
                | State::Instantiated
                | State::StepComplete
                | State::EventMode
                | State::ContinuousTimeMode
        )
    {
        return Ok(Status::Ok);
    }
    let initializing = matches!(
        data.state(),
        State::InitializationMode | State::Instantiated
    );
    match data.refresh_outputs() {
        Ok(Some(outcome)) if !initializing => {
            let t = data.time();
            super::lifecycle::evaluation_outcome(logger, outcome, t)
        }
        Ok(_) => Ok(Status::Ok),
        Err(e) if initializing => Err(reject(format!("cannot compute the outputs: {e}"))),
        Err(e) => Err(fail(format!("cannot compute the outputs: {e}"))),
    }
}

/// The one getter.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn get_values<M: Fmu, T: BaseType>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, T::GET, |inst| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "vr")?;
            let values = c_slice_mut(value, nvr, "value")?;
            let status = if T::HAS_VARIABLES {
                refresh_for_get(inst, vrs)?
            } else {
                Status::Ok
            };
            for (&r, out) in vrs.iter().zip(values.iter_mut()) {
                *out = T::get::<M>(&inst.data, lookup::<M>(r)?).map_err(reject)?;
            }
            Ok(status)
        })
    }
}

/// The one setter: every value is checked before any is stored.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn set_values<M: Fmu, T: BaseType>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, T::SET, |inst| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "vr")?;
            let values = c_slice(value, nvr, "value")?;
            for (&r, &x) in vrs.iter().zip(values) {
                T::check::<M>(&inst.data, lookup::<M>(r)?, x).map_err(reject)?;
            }
            for (&r, &x) in vrs.iter().zip(values) {
                T::set::<M>(&mut inst.data, lookup::<M>(r)?, x).map_err(fail)?;
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2GetReal<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut f64,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<M, Real>(c, vr, nvr, value) }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2GetInteger<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<M, Integer>(c, vr, nvr, value) }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2GetBoolean<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<M, Boolean>(c, vr, nvr, value) }
}

/// `fmi2GetString`: no String variables, so every reference is an error.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2GetString<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut *const c_char,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<M, Text>(c, vr, nvr, value) }
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2SetReal<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const f64,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<M, Real>(c, vr, nvr, value) }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2SetInteger<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<M, Integer>(c, vr, nvr, value) }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2SetBoolean<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<M, Boolean>(c, vr, nvr, value) }
}

/// `fmi2SetString`: no String variables, so every reference is an error.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn fmi2SetString<M: Fmu>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const *const c_char,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<M, Text>(c, vr, nvr, value) }
}
