//! Instance data: parameters, inputs, time, state-machine state, outputs and the running
//! criteria. [`InstanceData`] is exactly what an FMU state (`fmi2GetFMUstate`) captures.
//!
//! Co-simulation semantics (SPEC §9): the outputs at a communication point are the model
//! evaluated at that time with the inputs current when the step was requested; the running
//! criteria are fed with the samples at the communication points (the start time included).
//! In initialization mode outputs are recomputed lazily, so values set there are visible to
//! `fmi2GetReal` in the same mode (fmi2-rules G4).

use serde::{Deserialize, Serialize};

use super::state::State;
use super::variables::{Accessor, Causality, VarType, Variability, Variable};
use crate::model::criteria::CriteriaMonitor;
use crate::model::tension::{AllocationStatus, TensionBounds};
use crate::model::{
    AllocatorKind, DayRecord, EulerMotion, GravityModel, Model, ParameterError, Parameters, Wrench,
};

/// A model parameter as the FMI layer sees it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParameterId {
    Phi,
    Theta,
    Latitude,
    ConcentratorRadius,
    AntennaRadius,
    ConcentratorMass,
    ConcentratorInertia(usize),
    PvMass,
    PvInertia(usize),
    PvOffset,
    OrbitRate,
    Obliquity,
    Mu,
    GravityModel,
    Allocator,
    FailOnInfeasible,
    TensionTarget,
    TensionMin,
    TensionMax,
    Delta1,
    Delta2,
}

/// An output quantity. Body index 0 = concentrator, 1 = PV array; component 0..3 = α, β, γ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputId {
    Angle(usize, usize),
    Rate(usize, usize),
    Acc(usize, usize),
    Length(usize),
    LengthRate(usize),
    Tension(usize),
    Wrench(usize),
    TensionFeasible,
    TensionResidual,
    MaxTensionStep,
    MaxTensionSecondDifference,
    TensionContinuous,
    ReservedCableLength,
}

/// Why a parameter set is not usable, with the FMI variable name.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    /// FMI variable name(s), e.g. `concentratorRadius` or `tensionMin, tensionTarget`.
    pub variable: String,
    /// Human readable reason incl. expected vs actual.
    pub reason: String,
}

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "invalid parameter {}: {}", self.variable, self.reason)
    }
}

/// Map a physics-side parameter name (Rust field path) to the FMI variable name.
pub fn fmi_parameter_name(rust_name: &str) -> String {
    // camelCase of the field path: "concentrator_radius" -> "concentratorRadius",
    // "concentrator.mass" -> "concentratorMass", "pv.inertia[1]" -> "pvInertia[1]"
    let mut out = String::with_capacity(rust_name.len());
    let mut upper = false;
    for ch in rust_name.chars() {
        if ch == '_' || ch == '.' {
            upper = true;
        } else if upper {
            out.extend(ch.to_uppercase());
            upper = false;
        } else {
            out.push(ch);
        }
    }
    // Rust indices are 0-based, FMI structured names 1-based: "pvInertia[0]" -> "pvInertia[1]"
    if let Some((base, rest)) = out.split_once('[')
        && let Some(Ok(k)) = rest.strip_suffix(']').map(str::parse::<usize>)
    {
        return format!("{base}[{}]", k + 1);
    }
    match out.as_str() {
        "tensionBounds" => "tensionMin, tensionTarget, tensionMax".to_string(),
        "gravity" => "gravityModel".to_string(),
        _ => out,
    }
}

/// Translate a [`ParameterError`] into FMI terms.
pub fn invalid_parameter(e: &ParameterError) -> InvalidParameter {
    match e {
        ParameterError::NonFinite { name, value } => InvalidParameter {
            variable: fmi_parameter_name(name),
            reason: format!("expected a finite value but was {value}"),
        },
        ParameterError::OutOfRange {
            name,
            value,
            expected,
        } => InvalidParameter {
            variable: fmi_parameter_name(name),
            reason: format!("expected {expected} but was {value}"),
        },
        ParameterError::InconsistentTensionBounds { min, target, max } => InvalidParameter {
            variable: "tensionMin, tensionTarget, tensionMax".to_string(),
            reason: format!(
                "expected 0 < tensionMin <= tensionTarget <= tensionMax but was {min} <= {target} <= {max}"
            ),
        },
    }
}

