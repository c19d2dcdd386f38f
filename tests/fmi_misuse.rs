//! Misuse and semantics through the C ABI: instantiate failures, logging (environment, name
//! copy, escaping), error messages, get/set rules, stepping checks, parameter validation,
//! infeasible tensions, reset, start values, panic containment.
//!
//! Longer than 600 lines on purpose: every integration test file is its own binary linked
//! against the whole crate, so the misuse cases share one binary (and its helpers) instead of
//! adding link time per concern; the sections follow the list above.

mod fmi_support;

use std::ffi::{CString, c_int};

use fmi_support::*;
use omega_cable::fmi::abi::*;
use omega_cable::fmi::cable::{guid, render};
use omega_cable::fmi::state::State;

fn instantiate_with(
    name: Option<&str>,
    fmu_type: c_int,
    g: Option<&str>,
    sink: &LogSink,
    logger: bool,
) -> Fmi2Component {
    let mut cb = callbacks(sink);
    if !logger {
        cb.logger = None;
    }
    let name = name.map(|n| CString::new(n).unwrap());
    let g = g.map(|n| CString::new(n).unwrap());
    unsafe {
        fmi2Instantiate(
            name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
            fmu_type,
            g.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    }
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_logged_reason() {
    let sink = LogSink::new(false);
    let cases: [(Option<&str>, c_int, Option<&str>, &str); 6] = [
        // (a Model Exchange instance is fine: both interfaces, see the ME tests below)
        (
            None,
            FmuType::CoSimulation as c_int,
            Some(guid()),
            "instanceName is NULL",
        ),
        (
            Some(""),
            FmuType::CoSimulation as c_int,
            Some(guid()),
            "non-empty instanceName",
        ),
        (
            Some("  \t"),
            FmuType::CoSimulation as c_int,
            Some(guid()),
            "non-empty instanceName",
        ),
        (
            Some("a"),
            FmuType::CoSimulation as c_int,
            Some("{wrong}"),
            "expected fmuGUID",
        ),
        (
            Some("a"),
            FmuType::CoSimulation as c_int,
            None,
            "fmuGUID is NULL",
        ),
        (
            Some("a"),
            7,
            Some(guid()),
            "expected fmuType 0 = fmi2ModelExchange or 1 = fmi2CoSimulation but was 7",
        ),
    ];
    for (name, ty, g, needle) in cases {
        sink.clear();
        let c = instantiate_with(name, ty, g, &sink, true);
        assert!(c.is_null(), "{needle}");
        let last = sink.last().expect("a logged reason");
        assert!(last.message.contains(needle), "{needle}: {}", last.message);
        assert_eq!(last.status, Status::Error as c_int);
        assert_eq!(last.category, "logStatusError");
    }
    // wrong GUID: expected vs actual
    sink.clear();
    instantiate_with(
        Some("a"),
        FmuType::CoSimulation as c_int,
        Some("{x}"),
        &sink,
        true,
    );
    let m = sink.last().unwrap().message;
    assert!(m.contains(guid()) && m.contains("{x}"), "{m}");
    // both interfaces instantiate from the same binary
    for ty in [FmuType::ModelExchange, FmuType::CoSimulation] {
        let c = instantiate_with(Some("a"), ty as c_int, Some(guid()), &sink, true);
        assert!(!c.is_null(), "{ty:?}");
        unsafe { fmi2FreeInstance(c) };
    }
    // NULL logger / NULL callbacks
    assert!(
        instantiate_with(
            Some("a"),
            FmuType::CoSimulation as c_int,
            Some(guid()),
            &sink,
            false
        )
        .is_null()
    );
    let g = CString::new(guid()).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            c"a".as_ptr(),
            1,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
}

#[test]
fn logger_gets_the_environment_and_a_copy_of_the_instance_name() {
    let sink = Box::new(LogSink::new(false));
    let cb = callbacks(&sink);
    let name = CString::new("my instance").unwrap();
    let name_ptr = name.as_ptr();
    let g = CString::new(guid()).unwrap();
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    drop(name); // the FMU must have copied it
    unsafe {
        // an illegal call logs
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), Status::Error);
    }
    let r = sink.last().unwrap();
    assert_eq!(r.environment, sink.env_ptr() as usize);
    assert_eq!(r.instance_name, "my instance");
    assert_ne!(
        r.instance_name_ptr, name_ptr as usize,
        "the FMU must pass its own copy"
    );
    assert!(
        r.message.contains("fmi2DoStep") && r.message.contains("instantiated"),
        "{}",
        r.message
    );
    assert!(!r.message.ends_with('\n'));
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn the_importer_and_the_fmu_agree_on_the_callback_struct_layout() {
    use std::mem::{align_of, offset_of, size_of};
    type Fmu = CallbackFunctions;
    type Imp = fmi_importer::CallbackFunctions;
    assert_eq!(size_of::<Fmu>(), size_of::<Imp>());
    assert_eq!(align_of::<Fmu>(), align_of::<Imp>());
    assert_eq!(offset_of!(Fmu, logger), offset_of!(Imp, logger));
    assert_eq!(
        offset_of!(Fmu, allocate_memory),
        offset_of!(Imp, allocate_memory)
    );
    assert_eq!(offset_of!(Fmu, free_memory), offset_of!(Imp, free_memory));
    assert_eq!(
        offset_of!(Fmu, step_finished),
        offset_of!(Imp, step_finished)
    );
    assert_eq!(
        offset_of!(Fmu, component_environment),
        offset_of!(Imp, component_environment)
    );
}

#[test]
fn messages_escape_percent_and_hash() {
    let f = Fmu::new("esc");
    let bad = CString::new("50% #weird#").unwrap();
    let cats = [bad.as_ptr()];
    let s = unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) };
    assert_eq!(s, Status::Error);
    let m = f.sink.last().unwrap().message;
    assert!(m.contains("50%% ##weird##"), "{m}");
}

