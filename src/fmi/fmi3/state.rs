//! The FMI 3.0 co-simulation state machine in one place: the [`State`] enum and ONE table,
//! [`FUNCTIONS`], that says for every exported `fmi3*` function in which states it may be
//! called. Every instance function consults it through the one FMI 3.0 guard in `abi::fmi3`.
//!
//! States (FMI 3.0 §2.3 "common states", §4.2 co-simulation): this FMU is instantiated with
//! `eventModeUsed = false` (`hasEventMode="false"`, instantiation with `eventModeUsed = true`
//! is refused), has no structural parameters (so Configuration and Reconfiguration Mode must
//! never be entered), no clocks and no intermediate update. Of the standard's states the
//! reachable ones are therefore Instantiated, Initialization Mode, Step Mode and Terminated;
//! [`State::Fatal`] stands for "left the super state FMU State Setable with `fmi3Fatal`"
//! (only `fmi3FreeInstance` remains). Event Mode, Configuration/Reconfiguration Mode,
//! Intermediate Update Mode (and the ME/SE states) cannot be entered, so the functions that are
//! only legal there (`fmi3EnterStepMode`, `fmi3UpdateDiscreteStates`, `fmi3ExitConfigurationMode`,
//! clock functions, …) are allowed in no state.
//!
//! Documented choices within the standard's room:
//! - `fmi3Get{VariableType}` is allowed in Instantiated (the standard's table for Instantiated
//!   lists getting start values), Initialization Mode, Step Mode and Terminated.
//! - A *rejected* call (wrong state, NULL/invalid arguments, unknown value references, wrong
//!   `nValues`, non-finite values) returns `fmi3Error` and leaves the instance unchanged, as in
//!   the FMI 2.0 layer; the standard then only promises `fmi3Reset`, `fmi3SetFMUState` and
//!   `fmi3FreeInstance`, all of which work. A call that *fails* while doing its work (invalid
//!   parameters at `fmi3ExitInitializationMode`, a condition with `conditionStatus = 3`)
//!   moves the instance to Terminated, as FMI 3.0 §2.3 requires after `fmi3Error`.
//! - `fmi3FreeInstance` always releases the instance (also in Fatal).

use serde::{Deserialize, Serialize};

use crate::fmi::state::{State as CoreState, StateMask, mask};

/// The FMI 3.0 states an instance of this FMU can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
    Fatal,
}

impl State {
    /// Every state, in table order.
    pub const ALL: [State; 5] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
        State::Terminated,
        State::Fatal,
    ];

    /// The standard's name of the state.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "Initialization Mode",
            State::StepMode => "Step Mode",
            State::Terminated => "Terminated",
            State::Fatal => "fatal (after fmi3Fatal)",
        }
    }

    /// The phase of the shared instance core ([`crate::fmi::instance::InstanceData::state`])
    /// that implements this state: Step Mode is the core's communication point.
    pub const fn core(self) -> CoreState {
        match self {
            State::Instantiated => CoreState::Instantiated,
            State::InitializationMode => CoreState::InitializationMode,
            State::StepMode => CoreState::StepComplete,
            State::Terminated => CoreState::Terminated,
            State::Fatal => CoreState::Fatal,
        }
    }

    /// The FMI 3.0 state a core phase implements (the inverse of [`Self::core`]; the core's
    /// other phases are never entered by an FMI 3.0 instance: a failed call is Terminated).
    pub fn of_core(core: CoreState) -> Self {
        match core {
            CoreState::Instantiated => State::Instantiated,
            CoreState::InitializationMode => State::InitializationMode,
            CoreState::StepComplete => State::StepMode,
            CoreState::Terminated | CoreState::Error => State::Terminated,
            _ => State::Fatal,
        }
    }
}

// The masks are sets of core phases ([`State::core`]): Step Mode is the core's stepComplete.
use CoreState::{InitializationMode, Instantiated, StepComplete as StepMode, Terminated};

const NONE: StateMask = StateMask::EMPTY;
/// The super state FMU State Setable (every state but fatal).
const SETABLE: StateMask = mask(&[Instantiated, InitializationMode, StepMode, Terminated]);
/// `fmi3Get{VariableType}`.
const GET: StateMask = SETABLE;
/// `fmi3Set{VariableType}`: Instantiated/Initialization Mode (initial exact), Step Mode (inputs,
/// tunable parameters).
const SET: StateMask = mask(&[Instantiated, InitializationMode, StepMode]);
/// Derivative functions (not provided; the guard's state check still applies).
const DERIVATIVES: StateMask = mask(&[InitializationMode, StepMode, Terminated]);

