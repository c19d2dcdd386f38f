//! `OmegaCable`: the cable mechanism ([`crate::model`]) as an [`FmuModel`]. Its tables are the
//! model's own ([`PARAMETERS`], [`INPUTS`], [`OUTPUTS`]); its step is the one pipeline
//! ([`Mechanism::step`]).

use super::model::{
    Condition, DerivativeError, FmuModel, InvalidParameter, Known, Outcome, invalid_parameter,
};
use super::model_description::{guid_of, render_of};
use super::tables::Fmu;
use super::variables::Variable;
use crate::model::criteria::CriteriaMonitor;
use crate::model::inputs::{INPUT_COUNT, Inputs};
use crate::model::parameters::TENSION_TARGET;
use crate::model::record::InputSpec;
use crate::model::table::{OutputSpec, ParameterSpec};
use crate::model::tangent::{Linearization, Seed};
use crate::model::tension::AllocationStatus;
use crate::model::units::Unit;
use crate::model::{DayRecord, INPUTS, Mechanism, OUTPUTS, PARAMETERS, Parameters};

/// Upper bound on the criteria sample count of a plausible state (2^53, far beyond any run).
pub const MAX_SAMPLES: u64 = 1 << 53;

/// OmegaCable's cache: the [`Mechanism`] and the last linearisation (directional
/// derivatives at one point, reused while time, inputs and tension bounds are unchanged).
#[derive(Debug, Clone)]
pub struct CableCache {
    /// The mechanism of the fixed parameters.
    pub mechanism: Mechanism,
    linearization: Option<(LinearizationKey, Linearization)>,
}

/// Bit patterns of what a linearisation depends on besides the fixed parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct LinearizationKey {
    time: u64,
    inputs: [u64; INPUT_COUNT],
    bounds: [u64; 3],
}

impl LinearizationKey {
    fn new(p: &Parameters, t: f64, inputs: &[f64; INPUT_COUNT]) -> Self {
        Self {
            time: t.to_bits(),
            inputs: inputs.map(f64::to_bits),
            bounds: [p.tension_min, p.tension_target, p.tension_max].map(f64::to_bits),
        }
    }
}

/// The OmegaCable FMU (`modelIdentifier="OmegaCable"`).
#[derive(Debug, Clone, Copy)]
pub struct CableFmu;

crate::fmu_tables!(CableFmu);

/// OmegaCable's model identifier (binary base name, `CoSimulation/@modelIdentifier`).
pub const MODEL_IDENTIFIER: &str = CableFmu::MODEL_IDENTIFIER;

/// OmegaCable's model name.
pub const MODEL_NAME: &str = CableFmu::MODEL_NAME;

/// Magic bytes at the start of a serialized OmegaCable state.
pub const MAGIC: [u8; 8] = CableFmu::STATE_MAGIC;

/// OmegaCable's GUID.
pub fn guid() -> &'static str {
    guid_of::<CableFmu>()
}

/// OmegaCable's complete FMI 2.0 modelDescription.xml text.
pub fn render() -> String {
    render_of::<CableFmu>()
}

/// OmegaCable's variables in `ModelVariables` order.
pub fn variables() -> &'static [Variable<CableFmu>] {
    CableFmu::table().variables()
}

/// OmegaCable's variable of a value reference.
pub fn by_vr(vr: u32) -> Option<&'static Variable<CableFmu>> {
    CableFmu::table().by_vr(vr)
}

/// OmegaCable's variable of a name.
pub fn by_name(name: &str) -> Option<&'static Variable<CableFmu>> {
    CableFmu::table().by_name(name)
}

impl FmuModel for CableFmu {
    type Parameters = Parameters;
    type Record = DayRecord;
    type Running = CriteriaMonitor;
    type Cache = CableCache;
    type Inputs = [f64; INPUT_COUNT];

    const MODEL_IDENTIFIER: &'static str = "OmegaCable";
    const MODEL_NAME: &'static str = "OmegaCable";
    const DESCRIPTION: &'static str =
        "SSPS-OMEGA parallel cable mechanism: attitudes, cable lengths and tensions (SPEC.md)";
    const INSTANCE_TAG: u64 = 0x4f4d_4547_4143_4142; // "OMEGACAB"
    const STATE_MAGIC: [u8; 8] = *b"OMGCABLE";