/// Everything an FMU state holds: the complete, pointer-free instance data (the cached
/// [`Model`] is rebuilt from the parameters when missing).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct InstanceData {
    pub state: State,
    pub parameters: Parameters,
    pub fail_on_infeasible: bool,
    /// W_ext = [externalForce; externalTorque] (body frame, about O_b).
    pub inputs: [f64; 6],
    /// Current time = last communication point (start time before the first step).
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub outputs: DayRecord,
    /// False when parameters/inputs changed in instantiated/initialization mode since the
    /// outputs were computed.
    pub outputs_valid: bool,
    /// Tunable parameters changed in stepComplete, applied at the next communication point.
    pub tunables_pending: bool,
    pub criteria: Option<CriteriaMonitor>,
    pub last_successful_time: f64,
    pub terminated: bool,
    #[serde(skip)]
    pub model: Option<Model>,
}

impl InstanceData {
    /// The data right after `fmi2Instantiate`: defaults = XML start values.
    pub fn instantiated() -> Self {
        Self {
            state: State::Instantiated,
            parameters: Parameters::default(),
            fail_on_infeasible: false,
            inputs: [0.0; 6],
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            outputs: DayRecord::default(),
            outputs_valid: false,
            tunables_pending: false,
            criteria: None,
            last_successful_time: 0.0,
            terminated: false,
            model: None,
        }
    }

    fn external_wrench(&self) -> Wrench {
        Wrench::from_column_slice(&self.inputs)
    }

    /// Check the current parameters; errors name the FMI variable.
    pub fn validate_parameters(&self) -> Result<(), InvalidParameter> {
        // Non-finite values are reported here with the exact FMI name.
        for v in super::variables::VARIABLES.iter() {
            if let (Accessor::Parameter(_), VarType::Real) = (v.accessor, v.var_type) {
                let x = self.get_real(v).unwrap_or(0.0);
                if !x.is_finite() {
                    return Err(InvalidParameter {
                        variable: v.name.to_string(),
                        reason: format!("expected a finite value but was {x}"),
                    });
                }
            }
        }
        self.parameters
            .validate()
            .map_err(|e| invalid_parameter(&e))
    }

    /// Build the model if needed (validating the parameters).
    pub fn ensure_model(&mut self) -> Result<&mut Model, InvalidParameter> {
        if self.model.is_none() {
            self.validate_parameters()?;
            let model = Model::new(self.parameters).map_err(|e| invalid_parameter(&e))?;
            self.model = Some(model);
        }
        match self.model.as_mut() {
            Some(m) => Ok(m),
            None => Err(InvalidParameter {
                variable: String::new(),
                reason: "internal: model missing".to_string(),
            }),
        }
    }

    /// Start the running criteria at the start time: evaluate, fresh monitor, first sample.
    /// Returns the allocation status of the sample.
    pub fn compute_initial_outputs(&mut self) -> Result<AllocationStatus, InvalidParameter> {
        let t = self.time;
        let external = self.external_wrench();
        let (d1, d2) = (self.parameters.delta1, self.parameters.delta2);
        let model = self.ensure_model()?;
        let sample = model.evaluate(t, &external);
        let mut criteria = CriteriaMonitor::new(d1, d2);
        criteria.push(&sample.tensions, &sample.lengths);
        self.outputs = DayRecord::from_sample(&sample, &criteria);
        self.criteria = Some(criteria);
        self.outputs_valid = true;
        Ok(sample.status)
    }