/// What kind of function a row is (for the guard's message).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Implemented (possibly refusing its arguments).
    Implemented,
    /// A Model Exchange function: this FMU has no `<ModelExchange>` element.
    ModelExchange,
    /// A Scheduled Execution function: no `<ScheduledExecution>` element.
    ScheduledExecution,
}

/// One row of the call table.
#[derive(Debug, Clone, Copy)]
pub struct FunctionSpec {
    /// The C symbol name.
    pub name: &'static str,
    /// States in which the call is legal (instance-less functions: none).
    pub allowed: StateMask,
    pub kind: Kind,
}

const fn row(name: &'static str, allowed: StateMask) -> FunctionSpec {
    FunctionSpec {
        name,
        allowed,
        kind: Kind::Implemented,
    }
}

const fn me(name: &'static str) -> FunctionSpec {
    FunctionSpec {
        name,
        allowed: NONE,
        kind: Kind::ModelExchange,
    }
}

macro_rules! functions {
    ($($variant:ident = $spec:expr;)*) => {
        /// Every exported `fmi3*` function (`fmi3Functions.h`, 75 functions).
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Function { $($variant,)* }

        /// THE table: in which states each function may be called (indexed by `Function as usize`).
        pub const FUNCTIONS: &[FunctionSpec] = &[$($spec,)*];

        impl Function {
            /// Every function, in table order.
            pub const ALL: &[Function] = &[$(Function::$variant,)*];
        }
    };
}

