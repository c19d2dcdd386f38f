//! `fmi3GetFMUState`, `fmi3SetFMUState`, `fmi3FreeFMUState` and (de)serialization. A state
//! pointer is a boxed [`Snapshot3`] (FMI 3.0 state + instance data) recognised by its tag;
//! the serialized form is [`crate::fmi::fmi3::fmu_state`].

use std::ffi::c_void;

use super::{Fmi3FmuState, Fmi3Instance, guard3, instance_tag};
use crate::fmi::abi::guard::{Failure, c_slice, c_slice_mut, reject, write_out};
use crate::fmi::fmi3::fmu_state::{decode, encode};
use crate::fmi::fmi3::state::{Function, State};
use crate::fmi::fmu_state::SNAPSHOT_TAG;
use crate::fmi::instance::InstanceData;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// What `fmi3FMUState` points to.
#[repr(C)]
struct Snapshot3<M: Fmu> {
    tag: u64,
    state: State,
    data: InstanceData<M>,
}

fn snapshot_tag<M: Fmu>() -> u64 {
    SNAPSHOT_TAG ^ instance_tag::<M>()
}

/// # Safety
/// `s` NULL or a pointer from fmi3GetFMUState/fmi3DeserializeFMUState not yet freed.
unsafe fn snapshot<'a, M: Fmu>(s: Fmi3FmuState) -> Result<&'a mut Snapshot3<M>, Failure> {
    if s.is_null() {
        return Err(reject("FMUState is NULL"));
    }
    // SAFETY: caller contract: a live snapshot whose first field is the tag.
    let tag = unsafe { *s.cast::<u64>() };
    if tag != snapshot_tag::<M>() {
        return Err(reject("FMUState is not a state of this FMU (or was freed)"));
    }
    // SAFETY: as above; the tag says it is a `Snapshot3<M>`.
    Ok(unsafe { &mut *s.cast::<Snapshot3<M>>() })
}

/// # Safety
/// `out` NULL or valid; `*out` NULL or a live state of this FMU.
unsafe fn store_state<M: Fmu>(
    out: *mut Fmi3FmuState,
    state: State,
    data: InstanceData<M>,
) -> Result<(), Failure> {
    if out.is_null() {
        return Err(reject("FMUState is NULL"));
    }
    // SAFETY: non-NULL and valid for reads (caller contract).
    let existing = unsafe { *out };
    if existing.is_null() {
        let snap = Box::new(Snapshot3 {
            tag: snapshot_tag::<M>(),
            state,
            data,
        });
        // SAFETY: non-NULL and valid for writes (caller contract).
        unsafe { *out = Box::into_raw(snap).cast::<c_void>() };
    } else {
        // SAFETY: a live state (caller contract), checked by tag.
        let snap = unsafe { snapshot::<M>(existing)? };
        snap.state = state;
        snap.data = data;
    }
    Ok(())
}

/// `fmi3GetFMUState`: a deep copy; `*FMUState` non-NULL is reused.
///
/// # Safety
/// `instance` NULL or live; `FMUState` NULL or valid, `*FMUState` NULL or a live state.
pub unsafe fn fmi3GetFMUState<M: Fmu>(
    instance: Fmi3Instance,
    FMUState: *mut Fmi3FmuState,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::GetFMUState, |inst| {
            // SAFETY: caller contract on `FMUState`.
            store_state(FMUState, inst.state(), inst.data.clone())?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi3SetFMUState`: restores everything, FMI 3.0 state and time included.
///
/// # Safety
/// `instance` NULL or live; `FMUState` NULL or a live state.
pub unsafe fn fmi3SetFMUState<M: Fmu>(instance: Fmi3Instance, FMUState: Fmi3FmuState) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::SetFMUState, |inst| {
            // SAFETY: caller contract.
            let snap = snapshot::<M>(FMUState)?;
            inst.data = snap.data.clone();
            inst.set_state(snap.state);
            Ok(Status::Ok)
        })
    }
}

/// `fmi3FreeFMUState`: NULL or `*FMUState == NULL` are no-ops; sets `*FMUState = NULL`.
///
/// # Safety
/// `instance` NULL or live; `FMUState` NULL or valid; `*FMUState` NULL or a live state.
pub unsafe fn fmi3FreeFMUState<M: Fmu>(
    instance: Fmi3Instance,
    FMUState: *mut Fmi3FmuState,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::FreeFMUState, |_inst| {
            if FMUState.is_null() || (*FMUState).is_null() {
                return Ok(Status::Ok);
            }
            // SAFETY: caller contract: a live state.
            let snap = snapshot::<M>(*FMUState)?;
            snap.tag = 0;
            // SAFETY: allocated by Box::into_raw in store_state; not used after this.
            drop(Box::from_raw((*FMUState).cast::<Snapshot3<M>>()));
            *FMUState = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `instance` NULL or live; `FMUState` NULL or a live state; `size` NULL or valid.
pub unsafe fn fmi3SerializedFMUStateSize<M: Fmu>(
    instance: Fmi3Instance,
    FMUState: Fmi3FmuState,
    size: *mut usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::SerializedFMUStateSize, |_inst| {
            let snap = snapshot::<M>(FMUState)?;
            let bytes = encode(snap.state, &snap.data).map_err(reject)?;
            write_out(size, bytes.len(), "size")?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi3SerializeFMUState`: `size` must be the value of `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `instance` NULL or live; `FMUState` NULL or a live state; `serializedState` NULL or `size`
/// writable bytes.
pub unsafe fn fmi3SerializeFMUState<M: Fmu>(
    instance: Fmi3Instance,
    FMUState: Fmi3FmuState,
    serializedState: *mut u8,
    size: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::SerializeFMUState, |_inst| {
            let snap = snapshot::<M>(FMUState)?;
            let bytes = encode(snap.state, &snap.data).map_err(reject)?;
            if size != bytes.len() {
                return Err(reject(format!(
                    "expected size = {} (fmi3SerializedFMUStateSize) but was {size}",
                    bytes.len()
                )));
            }
            let out = c_slice_mut(serializedState, size, "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }
}

/// `fmi3DeserializeFMUState`: validates magic, version, token, length, checksum and invariants.
///
/// # Safety
/// `instance` NULL or live; `serializedState` NULL or `size` readable bytes; `FMUState` NULL or
/// valid, `*FMUState` NULL or a live state.
pub unsafe fn fmi3DeserializeFMUState<M: Fmu>(
    instance: Fmi3Instance,
    serializedState: *const u8,
    size: usize,
    FMUState: *mut Fmi3FmuState,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard3::<M, _>(instance, Function::DeserializeFMUState, |_inst| {
            if FMUState.is_null() {
                return Err(reject("FMUState is NULL"));
            }
            if serializedState.is_null() {
                return Err(reject("serializedState is NULL"));
            }
            let bytes = c_slice(serializedState, size, "serializedState")?;
            let (state, data) = decode::<M>(bytes).map_err(reject)?;
            store_state(FMUState, state, data)?;
            Ok(Status::Ok)
        })
    }
}
