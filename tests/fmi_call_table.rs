//! Every exported instance function called in every state of both interfaces, compared with
//! the FMI 2.0 tables of allowed calls — co-simulation (FMI 2.0 §4.2.4) and Model Exchange
//! (FMI 2.0 §3.2.3), written out here independently of `fmi::state::FUNCTIONS`. A function of
//! the other interface is illegal in every state. An illegal call must return fmi2Error, log,
//! and leave the state unchanged; a legal one returns the status the standard prescribes for
//! this FMU.

mod fmi_support;

use std::ffi::c_int;

use fmi_support::*;
use omega_cable::fmi::abi::*;
use omega_cable::fmi::state::State;

const STATES: [State; 9] = [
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

/// Columns: inst, init, stepComplete, stepInProgress, stepFailed, stepCanceled, terminated,
/// error, fatal ("x" = allowed), from the standard's table (+ the documented leniency: SetXXX
/// in instantiated).
const TABLE: &[(&str, &str)] = &[
    ("fmi2SetDebugLogging", "xxxxxxxx."),
    ("fmi2SetupExperiment", "x........"),
    ("fmi2EnterInitializationMode", "x........"),
    ("fmi2ExitInitializationMode", ".x......."),
    ("fmi2Terminate", "..x.x...."),
    ("fmi2Reset", "xxx.xxxx."),
    ("fmi2GetReal", ".xx.xxxx."),
    ("fmi2GetInteger", ".xx.xxxx."),
    ("fmi2GetBoolean", ".xx.xxxx."),
    ("fmi2GetString", ".xx.xxxx."),
    ("fmi2SetReal", "xxx......"),
    ("fmi2SetInteger", "xxx......"),
    ("fmi2SetBoolean", "xxx......"),
    ("fmi2SetString", "xxx......"),
    ("fmi2GetFMUstate", "xxx.xxxx."),
    ("fmi2SetFMUstate", "xxx.xxxx."),
    ("fmi2FreeFMUstate", "xxx.xxxx."),
    ("fmi2SerializedFMUstateSize", "xxx.xxxx."),
    ("fmi2SerializeFMUstate", "xxx.xxxx."),
    ("fmi2DeSerializeFMUstate", "xxx.xxxx."),
    ("fmi2GetDirectionalDerivative", ".xx.xxxx."),
    ("fmi2SetRealInputDerivatives", "xxx......"),
    ("fmi2GetRealOutputDerivatives", "..x.xxxx."),
    ("fmi2DoStep", "..x......"),
    ("fmi2CancelStep", "...x....."),
    ("fmi2GetStatus", "..xxx.x.."),
    ("fmi2GetRealStatus", "..xxx.x.."),
    ("fmi2GetIntegerStatus", "..xxx.x.."),
    ("fmi2GetBooleanStatus", "..xxx.x.."),
    ("fmi2GetStringStatus", "..xxx.x.."),
    // Model Exchange functions on a co-simulation instance: never
    ("fmi2EnterEventMode", "........."),
    ("fmi2NewDiscreteStates", "........."),
    ("fmi2EnterContinuousTimeMode", "........."),
    ("fmi2CompletedIntegratorStep", "........."),
    ("fmi2SetTime", "........."),
    ("fmi2SetContinuousStates", "........."),
    ("fmi2GetDerivatives", "........."),
    ("fmi2GetEventIndicators", "........."),
    ("fmi2GetContinuousStates", "........."),
    ("fmi2GetNominalsOfContinuousStates", "........."),
];

/// Model Exchange states, the columns of [`ME_TABLE`].
const ME_STATES: [State; 7] = [
    State::Instantiated,
    State::InitializationMode,
    State::EventMode,
    State::ContinuousTimeMode,
    State::Terminated,
    State::Error,
    State::Fatal,
];

/// Columns: instantiated, initializationMode, eventMode, continuousTimeMode, terminated, error,
/// fatal, from the FMI 2.0 §3.2.3 table (+ the documented leniency: SetXXX in instantiated).
/// fmi2SetReal in continuousTimeMode: continuous inputs (every input of this FMU).
const ME_TABLE: &[(&str, &str)] = &[
    ("fmi2SetDebugLogging", "xxxxxx."),
    ("fmi2SetupExperiment", "x......"),
    ("fmi2EnterInitializationMode", "x......"),
    ("fmi2ExitInitializationMode", ".x....."),
    ("fmi2Terminate", "..xx..."),
    ("fmi2Reset", "xxxxxx."),
    ("fmi2GetReal", ".xxxxx."),
    ("fmi2GetInteger", ".xxxxx."),
    ("fmi2GetBoolean", ".xxxxx."),
    ("fmi2GetString", ".xxxxx."),
    ("fmi2SetReal", "xxxx..."),
    ("fmi2SetInteger", "xxx...."),
    ("fmi2SetBoolean", "xxx...."),
    ("fmi2SetString", "xxx...."),
    ("fmi2GetFMUstate", "xxxxxx."),
    ("fmi2SetFMUstate", "xxxxxx."),
    ("fmi2FreeFMUstate", "xxxxxx."),
    ("fmi2SerializedFMUstateSize", "xxxxxx."),
    ("fmi2SerializeFMUstate", "xxxxxx."),
    ("fmi2DeSerializeFMUstate", "xxxxxx."),
    ("fmi2GetDirectionalDerivative", ".xxxxx."),
    ("fmi2EnterEventMode", "..xx..."),
    ("fmi2NewDiscreteStates", "..x...."),
    ("fmi2EnterContinuousTimeMode", "..x...."),
    ("fmi2CompletedIntegratorStep", "...x..."),
    ("fmi2SetTime", "..xx..."),
    ("fmi2SetContinuousStates", "...x..."),
    ("fmi2GetDerivatives", "..xxxx."),
    ("fmi2GetEventIndicators", ".xxxxx."),
    ("fmi2GetContinuousStates", ".xxxxx."),
    ("fmi2GetNominalsOfContinuousStates", "x.xxxx."),
    // co-simulation functions on a Model Exchange instance: never
    ("fmi2SetRealInputDerivatives", "......."),
    ("fmi2GetRealOutputDerivatives", "......."),
    ("fmi2DoStep", "......."),
    ("fmi2CancelStep", "......."),
    ("fmi2GetStatus", "......."),
    ("fmi2GetRealStatus", "......."),
    ("fmi2GetIntegerStatus", "......."),
    ("fmi2GetBooleanStatus", "......."),
    ("fmi2GetStringStatus", "......."),
];

/// Bring a fresh Model Exchange instance into `state`.
fn me_instance_in(state: State) -> Fmu {
    let f = Fmu::new_me("me-table");
    let init = |f: &Fmu| {
        assert_eq!(f.setup(0.0, Some(86400.0)), Status::Ok);
        assert_eq!(f.enter_init(), Status::Ok);
    };
    match state {
        State::Instantiated => {}
        State::InitializationMode => init(&f),
        State::EventMode | State::ContinuousTimeMode | State::Terminated | State::Fatal => {
            init(&f);
            assert_eq!(f.exit_init(), Status::Ok, "{:?}", f.sink.messages());
            assert_eq!(f.state(), State::EventMode);
            match state {
                State::ContinuousTimeMode => unsafe {
                    assert_eq!(fmi2EnterContinuousTimeMode(f.c), Status::Ok);
                },
                State::Terminated => assert_eq!(f.terminate(), Status::Ok),
                // no ME entry point can panic on request: force the state
                State::Fatal => unsafe {
                    testing::force_state::<omega_cable::fmi::cable::CableFmu>(f.c, State::Fatal)
                },
                _ => {}
            }
        }
        State::Error => {
            init(&f);
            assert_eq!(f.set_real("concentratorRadius", -1.0), Status::Ok);
            assert_eq!(f.exit_init(), Status::Error);
        }
        other => panic!("{} is not a Model Exchange state", other.name()),
    }
    assert_eq!(f.state(), state);
    f
}

/// Bring a fresh instance into `state`.
fn instance_in(state: State) -> Fmu {
    let f = Fmu::new("table");
    let init = |f: &Fmu| {
        assert_eq!(f.setup(0.0, Some(86400.0)), Status::Ok);
        assert_eq!(f.enter_init(), Status::Ok);
    };
    match state {
        State::Instantiated => {}
        State::InitializationMode => init(&f),
        State::StepComplete | State::StepInProgress | State::StepFailed | State::StepCanceled => {
            init(&f);
            assert_eq!(f.exit_init(), Status::Ok, "{:?}", f.sink.messages());
            assert_eq!(f.do_step(0.0, 360.0), Status::Ok);
            if state != State::StepComplete {
                // never entered by this synchronous FMU on its own
                unsafe { testing::force_state::<omega_cable::fmi::cable::CableFmu>(f.c, state) };
            }
        }
        State::Terminated => {
            init(&f);
            assert_eq!(f.exit_init(), Status::Ok);
            assert_eq!(f.terminate(), Status::Ok);
        }
        State::Error => {
            init(&f);
            assert_eq!(f.set_real("concentratorRadius", -1.0), Status::Ok);
            assert_eq!(f.exit_init(), Status::Error);
        }
        State::Fatal => {
            init(&f);
            assert_eq!(f.exit_init(), Status::Ok);
            unsafe { testing::arm_panic_in_next_step::<omega_cable::fmi::cable::CableFmu>(f.c) };
            assert_eq!(f.do_step(0.0, 360.0), Status::Fatal);
        }
        other => panic!("{} is not a co-simulation state", other.name()),
    }
    assert_eq!(f.state(), state);
    f
}

/// A state blob valid for this FMU (taken from a fresh instance), for the deserialize call.
fn valid_blob() -> Vec<u8> {
    Fmu::new("blob").serialize()
}

/// Call `name` with valid arguments; returns the status.
fn call(f: &Fmu, name: &str, blob: &[u8]) -> Status {
    let c = f.c;
    let t = f.get_time_for_step();
    let input = vr("externalForce[1]");
    let out = vr("cable[1].tension");
    let flag = vr("tensionFeasible");
    unsafe {
        match name {
            "fmi2SetDebugLogging" => fmi2SetDebugLogging(c, 1, 0, std::ptr::null()),
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => {
                let mut x = 0.0;
                fmi2GetReal(c, &out, 1, &mut x)
            }
            "fmi2GetInteger" => {
                let r = vr("gravityModel");
                let mut x = 0;
                fmi2GetInteger(c, &r, 1, &mut x)
            }
            "fmi2GetBoolean" => {
                let mut x = 0;
                fmi2GetBoolean(c, &flag, 1, &mut x)
            }
            "fmi2GetString" => fmi2GetString(c, std::ptr::null(), 0, std::ptr::null_mut()),
            "fmi2SetReal" => fmi2SetReal(c, &input, 1, &1.0),
            "fmi2SetInteger" => fmi2SetInteger(c, std::ptr::null(), 0, std::ptr::null()),
            "fmi2SetBoolean" => fmi2SetBoolean(c, std::ptr::null(), 0, std::ptr::null()),
            "fmi2SetString" => fmi2SetString(c, std::ptr::null(), 0, std::ptr::null()),
            "fmi2GetFMUstate" => {
                let mut s: Fmi2FmuState = std::ptr::null_mut();
                let st = fmi2GetFMUstate(c, &mut s);
                if !s.is_null() {
                    // free through an instance that may free (a fresh one)
                    let g = Fmu::new("free");
                    assert_eq!(fmi2FreeFMUstate(g.c, &mut s), Status::Ok);
                }
                st
            }
            "fmi2SetFMUstate"
            | "fmi2FreeFMUstate"
            | "fmi2SerializedFMUstateSize"
            | "fmi2SerializeFMUstate" => {
                // a state owned by a helper instance in the same (current) state class
                let g = Fmu::new("owner");
                let mut s: Fmi2FmuState = std::ptr::null_mut();
                assert_eq!(fmi2GetFMUstate(g.c, &mut s), Status::Ok);
                let mut size = 0usize;
                assert_eq!(fmi2SerializedFMUstateSize(g.c, s, &mut size), Status::Ok);
                let st = match name {
                    "fmi2SetFMUstate" => fmi2SetFMUstate(c, s),
                    "fmi2FreeFMUstate" => {
                        let st = fmi2FreeFMUstate(c, &mut s);
                        if st == Status::Ok {
                            assert!(s.is_null());
                        }
                        st
                    }
                    "fmi2SerializedFMUstateSize" => {
                        let mut n = 0usize;
                        fmi2SerializedFMUstateSize(c, s, &mut n)
                    }
                    _ => {
                        let mut buf = vec![0u8; size];
                        fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size)
                    }
                };
                if !s.is_null() {
                    assert_eq!(fmi2FreeFMUstate(g.c, &mut s), Status::Ok);
                }
                st
            }
            "fmi2DeSerializeFMUstate" => {
                let mut s: Fmi2FmuState = std::ptr::null_mut();
                let st = fmi2DeSerializeFMUstate(c, blob.as_ptr(), blob.len(), &mut s);
                if !s.is_null() {
                    let g = Fmu::new("free");
                    assert_eq!(fmi2FreeFMUstate(g.c, &mut s), Status::Ok);
                }
                st
            }
            "fmi2GetDirectionalDerivative" => {
                fmi2GetDirectionalDerivative(c, &out, 1, &input, 1, &1.0, &mut 0.0)
            }
            "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivatives(c, &input, 1, &1, &0.0),
            "fmi2GetRealOutputDerivatives" => {
                fmi2GetRealOutputDerivatives(c, &out, 1, &1, &mut 0.0)
            }
            "fmi2DoStep" => fmi2DoStep(c, t, 360.0, 1),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => {
                let mut x = 0;
                fmi2GetStatus(c, StatusKind::DoStepStatus as c_int, &mut x)
            }
            "fmi2GetRealStatus" => {
                let mut x = 0.0;
                fmi2GetRealStatus(c, StatusKind::LastSuccessfulTime as c_int, &mut x)
            }
            "fmi2GetIntegerStatus" => {
                let mut x = 0;
                fmi2GetIntegerStatus(c, StatusKind::DoStepStatus as c_int, &mut x)
            }
            "fmi2GetBooleanStatus" => {
                let mut x = 0;
                fmi2GetBooleanStatus(c, StatusKind::Terminated as c_int, &mut x)
            }
            "fmi2GetStringStatus" => {
                let mut x = std::ptr::null();
                fmi2GetStringStatus(c, StatusKind::PendingStatus as c_int, &mut x)
            }
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => {
                let mut info = [0u64; 4]; // ≥ sizeof(fmi2EventInfo)
                fmi2NewDiscreteStates(c, info.as_mut_ptr().cast())
            }
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                let (mut event, mut terminate) = (0, 0);
                fmi2CompletedIntegratorStep(c, 1, &mut event, &mut terminate)
            }
            "fmi2SetTime" => fmi2SetTime(c, 0.0),
            "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, std::ptr::null(), 0),
            "fmi2GetDerivatives" => fmi2GetDerivatives(c, std::ptr::null_mut(), 0),
            "fmi2GetEventIndicators" => fmi2GetEventIndicators(c, std::ptr::null_mut(), 0),
            "fmi2GetContinuousStates" => fmi2GetContinuousStates(c, std::ptr::null_mut(), 0),
            "fmi2GetNominalsOfContinuousStates" => {
                fmi2GetNominalsOfContinuousStates(c, std::ptr::null_mut(), 0)
            }
            other => panic!("no call for {other}"),
        }
    }
}

