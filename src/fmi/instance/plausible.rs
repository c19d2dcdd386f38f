//! The plausibility check of a deserialized instance ([`InstanceData::check_plausible`]): a
//! crafted payload with a valid checksum must not reach the model with values the FMI layer
//! never lets through.

use super::InstanceData;
use crate::fmi::model::FmuModel;
use crate::fmi::state::State;

impl<M: FmuModel> InstanceData<M> {
    /// Invariants every state produced by this FMU satisfies (either interface); else the
    /// reason, `corrupted state: …`.
    pub fn check_plausible(&self) -> Result<(), String> {
        let data = self;
        // invariants every state produced by this FMU satisfies (a crafted payload with a valid
        // checksum must not reach the model with values the FMI layer never lets through)
        let times = [data.time, data.start_time, data.last_successful_time];
        if times.iter().any(|t| !t.is_finite()) || data.stop_time.is_some_and(|t| !t.is_finite()) {
            return Err("corrupted state: non-finite time".to_string());
        }
        if data.inputs.as_ref().iter().any(|x| !x.is_finite()) {
            return Err("corrupted state: non-finite input".to_string());
        }
        let inputs = data.inputs.as_ref();
        if (0..inputs.len()).any(|i| !M::input_spec(i).is_some_and(|s| s.range.contains(inputs[i])))
        {
            return Err("corrupted state: input outside its declared range".to_string());
        }
        for running in [&data.criteria, &data.criteria_before] {
            M::check_running(running).map_err(|why| format!("corrupted state: {why}"))?;
        }
        if matches!(data.state, State::Fatal | State::StepInProgress) {
            return Err(format!(
                "corrupted state: state-machine state {} cannot be restored",
                data.state.name()
            ));
        }
        Ok(())
    }
}