functions! {
    GetVersion = row("fmi3GetVersion", NONE);
    SetDebugLogging = row("fmi3SetDebugLogging", SETABLE);
    InstantiateModelExchange = row("fmi3InstantiateModelExchange", NONE);
    InstantiateCoSimulation = row("fmi3InstantiateCoSimulation", NONE);
    InstantiateScheduledExecution = row("fmi3InstantiateScheduledExecution", NONE);
    FreeInstance = row("fmi3FreeInstance", SETABLE);
    EnterInitializationMode = row("fmi3EnterInitializationMode", mask(&[Instantiated]));
    ExitInitializationMode = row("fmi3ExitInitializationMode", mask(&[InitializationMode]));
    // only with eventModeUsed = true, which this FMU refuses at instantiation
    EnterEventMode = row("fmi3EnterEventMode", NONE);
    Terminate = row("fmi3Terminate", mask(&[StepMode]));
    Reset = row("fmi3Reset", SETABLE);
    GetFloat32 = row("fmi3GetFloat32", GET);
    GetFloat64 = row("fmi3GetFloat64", GET);
    GetInt8 = row("fmi3GetInt8", GET);
    GetUInt8 = row("fmi3GetUInt8", GET);
    GetInt16 = row("fmi3GetInt16", GET);
    GetUInt16 = row("fmi3GetUInt16", GET);
    GetInt32 = row("fmi3GetInt32", GET);
    GetUInt32 = row("fmi3GetUInt32", GET);
    GetInt64 = row("fmi3GetInt64", GET);
    GetUInt64 = row("fmi3GetUInt64", GET);
    GetBoolean = row("fmi3GetBoolean", GET);
    GetString = row("fmi3GetString", GET);
    GetBinary = row("fmi3GetBinary", GET);
    // no clocks: clock functions are legal in no state of this FMU
    GetClock = row("fmi3GetClock", NONE);
    SetFloat32 = row("fmi3SetFloat32", SET);
    SetFloat64 = row("fmi3SetFloat64", SET);
    SetInt8 = row("fmi3SetInt8", SET);
    SetUInt8 = row("fmi3SetUInt8", SET);
    SetInt16 = row("fmi3SetInt16", SET);
    SetUInt16 = row("fmi3SetUInt16", SET);
    SetInt32 = row("fmi3SetInt32", SET);
    SetUInt32 = row("fmi3SetUInt32", SET);
    SetInt64 = row("fmi3SetInt64", SET);
    SetUInt64 = row("fmi3SetUInt64", SET);
    SetBoolean = row("fmi3SetBoolean", SET);
    SetString = row("fmi3SetString", SET);
    SetBinary = row("fmi3SetBinary", SET);
    SetClock = row("fmi3SetClock", NONE);
    GetNumberOfVariableDependencies = row("fmi3GetNumberOfVariableDependencies", SETABLE);
    GetVariableDependencies = row("fmi3GetVariableDependencies", SETABLE);
    GetFMUState = row("fmi3GetFMUState", SETABLE);
    SetFMUState = row("fmi3SetFMUState", SETABLE);
    FreeFMUState = row("fmi3FreeFMUState", SETABLE);
    SerializedFMUStateSize = row("fmi3SerializedFMUStateSize", SETABLE);
    SerializeFMUState = row("fmi3SerializeFMUState", SETABLE);
    DeserializeFMUState = row("fmi3DeserializeFMUState", SETABLE);
    GetDirectionalDerivative = row("fmi3GetDirectionalDerivative", DERIVATIVES);
    GetAdjointDerivative = row("fmi3GetAdjointDerivative", DERIVATIVES);
    // no structural parameters: Configuration Mode must not be entered (FMI 3.0 §2.3)
    EnterConfigurationMode = row("fmi3EnterConfigurationMode", NONE);
    ExitConfigurationMode = row("fmi3ExitConfigurationMode", NONE);
    GetIntervalDecimal = row("fmi3GetIntervalDecimal", NONE);
    GetIntervalFraction = row("fmi3GetIntervalFraction", NONE);
    GetShiftDecimal = row("fmi3GetShiftDecimal", NONE);
    GetShiftFraction = row("fmi3GetShiftFraction", NONE);
    SetIntervalDecimal = row("fmi3SetIntervalDecimal", NONE);
    SetIntervalFraction = row("fmi3SetIntervalFraction", NONE);
    SetShiftDecimal = row("fmi3SetShiftDecimal", NONE);
    SetShiftFraction = row("fmi3SetShiftFraction", NONE);
    // Event Mode only
    EvaluateDiscreteStates = row("fmi3EvaluateDiscreteStates", NONE);
    UpdateDiscreteStates = row("fmi3UpdateDiscreteStates", NONE);
    EnterContinuousTimeMode = me("fmi3EnterContinuousTimeMode");
    CompletedIntegratorStep = me("fmi3CompletedIntegratorStep");
    SetTime = me("fmi3SetTime");
    SetContinuousStates = me("fmi3SetContinuousStates");
    GetContinuousStateDerivatives = me("fmi3GetContinuousStateDerivatives");
    GetEventIndicators = me("fmi3GetEventIndicators");
    GetContinuousStates = me("fmi3GetContinuousStates");
    GetNominalsOfContinuousStates = me("fmi3GetNominalsOfContinuousStates");
    GetNumberOfEventIndicators = me("fmi3GetNumberOfEventIndicators");
    GetNumberOfContinuousStates = me("fmi3GetNumberOfContinuousStates");
    // Event Mode only
    EnterStepMode = row("fmi3EnterStepMode", NONE);
    GetOutputDerivatives = row("fmi3GetOutputDerivatives", mask(&[StepMode, Terminated]));
    DoStep = row("fmi3DoStep", mask(&[StepMode]));
    ActivateModelPartition = FunctionSpec { name: "fmi3ActivateModelPartition", allowed: NONE, kind: Kind::ScheduledExecution };
}

impl Function {
    /// This function's row of [`FUNCTIONS`].
    pub fn spec(self) -> &'static FunctionSpec {
        &FUNCTIONS[self as usize]
    }
    /// The C symbol name.
    pub fn name(self) -> &'static str {
        self.spec().name
    }
}

/// Is `f` callable in state `s`?
pub fn is_allowed(f: Function, s: State) -> bool {
    f.spec().allowed.contains(s.core())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_has_every_fmi3_function_once() {
        assert_eq!(FUNCTIONS.len(), 75);
        assert_eq!(Function::ALL.len(), 75);
        let names: std::collections::BTreeSet<&str> = FUNCTIONS.iter().map(|f| f.name).collect();
        assert_eq!(names.len(), 75);
        for f in Function::ALL {
            assert!(f.name().starts_with("fmi3"));
        }
        assert_eq!(Function::DoStep.name(), "fmi3DoStep");
    }
}
