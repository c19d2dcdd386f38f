//! What the FMI layer needs from a model: [`FmuModel`]. This module depends on nothing else in
//! `fmi`: the variable tables derived from a model's tables (`variables`, `fmi3::variables`)
//! and the [`crate::fmi::tables::Fmu`] trait that hands them out are built on top of it, and
//! the whole C ABI (`abi`), `modelDescription.xml` (`model_description`), the instance data
//! (`instance`) and FMU states (`fmu_state`) are generic over that. The two FMUs of this
//! workspace are `cable::CableFmu` (`OmegaCable`) and `environment::EnvironmentFmu`
//! (`OmegaEnvironment`). Each cdylib exports the `fmi2*` symbols of one model with
//! `export_fmi2!`.

use std::fmt::Debug;

use serde::Serialize;
use serde::de::DeserializeOwned;

pub use crate::model::parameters::ConditionStatus;
use crate::model::record::InputSpec;
use crate::model::table::{OutputSpec, ParameterSpec};
use crate::model::units::Unit;
use crate::model::{ParameterError, Vocabulary};

/// Why a parameter set is not usable, with the FMI variable name(s).
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    /// FMI variable name(s), e.g. `concentratorRadius` or `tensionMin, tensionTarget, tensionMax`.
    pub variable: String,
    /// The message naming the variable(s), expected vs actual.
    pub message: String,
}

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "invalid parameter {}", self.message)
    }
}

/// Translate a [`ParameterError`] into FMI terms.
pub fn invalid_parameter(e: &ParameterError) -> InvalidParameter {
    let variable = e.fmi_variables();
    InvalidParameter {
        variable,
        message: e.describe(Vocabulary::Fmi),
    }
}

/// How an evaluation ended (besides its record). Carries no heap data: the messages are
/// formatted by the FMI layer, only when logged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Nothing to report.
    Ok,
    /// A degenerate problem solved by a fallback (debug message in `logTension`, status OK).
    Degenerate,
    /// A condition the outputs already show, reported through the status the user chose
    /// (`conditionStatus`, [`ConditionStatus`]): OK (message in `logConditions`), Warning, or
    /// Error + error state.
    Condition {
        condition: Condition,
        status: ConditionStatus,
    },
}

/// A condition met by an evaluation ([`Outcome::Condition`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Condition {
    /// The tension problem is infeasible (`tensionFeasible = false`).
    Infeasible { residual: f64 },
    /// The continuous-time capacity margin of the last interval dropped below the warning
    /// force (once per pass).
    LowMargin {
        margin: f64,
        at: f64,
        threshold: f64,
    },
}

/// A known of a directional derivative (FMI 2.0 `vKnown_ref`, FMI 3.0 `knowns`), resolved from
/// its value reference by the FMI layer: an input component or a parameter component.
#[derive(Debug, Clone, Copy)]
pub enum Known<M: FmuModel> {
    /// Flat input component `i` (the layout of [`FmuModel::inputs`]).
    Input(usize),
    /// Component `k` of a parameter table entry.
    Parameter(&'static ParameterSpec<M::Parameters>, usize),
}

/// Why [`FmuModel::tangent`] gives no derivative.
#[derive(Debug, Clone, PartialEq)]
pub enum DerivativeError {
    /// The model provides no directional derivatives (`providesDirectionalDerivative="false"`).
    NotProvided,
    /// Not with respect to this known (the message names it).
    Known(String),
    /// Not at this point (a kink in every direction, an infeasible allocation …).
    NotDifferentiable(String),
}

/// A model exported as an FMI 2.0 co-simulation FMU.
///
/// Semantics the layer implements for every model: outputs at a communication point are the
/// model evaluated at that time with the inputs current then ([`Self::evaluate`] with
/// `commit`); after `fmi2SetReal` of an input, the first get re-evaluates once at the current
/// time (direct feedthrough), replacing the communication point's sample in the running
/// state ([`Self::Running`] is restored to its value before that sample first).
pub trait FmuModel: Sized + Copy + Debug + 'static {
    /// The parameter struct the parameter table reads and writes.
    type Parameters: Clone + Debug + Default + Serialize + DeserializeOwned;
    /// The output record the output table reads.
    type Record: Clone + Debug + Default + Serialize + DeserializeOwned;
    /// State carried from one communication point to the next (running criteria).
    type Running: Clone + Debug + Default + Serialize + DeserializeOwned;
    /// Cache built from validated parameters (not part of an FMU state).
    type Cache: Clone + Debug;
    /// The input vector (a fixed-size array).
    type Inputs: Copy + Debug + Default + Serialize + DeserializeOwned + AsRef<[f64]> + AsMut<[f64]>;

