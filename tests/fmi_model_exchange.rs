//! Model Exchange misuse through the C ABI (in process): calls in the wrong mode, state-vector
//! sizes, time going back or non-finite, discrete setters in continuous-time mode, the other
//! interface's functions; every message names the function and expected vs actual, and the
//! instance is unchanged. (The call table itself: tests/fmi_call_table.rs; the packaged FMU:
//! tests/fmu_model_exchange.rs.)

mod fmi_support;

use fmi_support::*;
use omega_cable::fmi::abi::*;

#[test]
fn model_exchange_misuse_names_function_and_expected_vs_actual() {
    let f = Fmu::initialized_me("me-misuse");
    let t = vr("cable[1].tension");
    let before = f.get_real("cable[1].tension");
    let last = |f: &Fmu| f.sink.last().map(|r| r.message).unwrap_or_default();
    unsafe {
        // event mode: no continuous-time functions
        assert_eq!(
            fmi2CompletedIntegratorStep(f.c, 1, &mut 0, &mut 0),
            Status::Error
        );
        assert!(last(&f).contains(
            "fmi2CompletedIntegratorStep: illegal call sequence: not allowed in state eventMode"
        ));
        let mut info = [0u64; 4];
        assert_eq!(
            fmi2NewDiscreteStates(f.c, info.as_mut_ptr().cast()),
            Status::Ok
        );
        assert_eq!(
            fmi2NewDiscreteStates(f.c, std::ptr::null_mut()),
            Status::Error
        );
        assert!(last(&f).contains("fmi2NewDiscreteStates: eventInfo is NULL"));
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), Status::Ok);
        let mut x = [0.0; 2];
        assert_eq!(
            fmi2GetContinuousStates(f.c, x.as_mut_ptr(), 2),
            Status::Error
        );
        assert!(last(&f).contains("fmi2GetContinuousStates: expected nx = 0 (no continuous states / event indicators) but was 2"));
        assert_eq!(
            fmi2GetEventIndicators(f.c, x.as_mut_ptr(), 1),
            Status::Error
        );
        assert!(last(&f).contains("fmi2GetEventIndicators: expected ni = 0"));
        assert_eq!(fmi2SetTime(f.c, f64::INFINITY), Status::Error);
        assert!(last(&f).contains("fmi2SetTime: expected a finite time but was inf"));
        assert_eq!(fmi2SetTime(f.c, -1.0), Status::Error);
        assert!(last(&f).contains("fmi2SetTime: expected a time after the last completed integrator step or event, t = 0, but was -1"));
        // discrete setters are not allowed in continuous-time mode, co-simulation never
        let choice = vr("conditionStatus");
        assert_eq!(fmi2SetInteger(f.c, &choice, 1, &2), Status::Error);
        assert!(last(&f).contains(
            "fmi2SetInteger: illegal call sequence: not allowed in state continuousTimeMode"
        ));
        assert_eq!(fmi2DoStep(f.c, 0.0, 1.0, 1), Status::Error);
        assert!(last(&f).contains("fmi2DoStep: illegal call: a co-simulation function, but the instance was instantiated for Model Exchange"));
        // tunable parameters only in event mode
        assert_eq!(f.set_real("tensionTarget", 150.0), Status::Error);
        assert!(last(&f).contains("tunable parameter tensionTarget"));
        let mut y = 0.0;
        assert_eq!(fmi2GetReal(f.c, &t, 1, &mut y), Status::Ok);
        assert_eq!(y, before, "nothing changed");
        assert_eq!(
            f.state(),
            omega_cable::fmi::state::State::ContinuousTimeMode
        );
    }
    // Model Exchange functions on a co-simulation instance
    let cs = Fmu::initialized("cs-misuse");
    unsafe {
        assert_eq!(fmi2SetTime(cs.c, 1.0), Status::Error);
    }
    assert!(last(&cs).contains("fmi2SetTime: illegal call: a Model Exchange function, but the instance was instantiated for co-simulation"));
}