trait TimeForStep {
    fn get_time_for_step(&self) -> f64;
}
impl TimeForStep for Fmu {
    fn get_time_for_step(&self) -> f64 {
        let mut t = 0.0;
        let r = vr("time");
        unsafe { fmi2GetReal(self.c, &r, 1, &mut t) };
        t
    }
}

/// What a legal call returns for this FMU.
fn expected_when_allowed(name: &str, state: State) -> Status {
    match name {
        // provided, but in the error state the outputs were never computed: rejected
        "fmi2GetDirectionalDerivative" if state == State::Error => Status::Error,
        "fmi2GetDirectionalDerivative" => Status::Ok,
        // not supported: logged fmi2Error
        "fmi2SetRealInputDerivatives" | "fmi2GetRealOutputDerivatives" | "fmi2CancelStep" => {
            Status::Error
        }
        // synchronous FMU: no such status, fmi2Discard
        "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => Status::Discard,
        // SetReal of an input is fine
        _ => {
            let _ = state;
            Status::Ok
        }
    }
}

/// Check every (function, state) cell of `table` on instances made by `make`.
fn check_table(
    table: &[(&str, &str)],
    states: &[State],
    make: fn(State) -> Fmu,
    failures: &mut Vec<String>,
) -> usize {
    let blob = valid_blob();
    let mut cells = 0;
    for (name, row) in table {
        assert_eq!(row.len(), states.len());
        for (state, allowed) in states.iter().zip(row.chars()) {
            let f = make(*state);
            f.sink.clear();
            let status = call(&f, name, &blob);
            cells += 1;
            if allowed == 'x' {
                let want = expected_when_allowed(name, *state);
                if status != want {
                    failures.push(format!(
                        "{name} in {}: expected status {want} but was {status} ({:?})",
                        state.name(),
                        f.sink.messages()
                    ));
                }
            } else {
                if status != Status::Error {
                    failures.push(format!(
                        "{name} in {}: illegal call must return fmi2Error but was {status}",
                        state.name()
                    ));
                }
                if f.state() != *state {
                    failures.push(format!(
                        "{name} in {}: illegal call changed the state to {}",
                        state.name(),
                        f.state().name()
                    ));
                }
                let logged = f.sink.last();
                if !logged
                    .is_some_and(|r| r.message.contains(name) && r.status == Status::Error as c_int)
                {
                    failures.push(format!("{name} in {}: no error logged", state.name()));
                }
            }
        }
    }
    cells
}