    /// Recompute the outputs in instantiated / initialization mode when inputs or parameters
    /// changed (lazy, G4).
    pub fn refresh_initial_outputs(&mut self) -> Result<(), InvalidParameter> {
        if !self.outputs_valid {
            self.compute_initial_outputs()?;
        }
        Ok(())
    }

    /// Apply pending tunable parameters (at a communication point). On error nothing changes.
    pub fn apply_tunables(&mut self) -> Result<(), InvalidParameter> {
        if !self.tunables_pending {
            return Ok(());
        }
        self.validate_parameters()?;
        let p = self.parameters;
        let bounds = TensionBounds {
            min: p.tension_min,
            target: p.tension_target,
            max: p.tension_max,
        };
        let model = self.ensure_model()?;
        model
            .set_tension_bounds(bounds)
            .map_err(|e| invalid_parameter(&e))?;
        model
            .set_continuity_bounds(p.delta1, p.delta2)
            .map_err(|e| invalid_parameter(&e))?;
        if let Some(c) = self.criteria.as_mut() {
            c.set_thresholds(p.delta1, p.delta2);
        }
        self.tunables_pending = false;
        Ok(())
    }

    /// Advance to `t_end`: evaluate the model there with the current inputs and push the
    /// sample into the running criteria. No heap allocation on this path.
    pub fn advance(&mut self, t_end: f64) -> Result<AllocationStatus, InvalidParameter> {
        let external = self.external_wrench();
        let (d1, d2) = (self.parameters.delta1, self.parameters.delta2);
        let model = self.ensure_model()?;
        let sample = model.evaluate(t_end, &external);
        let criteria = self
            .criteria
            .get_or_insert_with(|| CriteriaMonitor::new(d1, d2));
        criteria.push(&sample.tensions, &sample.lengths);
        self.outputs = DayRecord::from_sample(&sample, criteria);
        self.time = t_end;
        self.last_successful_time = t_end;
        Ok(sample.status)
    }

    fn parameter_real(&self, id: ParameterId) -> Option<f64> {
        let p = &self.parameters;
        Some(match id {
            ParameterId::Phi => p.phi,
            ParameterId::Theta => p.theta,
            ParameterId::Latitude => p.latitude,
            ParameterId::ConcentratorRadius => p.concentrator_radius,
            ParameterId::AntennaRadius => p.antenna_radius,
            ParameterId::ConcentratorMass => p.concentrator.mass,
            ParameterId::ConcentratorInertia(i) => *p.concentrator.inertia.get(i)?,
            ParameterId::PvMass => p.pv.mass,
            ParameterId::PvInertia(i) => *p.pv.inertia.get(i)?,
            ParameterId::PvOffset => p.pv_offset,
            ParameterId::OrbitRate => p.orbit_rate,
            ParameterId::Obliquity => p.obliquity,
            ParameterId::Mu => p.mu,
            ParameterId::TensionTarget => p.tension_target,
            ParameterId::TensionMin => p.tension_min,
            ParameterId::TensionMax => p.tension_max,
            ParameterId::Delta1 => p.delta1,
            ParameterId::Delta2 => p.delta2,
            ParameterId::GravityModel | ParameterId::Allocator | ParameterId::FailOnInfeasible => {
                return None;
            }
        })
    }

    fn parameter_real_mut(&mut self, id: ParameterId) -> Option<&mut f64> {
        let p = &mut self.parameters;
        Some(match id {
            ParameterId::Phi => &mut p.phi,
            ParameterId::Theta => &mut p.theta,
            ParameterId::Latitude => &mut p.latitude,
            ParameterId::ConcentratorRadius => &mut p.concentrator_radius,
            ParameterId::AntennaRadius => &mut p.antenna_radius,
            ParameterId::ConcentratorMass => &mut p.concentrator.mass,
            ParameterId::ConcentratorInertia(i) => p.concentrator.inertia.get_mut(i)?,
            ParameterId::PvMass => &mut p.pv.mass,
            ParameterId::PvInertia(i) => p.pv.inertia.get_mut(i)?,
            ParameterId::PvOffset => &mut p.pv_offset,
            ParameterId::OrbitRate => &mut p.orbit_rate,
            ParameterId::Obliquity => &mut p.obliquity,
            ParameterId::Mu => &mut p.mu,
            ParameterId::TensionTarget => &mut p.tension_target,
            ParameterId::TensionMin => &mut p.tension_min,
            ParameterId::TensionMax => &mut p.tension_max,
            ParameterId::Delta1 => &mut p.delta1,
            ParameterId::Delta2 => &mut p.delta2,
            ParameterId::GravityModel | ParameterId::Allocator | ParameterId::FailOnInfeasible => {
                return None;
            }
        })
    }