#[test]
fn debug_logging_categories() {
    let f = Fmu::try_new("dbg", false).unwrap();
    // calls are not traced by default
    f.setup(0.0, None);
    assert!(f.sink.records().iter().all(|r| r.category != "logFmiCalls"));
    let cat = CString::new("logFmiCalls").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) },
        Status::Ok
    );
    f.enter_init();
    let r = f.sink.last().unwrap();
    assert_eq!(r.category, "logFmiCalls");
    assert!(r.message.contains("fmi2EnterInitializationMode"));
    // nCategories = 0 switches all off; errors are still reported
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 0, 0, std::ptr::null()) },
        Status::Ok
    );
    f.sink.clear();
    f.enter_init(); // illegal now
    let r = f.sink.last().unwrap();
    assert_eq!(r.category, "logStatusError");
    // NULL categories with n > 0
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 1, 2, std::ptr::null()) },
        Status::Error
    );
}

#[test]
fn get_and_set_argument_errors_name_the_reference() {
    let f = Fmu::initialized("args");
    unsafe {
        // nvr = 0 with NULL arrays is fine
        assert_eq!(
            fmi2GetReal(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            Status::Ok
        );
        assert_eq!(
            fmi2SetReal(f.c, std::ptr::null(), 0, std::ptr::null()),
            Status::Ok
        );
        assert_eq!(
            fmi2GetBoolean(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            Status::Ok
        );
        // NULL arrays with nvr > 0
        assert_eq!(
            fmi2GetReal(f.c, std::ptr::null(), 1, std::ptr::null_mut()),
            Status::Error
        );
        assert!(f.sink.last().unwrap().message.contains("NULL"));
        // unknown VR
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(f.c, &9999, 1, &mut x), Status::Error);
        assert!(
            f.sink
                .last()
                .unwrap()
                .message
                .contains("unknown value reference 9999")
        );
        // wrong type
        let b = vr("tensionFeasible");
        assert_eq!(fmi2GetReal(f.c, &b, 1, &mut x), Status::Error);
        let m = f.sink.last().unwrap().message;
        assert!(
            m.contains("tensionFeasible") && m.contains("Boolean"),
            "{m}"
        );
        let mut s = std::ptr::null();
        let r = vr("phi");
        assert_eq!(fmi2GetString(f.c, &r, 1, &mut s), Status::Error);
        assert!(f.sink.last().unwrap().message.contains("phi"));
    }
    // setting an output ever, a fixed parameter after init, the independent variable
    assert_eq!(f.set_real("cable[3].tension", 1.0), Status::Error);
    assert!(f.sink.last().unwrap().message.contains("cable[3].tension"));
    assert_eq!(f.set_real("phi", 0.5), Status::Error);
    let m = f.sink.last().unwrap().message;
    assert!(m.contains("fixed parameter phi"), "{m}");
    assert_eq!(f.set_real("time", 1.0), Status::Error);
    assert_eq!(f.set_integer("gravityModel", 2), Status::Error);
    assert_eq!(f.set_integer("conditionStatus", 3), Status::Error);
    // non-finite input
    assert_eq!(f.set_real("externalForce[2]", f64::NAN), Status::Error);
    let m = f.sink.last().unwrap().message;
    assert!(
        m.contains("externalForce[2]") && m.contains("finite"),
        "{m}"
    );
    assert_eq!(
        f.set_real("externalTorque[1]", f64::INFINITY),
        Status::Error
    );
    // the instance is still usable: rejected calls leave it unchanged
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.do_step(0.0, 360.0), Status::Ok);
    // a rejected multi-value set stores nothing
    let vrs = [vr("externalForce[1]"), vr("cable[1].length")];
    let xs = [5.0, 1.0];
    assert_eq!(
        unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, xs.as_ptr()) },
        Status::Error
    );
    assert_eq!(f.get_real("externalForce[1]"), 0.0);
}

