//! Instance data: parameters, inputs, time, state-machine state, outputs and the running
//! criteria. [`InstanceData`] is exactly what an FMU state (`fmi2GetFMUstate`) captures.
//!
//! Co-simulation semantics (SPEC §9): the outputs at a communication point are the model
//! evaluated at that time with the inputs current when the step was requested; the running
//! criteria are fed with the samples at the communication points (the start time included).
//! In initialization mode outputs are recomputed lazily, so values set there are visible to
//! `fmi2GetReal` in the same mode (fmi2-rules G4). Direct feedthrough (as `ModelStructure`
//! declares): after an input changes at a communication point, the first get of an output
//! (or the next `fmi2DoStep`) re-evaluates the model once at the current time with the new
//! input; that sample replaces the communication point's sample in the running criteria, so
//! the criteria always use the communication points' values with the inputs current there.
//!
//! Get/set dispatch goes through the table entry behind each variable
//! ([`Accessor`]): nothing here names an individual parameter or output. The parameters live
//! in one place, [`InstanceData::parameters`]; the model cache is built from the
//! fixed ones and reads the tunables from there at every evaluation.

use serde::{Deserialize, Serialize};

use super::model::{FmuModel, Outcome};
pub use super::model::{InvalidParameter, invalid_parameter};
use super::state::State;
use super::variables::{Accessor, Causality, VarType, Variability, Variable};
use crate::model::Vocabulary;
use crate::model::parameters::Value;

mod derivative;
mod plausible;
#[cfg(feature = "test-hooks")]
mod testing;

/// Everything an FMU state holds: the complete, pointer-free instance data (the cached
/// model is rebuilt from the parameters when missing).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct InstanceData<M: FmuModel> {
    /// The state-machine state; written only by [`InstanceData::enter`].
    state: State,
    /// The parameters (the one place they live; tunables included).
    parameters: M::Parameters,
    /// The inputs (OmegaCable: W_ext = [externalForce; externalTorque], body frame, about O_b).
    inputs: M::Inputs,
    /// Current time = last communication point (start time before the first step).
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    outputs: M::Record,
    /// False when parameters/inputs changed since the outputs were computed: the next get
    /// of an output re-evaluates at the current time (initialization: lazily, G4; after
    /// `fmi2ExitInitializationMode`: direct feedthrough of the inputs).
    outputs_valid: bool,
    /// Tunable parameters changed in stepComplete; validated once, at the next step.
    tunables_pending: bool,
    /// The running criteria, the sample at the current communication point included.
    criteria: M::Running,
    /// The running criteria before the current communication point's sample (restored when
    /// that sample is re-evaluated with new inputs).
    criteria_before: M::Running,
    last_successful_time: f64,
    /// Cache built from the fixed parameters (not part of the state).
    #[serde(skip)]
    model: Option<M::Cache>,
}

