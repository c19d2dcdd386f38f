//! Fuzz the Model Exchange entry points and `fmi2GetDirectionalDerivative` through the C ABI.
//!
//! The input is a program: byte pairs (opcode, argument) drive one Model Exchange instance
//! through arbitrary call sequences — set time (forward, backward, non-finite), set inputs
//! (any value), complete steps, enter event / continuous-time mode, event iterations,
//! tunable parameters, state vectors of wrong sizes, directional derivatives with arbitrary
//! value references and seeds, FMU state get/set, terminate/reset. Every call must return a
//! valid `fmi2Status`; outputs and derivatives that are returned with fmi2OK/fmi2Warning must
//! be finite; nothing may crash.
#![no_main]

use std::ffi::{CString, c_char, c_int, c_void};

use libfuzzer_sys::fuzz_target;
use omega_cable::fmi::abi::*;
use omega_cable::fmi::cable::guid;

unsafe extern "C" fn quiet_logger(
    _env: *mut c_void,
    _name: *const c_char,
    _status: c_int,
    _category: *const c_char,
    _message: *const c_char,
) {
}

fn value(arg: u8) -> f64 {
    match arg % 8 {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => -1e300,
        3 => 0.0,
        _ => (f64::from(arg) - 128.0) * 0.01,
    }
}

fuzz_target!(|data: &[u8]| {
    let cb = CallbackFunctions {
        logger: Some(quiet_logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let g = CString::new(guid()).unwrap_or_default();
    // SAFETY: valid NUL-terminated strings and callbacks for the duration of the call.
    let c = unsafe {
        fmi2Instantiate(
            c"fuzz-me".as_ptr(),
            FmuType::ModelExchange as c_int,
            g.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    let vars = omega_cable::fmi::cable::variables();
    let vrs: Vec<u32> = vars.iter().map(|v| v.vr).collect();
    let mut time = 0.0;
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    // SAFETY: `c` is live; every buffer is valid for the length passed; the state is freed.
    unsafe {
        let _ = fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        let _ = fmi2EnterInitializationMode(c);
        let _ = fmi2ExitInitializationMode(c);
        for op in data.chunks(2) {
            let (code, arg) = (op[0], op.get(1).copied().unwrap_or(0));
            let st = match code % 14 {
                0 => {
                    time = match arg % 4 {
                        0 => time + f64::from(arg) * 10.0,
                        1 => time - 1.0,
                        2 => value(arg),
                        _ => time,
                    };
                    fmi2SetTime(c, time)
                }
                1 => {
                    let k = vrs[usize::from(arg) % vrs.len()];
                    fmi2SetReal(c, &k, 1, &value(arg.wrapping_mul(7)))
                }
                2 => fmi2CompletedIntegratorStep(c, 1, &mut 0, &mut 0),
                3 => fmi2EnterEventMode(c),
                4 => {
                    let mut info = [0u64; 4];
                    fmi2NewDiscreteStates(c, info.as_mut_ptr().cast())
                }
                5 => fmi2EnterContinuousTimeMode(c),
                6 => {
                    let mut x = [0.0; 4];
                    let n = usize::from(arg % 3);
                    match arg % 4 {
                        0 => fmi2GetContinuousStates(c, x.as_mut_ptr(), n),
                        1 => fmi2GetEventIndicators(c, x.as_mut_ptr(), n),
                        2 => fmi2GetDerivatives(c, x.as_mut_ptr(), n),
                        _ => fmi2SetContinuousStates(c, x.as_ptr(), n),
                    }
                }
                7 | 8 => {
                    let unknowns: Vec<u32> = (0..=usize::from(arg % 5))
                        .map(|i| vrs[(usize::from(arg) * 31 + i * 7) % vrs.len()])
                        .collect();
                    let knowns: Vec<u32> = (0..=usize::from(arg % 3))
                        .map(|i| vrs[(usize::from(arg) * 13 + i * 11) % vrs.len()])
                        .collect();
                    let seed: Vec<f64> = knowns.iter().map(|k| value(*k as u8 ^ arg)).collect();
                    let mut out = vec![0.0; unknowns.len()];
                    let st = fmi2GetDirectionalDerivative(
                        c,
                        unknowns.as_ptr(),
                        unknowns.len(),
                        knowns.as_ptr(),
                        knowns.len(),
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    if st <= Status::Warning {
                        assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
                    }
                    st
                }
                9 => {
                    let mut out = vec![0.0; vrs.len()];
                    fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                }
                10 => {
                    if state.is_null() {
                        fmi2GetFMUstate(c, &mut state)
                    } else {
                        fmi2SetFMUstate(c, state)
                    }
                }
                11 => {
                    let k = vrs[usize::from(arg) % vrs.len()];
                    fmi2SetReal(c, &k, 1, &(150.0 + f64::from(arg)))
                }
                12 => fmi2Terminate(c),
                _ => {
                    if arg % 16 == 0 {
                        let st = fmi2Reset(c);
                        let _ = fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                        let _ = fmi2EnterInitializationMode(c);
                        let _ = fmi2ExitInitializationMode(c);
                        time = 0.0;
                        st
                    } else {
                        fmi2DoStep(c, time, 1.0, 1)
                    }
                }
            };
            // fmi2Fatal only comes from a caught panic: a bug
            assert!(st < Status::Fatal, "{st}");
        }
        if !state.is_null() {
            assert_eq!(fmi2FreeFMUstate(c, &mut state), Status::Ok);
        }
        fmi2FreeInstance(c);
    }
});
