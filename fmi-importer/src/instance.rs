//! One instance of an FMU ([`Instance`], co-simulation or Model Exchange) and its calls.

use std::ffi::{c_int, c_void};

use crate::{
    CallbackFunctions, Component, Error, Functions, LogRecord, LogSink, ModelDescription, Result,
    Status,
};

/// An `fmi2FMUstate` of an instance (opaque; release it with [`Instance::free_state`] of the
/// same instance, or it leaks).
#[derive(Debug)]
pub struct FmuState(*mut c_void);

/// An instance; `fmi2FreeInstance` on drop.
pub struct Instance<'a> {
    /// The functions of its binary.
    pub f: &'a Functions,
    pub(crate) md: Option<&'a ModelDescription>,
    /// The `fmi2Component`.
    pub component: Component,
    /// Where the logger stores messages (the `componentEnvironment`).
    pub sink: Box<LogSink>,
    pub(crate) _callbacks: Box<CallbackFunctions>,
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: component came from fmi2Instantiate of this binary and is freed exactly once.
        unsafe { (self.f.free_instance)(self.component) };
    }
}

impl Instance<'_> {
    /// The `componentEnvironment` pointer given at instantiation.
    pub fn env_ptr(&self) -> usize {
        self.sink.env_ptr() as usize
    }

    /// Messages received so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.sink.records()
    }

    /// `Ok(status)` for fmi2OK/fmi2Warning, else an [`Error`] naming the call, the status and
    /// the last log messages.
    pub fn check(&self, what: &str, raw: c_int) -> Result<Status> {
        crate::states::check(&self.sink, what, raw)
    }

    /// The value reference of a variable by name (from the model description).
    pub fn vr(&self, name: &str) -> Result<u32> {
        let md = self.md.ok_or_else(|| {
            Error::new(format!(
                "no modelDescription.xml for this instance: cannot look up {name:?}"
            ))
        })?;
        md.value_reference(name).ok_or_else(|| {
            Error::new(format!(
                "modelDescription.xml has no variable named {name:?}"
            ))
        })
    }

    fn vrs(&self, names: &[&str]) -> Result<Vec<u32>> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    /// `fmi2SetupExperiment` (tolerance undefined; stop time defined if `Some`).
    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe {
            (self.f.setup_experiment)(
                self.component,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.enter_initialization_mode)(self.component) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.exit_initialization_mode)(self.component) };
        self.check("fmi2ExitInitializationMode", s)
    }

    /// Setup, enter and exit initialization (the usual importer sequence).
    pub fn initialize(&self, start: f64, stop: Option<f64>) -> Result<()> {
        self.setup_experiment(start, stop)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()?;
        Ok(())
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`; the raw status.
    pub fn do_step_raw(&self, t: f64, h: f64) -> c_int {
        // SAFETY: a live component of this binary.
        unsafe { (self.f.do_step)(self.component, t, h, 1) }
    }

    /// `fmi2DoStep`; fmi2OK or fmi2Warning accepted.
    pub fn do_step(&self, t: f64, h: f64) -> Result<Status> {
        let s = self.do_step_raw(t, h);
        self.check("fmi2DoStep", s)
    }

    /// `fmi2GetDirectionalDerivative`: `(∂ unknowns / ∂ knowns) · seed` (both interfaces).
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<Vec<f64>> {
        if knowns.len() != seed.len() {
            return Err(Error::new(format!(
                "fmi2GetDirectionalDerivative: expected {} seed values but got {}",
                knowns.len(),
                seed.len()
            )));
        }
        let mut out = vec![0.0; unknowns.len()];
        // SAFETY: a live component; the arrays have the lengths passed.
        let s = unsafe {
            (self.f.get_directional_derivative)(
                self.component,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        self.check("fmi2GetDirectionalDerivative", s)?;
        Ok(out)
    }

    /// `fmi2EnterEventMode` (Model Exchange).
    pub fn enter_event_mode(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.enter_event_mode)(self.component) };
        self.check("fmi2EnterEventMode", s)
    }

    /// `fmi2NewDiscreteStates` (Model Exchange): the event info.
    pub fn new_discrete_states(&self) -> Result<crate::EventInfo> {
        let mut info = crate::EventInfo::default();
        // SAFETY: a live component; `info` is a writable fmi2EventInfo.
        let s = unsafe { (self.f.new_discrete_states)(self.component, &mut info) };
        self.check("fmi2NewDiscreteStates", s)?;
        Ok(info)
    }

    /// `fmi2EnterContinuousTimeMode` (Model Exchange).
    pub fn enter_continuous_time_mode(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.enter_continuous_time_mode)(self.component) };
        self.check("fmi2EnterContinuousTimeMode", s)
    }

    /// `fmi2CompletedIntegratorStep(noSetFMUStatePriorToCurrentPoint = true)` (Model Exchange):
    /// `(enterEventMode, terminateSimulation)`.
    pub fn completed_integrator_step(&self) -> Result<(bool, bool)> {
        let (mut event, mut terminate) = (0, 0);
        // SAFETY: a live component; both out pointers are writable.
        let s = unsafe {
            (self.f.completed_integrator_step)(self.component, 1, &mut event, &mut terminate)
        };
        self.check("fmi2CompletedIntegratorStep", s)?;
        Ok((event != 0, terminate != 0))
    }

    /// `fmi2SetTime` (Model Exchange).
    pub fn set_time(&self, t: f64) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.set_time)(self.component, t) };
        self.check("fmi2SetTime", s)
    }

    /// The continuous states (`fmi2GetContinuousStates` with `nx` elements).
    pub fn continuous_states(&self, nx: usize) -> Result<Vec<f64>> {
        let mut x = vec![0.0; nx];
        // SAFETY: a live component; `x` has `nx` elements.
        let s = unsafe { (self.f.get_continuous_states)(self.component, x.as_mut_ptr(), nx) };
        self.check("fmi2GetContinuousStates", s)?;
        Ok(x)
    }

    /// The state derivatives (`fmi2GetDerivatives` with `nx` elements).
    pub fn derivatives(&self, nx: usize) -> Result<Vec<f64>> {
        let mut x = vec![0.0; nx];
        // SAFETY: a live component; `x` has `nx` elements.
        let s = unsafe { (self.f.get_derivatives)(self.component, x.as_mut_ptr(), nx) };
        self.check("fmi2GetDerivatives", s)?;
        Ok(x)
    }

    /// `fmi2SetContinuousStates`.
    pub fn set_continuous_states(&self, x: &[f64]) -> Result<Status> {
        // SAFETY: a live component; `x` has `x.len()` elements.
        let s = unsafe { (self.f.set_continuous_states)(self.component, x.as_ptr(), x.len()) };
        self.check("fmi2SetContinuousStates", s)
    }

    /// The event indicators (`fmi2GetEventIndicators` with `nz` elements).
    pub fn event_indicators(&self, nz: usize) -> Result<Vec<f64>> {
        let mut z = vec![0.0; nz];
        // SAFETY: a live component; `z` has `nz` elements.
        let s = unsafe { (self.f.get_event_indicators)(self.component, z.as_mut_ptr(), nz) };
        self.check("fmi2GetEventIndicators", s).map(|_| z)
    }

    /// The event iteration of FMI 2.0 §3.2.4: `fmi2NewDiscreteStates` until no new discrete
    /// states are needed; `Err` when the FMU asks to terminate. Returns the last event info.
    pub fn event_iteration(&self) -> Result<crate::EventInfo> {
        for _ in 0..1000 {
            let info = self.new_discrete_states()?;
            if info.terminate_simulation != 0 {
                return Err(Error::new(
                    "fmi2NewDiscreteStates: the FMU requested termination",
                ));
            }
            if info.new_discrete_states_needed == 0 {
                return Ok(info);
            }
        }
        Err(Error::new(
            "fmi2NewDiscreteStates: no convergence after 1000 event iterations",
        ))
    }

    /// Model Exchange initialization: setup, enter/exit initialization mode, the event
    /// iteration, continuous-time mode.
    pub fn initialize_model_exchange(&self, start: f64, stop: Option<f64>) -> Result<()> {
        self.initialize(start, stop)?;
        self.event_iteration()?;
        self.enter_continuous_time_mode()?;
        Ok(())
    }

    /// One accepted Model Exchange step to `t` for a model with `nx` continuous states and
    /// `nz` event indicators, whose states were already advanced by the caller's integrator:
    /// `fmi2SetTime(t)`, `fmi2CompletedIntegratorStep`, and when the FMU requests a step
    /// event, the event iteration and back to continuous-time mode.
    pub fn me_step(&self, t: f64) -> Result<()> {
        self.set_time(t)?;
        let (event, terminate) = self.completed_integrator_step()?;
        if terminate {
            return Err(Error::new(
                "fmi2CompletedIntegratorStep: the FMU requested termination",
            ));
        }
        if event {
            self.enter_event_mode()?;
            self.event_iteration()?;
            self.enter_continuous_time_mode()?;
        }
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.terminate)(self.component) };
        self.check("fmi2Terminate", s)
    }

    /// `fmi2Reset`.
    pub fn reset(&self) -> Result<Status> {
        // SAFETY: a live component of this binary.
        let s = unsafe { (self.f.reset)(self.component) };
        self.check("fmi2Reset", s)
    }

    /// `fmi2GetReal` for the given value references.
    pub fn get_reals(&self, vrs: &[u32]) -> Result<Vec<f64>> {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: both arrays have vrs.len() elements.
        let s =
            unsafe { (self.f.get_real)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)?;
        Ok(out)
    }

    /// `fmi2GetBoolean` for the given value references.
    pub fn get_booleans(&self, vrs: &[u32]) -> Result<Vec<bool>> {
        let mut out: Vec<c_int> = vec![-1; vrs.len()];
        // SAFETY: both arrays have vrs.len() elements.
        let s = unsafe {
            (self.f.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetBoolean", s)?;
        Ok(out.into_iter().map(|x| x != 0).collect())
    }

    /// `fmi2GetReal` of one variable by name.
    pub fn real(&self, name: &str) -> Result<f64> {
        Ok(self.get_reals(&[self.vr(name)?])?[0])
    }

    /// `fmi2GetBoolean` of one variable by name.
    pub fn boolean(&self, name: &str) -> Result<bool> {
        Ok(self.get_booleans(&[self.vr(name)?])?[0])
    }

    /// `fmi2GetInteger` of one variable by name.
    pub fn integer(&self, name: &str) -> Result<i32> {
        let vr = [self.vr(name)?];
        let mut out: c_int = -1;
        // SAFETY: one element each.
        let s = unsafe { (self.f.get_integer)(self.component, vr.as_ptr(), 1, &mut out) };
        self.check("fmi2GetInteger", s)?;
        Ok(out)
    }

    /// `fmi2SetReal` of variables by name (`names` and `values` of equal length).
    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> Result<Status> {
        if names.len() != values.len() {
            return Err(Error::new(format!(
                "set_reals: expected as many values as names ({}) but got {}",
                names.len(),
                values.len()
            )));
        }
        let vrs = self.vrs(names)?;
        // SAFETY: both arrays have vrs.len() elements.
        let s =
            unsafe { (self.f.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// `fmi2SetReal` by value reference (no name lookup: what a master does in its loop).
    pub fn set_reals_vr(&self, vrs: &[u32], values: &[f64]) -> Result<Status> {
        if vrs.len() != values.len() {
            return Err(Error::new(format!(
                "set_reals_vr: expected as many values as value references ({}) but got {}",
                vrs.len(),
                values.len()
            )));
        }
        // SAFETY: both arrays have vrs.len() elements.
        let s =
            unsafe { (self.f.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// `fmi2SetInteger` of one variable by name.
    pub fn set_integer(&self, name: &str, value: i32) -> Result<Status> {
        let vr = [self.vr(name)?];
        // SAFETY: one element each.
        let s = unsafe { (self.f.set_integer)(self.component, vr.as_ptr(), 1, &value) };
        self.check("fmi2SetInteger", s)
    }

    /// `fmi2SetBoolean` of one variable by name.
    pub fn set_boolean(&self, name: &str, value: bool) -> Result<Status> {
        let vr = [self.vr(name)?];
        let value = c_int::from(value);
        // SAFETY: one element each.
        let s = unsafe { (self.f.set_boolean)(self.component, vr.as_ptr(), 1, &value) };
        self.check("fmi2SetBoolean", s)
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_state(&self) -> Result<FmuState> {
        // SAFETY: a valid out pointer (NULL → the FMU allocates).
        crate::states::get(&self.sink, "fmi2GetFMUstate", |out| unsafe {
            (self.f.get_fmu_state)(self.component, out)
        })
        .map(FmuState)
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&self, state: &FmuState) -> Result<Status> {
        // SAFETY: the state came from fmi2GetFMUstate/fmi2DeSerializeFMUstate of this binary
        // and was not freed (FmuState is consumed by free_state).
        let s = unsafe { (self.f.set_fmu_state)(self.component, state.0) };
        self.check("fmi2SetFMUstate", s)
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&self, state: FmuState) -> Result<Status> {
        let mut ptr = state.0;
        // SAFETY: as in set_state; freed exactly once (the FmuState is consumed).
        let s = unsafe { (self.f.free_fmu_state)(self.component, &mut ptr) };
        self.check("fmi2FreeFMUstate", s)
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize(&self, state: &FmuState) -> Result<Vec<u8>> {
        crate::states::serialize(
            &self.sink,
            ("fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate"),
            // SAFETY: a live state of this binary; a valid out pointer.
            |n| unsafe { (self.f.serialized_fmu_state_size)(self.component, state.0, n) },
            // SAFETY: as above; the buffer has its length.
            |b| unsafe {
                (self.f.serialize_fmu_state)(
                    self.component,
                    state.0,
                    b.as_mut_ptr().cast(),
                    b.len(),
                )
            },
        )
    }

    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState> {
        // SAFETY: the buffer has bytes.len() bytes; a valid out pointer.
        crate::states::get(&self.sink, "fmi2DeSerializeFMUstate", |out| unsafe {
            (self.f.deserialize_fmu_state)(self.component, bytes.as_ptr().cast(), bytes.len(), out)
        })
        .map(FmuState)
    }
}