impl<M: FmuModel> InstanceData<M> {
    /// The state-machine state.
    pub fn state(&self) -> State {
        self.state
    }
    /// The one state transition: every change of [`Self::state`] goes through here (the
    /// callers check the transition against the table of allowed calls first).
    pub fn enter(&mut self, to: State) {
        self.state = to;
    }
    /// The parameters.
    pub fn parameters(&self) -> &M::Parameters {
        &self.parameters
    }
    /// The input vector.
    pub fn inputs(&self) -> &M::Inputs {
        &self.inputs
    }
    /// The outputs as last computed.
    pub fn outputs(&self) -> &M::Record {
        &self.outputs
    }
    /// The running state (criteria), the current point's sample included.
    pub fn running(&self) -> &M::Running {
        &self.criteria
    }
    /// Current time (the last communication point, or the time of `fmi2SetTime`).
    pub fn time(&self) -> f64 {
        self.time
    }
    /// The stop time of the experiment, if one was given.
    pub fn stop_time(&self) -> Option<f64> {
        self.stop_time
    }
    /// The time of the last completed step / committed point.
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }
    /// True when the outputs are those of the current time and inputs.
    pub fn outputs_valid(&self) -> bool {
        self.outputs_valid
    }
    /// True when tunable parameters were set since the last step and wait to be applied.
    pub fn tunables_pending(&self) -> bool {
        self.tunables_pending
    }

    /// `fmi2ExitInitializationMode` / `fmi3ExitInitializationMode`: the model cache rebuilt
    /// from the parameters (validating them), the start sample evaluated, the running state
    /// started, then `to` entered and the start made the last successful time. On an error
    /// the state is unchanged (the caller escalates).
    pub fn exit_initialization(&mut self, to: State) -> Result<Outcome, InvalidParameter> {
        self.model = None;
        self.tunables_pending = false;
        let outcome = self.compute_initial_outputs()?;
        self.enter(to);
        self.last_successful_time = self.time;
        Ok(outcome)
    }

    /// The experiment of `fmi2SetupExperiment` / `fmi3EnterInitializationMode`: checks
    /// `start` (finite), `tolerance` (> 0 when given) and `stop` (≥ start when given), then sets
    /// the start, current and last successful time and the stop time; the outputs are to be
    /// recomputed. On a refused value nothing changes and the message says expected vs actual.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("expected a finite startTime but was {start}"));
        }
        if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
            return Err(format!("expected tolerance > 0 but was {tol}"));
        }
        if let Some(stop) = stop.filter(|s| !s.is_finite() || *s < start) {
            return Err(format!(
                "expected stopTime >= startTime = {start} but was {stop}"
            ));
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        self.outputs_valid = false;
        Ok(())
    }
    /// The data right after `fmi2Instantiate`: defaults = XML start values.
    pub fn instantiated() -> Self {
        Self {
            state: State::Instantiated,
            parameters: M::Parameters::default(),
            inputs: M::start_inputs(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs: M::Record::default(),
            outputs_valid: false,
            tunables_pending: false,
            criteria: M::Running::default(),
            criteria_before: M::Running::default(),
            last_successful_time: 0.0,
            model: None,
        }
    }

    /// Check the current parameters; errors name the FMI variable.
    pub fn validate_parameters(&self) -> Result<(), InvalidParameter> {
        M::validate(&self.parameters)
    }

    /// Build the model cache if needed (validating the parameters).
    pub fn ensure_model(&mut self) -> Result<&mut M::Cache, InvalidParameter> {
        if self.model.is_none() {
            self.model = Some(M::build(&self.parameters)?);
        }
        match self.model.as_mut() {
            Some(m) => Ok(m),
            None => Err(InvalidParameter {
                variable: String::new(),
                message: "internal: model missing".to_string(),
            }),
        }
    }

    /// Start the running criteria at the start time: evaluate, fresh monitor, first sample.
    pub fn compute_initial_outputs(&mut self) -> Result<Outcome, InvalidParameter> {
        self.criteria = M::Running::default();
        self.criteria_before = M::Running::default();
        let outcome = self.evaluate_at(self.time)?;
        self.outputs_valid = true;
        Ok(outcome)
    }

    /// Recompute the outputs when inputs or parameters changed since they were computed:
    /// in instantiated / initialization mode from scratch (lazy, G4); at a communication
    /// point (direct feedthrough) the current sample is replaced, the running criteria
    /// restored to their value before it. `Ok(None)` when nothing had to be done.
    pub fn refresh_outputs(&mut self) -> Result<Option<Outcome>, InvalidParameter> {
        if self.outputs_valid {
            return Ok(None);
        }
        match self.state {
            State::Instantiated | State::InitializationMode => {
                self.compute_initial_outputs().map(Some)
            }
            _ => {
                self.criteria = self.criteria_before.clone();
                let outcome = self.evaluate_at(self.time)?;
                self.outputs_valid = true;
                Ok(Some(outcome))
            }
        }
    }

    /// Model Exchange `fmi2SetTime(t)`. The sample at the current time is *committed* once
    /// [`Self::commit`] ran there (`last_successful_time == time`); moving on from a committed
    /// point makes it the base of the running state (`criteria_before = criteria`), moving on
    /// from an uncommitted one (an integrator's trial point) discards that sample. `t` must be
    /// finite and not before the last committed point; the outputs are re-evaluated at `t`
    /// when next read. Rejected calls change nothing.
    pub fn set_time(&mut self, t: f64) -> Result<(), String> {
        if !t.is_finite() {
            return Err(format!("expected a finite time but was {t}"));
        }
        let committed = self.last_successful_time;
        if t.to_bits() == self.time.to_bits() {
            return Ok(());
        }
        if t < committed || (t == committed && self.time != committed) {
            return Err(format!(
                "expected a time after the last completed integrator step or event, t = {committed}, \
                 but was {t}"
            ));
        }
        if self.time == committed {
            self.criteria_before = self.criteria.clone();
        }
        self.time = t;
        self.outputs_valid = false;
        Ok(())
    }

    /// Model Exchange: commit the sample at the current time (`fmi2CompletedIntegratorStep`,
    /// `fmi2NewDiscreteStates`): evaluate it if the time or the inputs changed, and mark it
    /// committed. Pending tunable parameters are applied first (validated; on error nothing
    /// changes). Returns the evaluation's outcome when one ran.
    pub fn commit(&mut self) -> Result<Option<Outcome>, InvalidParameter> {
        if self.tunables_pending {
            self.apply_tunables()?;
            self.outputs_valid = false;
        }
        let outcome = self.refresh_outputs()?;
        self.last_successful_time = self.time;
        Ok(outcome)
    }

    /// Validate pending tunable parameters (once, at a communication point). On error
    /// nothing changes and the values stay pending.
    pub fn apply_tunables(&mut self) -> Result<(), InvalidParameter> {
        if !self.tunables_pending {
            return Ok(());
        }
        M::validate_tunables(&self.parameters)?;
        self.tunables_pending = false;
        Ok(())
    }

    /// Advance to `t_end`: the model at `t_end` with the current inputs, the sample pushed
    /// into the running criteria. No heap allocation on this path.
    pub fn advance(&mut self, t_end: f64) -> Result<Outcome, InvalidParameter> {
        if !self.outputs_valid {
            // the current point's sample with the inputs set since (feedthrough, never read)
            self.refresh_outputs()?;
        }
        self.criteria_before = self.criteria.clone();
        let outcome = self.evaluate_at(t_end)?;
        self.time = t_end;
        self.last_successful_time = t_end;
        self.outputs_valid = true;
        Ok(outcome)
    }

    fn evaluate_at(&mut self, t: f64) -> Result<Outcome, InvalidParameter> {
        self.ensure_model()?;
        let Self {
            model,
            parameters,
            criteria,
            outputs,
            inputs,
            ..
        } = self;
        let Some(cache) = model.as_mut() else {
            return Err(InvalidParameter {
                variable: String::new(),
                message: "internal: model missing".to_string(),
            });
        };
        let (record, outcome) = M::evaluate(cache, parameters, t, inputs, criteria);
        *outputs = record;
        Ok(outcome)
    }

    fn value(&self, v: &Variable<M>) -> Option<Value> {
        Some(match v.accessor {
            Accessor::Time => Value::Real(self.time),
            Accessor::Parameter(spec, k) => spec.get(&self.parameters, k),
            Accessor::Input(i) => Value::Real(*self.inputs.as_ref().get(i)?),
            Accessor::Output(spec, k) => {
                let x = spec.read(&self.outputs, k);
                match v.var_type {
                    VarType::Boolean => Value::Boolean(x != 0.0),
                    _ => Value::Real(x),
                }
            }
        })
    }

    /// Read a Real variable (outputs as last computed).
    pub fn get_real(&self, v: &Variable<M>) -> Result<f64, String> {
        match self.value(v) {
            Some(Value::Real(x)) => Ok(x),
            _ => Err(wrong_type(v, VarType::Real)),
        }
    }

    /// Read an Integer variable.
    pub fn get_integer(&self, v: &Variable<M>) -> Result<i32, String> {
        match self.value(v) {
            Some(Value::Integer(i)) => Ok(i),
            _ => Err(wrong_type(v, VarType::Integer)),
        }
    }

    /// Read a Boolean variable.
    pub fn get_boolean(&self, v: &Variable<M>) -> Result<bool, String> {
        match self.value(v) {
            Some(Value::Boolean(b)) => Ok(b),
            _ => Err(wrong_type(v, VarType::Boolean)),
        }
    }

    /// The XML start value of `v` in this (freshly instantiated) instance.
    pub fn start_value_text(&self, v: &Variable<M>) -> Option<String> {
        if !v.has_start() {
            return None;
        }
        self.value(v).map(super::variables::value_text)
    }

    /// May `v` be set in the current state? (fmi2-rules §3.5, G1, G3.)
    pub fn check_settable(&self, v: &Variable<M>) -> Result<(), String> {
        match v.causality {
            Causality::Output => Err(format!(
                "variable {} (vr = {}) is an output and cannot be set",
                v.name, v.vr
            )),
            Causality::Independent => Err(format!(
                "variable {} (vr = {}) is the independent variable and cannot be set",
                v.name, v.vr
            )),
            Causality::Input => Ok(()),
            Causality::Parameter => match (v.variability, self.state) {
                (_, State::Instantiated | State::InitializationMode) => Ok(()),
                (Variability::Tunable, State::StepComplete | State::EventMode) => Ok(()),
                (Variability::Tunable, s) => Err(format!(
                    "tunable parameter {} (vr = {}) cannot be set in state {}",
                    v.name,
                    v.vr,
                    s.name()
                )),
                _ => Err(format!(
                    "fixed parameter {} (vr = {}) can only be set before fmi2ExitInitializationMode \
                     (state is {})",
                    v.name,
                    v.vr,
                    self.state.name()
                )),
            },
        }
    }

    /// Can `value` be stored into `v` now? Settability, type, and the value itself: finite
    /// for Reals (the range is checked with the whole set, at initialization or the next
    /// step), a declared choice for Integers. Nothing changes.
    pub fn check(&self, v: &Variable<M>, value: Value) -> Result<(), String> {
        let kind_ok = matches!(
            (v.var_type, value),
            (VarType::Real, Value::Real(_))
                | (VarType::Integer, Value::Integer(_))
                | (VarType::Boolean, Value::Boolean(_))
        );
        if !kind_ok {
            let requested = match value {
                Value::Real(_) => VarType::Real,
                Value::Integer(_) => VarType::Integer,
                Value::Boolean(_) => VarType::Boolean,
            };
            return Err(wrong_type(v, requested));
        }
        self.check_settable(v)?;
        match (value, v.accessor) {
            (Value::Real(x), _) if !x.is_finite() => Err(format!(
                "variable {} (vr = {}) must be finite but was {x}",
                v.name, v.vr
            )),
            (Value::Real(x), Accessor::Input(i))
                if !M::input_spec(i).is_some_and(|s| s.range.contains(x)) =>
            {
                Err(format!(
                    "input {} (vr = {}) must be within its declared min/max but was {x}",
                    v.name, v.vr
                ))
            }
            (Value::Integer(_), Accessor::Parameter(spec, k)) => spec
                .check(k, value)
                .map_err(|e| format!("{} (vr = {})", e.describe(Vocabulary::Fmi), v.vr)),
            _ => Ok(()),
        }
    }

    /// Can `value` be stored into Real `v` now?
    pub fn check_real(&self, v: &Variable<M>, value: f64) -> Result<(), String> {
        self.check(v, Value::Real(value))
    }

    /// Can `value` be stored into Integer `v` now?
    pub fn check_integer(&self, v: &Variable<M>, value: i32) -> Result<(), String> {
        self.check(v, Value::Integer(value))
    }

    /// Can a Boolean be stored into `v` now?
    pub fn check_boolean(&self, v: &Variable<M>) -> Result<(), String> {
        self.check(v, Value::Boolean(false))
    }

    /// Store a value; checks like [`Self::check`].
    pub fn set(&mut self, v: &Variable<M>, value: Value) -> Result<(), String> {
        self.check(v, value)?;
        match (v.accessor, value) {
            (Accessor::Input(i), Value::Real(x)) => match self.inputs.as_mut().get_mut(i) {
                // an unchanged input changes no output (masters re-set every input each step)
                Some(slot) if slot.to_bits() == x.to_bits() => return Ok(()),
                Some(slot) => *slot = x,
                None => return Err(wrong_type(v, v.var_type)),
            },
            (Accessor::Parameter(spec, k), _) => spec.set(&mut self.parameters, k, value),
            _ => return Err(wrong_type(v, v.var_type)),
        }
        match self.state {
            State::Instantiated | State::InitializationMode => {
                self.outputs_valid = false;
                if v.causality == Causality::Parameter {
                    self.model = None;
                }
            }
            _ => {
                if v.causality == Causality::Parameter {
                    self.tunables_pending = true;
                } else {
                    // direct feedthrough: the next get re-evaluates at the current time
                    self.outputs_valid = false;
                }
            }
        }
        Ok(())
    }

    /// Store a Real.
    pub fn set_real(&mut self, v: &Variable<M>, value: f64) -> Result<(), String> {
        self.set(v, Value::Real(value))
    }

    /// Store an Integer.
    pub fn set_integer(&mut self, v: &Variable<M>, value: i32) -> Result<(), String> {
        self.set(v, Value::Integer(value))
    }

    /// Store a Boolean.
    pub fn set_boolean(&mut self, v: &Variable<M>, value: bool) -> Result<(), String> {
        self.set(v, Value::Boolean(value))
    }
}

/// Error text for a type mismatch.
pub fn wrong_type<M: FmuModel>(v: &Variable<M>, requested: VarType) -> String {
    wrong_type_name(v, requested.xml_name())
}

/// Error text for a type mismatch (requested type by name, e.g. `String`).
pub fn wrong_type_name<M: FmuModel>(v: &Variable<M>, requested: &str) -> String {
    format!(
        "variable {} (vr = {}) is of type {} but was accessed as {requested}",
        v.name,
        v.vr,
        v.var_type.xml_name(),
    )
}
