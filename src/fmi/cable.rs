//! `OmegaCable`: the cable mechanism ([`crate::model`]) as an [`FmuModel`]. Its tables are the
//! model's own ([`PARAMETERS`], [`INPUTS`], [`OUTPUTS`]); its step is the one pipeline
//! ([`Mechanism::step`]).

use std::sync::OnceLock;

use super::instance::{InvalidParameter, invalid_parameter};
use super::model::{FmuModel, Outcome};
use super::variables::VariableTable;
use crate::model::criteria::CriteriaMonitor;
use crate::model::inputs::{INPUT_COUNT, Inputs};
use crate::model::record::InputSpec;
use crate::model::table::{OutputSpec, ParameterSpec};
use crate::model::tension::AllocationStatus;
use crate::model::units::Unit;
use crate::model::{DayRecord, INPUTS, Mechanism, OUTPUTS, PARAMETERS, Parameters};

/// Upper bound on the criteria sample count of a plausible state (2^53, far beyond any run).
pub const MAX_SAMPLES: u64 = 1 << 53;

/// The OmegaCable FMU (`modelIdentifier="OmegaCable"`).
#[derive(Debug, Clone, Copy)]
pub struct CableFmu;

impl FmuModel for CableFmu {
    type Parameters = Parameters;
    type Record = DayRecord;
    type Running = CriteriaMonitor;
    type Cache = Mechanism;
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
    fn table() -> &'static VariableTable<Self> {
        static TABLE: OnceLock<VariableTable<CableFmu>> = OnceLock::new();
        TABLE.get_or_init(VariableTable::build)
    }
    fn validate(p: &Parameters) -> Result<(), InvalidParameter> {
        p.validate().map_err(|e| invalid_parameter(&e))
    }
    fn validate_tunables(p: &Parameters) -> Result<(), InvalidParameter> {
        p.validate_tunables().map_err(|e| invalid_parameter(&e))
    }
    fn build(p: &Parameters) -> Result<Mechanism, InvalidParameter> {
        Mechanism::new(p).map_err(|e| invalid_parameter(&e))
    }
    fn evaluate(
        cache: &mut Mechanism,
        p: &Parameters,
        t: f64,
        inputs: &[f64; INPUT_COUNT],
        running: &mut CriteriaMonitor,
    ) -> (DayRecord, Outcome) {
        let inputs = Inputs::from_vector(inputs);
        let (record, sample) = cache.step(p, t, &inputs, running);
        let outcome = if !record.feasible {
            Outcome::Infeasible {
                residual: record.residual,
                fail: p.fail_on_infeasible,
            }
        } else if record.margin_warning {
            Outcome::LowMargin {
                margin: record.interval_min_capacity_margin,
                at: running.interval().min_time(),
                threshold: p.margin_warning_force,
            }
        } else if sample.status == AllocationStatus::Degenerate {
            Outcome::Degenerate
        } else {
            Outcome::Ok
        };
        (record, outcome)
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