    /// Read a Real variable (outputs as last computed).
    pub fn get_real(&self, v: &Variable) -> Result<f64, String> {
        let o = &self.outputs;
        let value = match v.accessor {
            Accessor::Time => Some(self.time),
            Accessor::Parameter(id) => self.parameter_real(id),
            Accessor::ExternalWrench(i) => self.inputs.get(i).copied(),
            Accessor::Output(id) => match id {
                OutputId::Angle(b, k) => body_motion(o, b).angles.get(k).copied(),
                OutputId::Rate(b, k) => body_motion(o, b).rates.get(k).copied(),
                OutputId::Acc(b, k) => body_motion(o, b).accelerations.get(k).copied(),
                OutputId::Length(j) => o.lengths.get(j).copied(),
                OutputId::LengthRate(j) => o.length_rates.get(j).copied(),
                OutputId::Tension(j) => o.tensions.get(j).copied(),
                OutputId::Wrench(k) => o.wrench.get(k).copied(),
                OutputId::TensionResidual => Some(o.residual),
                OutputId::MaxTensionStep => Some(o.max_tension_step),
                OutputId::MaxTensionSecondDifference => Some(o.max_tension_second_difference),
                OutputId::ReservedCableLength => Some(o.reserved_cable_length),
                OutputId::TensionFeasible | OutputId::TensionContinuous => None,
            },
        };
        value.ok_or_else(|| wrong_type(v, VarType::Real))
    }

    /// Read an Integer variable.
    pub fn get_integer(&self, v: &Variable) -> Result<i32, String> {
        match v.accessor {
            Accessor::Parameter(ParameterId::GravityModel) => Ok(match self.parameters.gravity {
                GravityModel::Uniform => 1,
                GravityModel::Gradient => 2,
            }),
            Accessor::Parameter(ParameterId::Allocator) => Ok(match self.parameters.allocator {
                AllocatorKind::Exact => 1,
                AllocatorKind::Clarabel => 2,
            }),
            _ => Err(wrong_type(v, VarType::Integer)),
        }
    }

    /// Read a Boolean variable.
    pub fn get_boolean(&self, v: &Variable) -> Result<bool, String> {
        match v.accessor {
            Accessor::Parameter(ParameterId::FailOnInfeasible) => Ok(self.fail_on_infeasible),
            Accessor::Output(OutputId::TensionFeasible) => Ok(self.outputs.feasible),
            Accessor::Output(OutputId::TensionContinuous) => Ok(self.outputs.tension_continuous),
            _ => Err(wrong_type(v, VarType::Boolean)),
        }
    }

