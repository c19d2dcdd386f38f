//! Every exported FMI 3.0 instance function called in every state of this FMU, compared with
//! the FMI 3.0 table of allowed calls written out here independently of
//! `fmi::fmi3::state::FUNCTIONS`, from the state descriptions of the standard (FMI 3.0 §2.3
//! "common states": super state FMU State Setable, Instantiated, Initialization Mode,
//! Initialized, Terminated; §4.2 co-simulation Step Mode) for a co-simulation FMU that is
//! instantiated with `eventModeUsed = false` and has no clocks, no structural parameters, no
//! Model Exchange and no Scheduled Execution interface. An illegal call must return
//! `fmi3Error`, log "illegal call sequence" naming the function, and leave the state
//! unchanged; a legal one must not be refused for its state.

mod fmi3_support;

use fmi_importer::functions::FMI3_FUNCTIONS;
use fmi3_support::*;
use omega_cable::fmi::abi::fmi3;
use omega_cable::fmi::fmi3::state::{Function, State, is_allowed};

const STATES: [State; 5] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepMode,
    State::Terminated,
    State::Fatal,
];

/// Columns: Instantiated, Initialization Mode, Step Mode, Terminated, fatal ("x" = allowed).
const TABLE: &[(&str, &str)] = &[
    ("fmi3SetDebugLogging", "xxxx."),
    ("fmi3EnterInitializationMode", "x...."),
    ("fmi3ExitInitializationMode", ".x..."),
    // only with eventModeUsed = true
    ("fmi3EnterEventMode", "....."),
    // Initialized super state: Step Mode (Event Mode unused)
    ("fmi3Terminate", "..x.."),
    ("fmi3Reset", "xxxx."),
    // Get: Instantiated (start values), Initialization Mode, Step Mode, Terminated
    ("fmi3GetFloat32", "xxxx."),
    ("fmi3GetFloat64", "xxxx."),
    ("fmi3GetInt8", "xxxx."),
    ("fmi3GetUInt8", "xxxx."),
    ("fmi3GetInt16", "xxxx."),
    ("fmi3GetUInt16", "xxxx."),
    ("fmi3GetInt32", "xxxx."),
    ("fmi3GetUInt32", "xxxx."),
    ("fmi3GetInt64", "xxxx."),
    ("fmi3GetUInt64", "xxxx."),
    ("fmi3GetBoolean", "xxxx."),
    ("fmi3GetString", "xxxx."),
    ("fmi3GetBinary", "xxxx."),
    ("fmi3GetClock", "....."),
    // Set: Instantiated / Initialization Mode (initial exact), Step Mode (inputs, tunables)
    ("fmi3SetFloat32", "xxx.."),
    ("fmi3SetFloat64", "xxx.."),
    ("fmi3SetInt8", "xxx.."),
    ("fmi3SetUInt8", "xxx.."),
    ("fmi3SetInt16", "xxx.."),
    ("fmi3SetUInt16", "xxx.."),
    ("fmi3SetInt32", "xxx.."),
    ("fmi3SetUInt32", "xxx.."),
    ("fmi3SetInt64", "xxx.."),
    ("fmi3SetUInt64", "xxx.."),
    ("fmi3SetBoolean", "xxx.."),
    ("fmi3SetString", "xxx.."),
    ("fmi3SetBinary", "xxx.."),
    ("fmi3SetClock", "....."),
    ("fmi3GetNumberOfVariableDependencies", "xxxx."),
    ("fmi3GetVariableDependencies", "xxxx."),
    // FMU State Setable super state
    ("fmi3GetFMUState", "xxxx."),
    ("fmi3SetFMUState", "xxxx."),
    ("fmi3FreeFMUState", "xxxx."),
    ("fmi3SerializedFMUStateSize", "xxxx."),
    ("fmi3SerializeFMUState", "xxxx."),
    ("fmi3DeserializeFMUState", "xxxx."),
    // Initialization Mode, Step Mode, Terminated
    ("fmi3GetDirectionalDerivative", ".xxx."),
    ("fmi3GetAdjointDerivative", ".xxx."),
    // no structural parameters: Configuration Mode must not be entered
    ("fmi3EnterConfigurationMode", "....."),
    ("fmi3ExitConfigurationMode", "....."),
    // clocks
    ("fmi3GetIntervalDecimal", "....."),
    ("fmi3GetIntervalFraction", "....."),
    ("fmi3GetShiftDecimal", "....."),
    ("fmi3GetShiftFraction", "....."),
    ("fmi3SetIntervalDecimal", "....."),
    ("fmi3SetIntervalFraction", "....."),
    ("fmi3SetShiftDecimal", "....."),
    ("fmi3SetShiftFraction", "....."),
    // Event Mode only
    ("fmi3EvaluateDiscreteStates", "....."),
    ("fmi3UpdateDiscreteStates", "....."),
    // Model Exchange
    ("fmi3EnterContinuousTimeMode", "....."),
    ("fmi3CompletedIntegratorStep", "....."),
    ("fmi3SetTime", "....."),
    ("fmi3SetContinuousStates", "....."),
    ("fmi3GetContinuousStateDerivatives", "....."),
    ("fmi3GetEventIndicators", "....."),
    ("fmi3GetContinuousStates", "....."),
    ("fmi3GetNominalsOfContinuousStates", "....."),
    ("fmi3GetNumberOfEventIndicators", "....."),
    ("fmi3GetNumberOfContinuousStates", "....."),
    // co-simulation
    ("fmi3EnterStepMode", "....."),
    ("fmi3GetOutputDerivatives", "..xx."),
    ("fmi3DoStep", "..x.."),
    // Scheduled Execution
    ("fmi3ActivateModelPartition", "....."),
];

