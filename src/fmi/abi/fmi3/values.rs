//! `fmi3Get/Set{VariableType}`: one generic getter and one generic setter over the types this
//! FMU has (Float64, Int32, Boolean, and Int64 for the Enumerations), element by element through the FMI 2.0
//! scalar accessors of each variable's elements; the other types have no variables, so any
//! value reference is an error (unknown, or of another type). `nValues` must equal the sum of
//! the element counts of the referenced variables. Setters check every value before any is
//! stored. No heap allocation on the success path.

use std::ffi::c_char;

use super::{Fmi3Boolean, Fmi3Instance, Fmi3ValueReference, Instance3, guard3};
use crate::fmi::abi::guard::{Failure, c_slice, c_slice_mut, fail, reject};
use crate::fmi::abi::values::refresh_outputs;
use crate::fmi::fmi3::state::Function;
use crate::fmi::fmi3::variables::{Type3, Variable3};
use crate::fmi::instance::InstanceData;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;
use crate::fmi::variables::{Causality, Variable};
use crate::model::parameters::Value;

/// A base type with variables: its C type and how one element is read and converted.
trait Base3 {
    type C: Copy;
    const TYPE: Type3;
    /// The type as the function names it (`Float64`, `Int64`, …).
    const NAME: &'static str;
    const GET: Function;
    const SET: Function;
    fn get<M: Fmu>(d: &InstanceData<M>, e: &Variable<M>) -> Result<Self::C, String>;
    fn value(x: Self::C) -> Value;
}

struct Float64;
struct Int32;
/// Enumerations are accessed as Int64 (FMI 3.0); a value outside `i32` is no declared item.
struct Int64;
struct Boolean;

impl Base3 for Int64 {
    const NAME: &'static str = "Int64";
    type C = i64;
    const TYPE: Type3 = Type3::Enumeration;
    const GET: Function = Function::GetInt64;
    const SET: Function = Function::SetInt64;
    fn get<M: Fmu>(d: &InstanceData<M>, e: &Variable<M>) -> Result<i64, String> {
        d.get_integer(e).map(i64::from)
    }
    fn value(x: i64) -> Value {
        Value::Integer(i32::try_from(x).unwrap_or(i32::MIN))
    }
}

impl Base3 for Float64 {
    const NAME: &'static str = "Float64";
    type C = f64;
    const TYPE: Type3 = Type3::Float64;
    const GET: Function = Function::GetFloat64;
    const SET: Function = Function::SetFloat64;
    fn get<M: Fmu>(d: &InstanceData<M>, e: &Variable<M>) -> Result<f64, String> {
        d.get_real(e)
    }
    fn value(x: f64) -> Value {
        Value::Real(x)
    }
}

impl Base3 for Int32 {
    const NAME: &'static str = "Int32";
    type C = i32;
    const TYPE: Type3 = Type3::Int32;
    const GET: Function = Function::GetInt32;
    const SET: Function = Function::SetInt32;
    fn get<M: Fmu>(d: &InstanceData<M>, e: &Variable<M>) -> Result<i32, String> {
        d.get_integer(e)
    }
    fn value(x: i32) -> Value {
        Value::Integer(x)
    }
}

impl Base3 for Boolean {
    const NAME: &'static str = "Boolean";
    type C = Fmi3Boolean;
    const TYPE: Type3 = Type3::Boolean;
    const GET: Function = Function::GetBoolean;
    const SET: Function = Function::SetBoolean;
    fn get<M: Fmu>(d: &InstanceData<M>, e: &Variable<M>) -> Result<Fmi3Boolean, String> {
        d.get_boolean(e).map(Fmi3Boolean::from)
    }
    fn value(x: Fmi3Boolean) -> Value {
        Value::Boolean(x != 0)
    }
}

/// The variable of a value reference, of type `ty` (`requested` names the function's type).
fn lookup3<M: Fmu>(
    vr: Fmi3ValueReference,
    ty: Option<Type3>,
    requested: &str,
) -> Result<&'static Variable3<M>, Failure> {
    let v = M::table3()
        .by_vr(vr)
        .ok_or_else(|| reject(format!("unknown value reference {vr}")))?;
    if Some(v.type3) != ty {
        return Err(reject(format!(
            "variable {} (vr = {vr}) is of type {} but was accessed as {requested}",
            v.name,
            v.type_name()
        )));
    }
    Ok(v)
}

