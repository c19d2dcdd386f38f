//! `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and the serialization functions.
//! A state pointer is a boxed [`Snapshot`] (see [`crate::fmi::fmu_state`]), recognised by its
//! tag.

use crate::fmi::tables::Fmu;
use std::ffi::c_void;

use super::guard::{Failure, c_slice, c_slice_mut, guard, reject, write_out};
use super::{Fmi2Component, Fmi2FmuState};
use crate::fmi::fmu_state::{SNAPSHOT_TAG, Snapshot, decode, encode};
use crate::fmi::instance::InstanceData;
use crate::fmi::state::Function;
use crate::fmi::status::Status;

/// The snapshot behind a state pointer, checked by its tag.
///
/// # Safety
/// `s` NULL or a pointer from fmi2GetFMUstate/fmi2DeSerializeFMUstate not yet freed.
unsafe fn snapshot<'a, M: Fmu>(s: Fmi2FmuState) -> Result<&'a mut Snapshot<M>, Failure> {
    if s.is_null() {
        return Err(reject("FMUstate is NULL"));
    }
    // SAFETY: caller contract: a live Snapshot allocated by Box::into_raw.
    // The tag is the first field (`repr(C)`), read before the model-specific part.
    let tag = unsafe { *s.cast::<u64>() };
    if tag != SNAPSHOT_TAG ^ M::INSTANCE_TAG {
        return Err(reject("FMUstate is not a state of this FMU (or was freed)"));
    }
    // SAFETY: as above; the tag says it is a `Snapshot<M>`.
    Ok(unsafe { &mut *s.cast::<Snapshot<M>>() })
}

/// Store `data` into `*out`: reuse the state it points to, or allocate one.
///
/// # Safety
/// `out` NULL or valid for reads and writes; `*out` NULL or a live state of this FMU.
unsafe fn store_state<M: Fmu>(
    out: *mut Fmi2FmuState,
    data: InstanceData<M>,
) -> Result<(), Failure> {
    if out.is_null() {
        return Err(reject("FMUstate is NULL"));
    }
    // SAFETY: non-NULL and valid for reads (caller contract).
    let existing = unsafe { *out };
    if existing.is_null() {
        let snap = Box::new(Snapshot {
            tag: SNAPSHOT_TAG ^ M::INSTANCE_TAG,
            data,
        });
        // SAFETY: non-NULL and valid for writes (caller contract).
        unsafe { *out = Box::into_raw(snap).cast::<c_void>() };
    } else {
        // SAFETY: `existing` is a live state (caller contract), checked by tag.
        let snap = unsafe { snapshot::<M>(existing)? };
        snap.data = data;
    }
    Ok(())
}

/// `fmi2GetFMUstate`: a deep copy; `*FMUstate` non-NULL is reused.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or valid, `*FMUstate` NULL or a live state.
pub unsafe fn fmi2GetFMUstate<M: Fmu>(c: Fmi2Component, FMUstate: *mut Fmi2FmuState) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::GetFMUstate, |inst| {
            // SAFETY: caller contract on `FMUstate`.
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
pub unsafe fn fmi2SetFMUstate<M: Fmu>(c: Fmi2Component, FMUstate: Fmi2FmuState) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::SetFMUstate, |inst| {
            // SAFETY: caller contract.
            let snap = snapshot::<M>(FMUstate)?;
            let state = snap.data.state();
            if !state.belongs_to(inst.interface) {
                return Err(reject(format!(
                    "the FMU state was taken in state {} of the other interface; this instance \
                     was instantiated for {}",
                    state.name(),
                    inst.interface.name()
                )));
            }
            inst.data = snap.data.clone();
            Ok(Status::Ok)
        })
    }
}

/// `fmi2FreeFMUstate`: NULL or `*FMUstate == NULL` are no-ops; sets `*FMUstate = NULL`.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or valid; `*FMUstate` NULL or a live state.
pub unsafe fn fmi2FreeFMUstate<M: Fmu>(c: Fmi2Component, FMUstate: *mut Fmi2FmuState) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::FreeFMUstate, |_inst| {
            if FMUstate.is_null() || (*FMUstate).is_null() {
                return Ok(Status::Ok);
            }
            // SAFETY: caller contract: a live state.
            let snap = snapshot::<M>(*FMUstate)?;
            snap.tag = 0;
            // SAFETY: allocated by Box::into_raw in store_state; not used after this.
            drop(Box::from_raw((*FMUstate).cast::<Snapshot<M>>()));
            *FMUstate = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or a live state; `size` NULL or valid.
pub unsafe fn fmi2SerializedFMUstateSize<M: Fmu>(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    size: *mut usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::SerializedFMUstateSize, |_inst| {
            // SAFETY: caller contract.
            let snap = snapshot::<M>(FMUstate)?;
            if size.is_null() {
                return Err(reject("size is NULL"));
            }
            let bytes = encode(&snap.data).map_err(reject)?;
            // SAFETY: non-NULL, valid per the caller contract.
            write_out(size, bytes.len(), "size")?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2SerializeFMUstate`: `size` must be the value of `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` NULL or a live instance; `FMUstate` NULL or a live state; `serializedState` NULL or
/// `size` writable bytes.
pub unsafe fn fmi2SerializeFMUstate<M: Fmu>(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    serializedState: *mut u8,
    size: usize,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::SerializeFMUstate, |_inst| {
            // SAFETY: caller contract.
            let snap = snapshot::<M>(FMUstate)?;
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
pub unsafe fn fmi2DeSerializeFMUstate<M: Fmu>(
    c: Fmi2Component,
    serializedState: *const u8,
    size: usize,
    FMUstate: *mut Fmi2FmuState,
) -> Status {
    // SAFETY: forwarded caller contract.
    unsafe {
        guard::<M, _>(c, Function::DeSerializeFMUstate, |_inst| {
            if FMUstate.is_null() {
                return Err(reject("FMUstate is NULL"));
            }
            if serializedState.is_null() {
                return Err(reject("serializedState is NULL"));
            }
            // SAFETY: caller contract on the buffer.
            let bytes = c_slice(serializedState, size, "serializedState")?;
            let data = decode::<M>(bytes).map_err(reject)?;
            // SAFETY: non-NULL, caller contract on `*FMUstate`.
            store_state(FMUstate, data)?;
            Ok(Status::Ok)
        })
    }
}