/// Instance-less (or always-effective) functions, tested separately below.
const INSTANCE_LESS: [&str; 5] = [
    "fmi3GetVersion",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
];

/// A fresh instance in `state`, reached by the API where possible.
fn instance_in(state: State) -> Fmu3 {
    let f = Fmu3::new("table");
    match state {
        State::Instantiated => {}
        State::InitializationMode => assert_eq!(f.enter_init(), 0),
        State::StepMode => {
            assert_eq!(f.enter_init(), 0);
            assert_eq!(f.exit_init(), 0);
        }
        State::Terminated => {
            assert_eq!(f.enter_init(), 0);
            assert_eq!(f.exit_init(), 0);
            // SAFETY: live instance.
            assert_eq!(unsafe { fmi3::fmi3Terminate(f.c) } as i32, 0);
        }
        State::Fatal => f.force(State::Fatal),
    }
    assert_eq!(f.state(), state);
    f
}

#[test]
fn the_table_lists_every_instance_function_of_the_header() {
    let listed: Vec<&str> = TABLE.iter().map(|(n, _)| *n).chain(INSTANCE_LESS).collect();
    let mut a = listed.clone();
    a.sort_unstable();
    let mut b = FMI3_FUNCTIONS.to_vec();
    b.sort_unstable();
    assert_eq!(a, b, "the test table covers exactly the 75 fmi3* functions");
}

#[test]
fn the_fmu_table_equals_the_standard() {
    for f in Function::ALL {
        let Some((_, row)) = TABLE.iter().find(|(n, _)| *n == f.name()) else {
            assert!(INSTANCE_LESS.contains(&f.name()), "{} missing", f.name());
            continue;
        };
        for (k, s) in STATES.iter().enumerate() {
            let expected = row.as_bytes()[k] == b'x';
            assert_eq!(
                is_allowed(*f, *s),
                expected,
                "{} in {}: FMU table vs standard",
                f.name(),
                s.name()
            );
        }
    }
}

#[test]
fn every_function_in_every_state_through_the_c_abi() {
    for (name, row) in TABLE {
        for (k, &state) in STATES.iter().enumerate() {
            let allowed = row.as_bytes()[k] == b'x';
            let f = instance_in(state);
            f.sink.clear();
            // SAFETY: a live instance; NULL/zero arguments.
            let status = unsafe { call(name, f.c) };
            let illegal = f
                .messages()
                .iter()
                .any(|m| m.contains("illegal call sequence"));
            if allowed {
                assert!(
                    !illegal,
                    "{name} in {}: refused as illegal: {:?}",
                    state.name(),
                    f.messages()
                );
            } else {
                assert_eq!(status, 3, "{name} in {}: expected fmi3Error", state.name());
                assert!(
                    illegal
                        || state == State::Fatal
                        || f.messages().iter().any(|m| m.contains("not supported")),
                    "{name} in {}: expected a logged refusal, got {:?}",
                    state.name(),
                    f.messages()
                );
                assert_eq!(
                    f.state(),
                    state,
                    "{name} in {}: state changed",
                    state.name()
                );
                if illegal {
                    assert!(
                        f.last_message().starts_with(name),
                        "message names the function"
                    );
                }
            }
        }
    }
}

#[test]
fn instance_less_functions() {
    // SAFETY: no arguments.
    let v = unsafe { std::ffi::CStr::from_ptr(fmi3::fmi3GetVersion()) };
    assert_eq!(v.to_str().unwrap(), "3.0");
    // FreeInstance: NULL is a no-op, a fatal instance is freed (no crash, no leak under valgrind)
    // SAFETY: NULL is allowed.
    unsafe { fmi3::fmi3FreeInstance(std::ptr::null_mut()) };
    let f = instance_in(State::Fatal);
    drop(f);
    // an FMI 2.0 function refuses an FMI 3.0 instance
    let f = Fmu3::new("cross");
    // SAFETY: a foreign instance pointer must be refused by its tag.
    let s = unsafe { omega_cable::fmi::abi::fmi2Terminate(f.c) };
    assert_eq!(s as i32, 3);
    assert_eq!(f.state(), State::Instantiated);
}

#[test]
fn a_panic_in_do_step_is_contained_and_fatal() {
    let f = Fmu3::initialized("panic");
    // SAFETY: live instance.
    assert!(unsafe {
        fmi3::testing::arm_panic_in_next_step::<omega_cable::fmi::cable::CableFmu>(f.c)
    });
    let (s, _, _) = f.do_step(0.0, 360.0);
    assert_eq!(s, 4, "fmi3Fatal");
    assert_eq!(f.state(), State::Fatal);
    assert!(f.last_message().contains("panic"), "{:?}", f.messages());
    // SAFETY: live instance; every call is now refused.
    assert_eq!(unsafe { fmi3::fmi3Reset(f.c) } as i32, 3);
}