/// Every variable exists with the right type; returns the sum of their element counts.
fn count_values<M: Fmu>(
    vrs: &[Fmi3ValueReference],
    ty: Type3,
    requested: &str,
) -> Result<usize, Failure> {
    let mut n = 0;
    for &vr in vrs {
        n += lookup3::<M>(vr, Some(ty), requested)?.len();
    }
    Ok(n)
}

fn check_n_values(expected: usize, actual: usize, nvr: usize) -> Result<(), Failure> {
    if expected == actual {
        Ok(())
    } else {
        Err(reject(format!(
            "expected nValues = {expected} (the element count of the {nvr} variables) but was {actual}"
        )))
    }
}

/// An FMI 2.0 element message in FMI 3.0 terms: `(vr = <element vr>)` becomes the variable's
/// value reference and the 1-based element index.
fn element_message<M: Fmu>(message: String, v: &Variable3<M>, k: usize) -> String {
    let e = v.elements.get(k).map_or(0, |e| e.vr);
    let what = if v.array {
        format!("(vr = {}, element {} of {})", v.vr, k + 1, v.name)
    } else {
        format!("(vr = {})", v.vr)
    };
    message
        .replace(&format!("(vr = {e})"), &what)
        .replace("fmi2", "fmi3")
}

/// The one getter.
///
/// # Safety
/// `instance` NULL or live; `vr` NULL or `nvr` elements; `values` NULL or `nValues` elements.
unsafe fn get_values<M: Fmu, T: Base3>(
    instance: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut T::C,
    nValues: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, T::GET, |inst: &mut Instance3<M>| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "valueReferences")?;
            let out = c_slice_mut(values, nValues, "values")?;
            // one pass: the outputs are refreshed before the first output is read, the count
            // is checked at the end (the values are undefined when the call fails)
            let mut status = Status::Ok;
            let mut refreshed = false;
            let mut i = 0usize;
            for &r in vrs {
                let v = lookup3::<M>(r, Some(T::TYPE), T::NAME)?;
                if !refreshed && v.causality == Causality::Output {
                    status = refresh_outputs(&mut inst.data, &inst.logger, true)?;
                    refreshed = true;
                }
                for e in &v.elements {
                    if let Some(slot) = out.get_mut(i) {
                        *slot = T::get(&inst.data, e).map_err(reject)?;
                    }
                    i += 1;
                }
            }
            check_n_values(i, nValues, nvr)?;
            Ok(status)
        })
    }
}

/// The one setter: every value is checked before any is stored.
///
/// # Safety
/// `instance` NULL or live; `vr` NULL or `nvr` elements; `values` NULL or `nValues` elements.
unsafe fn set_values<M: Fmu, T: Base3>(
    instance: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const T::C,
    nValues: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, T::SET, |inst: &mut Instance3<M>| {
            // SAFETY: caller contract on the arrays.
            let vrs = c_slice(vr, nvr, "valueReferences")?;
            let n = count_values::<M>(vrs, T::TYPE, T::NAME)?;
            check_n_values(n, nValues, nvr)?;
            let xs = c_slice(values, nValues, "values")?;
            let mut it = xs.iter();
            for &r in vrs {
                let v = lookup3::<M>(r, Some(T::TYPE), T::NAME)?;
                for (k, e) in v.elements.iter().enumerate() {
                    if let Some(&x) = it.next() {
                        inst.data
                            .check(e, T::value(x))
                            .map_err(|m| reject(element_message(m, v, k)))?;
                    }
                }
            }
            let mut it = xs.iter();
            for &r in vrs {
                let v = lookup3::<M>(r, Some(T::TYPE), T::NAME)?;
                for (k, e) in v.elements.iter().enumerate() {
                    if let Some(&x) = it.next() {
                        inst.data
                            .set(e, T::value(x))
                            .map_err(|m| fail(element_message(m, v, k)))?;
                    }
                }
            }
            Ok(Status::Ok)
        })
    }
}

/// A getter/setter of a type without variables: every value reference is an error.
///
/// # Safety
/// `instance` NULL or live; `vr` NULL or `nvr` elements (the values are never touched).
unsafe fn no_variables<M: Fmu>(
    instance: Fmi3Instance,
    f: Function,
    requested: &'static str,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    nValues: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, f, |_inst: &mut Instance3<M>| {
            // SAFETY: caller contract on the array.
            let vrs = c_slice(vr, nvr, "valueReferences")?;
            for &r in vrs {
                lookup3::<M>(r, None, requested)?;
            }
            check_n_values(0, nValues, nvr)?;
            Ok(Status::Ok)
        })
    }
}

