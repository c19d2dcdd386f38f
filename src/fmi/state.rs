//! The co-simulation state machine in one place (FMI 2.0 §4.2.4 "allowed function calls",
//! fmi2-rules §3.5): the [`State`] enum and ONE table, [`FUNCTIONS`], that says for every
//! exported function in which states it may be called. Every entry point consults it through
//! the guard in `abi`.
//!
//! Deliberate leniency (documented in fmi2-rules §3.5): `fmi2SetReal/Integer/Boolean` are
//! allowed in `Instantiated` (the Compliance Checker and FMPy set inputs there).
//! `fmi2FreeInstance` always releases the instance (also in `Fatal`), because it returns
//! nothing and leaking is never better.

use serde::{Deserialize, Serialize};

/// States of an instance (the standard's "start/end" is "no instance").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl State {
    /// Every state, in table order.
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The standard's name of the state.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }

    const fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

/// A set of states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateMask(u16);

impl StateMask {
    pub const fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }
}

const fn mask(states: &[State]) -> StateMask {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    StateMask(m)
}

use State::*;

const NONE: StateMask = StateMask(0);
/// Every state with an instance except fatal.
const ALIVE: StateMask = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// Reset, FMU-state functions: not stepInProgress, not fatal.
const RESTORABLE: StateMask = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// GetXXX (stepFailed/stepCanceled/error "for debugging only").
const GETTABLE: StateMask = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// SetXXX (instantiated: leniency for inputs, see module docs).
const SETTABLE: StateMask = mask(&[Instantiated, InitializationMode, StepComplete]);
const STATUS: StateMask = mask(&[StepComplete, StepInProgress, StepFailed, Terminated]);

/// Every exported function (FMI 2.0 common, co-simulation, model-exchange stubs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    // common (25)
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    // co-simulation (9)
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    // model exchange (10, stubs)
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

/// One row of the call table.
#[derive(Debug, Clone, Copy)]
pub struct FunctionSpec {
    pub function: Function,
    /// The C symbol name.
    pub name: &'static str,
    /// States in which the call is legal. Instance-less functions (`fmi2GetTypesPlatform`,
    /// `fmi2GetVersion`, `fmi2Instantiate`) have no state to check and list all live states / none.
    pub allowed: StateMask,
    /// Model Exchange function: this FMU implements co-simulation only.
    pub model_exchange: bool,
}

const fn row(function: Function, name: &'static str, allowed: StateMask) -> FunctionSpec {
    FunctionSpec {
        function,
        name,
        allowed,
        model_exchange: false,
    }
}

const fn me(function: Function, name: &'static str) -> FunctionSpec {
    FunctionSpec {
        function,
        name,
        allowed: NONE,
        model_exchange: true,
    }
}

/// THE table: in which states each function may be called (indexed by `Function as usize`).
#[rustfmt::skip]
pub const FUNCTIONS: [FunctionSpec; 44] = [
    row(Function::GetTypesPlatform, "fmi2GetTypesPlatform", ALIVE),
    row(Function::GetVersion, "fmi2GetVersion", ALIVE),
    row(Function::SetDebugLogging, "fmi2SetDebugLogging", ALIVE),
    row(Function::Instantiate, "fmi2Instantiate", NONE),
    row(Function::FreeInstance, "fmi2FreeInstance", RESTORABLE),
    row(Function::SetupExperiment, "fmi2SetupExperiment", mask(&[Instantiated])),
    row(Function::EnterInitializationMode, "fmi2EnterInitializationMode", mask(&[Instantiated])),
    row(Function::ExitInitializationMode, "fmi2ExitInitializationMode", mask(&[InitializationMode])),
    row(Function::Terminate, "fmi2Terminate", mask(&[StepComplete, StepFailed])),
    row(Function::Reset, "fmi2Reset", RESTORABLE),
    row(Function::GetReal, "fmi2GetReal", GETTABLE),
    row(Function::GetInteger, "fmi2GetInteger", GETTABLE),
    row(Function::GetBoolean, "fmi2GetBoolean", GETTABLE),
    row(Function::GetString, "fmi2GetString", GETTABLE),
    row(Function::SetReal, "fmi2SetReal", SETTABLE),
    row(Function::SetInteger, "fmi2SetInteger", SETTABLE),
    row(Function::SetBoolean, "fmi2SetBoolean", SETTABLE),
    row(Function::SetString, "fmi2SetString", SETTABLE),
    row(Function::GetFMUstate, "fmi2GetFMUstate", RESTORABLE),
    row(Function::SetFMUstate, "fmi2SetFMUstate", RESTORABLE),
    row(Function::FreeFMUstate, "fmi2FreeFMUstate", RESTORABLE),
    row(Function::SerializedFMUstateSize, "fmi2SerializedFMUstateSize", RESTORABLE),
    row(Function::SerializeFMUstate, "fmi2SerializeFMUstate", RESTORABLE),
    row(Function::DeSerializeFMUstate, "fmi2DeSerializeFMUstate", RESTORABLE),
    row(Function::GetDirectionalDerivative, "fmi2GetDirectionalDerivative", GETTABLE),
    row(Function::SetRealInputDerivatives, "fmi2SetRealInputDerivatives", SETTABLE),
    row(Function::GetRealOutputDerivatives, "fmi2GetRealOutputDerivatives", mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])),
    row(Function::DoStep, "fmi2DoStep", mask(&[StepComplete])),
    row(Function::CancelStep, "fmi2CancelStep", mask(&[StepInProgress])),
    row(Function::GetStatus, "fmi2GetStatus", STATUS),
    row(Function::GetRealStatus, "fmi2GetRealStatus", STATUS),
    row(Function::GetIntegerStatus, "fmi2GetIntegerStatus", STATUS),
    row(Function::GetBooleanStatus, "fmi2GetBooleanStatus", STATUS),
    row(Function::GetStringStatus, "fmi2GetStringStatus", STATUS),
    me(Function::EnterEventMode, "fmi2EnterEventMode"),
    me(Function::NewDiscreteStates, "fmi2NewDiscreteStates"),
    me(Function::EnterContinuousTimeMode, "fmi2EnterContinuousTimeMode"),
    me(Function::CompletedIntegratorStep, "fmi2CompletedIntegratorStep"),
    me(Function::SetTime, "fmi2SetTime"),
    me(Function::SetContinuousStates, "fmi2SetContinuousStates"),
    me(Function::GetDerivatives, "fmi2GetDerivatives"),
    me(Function::GetEventIndicators, "fmi2GetEventIndicators"),
    me(Function::GetContinuousStates, "fmi2GetContinuousStates"),
    me(Function::GetNominalsOfContinuousStates, "fmi2GetNominalsOfContinuousStates"),
];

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
    f.spec().allowed.contains(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_rows_are_indexed_by_function() {
        for (i, spec) in FUNCTIONS.iter().enumerate() {
            assert_eq!(
                spec.function as usize, i,
                "row {} is out of place",
                spec.name
            );
        }
    }
}