#[test]
fn invalid_integer_enumerations_are_rejected_before_init() {
    let f = Fmu::new("int");
    assert_eq!(f.set_integer("gravityModel", 3), Status::Error);
    let m = f.sink.last().unwrap().message;
    assert!(m.contains("gravityModel") && m.contains("but was 3"), "{m}");
    assert_eq!(f.set_integer("allocator", 0), Status::Error);
    assert_eq!(f.set_integer("allocator", 2), Status::Ok);
    assert_eq!(f.set_integer("gravityModel", 2), Status::Ok);
}

#[test]
fn do_step_checks_time_step_size_and_stop_time() {
    let f = Fmu::new("step");
    assert_eq!(f.setup(0.0, Some(1000.0)), Status::Ok);
    assert_eq!(f.enter_init(), Status::Ok);
    assert_eq!(f.exit_init(), Status::Ok);
    assert_eq!(f.do_step(0.0, 360.0), Status::Ok);
    assert_eq!(f.do_step(361.0, 360.0), Status::Error);
    let m = f.sink.last().unwrap().message;
    assert!(
        m.contains("fmi2DoStep: expected currentCommunicationPoint = 360 but was 361"),
        "{m}"
    );
    assert_eq!(
        f.state(),
        State::StepComplete,
        "a rejected step leaves the instance usable"
    );
    // float noise is tolerated
    assert_eq!(f.do_step(360.0 + 1e-10, 100.0), Status::Ok);
    assert_eq!(f.do_step(460.0, 0.0), Status::Error);
    assert!(
        f.sink
            .last()
            .unwrap()
            .message
            .contains("communicationStepSize > 0")
    );
    assert_eq!(f.do_step(460.0, -1.0), Status::Error);
    assert_eq!(f.do_step(460.0, f64::NAN), Status::Error);
    assert_eq!(f.do_step(f64::INFINITY, 1.0), Status::Error);
    // past stopTime
    assert_eq!(f.do_step(460.0, 600.0), Status::Error);
    assert!(f.sink.last().unwrap().message.contains("stopTime = 1000"));
    // landing exactly on stopTime (with noise) works
    assert_eq!(f.do_step(460.0, 540.0 + 1e-10), Status::Ok);
    assert_eq!(f.get_real("time"), 1000.0);
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(f.c, StatusKind::LastSuccessfulTime as c_int, &mut t) },
        Status::Ok
    );
    assert_eq!(t, 1000.0);
    let mut term = 7;
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(f.c, StatusKind::Terminated as c_int, &mut term) },
        Status::Ok
    );
    assert_eq!(term, 0);
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 99, &mut t) }, Status::Error);
    assert_eq!(f.terminate(), Status::Ok);
    assert_eq!(f.terminate(), Status::Error, "terminate twice");
}

