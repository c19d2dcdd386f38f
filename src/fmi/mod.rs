//! FMI 2.0 co-simulation and Model Exchange and FMI 3.0 co-simulation through our own C ABI:
//! one version-neutral instance core, with thin FMI 2.0 and FMI 3.0 layers that translate
//! names, types, status codes and array shapes. Translates between C and [`crate::model`];
//! dependencies point fmi → model only, and inside `fmi` one way:
//! `model` ← `variables` ← `fmi3::variables` ← `tables` ← everything generic ← the models.
//!
//! Version-neutral core (safe code):
//! - [`model`]: [`model::FmuModel`], what the layer needs from a model, and
//!   [`model::InvalidParameter`]; depends on nothing else in `fmi`.
//! - [`variables`]: the variable table derived from the model's tables (value references,
//!   get/set dispatch through [`variables::Accessor`]); [`variables::Indexed`], the storage
//!   of both tables, refuses a duplicate value reference or name where a table is built.
//! - [`tables`]: [`tables::Fmu`], a model with its FMI 2.0 and 3.0 tables (what everything
//!   below is generic over), implemented per model by [`crate::fmu_tables!`].
//! - [`instance`]: the instance data (what an FMU state captures), with private fields and
//!   one state transition ([`instance::InstanceData::enter`]); co-simulation and Model
//!   Exchange semantics, plausibility of restored states.
//! - [`state`]: the state machine (the union of both standards' states) and the FMI 2.0 table
//!   of allowed calls; [`state::StateMask`] is also the FMI 3.0 table's mask type.
//! - [`fmu_state`]: FMU state snapshots and their versioned, checksummed serialization.
//! - [`model_description`]: `modelDescription.xml` (FMI 2.0) and the writers both versions
//!   share (document frame, identity hash, variable and type attributes, units, categories).
//! - [`logging`], [`status`]: categories, escaping, the per-instance logger; the one status
//!   type.
//!
//! FMI 3.0 specifics: [`fmi3`] (state table over the core states, array variables grouped
//! from [`variables`], its XML and FMU-state payload).
//!
//! C ABI: [`abi`], the only module with `unsafe` (every other one is
//! `#[forbid(unsafe_code)]`): one instance type and one guard for both standards
//! (`abi::guard::run`: state check, trace, `catch_unwind`, escalation), one FMU-state
//! implementation (`abi::snapshot`), and the `fmi2*` / `fmi3*` functions as thin layers
//! (`abi::*`, `abi::fmi3::*`), exported per cdylib by [`crate::export_fmi2!`] /
//! [`crate::export_fmi3!`].
//!
//! The models: [`cable::CableFmu`] (`OmegaCable`, with the OmegaCable helpers `cable::guid`,
//! `cable::render`, `cable::variables`, …) and [`environment::EnvironmentFmu`]. Nothing else
//! in `fmi` names a model, except the two `fmi2_functions!` / `fmi3_functions!`
//! instantiations in `abi` that give the tests OmegaCable's functions in-process.
//!
//! The cargo feature `test-hooks` adds `abi::testing` (panic injection, forced states) for the
//! tests; `fmu-build` never enables it and refuses a binary built with it.
//!
//! ## Choices where the standard or SPEC leave room (documented here once)
//! - **Dependencies** (`ModelStructure`): at communication points, outputs computed from the
//!   required wrench (`wrench.*`, `cable[j].tension`, `tensionFeasible`, `tensionResidual`,
//!   `maxTensionStep`, `maxTensionSecondDifference`, `tensionContinuous`, the winch power and
//!   energies) list the six external-wrench inputs; `cable[j].unstretchedLength` and
//!   `…Rate` also list the eight `cableTemperature` inputs; attitude, length, length-rate
//!   outputs and `reservedCableLength` list none (`dependencies=""`).
//! - **Input ranges**: `fmi2SetReal` rejects a `cableTemperature` outside its declared
//!   (0, 1000] K (`min`/`max` in the XML) like a non-finite value: `fmi2Error`, nothing changes. `InitialUnknowns` list the same inputs plus the exact
//!   parameters each output is computed from (attitude / geometry / all), see [`variables`].
//! - **Rejected vs failed calls**: a call in the wrong state, with NULL/invalid arguments,
//!   unknown value references, wrong types, non-settable variables or non-finite values logs,
//!   returns `fmi2Error` and leaves the instance unchanged. Failures while doing the work
//!   (invalid parameters at `fmi2ExitInitializationMode`, a condition with
//!   `conditionStatus = 3`) move it to the `error` state; a panic moves it to `fatal`.
//! - **Parameter validation** happens at `fmi2ExitInitializationMode` (and lazily when outputs
//!   are read in initialization mode); messages name the FMI variable (1-based indices).
//! - **Tunable parameters** (`tensionTarget/Min/Max`, `delta1/2`) set in stepComplete are
//!   checked for finiteness at once and applied at the next `fmi2DoStep`, where the combined
//!   check (`0 < tensionMin <= tensionTarget <= tensionMax`) runs; if it fails the step is
//!   rejected (instance unchanged, the pending values stay and can be corrected), so bounds may
//!   be changed one variable per `fmi2SetReal` call.
//! - **Inputs** are accepted in instantiated state too (Compliance Checker / FMPy leniency).
//! - **Time**: `currentCommunicationPoint` must equal the FMU's time within
//!   1e-9 s + 1e-9·|t|; the step ends at `tc + h` (snapped to `stopTime` within the same
//!   tolerance). Outputs after a step are the model at that time with the inputs current at
//!   the `fmi2DoStep` call; after `fmi2SetReal` of an input the first `fmi2GetReal` of an
//!   output re-evaluates the model once at the current time with the new input (direct
//!   feedthrough, as `ModelStructure` declares), replacing the current point's sample in the
//!   running criteria.
//! - **Model Exchange** (`fmuType = fmi2ModelExchange`, `<ModelExchange>` beside
//!   `<CoSimulation>`, same `modelIdentifier`): zero continuous states and event indicators;
//!   outputs are the model at the time of the last `fmi2SetTime` with the current inputs; the
//!   running criteria take one sample per *committed* point — the start, every
//!   `fmi2CompletedIntegratorStep` and every `fmi2NewDiscreteStates` (at one instant it
//!   replaces that instant's sample) — so completing integrator steps at a co-simulation run's
//!   communication points reproduces its outputs; integrator trial points leave no trace.
//!   Time may not go back before the last committed point. Tunables set in event mode apply at
//!   `fmi2NewDiscreteStates`. See `abi::model_exchange`.
//! - **Directional derivatives** (`providesDirectionalDerivative="true"` for OmegaCable, both
//!   interfaces): exact, [`model::FmuModel::tangent`] (the cable FMU: [`crate::model::tangent`],
//!   the tension allocation differentiated on its active set, one-sided at kinks); unknowns are
//!   Real outputs, knowns the inputs and the tunable `tensionTarget`; at points where the
//!   allocation is not differentiable (infeasible, degenerate, fewer than six free cables) the
//!   call is rejected with the reason. While tunables are pending (set in stepComplete/event
//!   mode, not yet applied) it is rejected too. OmegaEnvironment says "not provided".
//! - **Models**: the layer is generic over [`model::FmuModel`]; [`cable::CableFmu`] and
//!   [`environment::EnvironmentFmu`] are the two FMUs, each exported from its own cdylib crate
//!   by [`crate::export_fmi2!`].
//! - **Conditions** (infeasible tensions: `tensionFeasible = false`, `tensionResidual > 0`; a
//!   capacity-margin pass below `marginWarningForce`: `intervalMinCapacityMargin`): always in
//!   the outputs; the status is the user's choice, `conditionStatus` (one parameter for every
//!   condition): 1 `fmi2OK` with a `logConditions` message (the default, because OMSimulator
//!   ends a run on any other status from `fmi2DoStep` or a get and Ecos' proxyfmu drops the
//!   values of a get that returns `fmi2Warning`), 2 `fmi2Warning` with a `logStatusWarning`
//!   message, 3 `fmi2Error` + error state. Degenerate allocations are reported in
//!   `logTension` only.
//! - **Logging**: Error/Fatal always delivered, Warning/Discard on by default, `logFmiCalls`,
//!   `logTension` and `logConditions` follow `loggingOn`; messages preformatted with `%` → `%%`, `#` → `##`.
//! - **FMU state**: a deep copy of [`instance::InstanceData`]; serialized as a 40-byte header
//!   (magic, version, GUID hash, length, FNV-1a checksum) + postcard payload, see
//!   [`fmu_state`]. Deserialization also checks invariants the FMI layer enforces (finite
//!   times/inputs, plausible counters).
#![deny(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::todo,
    clippy::unimplemented
)]

pub mod abi;
#[forbid(unsafe_code)]
pub mod cable;
#[forbid(unsafe_code)]
pub mod environment;
pub mod fmi3;
#[forbid(unsafe_code)]
pub mod fmu_state;
#[forbid(unsafe_code)]
pub mod instance;
#[forbid(unsafe_code)]
pub mod logging;
#[forbid(unsafe_code)]
pub mod model;
#[forbid(unsafe_code)]
pub mod model_description;
#[forbid(unsafe_code)]
pub mod state;
#[forbid(unsafe_code)]
pub mod status;
#[forbid(unsafe_code)]
pub mod tables;
#[forbid(unsafe_code)]
pub mod variables;
