//! The state machines of both interfaces in one place — co-simulation (FMI 2.0 §4.2.4
//! "allowed function calls", fmi2-rules §3.5) and Model Exchange (FMI 2.0 §3.2.3): the
//! [`State`] enum (the union of both machines' states) and ONE table, [`FUNCTIONS`], that says
//! for every exported function to which interface it belongs ([`Interface`]) and in which
//! states it may be called. Every entry point consults it through the guard in `abi`: a
//! function of the other interface than the instance's (`fmuType` of `fmi2Instantiate`) is
//! refused like a call in a wrong state. An instance of one interface never reaches a state
//! of the other (co-simulation: stepComplete … stepCanceled; Model Exchange: eventMode,
//! continuousTimeMode), so each common function has one mask for both.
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
    /// Model Exchange: event mode (after `fmi2ExitInitializationMode`, `fmi2EnterEventMode`).
    EventMode,
    /// Model Exchange: continuous-time mode (`fmi2EnterContinuousTimeMode`).
    ContinuousTimeMode,
}

impl State {
    /// Every state, in table order.
    pub const ALL: [State; 11] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    /// Can an instance of `interface` be in this state?
    pub fn belongs_to(self, interface: Interface) -> bool {
        match self {
            State::StepComplete
            | State::StepInProgress
            | State::StepFailed
            | State::StepCanceled => interface != Interface::ModelExchange,
            State::EventMode | State::ContinuousTimeMode => interface != Interface::CoSimulation,
            _ => true,
        }
    }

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
            State::EventMode => "eventMode",
            State::ContinuousTimeMode => "continuousTimeMode",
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
    /// No state.
    pub const EMPTY: StateMask = StateMask(0);
    /// Is `s` in the set?
    pub const fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }
}

/// The set of `states`.
pub const fn mask(states: &[State]) -> StateMask {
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
    EventMode,
    ContinuousTimeMode,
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
    EventMode,
    ContinuousTimeMode,
]);
/// GetXXX (stepFailed/stepCanceled/error "for debugging only").
const GETTABLE: StateMask = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
]);
/// fmi2SetReal (instantiated: leniency for inputs, see module docs; continuousTimeMode:
/// continuous inputs only, which every input of these FMUs is).
const SETTABLE_REAL: StateMask = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
]);
/// fmi2SetInteger/Boolean/String: discrete variables, not in continuousTimeMode.
const SETTABLE: StateMask = mask(&[Instantiated, InitializationMode, StepComplete, EventMode]);
const STATUS: StateMask = mask(&[StepComplete, StepInProgress, StepFailed, Terminated]);
/// fmi2GetEventIndicators, fmi2GetContinuousStates.
const ME_GETTABLE: StateMask = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);

/// Every exported function (FMI 2.0 common, co-simulation, Model Exchange).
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
    // model exchange (10)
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

/// The interface a function (or an instance) belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    /// Functions of both interfaces (FMI 2.0 §2.1).
    Common,
    /// Co-simulation (`fmuType = fmi2CoSimulation`).
    CoSimulation,
    /// Model Exchange (`fmuType = fmi2ModelExchange`).
    ModelExchange,
}

impl Interface {
    /// The standard's name.
    pub fn name(self) -> &'static str {
        match self {
            Interface::Common => "common",
            Interface::CoSimulation => "co-simulation",
            Interface::ModelExchange => "Model Exchange",
        }
    }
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
    /// The interface it belongs to; an instance of the other interface refuses it.
    pub interface: Interface,
}

const fn row(function: Function, name: &'static str, allowed: StateMask) -> FunctionSpec {
    FunctionSpec {
        function,
        name,
        allowed,
        interface: Interface::Common,
    }
}

const fn cs(function: Function, name: &'static str, allowed: StateMask) -> FunctionSpec {
    FunctionSpec {
        function,
        name,
        allowed,
        interface: Interface::CoSimulation,
    }
}

const fn me(function: Function, name: &'static str, allowed: StateMask) -> FunctionSpec {
    FunctionSpec {
        function,
        name,
        allowed,
        interface: Interface::ModelExchange,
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
    row(Function::Terminate, "fmi2Terminate", mask(&[StepComplete, StepFailed, EventMode, ContinuousTimeMode])),
    row(Function::Reset, "fmi2Reset", RESTORABLE),
    row(Function::GetReal, "fmi2GetReal", GETTABLE),
    row(Function::GetInteger, "fmi2GetInteger", GETTABLE),
    row(Function::GetBoolean, "fmi2GetBoolean", GETTABLE),
    row(Function::GetString, "fmi2GetString", GETTABLE),
    row(Function::SetReal, "fmi2SetReal", SETTABLE_REAL),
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
    cs(Function::SetRealInputDerivatives, "fmi2SetRealInputDerivatives", mask(&[Instantiated, InitializationMode, StepComplete])),
    cs(Function::GetRealOutputDerivatives, "fmi2GetRealOutputDerivatives", mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])),
    cs(Function::DoStep, "fmi2DoStep", mask(&[StepComplete])),
    cs(Function::CancelStep, "fmi2CancelStep", mask(&[StepInProgress])),
    cs(Function::GetStatus, "fmi2GetStatus", STATUS),
    cs(Function::GetRealStatus, "fmi2GetRealStatus", STATUS),
    cs(Function::GetIntegerStatus, "fmi2GetIntegerStatus", STATUS),
    cs(Function::GetBooleanStatus, "fmi2GetBooleanStatus", STATUS),
    cs(Function::GetStringStatus, "fmi2GetStringStatus", STATUS),
    me(Function::EnterEventMode, "fmi2EnterEventMode", mask(&[EventMode, ContinuousTimeMode])),
    me(Function::NewDiscreteStates, "fmi2NewDiscreteStates", mask(&[EventMode])),
    me(Function::EnterContinuousTimeMode, "fmi2EnterContinuousTimeMode", mask(&[EventMode])),
    me(Function::CompletedIntegratorStep, "fmi2CompletedIntegratorStep", mask(&[ContinuousTimeMode])),
    me(Function::SetTime, "fmi2SetTime", mask(&[EventMode, ContinuousTimeMode])),
    me(Function::SetContinuousStates, "fmi2SetContinuousStates", mask(&[ContinuousTimeMode])),
    me(Function::GetDerivatives, "fmi2GetDerivatives", mask(&[EventMode, ContinuousTimeMode, Terminated, Error])),
    me(Function::GetEventIndicators, "fmi2GetEventIndicators", ME_GETTABLE),
    me(Function::GetContinuousStates, "fmi2GetContinuousStates", ME_GETTABLE),
    me(Function::GetNominalsOfContinuousStates, "fmi2GetNominalsOfContinuousStates", mask(&[Instantiated, EventMode, ContinuousTimeMode, Terminated, Error])),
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

/// Does `f` belong to an instance of `interface` (common functions belong to both)?
pub fn is_available(f: Function, interface: Interface) -> bool {
    let own = f.spec().interface;
    own == Interface::Common || own == interface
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