#[test]
fn do_step_rejects_a_step_whose_end_is_not_finite() {
    // tc and h are finite, their sum overflows to +inf.
    let big = f64::MAX / 2.0 * 1.5;
    let f = Fmu::new("overflow");
    assert_eq!(f.setup(big, None), Status::Ok);
    assert_eq!(f.enter_init(), Status::Ok);
    let s = f.exit_init();
    assert!(
        s == Status::Ok || s == Status::Warning,
        "{:?}",
        f.sink.messages()
    );
    let before = f.all_reals();
    assert_eq!(f.do_step(big, big), Status::Error);
    let r = f.sink.last().unwrap();
    assert_eq!(r.status, Status::Error as c_int);
    assert_eq!(
        r.message,
        "fmi2DoStep: expected a finite currentCommunicationPoint + communicationStepSize but was inf"
    );
    assert_eq!(
        f.state(),
        State::StepComplete,
        "a rejected step leaves the instance usable"
    );
    assert_eq!(
        f.all_reals(),
        before,
        "a rejected step leaves the outputs unchanged"
    );
    assert_eq!(f.get_real("time"), big);
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(f.c, StatusKind::LastSuccessfulTime as c_int, &mut t) },
        Status::Ok
    );
    assert_eq!(t, big);
    // The instance still steps normally afterwards.
    let s = f.do_step(big, 1.0e292);
    assert!(
        s == Status::Ok || s == Status::Warning,
        "{:?}",
        f.sink.messages()
    );
}

#[test]
fn invalid_parameters_fail_exit_initialization_naming_the_variable() {
    for (name, value, needle) in [
        ("concentratorRadius", -1.0, "concentratorRadius"),
        ("antennaRadius", 0.0, "antennaRadius"),
        ("phi", 2.0, "phi"),
        ("tensionMin", 300.0, "tensionMin"),
        ("tensionMax", 100.0, "tensionMax"),
        ("concentratorInertia[2]", -5.0, "concentratorInertia[2]"),
        ("pvInertia[1]", 0.0, "pvInertia[1]"),
        ("pvMass", -1.0, "pvMass"),
        ("orbitRate", 0.0, "orbitRate"),
    ] {
        let f = Fmu::new("bad");
        f.setup(0.0, None);
        f.enter_init();
        assert_eq!(f.set_real(name, value), Status::Ok);
        // in initialization mode the outputs cannot be computed either
        let (s, _) = f.get_reals(&[vr("cable[1].tension")]);
        assert_eq!(s, Status::Error);
        assert_eq!(f.state(), State::InitializationMode);
        assert_eq!(f.exit_init(), Status::Error);
        let m = f.sink.last().unwrap().message;
        assert!(
            m.starts_with("fmi2ExitInitializationMode") && m.contains(needle),
            "{name}: {m}"
        );
        assert_eq!(f.state(), State::Error);
        // from the error state Reset leads back
        assert_eq!(f.reset(), Status::Ok);
        assert_eq!(f.state(), State::Instantiated);
    }
}

#[test]
fn values_set_in_initialization_mode_are_visible_there() {
    let f = Fmu::new("init");
    f.setup(0.0, None);
    f.enter_init();
    let l0 = f.get_real("cable[1].length");
    assert_eq!(f.set_real("concentratorRadius", 1400.0), Status::Ok);
    let l1 = f.get_real("cable[1].length");
    assert_ne!(l0, l1);
    let w0 = f.get_real("wrench.force[1]");
    assert_eq!(f.set_real("externalForce[1]", 10.0), Status::Ok);
    let w1 = f.get_real("wrench.force[1]");
    assert!(
        (w1 - (w0 - 10.0)).abs() < 1e-6,
        "W = [F;T] - W_ext: {w0} -> {w1}"
    );
    assert_eq!(f.exit_init(), Status::Ok);
    assert_eq!(f.get_real("cable[1].length"), l1);
}

