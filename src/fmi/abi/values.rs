//! `fmi2Get/Set{Real,Integer,Boolean,String}`: one generic getter and one generic setter over
//! the base type ([`BaseType`]); the exported functions only pick the type.
//!
//! Getters: in instantiated/initialization mode the outputs are computed on demand when an
//! output is requested. Setters check every value before any is stored (a rejected call leaves
//! the instance unchanged).

use std::ffi::{c_char, c_int};

use super::guard::{Failure, c_slice, c_slice_mut, fail, guard, lookup, reject};
use super::{Fmi2Component, Fmi2ValueReference, Instance};
use crate::fmi::instance::{InstanceData, wrong_type_name};
use crate::fmi::state::{Function, State};
use crate::fmi::status::Status;
use crate::fmi::variables::{Causality, Variable, by_vr};

/// An FMI base type as it crosses the C ABI: its C representation and how it is read, checked
/// and written on the instance data.
trait BaseType {
    /// The C type of one value.
    type C: Copy;
    const GET: Function;
    const SET: Function;
    /// Whether a get may need the outputs (false for a type without variables).
    const HAS_VARIABLES: bool = true;
    fn get(d: &InstanceData, v: &Variable) -> Result<Self::C, String>;
    fn check(d: &InstanceData, v: &Variable, x: Self::C) -> Result<(), String>;
    fn set(d: &mut InstanceData, v: &Variable, x: Self::C) -> Result<(), String>;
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
    fn get(d: &InstanceData, v: &Variable) -> Result<f64, String> {
        d.get_real(v)
    }
    fn check(d: &InstanceData, v: &Variable, x: f64) -> Result<(), String> {
        d.check_real(v, x)
    }
    fn set(d: &mut InstanceData, v: &Variable, x: f64) -> Result<(), String> {
        d.set_real(v, x)
    }
}

impl BaseType for Integer {
    type C = c_int;
    const GET: Function = Function::GetInteger;
    const SET: Function = Function::SetInteger;
    fn get(d: &InstanceData, v: &Variable) -> Result<c_int, String> {
        d.get_integer(v)
    }
    fn check(d: &InstanceData, v: &Variable, x: c_int) -> Result<(), String> {
        d.check_integer(v, x)
    }
    fn set(d: &mut InstanceData, v: &Variable, x: c_int) -> Result<(), String> {
        d.set_integer(v, x)
    }
}

impl BaseType for Boolean {
    type C = c_int;
    const GET: Function = Function::GetBoolean;
    const SET: Function = Function::SetBoolean;
    fn get(d: &InstanceData, v: &Variable) -> Result<c_int, String> {
        d.get_boolean(v).map(c_int::from)
    }
    fn check(d: &InstanceData, v: &Variable, _x: c_int) -> Result<(), String> {
        d.check_boolean(v)
    }
    fn set(d: &mut InstanceData, v: &Variable, x: c_int) -> Result<(), String> {
        d.set_boolean(v, x != 0)
    }
}

impl BaseType for Text {
    type C = *const c_char;
    const GET: Function = Function::GetString;
    const SET: Function = Function::SetString;
    const HAS_VARIABLES: bool = false;
    fn get(_d: &InstanceData, v: &Variable) -> Result<*const c_char, String> {
        Err(wrong_type_name(v, "String"))
    }
    fn check(_d: &InstanceData, v: &Variable, _x: *const c_char) -> Result<(), String> {
        Err(wrong_type_name(v, "String"))
    }
    fn set(_d: &mut InstanceData, v: &Variable, _x: *const c_char) -> Result<(), String> {
        Err(wrong_type_name(v, "String"))
    }
}

/// In instantiated/initialization mode, compute the outputs if one is requested.
fn refresh_for_get(inst: &mut Instance, vrs: &[Fmi2ValueReference]) -> Result<(), Failure> {
    if matches!(
        inst.data.state,
        State::InitializationMode | State::Instantiated
    ) && !inst.data.outputs_valid
        && vrs
            .iter()
            .any(|&vr| by_vr(vr).is_some_and(|v| v.causality == Causality::Output))
    {
        inst.data
            .refresh_initial_outputs()
            .map_err(|e| reject(format!("cannot compute the outputs: {e}")))?;
    }
    Ok(())
}

/// The one getter.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn get_values<T: BaseType>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, T::GET, |inst| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "vr")?;
            let values = c_slice_mut(value, nvr, "value")?;
            if T::HAS_VARIABLES {
                refresh_for_get(inst, vrs)?;
            }
            for (&r, out) in vrs.iter().zip(values.iter_mut()) {
                *out = T::get(&inst.data, lookup(r)?).map_err(reject)?;
            }
            Ok(Status::Ok)
        })
    }
}

/// The one setter: every value is checked before any is stored.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
unsafe fn set_values<T: BaseType>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard(c, T::SET, |inst| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "vr")?;
            let values = c_slice(value, nvr, "value")?;
            for (&r, &x) in vrs.iter().zip(values) {
                T::check(&inst.data, lookup(r)?, x).map_err(reject)?;
            }
            for (&r, &x) in vrs.iter().zip(values) {
                T::set(&mut inst.data, lookup(r)?, x).map_err(fail)?;
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut f64,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<Real>(c, vr, nvr, value) }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<Integer>(c, vr, nvr, value) }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<Boolean>(c, vr, nvr, value) }
}

/// `fmi2GetString`: no String variables, so every reference is an error.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut *const c_char,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { get_values::<Text>(c, vr, nvr, value) }
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const f64,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<Real>(c, vr, nvr, value) }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<Integer>(c, vr, nvr, value) }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<Boolean>(c, vr, nvr, value) }
}

/// `fmi2SetString`: no String variables, so every reference is an error.
///
/// # Safety
/// `c` NULL or a live instance; `vr` and `value` NULL or arrays of `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const *const c_char,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe { set_values::<Text>(c, vr, nvr, value) }
}