    fn parameters() -> &'static [ParameterSpec<Parameters>] {
        &PARAMETERS
    }
    fn inputs() -> &'static [InputSpec] {
        &INPUTS
    }
    fn outputs() -> &'static [OutputSpec<DayRecord>] {
        &OUTPUTS
    }
    fn units() -> &'static [Unit] {
        &Unit::ALL
    }
    fn validate(p: &Parameters) -> Result<(), InvalidParameter> {
        p.validate().map_err(|e| invalid_parameter(&e))
    }
    fn validate_tunables(p: &Parameters) -> Result<(), InvalidParameter> {
        p.validate_tunables().map_err(|e| invalid_parameter(&e))
    }
    fn build(p: &Parameters) -> Result<CableCache, InvalidParameter> {
        Ok(CableCache {
            mechanism: Mechanism::new(p).map_err(|e| invalid_parameter(&e))?,
            linearization: None,
        })
    }
    fn evaluate(
        cache: &mut CableCache,
        p: &Parameters,
        t: f64,
        inputs: &[f64; INPUT_COUNT],
        running: &mut CriteriaMonitor,
    ) -> (DayRecord, Outcome) {
        let inputs = Inputs::from_vector(inputs);
        let (record, sample) = cache.mechanism.step(p, t, &inputs, running);
        let condition = if !record.feasible {
            Some(Condition::Infeasible {
                residual: record.residual,
            })
        } else if record.margin_warning {
            Some(Condition::LowMargin {
                margin: record.interval_min_capacity_margin,
                at: running.interval().min_time(),
                threshold: p.margin_warning_force,
            })
        } else {
            None
        };
        let outcome = match condition {
            Some(condition) => Outcome::Condition {
                condition,
                status: p.condition_status,
            },
            None if sample.status == AllocationStatus::Degenerate => Outcome::Degenerate,
            None => Outcome::Ok,
        };
        (record, outcome)
    }
    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = true;

    /// Exact derivatives ([`crate::model::tangent`]) w.r.t. the 14 inputs and the tunable
    /// `tensionTarget`; the linearisation at a point is computed once and reused.
    fn tangent(
        cache: &mut CableCache,
        p: &Parameters,
        t: f64,
        inputs: &[f64; INPUT_COUNT],
        running_before: &CriteriaMonitor,
        seed: &mut dyn Iterator<Item = (Known<Self>, f64)>,
    ) -> Result<DayRecord, DerivativeError> {
        let mut direction = Seed::default();
        for (known, value) in seed {
            match known {
                Known::Input(i) if i < INPUT_COUNT => direction.inputs[i] += value,
                Known::Parameter(spec, 0) if std::ptr::eq(spec, TENSION_TARGET) => {
                    direction.tension_target += value
                }
                Known::Input(i) => {
                    return Err(DerivativeError::Known(format!("input component {i}")));
                }
                Known::Parameter(spec, k) => {
                    return Err(DerivativeError::Known(format!(
                        "{} (derivatives are provided w.r.t. the inputs and {} only)",
                        spec.fmi_component_name(k),
                        TENSION_TARGET.fmi_name
                    )));
                }
            }
        }
        let key = LinearizationKey::new(p, t, inputs);
        let inputs = Inputs::from_vector(inputs);
        let cached = matches!(&cache.linearization, Some((k, _)) if *k == key);
        if !cached {
            let lin = cache
                .mechanism
                .linearize(p, t, &inputs)
                .map_err(|e| DerivativeError::NotDifferentiable(e.to_string()))?;
            cache.linearization = Some((key, lin));
        }
        match &cache.linearization {
            Some((_, lin)) => Ok(lin.tangent(p, &inputs, running_before, &direction)),
            None => Err(DerivativeError::NotDifferentiable(
                "internal: linearisation missing".to_string(),
            )),
        }
    }
    fn check_running(running: &CriteriaMonitor) -> Result<(), &'static str> {
        if running.sample_count() > MAX_SAMPLES {
            return Err("implausible number of criteria samples");
        }
        let margins = [running.margins(), running.min_margins()];
        if margins
            .iter()
            .any(|m| !m.capacity.is_finite() || m.directional().iter().any(|x| !x.is_finite()))
        {
            return Err("non-finite margin in the running criteria");
        }
        if !running.interval().is_finite() {
            return Err("non-finite interval minimum in the running criteria");
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::VariableTable;

    /// OmegaCable's variables with one of them changed by `edit`.
    fn edited(edit: impl FnOnce(&mut Vec<Variable<CableFmu>>)) -> Vec<Variable<CableFmu>> {
        let mut v = variables().to_vec();
        edit(&mut v);
        v
    }

    #[test]
    fn the_table_refuses_a_duplicate_value_reference_naming_both_variables() {
        let vars = edited(|v| v[2].vr = v[1].vr);
        let (a, b) = (vars[1].name.clone(), vars[2].name.clone());
        let e = VariableTable::from_variables(vars)
            .err()
            .unwrap_or_default();
        assert!(
            e.starts_with("VariableTable::build: value reference"),
            "{e}"
        );
        assert!(e.contains(&a) && e.contains(&b), "{e}");
    }

    #[test]
    fn the_table_refuses_a_duplicate_name_naming_both_value_references() {
        let vars = edited(|v| v[3].name = v[1].name.clone());
        let (a, b) = (vars[1].vr, vars[3].vr);
        let e = VariableTable::from_variables(vars)
            .err()
            .unwrap_or_default();
        assert!(e.contains("declared twice"), "{e}");
        assert!(
            e.contains(&a.to_string()) && e.contains(&b.to_string()),
            "{e}"
        );
    }

    #[test]
    fn the_shipped_tables_have_unique_names_and_value_references() {
        assert!(VariableTable::from_variables(variables().to_vec()).is_ok());
        let _ = CableFmu::table3();
        let _ = crate::fmi::environment::EnvironmentFmu::table3();
    }
}