#[test]
fn tunable_parameters_take_effect_at_the_next_communication_point() {
    let tensions = |f: &Fmu| -> Vec<f64> {
        (1..=8)
            .map(|j| f.get_real(&format!("cable[{j}].tension")))
            .collect()
    };
    let f = Fmu::initialized("tune");
    let reference = Fmu::initialized("reference");
    // an instance that had F* = 300 N from the start
    let high = Fmu::new("high");
    high.setup(0.0, None);
    high.enter_init();
    assert_eq!(high.set_real("tensionTarget", 300.0), Status::Ok);
    assert_eq!(high.exit_init(), Status::Ok);
    for g in [&f, &reference, &high] {
        assert_eq!(g.do_step(0.0, 360.0), Status::Ok);
    }
    let before = tensions(&f);
    assert_eq!(before, tensions(&reference));
    assert_ne!(before, tensions(&high));
    assert_eq!(f.set_real("tensionTarget", 300.0), Status::Ok);
    // not yet effective
    assert_eq!(tensions(&f), before);
    for g in [&f, &reference, &high] {
        assert_eq!(g.do_step(360.0, 360.0), Status::Ok);
    }
    // effective at the next communication point: equal to the instance that had it all along
    assert_eq!(tensions(&f), tensions(&high));
    assert_ne!(tensions(&f), tensions(&reference));
    // inconsistent bounds: rejected at the step, naming the variables, instance unchanged
    assert_eq!(f.set_real("tensionMax", 100.0), Status::Ok);
    let t = f.get_real("time");
    assert_eq!(f.do_step(t, 360.0), Status::Error);
    let m = f.sink.last().unwrap().message;
    assert!(m.contains("tensionMax"), "{m}");
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.get_real("time"), t);
    assert_eq!(f.set_real("tensionMax", 1000.0), Status::Ok);
    assert_eq!(f.do_step(t, 360.0), Status::Ok);
    // non-finite tunables are rejected at once
    assert_eq!(f.set_real("delta1", f64::NAN), Status::Error);
    assert!(f.sink.last().unwrap().message.contains("delta1"));
}