    /// `CoSimulation/@modelIdentifier` and the binary's base name.
    const MODEL_IDENTIFIER: &'static str;
    /// `modelName`.
    const MODEL_NAME: &'static str;
    /// `fmiModelDescription/@description`.
    const DESCRIPTION: &'static str;
    /// Tag of a live instance (detects foreign pointers, also another model's instances).
    const INSTANCE_TAG: u64;
    /// Magic bytes of a serialized FMU state.
    const STATE_MAGIC: [u8; 8];

    /// The parameter table.
    fn parameters() -> &'static [ParameterSpec<Self::Parameters>];
    /// The input table.
    /// The input vector after `fmi2Instantiate` (every component at its table start value).
    fn start_inputs() -> Self::Inputs {
        let mut v = Self::Inputs::default();
        for spec in Self::inputs() {
            for slot in v.as_mut().iter_mut().skip(spec.offset).take(spec.len) {
                *slot = spec.start;
            }
        }
        v
    }
    /// The input-table entry of flat input component `i`.
    fn input_spec(i: usize) -> Option<&'static InputSpec> {
        Self::inputs()
            .iter()
            .find(|s| (s.offset..s.offset + s.len).contains(&i))
    }
    fn inputs() -> &'static [InputSpec];
    /// The output table.
    fn outputs() -> &'static [OutputSpec<Self::Record>];
    /// The `UnitDefinitions`, in order.
    fn units() -> &'static [Unit];

    /// Check a whole parameter set; errors name the FMI variable(s).
    fn validate(p: &Self::Parameters) -> Result<(), InvalidParameter>;
    /// Check the tunable parameters changed at a communication point.
    fn validate_tunables(p: &Self::Parameters) -> Result<(), InvalidParameter>;
    /// Build the cache from a parameter set (validating it).
    fn build(p: &Self::Parameters) -> Result<Self::Cache, InvalidParameter>;
    /// Evaluate at `t` with `inputs`, pushing the sample into `running`. No heap allocation.
    fn evaluate(
        cache: &mut Self::Cache,
        p: &Self::Parameters,
        t: f64,
        inputs: &Self::Inputs,
        running: &mut Self::Running,
    ) -> (Self::Record, Outcome);
    /// `providesDirectionalDerivative` in `modelDescription.xml`: whether [`Self::tangent`] is
    /// implemented.
    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = false;

    /// Directional derivatives of the outputs at `t` with `inputs` along `seed` (pairs of a
    /// known and its seed value, a known may repeat: the seeds add; every other known is held), as a record whose fields are the
    /// derivatives of the output record of [`Self::evaluate`] — read by the same output table.
    /// `running_before` is the running state before the current point's sample (as
    /// [`Self::evaluate`] would receive it). One implementation serves FMI 2.0
    /// `fmi2GetDirectionalDerivative` and FMI 3.0 `fmi3GetDirectionalDerivative`
    /// (see `InstanceData::directional_derivative`: unknown VRs, known VRs, seed,
    /// sensitivity). Default: not provided.
    fn tangent(
        cache: &mut Self::Cache,
        p: &Self::Parameters,
        t: f64,
        inputs: &Self::Inputs,
        running_before: &Self::Running,
        seed: &mut dyn Iterator<Item = (Known<Self>, f64)>,
    ) -> Result<Self::Record, DerivativeError> {
        let _ = (cache, p, t, inputs, running_before, seed);
        Err(DerivativeError::NotProvided)
    }
    /// A deserialized running state is plausible (invariants of states this FMU produces);
    /// else the reason, completing "corrupted state: …".
    fn check_running(running: &Self::Running) -> Result<(), &'static str>;
}
