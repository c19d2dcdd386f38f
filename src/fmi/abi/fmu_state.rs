//! `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and the serialization functions:
//! the FMI 2.0 names over the one implementation in `abi::snapshot`.

use super::guard::{guard, reject};
use super::snapshot::States;
use super::{Fmi2Component, Fmi2FmuState};
use crate::fmi::fmu_state::{SNAPSHOT_TAG, decode, encode};
use crate::fmi::state::Function;
use crate::fmi::status::Status;
use crate::fmi::tables::Fmu;

/// The FMI 2.0 FMU states of `M`.
fn states<M: Fmu>() -> States<M> {
    States {
        tag: SNAPSHOT_TAG ^ M::INSTANCE_TAG,
        arg: "FMUstate",
        size_function: "fmi2SerializedFMUstateSize",
        encode: encode::<M>,
        decode: decode::<M>,
    }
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
            states::<M>().store(FMUstate, inst.data.clone())?;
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
            let snap = states::<M>().snapshot(FMUstate)?;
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
            // SAFETY: caller contract.
            states::<M>().free(FMUstate)?;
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
            states::<M>().size(FMUstate, size)?;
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
            states::<M>().serialize(FMUstate, serializedState, size)?;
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
            // SAFETY: caller contract.
            states::<M>().deserialize(serializedState, size, FMUstate)?;
            Ok(Status::Ok)
        })
    }
}