#[test]
fn huge_external_wrench_is_infeasible_with_the_chosen_status() {
    // conditionStatus = 1 (default): fmi2OK, the outputs say it, the message only with logging on
    let quiet = Fmu::initialized("infeasible-quiet");
    assert_eq!(quiet.set_real("externalForce[1]", 1e9), Status::Ok);
    assert_eq!(quiet.do_step(0.0, 360.0), Status::Ok);
    assert!(!quiet.get_boolean("tensionFeasible"));
    assert!(quiet.get_real("tensionResidual") > 0.0);
    assert!(
        quiet.sink.messages().is_empty(),
        "{:?}",
        quiet.sink.messages()
    );
    let logged = Fmu::try_new("infeasible-logged", true).unwrap();
    logged.setup(0.0, None);
    logged.enter_init();
    assert_eq!(logged.exit_init(), Status::Ok);
    assert_eq!(logged.set_real("externalForce[1]", 1e9), Status::Ok);
    assert_eq!(logged.do_step(0.0, 360.0), Status::Ok);
    let r = logged
        .sink
        .records()
        .into_iter()
        .find(|r| r.category == "logConditions")
        .expect("a logConditions message");
    assert_eq!(r.status, Status::Ok as c_int);
    assert!(
        r.message.contains("infeasible at t = 360 s"),
        "{}",
        r.message
    );
    // conditionStatus = 2: fmi2Warning with its message
    let f = Fmu::new("infeasible");
    f.setup(0.0, None);
    f.enter_init();
    assert_eq!(f.set_integer("conditionStatus", 2), Status::Ok);
    assert_eq!(f.exit_init(), Status::Ok);
    assert_eq!(f.set_real("externalForce[1]", 1e9), Status::Ok);
    assert_eq!(f.do_step(0.0, 360.0), Status::Warning);
    let r = f.sink.last().unwrap();
    assert_eq!(r.status, Status::Warning as c_int);
    assert!(r.message.contains("infeasible"), "{}", r.message);
    assert!(!f.get_boolean("tensionFeasible"));
    assert!(f.get_real("tensionResidual") > 0.0);
    let tensions: Vec<f64> = (1..=8)
        .map(|j| f.get_real(&format!("cable[{j}].tension")))
        .collect();
    assert!(
        tensions
            .iter()
            .all(|x| x.is_finite() && *x >= 1.0 - 1e-9 && *x <= 1000.0 + 1e-9)
    );
    // back to feasible
    assert_eq!(f.set_real("externalForce[1]", 0.0), Status::Ok);
    assert_eq!(f.do_step(360.0, 360.0), Status::Ok);
    assert!(f.get_boolean("tensionFeasible"));

    let g = Fmu::new("strict");
    g.setup(0.0, None);
    g.enter_init();
    assert_eq!(g.set_integer("conditionStatus", 3), Status::Ok);
    assert_eq!(g.exit_init(), Status::Ok);
    assert_eq!(g.set_real("externalTorque[2]", 1e12), Status::Ok);
    assert_eq!(g.do_step(0.0, 360.0), Status::Error);
    assert!(
        g.sink
            .last()
            .unwrap()
            .message
            .contains("conditionStatus = error")
    );
    // an unknown choice is refused where it is set, naming the variable
    let h = Fmu::new("bad-choice");
    h.setup(0.0, None);
    h.enter_init();
    assert_eq!(h.set_integer("conditionStatus", 4), Status::Error);
    assert!(h.sink.last().unwrap().message.contains("conditionStatus"));
    assert_eq!(h.exit_init(), Status::Ok);
    assert_eq!(g.state(), State::Error);
}

#[test]
fn reset_reruns_identically() {
    let f = Fmu::initialized("reset");
    let first = run(&f, 24);
    assert_eq!(f.reset(), Status::Ok);
    assert_eq!(f.state(), State::Instantiated);
    assert_eq!(f.setup(0.0, None), Status::Ok);
    assert_eq!(f.enter_init(), Status::Ok);
    assert_eq!(f.exit_init(), Status::Ok);
    let second = run(&f, 24);
    assert_eq!(first, second);
}

#[test]
fn start_values_after_instantiate_equal_the_xml_start_values() {
    let xml = render();
    let f = Fmu::new("start");
    f.setup(0.0, None);
    f.enter_init(); // GetXXX is legal from initialization mode on
    let mut checked = 0;
    for v in omega_cable::fmi::cable::variables().iter() {
        // find `name="<name>"` ... `start="<x>"` in the XML text
        let at = xml.find(&format!("name=\"{}\"", v.name)).unwrap();
        let close = xml[at..].find("</ScalarVariable>").unwrap();
        let block = &xml[at..at + close];
        let Some(s) = block.find("start=\"") else {
            continue;
        };
        let text = &block[s + 7..];
        let text = &text[..text.find('"').unwrap()];
        let r = v.vr;
        unsafe {
            match v.var_type {
                omega_cable::fmi::variables::VarType::Real => {
                    let mut x = 0.0;
                    assert_eq!(fmi2GetReal(f.c, &r, 1, &mut x), Status::Ok);
                    assert_eq!(x, text.parse::<f64>().unwrap(), "{}", v.name);
                }
                omega_cable::fmi::variables::VarType::Integer => {
                    let mut x = 0;
                    assert_eq!(fmi2GetInteger(f.c, &r, 1, &mut x), Status::Ok);
                    assert_eq!(x, text.parse::<i32>().unwrap(), "{}", v.name);
                }
                omega_cable::fmi::variables::VarType::Boolean => {
                    let mut x = 0;
                    assert_eq!(fmi2GetBoolean(f.c, &r, 1, &mut x), Status::Ok);
                    assert_eq!(x != 0, text == "true", "{}", v.name);
                }
            }
        }
        checked += 1;
    }
    // every parameter component and every input has a start value
    let parameters: usize = omega_cable::model::PARAMETERS.iter().map(|s| s.len()).sum();
    assert_eq!(checked, parameters + omega_cable::model::INPUT_COUNT);
    // SPEC §9 defaults, independently
    assert!((f.get_real("phi").to_degrees() - 50.0).abs() < 1e-12);
    assert!((f.get_real("obliquity").to_degrees() - (23.0 + 26.0 / 60.0)).abs() < 1e-12);
    assert_eq!(f.get_real("concentratorMass"), 3.53e6);
    assert_eq!(f.get_real("tensionTarget"), 200.0);
    assert_eq!(f.get_real("cableTemperature[5]"), 293.15);
    assert_eq!(f.get_real("referenceTemperature"), 293.15);
}