    /// May `v` be set in the current state? (fmi2-rules §3.5, G1, G3.)
    pub fn check_settable(&self, v: &Variable) -> Result<(), String> {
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
                (Variability::Tunable, State::StepComplete) => Ok(()),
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

    /// Can `value` be stored into `v` now? (Settability, type, finiteness; nothing changes.)
    pub fn check_real(&self, v: &Variable, value: f64) -> Result<(), String> {
        if v.var_type != VarType::Real {
            return Err(wrong_type(v, VarType::Real));
        }
        self.check_settable(v)?;
        if !value.is_finite() {
            return Err(format!(
                "variable {} (vr = {}) must be finite but was {value}",
                v.name, v.vr
            ));
        }
        Ok(())
    }

    /// Can `value` be stored into `v` now?
    pub fn check_integer(&self, v: &Variable, value: i32) -> Result<(), String> {
        if v.var_type != VarType::Integer {
            return Err(wrong_type(v, VarType::Integer));
        }
        self.check_settable(v)?;
        let mut probe = self.parameters;
        set_integer_parameter(&mut probe, v, value)
    }

    /// Can a Boolean be stored into `v` now?
    pub fn check_boolean(&self, v: &Variable) -> Result<(), String> {
        if v.var_type != VarType::Boolean {
            return Err(wrong_type(v, VarType::Boolean));
        }
        self.check_settable(v)
    }

    /// Store a Real; checks like [`Self::check_real`].
    pub fn set_real(&mut self, v: &Variable, value: f64) -> Result<(), String> {
        self.check_real(v, value)?;
        match v.accessor {
            Accessor::ExternalWrench(i) if i < 6 => self.inputs[i] = value,
            Accessor::Parameter(id) => match self.parameter_real_mut(id) {
                Some(slot) => *slot = value,
                None => return Err(wrong_type(v, VarType::Real)),
            },
            _ => return Err(wrong_type(v, VarType::Real)),
        }
        self.after_set(v);
        Ok(())
    }

    /// Store an Integer; checks like [`Self::check_integer`].
    pub fn set_integer(&mut self, v: &Variable, value: i32) -> Result<(), String> {
        self.check_integer(v, value)?;
        set_integer_parameter(&mut self.parameters, v, value)?;
        self.after_set(v);
        Ok(())
    }

    /// Store a Boolean; checks like [`Self::check_boolean`].
    pub fn set_boolean(&mut self, v: &Variable, value: bool) -> Result<(), String> {
        self.check_boolean(v)?;
        match v.accessor {
            Accessor::Parameter(ParameterId::FailOnInfeasible) => self.fail_on_infeasible = value,
            _ => return Err(wrong_type(v, VarType::Boolean)),
        }
        self.after_set(v);
        Ok(())
    }

    fn after_set(&mut self, v: &Variable) {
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
                }
            }
        }
    }
}

fn set_integer_parameter(p: &mut Parameters, v: &Variable, value: i32) -> Result<(), String> {
    match v.accessor {
        Accessor::Parameter(ParameterId::GravityModel) => {
            p.gravity = match value {
                1 => GravityModel::Uniform,
                2 => GravityModel::Gradient,
                _ => {
                    return Err(format!(
                        "gravityModel (vr = {}) must be 1 (uniform) or 2 (gradient) but was {value}",
                        v.vr
                    ));
                }
            }
        }
        Accessor::Parameter(ParameterId::Allocator) => {
            p.allocator = match value {
                1 => AllocatorKind::Exact,
                2 => AllocatorKind::Clarabel,
                _ => {
                    return Err(format!(
                        "allocator (vr = {}) must be 1 (exact) or 2 (clarabel) but was {value}",
                        v.vr
                    ));
                }
            }
        }
        _ => return Err(wrong_type(v, VarType::Integer)),
    }
    Ok(())
}

/// Error text for a type mismatch.
pub fn wrong_type(v: &Variable, requested: VarType) -> String {
    wrong_type_name(v, requested.xml_name())
}

/// Error text for a type mismatch (requested type by name, e.g. `String`).
pub fn wrong_type_name(v: &Variable, requested: &str) -> String {
    format!(
        "variable {} (vr = {}) is of type {} but was accessed as {requested}",
        v.name,
        v.vr,
        v.var_type.xml_name(),
    )
}

/// The Euler motion of body `b` of an `OutputId` (0 concentrator, 1 PV).
fn body_motion(o: &DayRecord, b: usize) -> &EulerMotion {
    if b == 0 { &o.concentrator } else { &o.pv }
}