#[test]
fn every_function_in_every_state_follows_the_standard_table() {
    let mut failures = Vec::new();
    let cells = check_table(TABLE, &STATES, instance_in, &mut failures);
    eprintln!("co-simulation call table: {cells} (function, state) cells checked");
    assert_eq!(cells, 40 * 9);
    assert!(
        failures.is_empty(),
        "{} mismatches:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn every_function_in_every_model_exchange_state_follows_the_standard_table() {
    let mut failures = Vec::new();
    let cells = check_table(ME_TABLE, &ME_STATES, me_instance_in, &mut failures);
    eprintln!("Model Exchange call table: {cells} (function, state) cells checked");
    assert_eq!(cells, 40 * 7);
    assert!(
        failures.is_empty(),
        "{} mismatches:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn instance_less_functions_and_symbol_names() {
    let p = unsafe { std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()) };
    assert_eq!(p.to_str().unwrap(), "default");
    let v = unsafe { std::ffi::CStr::from_ptr(fmi2GetVersion()) };
    assert_eq!(v.to_str().unwrap(), "2.0");
    // the implementation table covers exactly the standard's 25 + 9 + 10 names
    let names: Vec<&str> = omega_cable::fmi::state::FUNCTIONS
        .iter()
        .map(|s| s.name)
        .collect();
    assert_eq!(names.len(), 44);
    for (name, _) in TABLE.iter().chain(ME_TABLE) {
        assert!(names.contains(name), "{name} in the implementation table");
    }
    for extra in [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2Instantiate",
        "fmi2FreeInstance",
    ] {
        assert!(names.contains(&extra));
    }
}

#[test]
fn null_instance_is_an_error_everywhere() {
    let null = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2DoStep(null, 0.0, 1.0, 1), Status::Error);
        assert_eq!(fmi2Reset(null), Status::Error);
        assert_eq!(
            fmi2SetupExperiment(null, 0, 0.0, 0.0, 0, 0.0),
            Status::Error
        );
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(null, &0, 1, &mut x), Status::Error);
        assert_eq!(fmi2SetTime(null, 0.0), Status::Error);
        fmi2FreeInstance(null); // no-op
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(null, &mut s), Status::Error);
    }
}