#[test]
fn a_panic_inside_a_call_becomes_fmi2fatal_and_the_process_lives() {
    let f = Fmu::initialized("panic");
    assert!(unsafe { testing::arm_panic_in_next_step::<omega_cable::fmi::cable::CableFmu>(f.c) });
    assert_eq!(f.do_step(0.0, 360.0), Status::Fatal);
    let r = f.sink.last().unwrap();
    assert_eq!(r.status, Status::Fatal as c_int);
    assert!(r.message.contains("panic"), "{}", r.message);
    assert_eq!(f.state(), State::Fatal);
    assert_eq!(
        f.reset(),
        Status::Error,
        "nothing but FreeInstance after fatal"
    );
    // other instances are unaffected
    let g = Fmu::initialized("other");
    assert_eq!(g.do_step(0.0, 360.0), Status::Ok);
}

#[test]
fn status_queries() {
    let f = Fmu::initialized("status");
    let mut s = 0;
    assert_eq!(
        unsafe { fmi2GetStatus(f.c, StatusKind::DoStepStatus as c_int, &mut s) },
        Status::Discard
    );
    assert!(f.sink.last().unwrap().message.contains("fmi2DoStepStatus"));
    assert_eq!(
        unsafe { fmi2GetStatus(f.c, StatusKind::DoStepStatus as c_int, std::ptr::null_mut()) },
        Status::Error
    );
    assert_eq!(
        f.state(),
        State::StepComplete,
        "Discard from a status query changes nothing"
    );
    assert_eq!(f.do_step(0.0, 360.0), Status::Ok);
}

#[test]
fn instances_are_bounded_in_size() {
    let size = testing::instance_size::<omega_cable::fmi::cable::CableFmu>();
    assert!(size < 16 * 1024, "instance size {size} bytes");
}

#[test]
fn variable_step_sizes_give_the_same_outputs_at_common_points() {
    // outputs at a communication point are the model at that time: independent of the path,
    // except the running criteria, which use the samples actually taken
    let names: Vec<String> = (1..=8)
        .flat_map(|j| [format!("cable[{j}].tension"), format!("cable[{j}].length")])
        .chain(["concentrator.alpha", "pv.gammaRate", "wrench.torque[2]"].map(String::from))
        .collect();
    let read = |f: &Fmu| -> Vec<f64> { names.iter().map(|n| f.get_real(n)).collect() };
    let fixed = Fmu::initialized("fixed");
    let varied = Fmu::initialized("varied");
    let mut t = 0.0;
    for k in 0..20 {
        assert_eq!(fixed.do_step(t, 720.0), Status::Ok);
        // 720 s as 180 + 540 or 600 + 120 (exact in binary floating point)
        let first = if k % 2 == 0 { 180.0 } else { 600.0 };
        assert_eq!(varied.do_step(t, first), Status::Ok);
        assert_eq!(varied.do_step(t + first, 720.0 - first), Status::Ok);
        t += 720.0;
        assert_eq!(read(&fixed), read(&varied), "at t = {t}");
    }
    // the running maximum step sees the finer sampling: never larger than with coarse steps
    assert!(varied.get_real("maxTensionStep") <= fixed.get_real("maxTensionStep"));
    assert!(fixed.get_real("maxTensionStep") > 0.0);
}

