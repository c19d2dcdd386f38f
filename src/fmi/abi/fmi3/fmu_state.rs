//! `fmi3GetFMUState`, `fmi3SetFMUState`, `fmi3FreeFMUState` and (de)serialization: the
//! FMI 3.0 names over the one implementation in `abi::snapshot`; the serialized form is
//! [`crate::fmi::fmi3::fmu_state`] (the FMI 3.0 state, derived from the core's, in the payload).

use super::{Fmi3FmuState, Fmi3Instance, guard3, instance_tag};
use crate::fmi::abi::snapshot::States;
use crate::fmi::fmi3::fmu_state::{decode, encode};
use crate::fmi::fmi3::state::{Function, State};
use crate::fmi::fmu_state::SNAPSHOT_TAG;
use crate::fmi::instance::InstanceData;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// The FMI 3.0 FMU states of `M`.
fn states<M: Fmu>() -> States<M> {
    States {
        tag: SNAPSHOT_TAG ^ instance_tag::<M>(),
        arg: "FMUState",
        size_function: "fmi3SerializedFMUStateSize",
        encode: |data: &InstanceData<M>| encode(State::of_core(data.state()), data),
        decode: |bytes: &[u8]| decode::<M>(bytes).map(|(_, data)| data),
    }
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
            states::<M>().store(FMUState, inst.data.clone())?;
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
            let snap = states::<M>().snapshot(FMUState)?;
            inst.data = snap.data.clone();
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
            // SAFETY: caller contract.
            states::<M>().free(FMUState)?;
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
            // SAFETY: caller contract.
            states::<M>().size(FMUState, size)?;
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
            // SAFETY: caller contract.
            states::<M>().serialize(FMUState, serializedState, size)?;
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
            // SAFETY: caller contract.
            states::<M>().deserialize(serializedState, size, FMUState)?;
            Ok(Status::Ok)
        })
    }
}
