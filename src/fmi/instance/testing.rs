//! Test hooks (cargo feature `test-hooks`): write fields past every check, to build the
//! corrupted FMU states the deserialization must refuse.

use super::InstanceData;
use crate::fmi::model::FmuModel;

impl<M: FmuModel> InstanceData<M> {
    /// Test hook: overwrite the current time.
    pub fn force_time(&mut self, t: f64) {
        self.time = t;
    }
    /// Test hook: overwrite flat input component `i`.
    pub fn force_input(&mut self, i: usize, x: f64) {
        if let Some(slot) = self.inputs.as_mut().get_mut(i) {
            *slot = x;
        }
    }
    /// Test hook: overwrite the running state.
    pub fn force_running(&mut self, running: M::Running) {
        self.criteria = running;
    }
}