#[test]
fn extreme_finite_inputs_give_a_proper_status_and_finite_outputs() {
    for x in [1e300, -f64::MAX, 1e-300] {
        let f = Fmu::initialized("extreme");
        assert_eq!(f.set_real("externalTorque[3]", x), Status::Ok);
        let s = f.do_step(0.0, 360.0);
        // conditionStatus = 1 (default): infeasibility is in the outputs, the status is OK
        assert_eq!(s, Status::Ok, "{x}: {:?}", f.sink.messages());
        for j in 1..=8 {
            let t = f.get_real(&format!("cable[{j}].tension"));
            assert!(
                t.is_finite() && (1.0 - 1e-9..=1000.0 + 1e-9).contains(&t),
                "{x}: F{j} = {t}"
            );
        }
        let r = f.get_real("tensionResidual");
        assert!(r.is_finite(), "{x}: residual {r}");
        assert_eq!(f.get_boolean("tensionFeasible"), x.abs() < 1.0, "{x}");
        if x.abs() >= 1.0 {
            assert!(r >= x.abs().min(f64::MAX) * 0.5, "{x}: residual {r}");
        }
        // the instance stays usable
        assert_eq!(f.set_real("externalTorque[3]", 0.0), Status::Ok);
        assert_eq!(f.do_step(360.0, 360.0), Status::Ok);
    }
}

#[test]
fn a_non_zero_start_time_is_honoured() {
    let f = Fmu::new("late");
    assert_eq!(f.setup(3600.0, Some(7200.0)), Status::Ok);
    f.enter_init();
    assert_eq!(f.get_real("time"), 3600.0);
    assert_eq!(f.exit_init(), Status::Ok);
    assert_eq!(f.do_step(0.0, 360.0), Status::Error);
    assert!(
        f.sink
            .last()
            .unwrap()
            .message
            .contains("expected currentCommunicationPoint = 3600 but was 0")
    );
    assert_eq!(f.do_step(3600.0, 360.0), Status::Ok);
    let early = Fmu::initialized("early");
    assert_eq!(early.do_step(0.0, 3960.0), Status::Ok);
    assert_eq!(
        f.get_real("cable[2].length"),
        early.get_real("cable[2].length")
    );
    assert_eq!(
        f.get_real("concentrator.gamma"),
        early.get_real("concentrator.gamma")
    );
}

#[test]
fn integer_parameters_select_allocator_and_gravity_model() {
    let with = |allocator: c_int, gravity: c_int| {
        let f = Fmu::new("ints");
        f.setup(0.0, None);
        f.enter_init();
        assert_eq!(f.set_integer("allocator", allocator), Status::Ok);
        assert_eq!(f.set_integer("gravityModel", gravity), Status::Ok);
        assert_eq!(f.exit_init(), Status::Ok, "{:?}", f.sink.messages());
        assert_eq!(f.do_step(0.0, 3600.0), Status::Ok);
        let tensions: Vec<f64> = (1..=8)
            .map(|j| f.get_real(&format!("cable[{j}].tension")))
            .collect();
        let torque = f.get_real("wrench.torque[2]").abs()
            + f.get_real("wrench.torque[1]").abs()
            + f.get_real("wrench.torque[3]").abs();
        (tensions, torque)
    };
    let (exact, w_uniform) = with(1, 1);
    let (clarabel, _) = with(2, 1);
    for (a, b) in exact.iter().zip(&clarabel) {
        assert!(
            (a - b).abs() < 1e-4,
            "exact {a} vs clarabel {b} (SPEC §8: 1e-4 N)"
        );
    }
    let (_, w_gradient) = with(1, 2);
    assert!(w_uniform < 1e-3, "uniform gravity: W = 0");
    assert!(
        w_gradient > 1e-3,
        "gravity gradient torque appears: {w_gradient}"
    );
}