macro_rules! typed {
    ($get:ident, $set:ident, $t:ty, $c:ty) => {
        /// The getter of this type (see the module docs).
        ///
        /// # Safety
        /// `instance` NULL or live; arrays NULL or of the given lengths.
        pub unsafe fn $get<M: Fmu>(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut $c,
            nValues: usize,
        ) -> Status {
            // SAFETY: forwarded caller contract.
            unsafe { get_values::<M, $t>(instance, vr, nvr, values, nValues) }
        }
        /// The setter of this type (see the module docs).
        ///
        /// # Safety
        /// `instance` NULL or live; arrays NULL or of the given lengths.
        pub unsafe fn $set<M: Fmu>(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *const $c,
            nValues: usize,
        ) -> Status {
            // SAFETY: forwarded caller contract.
            unsafe { set_values::<M, $t>(instance, vr, nvr, values, nValues) }
        }
    };
}

typed!(fmi3GetFloat64, fmi3SetFloat64, Float64, f64);
typed!(fmi3GetInt32, fmi3SetInt32, Int32, i32);
typed!(fmi3GetBoolean, fmi3SetBoolean, Boolean, Fmi3Boolean);
typed!(fmi3GetInt64, fmi3SetInt64, Int64, i64);

macro_rules! untyped {
    ($get:ident, $gv:ident, $set:ident, $sv:ident, $name:literal, $c:ty) => {
        /// No variables of this type: every value reference is an error.
        ///
        /// # Safety
        /// `instance` NULL or live; `vr` NULL or `nvr` elements.
        pub unsafe fn $get<M: Fmu>(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut $c,
            nValues: usize,
        ) -> Status {
            let _ = values;
            // SAFETY: forwarded caller contract.
            unsafe { no_variables::<M>(instance, Function::$gv, $name, vr, nvr, nValues) }
        }
        /// No variables of this type: every value reference is an error.
        ///
        /// # Safety
        /// `instance` NULL or live; `vr` NULL or `nvr` elements.
        pub unsafe fn $set<M: Fmu>(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *const $c,
            nValues: usize,
        ) -> Status {
            let _ = values;
            // SAFETY: forwarded caller contract.
            unsafe { no_variables::<M>(instance, Function::$sv, $name, vr, nvr, nValues) }
        }
    };
}

untyped!(
    fmi3GetFloat32,
    GetFloat32,
    fmi3SetFloat32,
    SetFloat32,
    "Float32",
    f32
);
untyped!(fmi3GetInt8, GetInt8, fmi3SetInt8, SetInt8, "Int8", i8);
untyped!(fmi3GetUInt8, GetUInt8, fmi3SetUInt8, SetUInt8, "UInt8", u8);
untyped!(fmi3GetInt16, GetInt16, fmi3SetInt16, SetInt16, "Int16", i16);
untyped!(
    fmi3GetUInt16,
    GetUInt16,
    fmi3SetUInt16,
    SetUInt16,
    "UInt16",
    u16
);
untyped!(
    fmi3GetUInt32,
    GetUInt32,
    fmi3SetUInt32,
    SetUInt32,
    "UInt32",
    u32
);
untyped!(
    fmi3GetUInt64,
    GetUInt64,
    fmi3SetUInt64,
    SetUInt64,
    "UInt64",
    u64
);
untyped!(
    fmi3GetString,
    GetString,
    fmi3SetString,
    SetString,
    "String",
    *const c_char
);

/// `fmi3GetBinary`: no Binary variables.
///
/// # Safety
/// `instance` NULL or live; `vr` NULL or `nvr` elements.
pub unsafe fn fmi3GetBinary<M: Fmu>(
    instance: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    valueSizes: *mut usize,
    values: *mut *const u8,
    nValues: usize,
) -> Status {
    let _ = (valueSizes, values);
    // SAFETY: forwarded caller contract.
    unsafe { no_variables::<M>(instance, Function::GetBinary, "Binary", vr, nvr, nValues) }
}

/// `fmi3SetBinary`: no Binary variables.
///
/// # Safety
/// `instance` NULL or live; `vr` NULL or `nvr` elements.
pub unsafe fn fmi3SetBinary<M: Fmu>(
    instance: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    valueSizes: *const usize,
    values: *const *const u8,
    nValues: usize,
) -> Status {
    let _ = (valueSizes, values);
    // SAFETY: forwarded caller contract.
    unsafe { no_variables::<M>(instance, Function::SetBinary, "Binary", vr, nvr, nValues) }
}
