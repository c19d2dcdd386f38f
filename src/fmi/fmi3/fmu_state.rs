//! The FMU state of an FMI 3.0 instance: the shared [`InstanceData`] plus its FMI 3.0
//! [`State`], serialized with the FMI 2.0 header ([`crate::fmi::fmu_state`]: magic, version,
//! token hash, length, FNV-1a checksum) whose token hash is that of the FMI 3.0
//! `instantiationToken`, so a state of one interface is refused by the other.

use super::model_description::token_of;
use super::state::State;
use crate::fmi::fmu_state::{check_data, decode_with, encode_with};
use crate::fmi::instance::InstanceData;
use crate::fmi::tables::Fmu;

/// Serialize an FMI 3.0 instance's state.
pub fn encode<M: Fmu>(state: State, data: &InstanceData<M>) -> Result<Vec<u8>, String> {
    encode_with::<M, _>(&(state, data), token_of::<M>())
}

/// Parse and validate a serialized FMI 3.0 state. Never panics on any input.
pub fn decode<M: Fmu>(bytes: &[u8]) -> Result<(State, InstanceData<M>), String> {
    let (state, data): (State, InstanceData<M>) = decode_with::<M, _>(bytes, token_of::<M>())?;
    check_data(&data)?;
    if state == State::Fatal {
        return Err("corrupted state: the fatal state cannot be restored".to_string());
    }
    if data.state() != state.core() {
        return Err(format!(
            "corrupted state: FMI 3.0 state {} does not match the core state {}",
            state.name(),
            data.state().name()
        ));
    }
    Ok((state, data))
}
