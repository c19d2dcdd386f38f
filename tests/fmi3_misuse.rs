//! FMI 3.0 bad input (issue 11 "Bad input"): NULL pointers, unknown value references, wrong
//! types, wrong `nValues`, non-finite or out-of-range values, refused instantiations — each
//! returns `fmi3Error` (or NULL) with a message naming function, variable and expected vs
//! actual, and leaves the instance unchanged (its serialized FMU state is byte-identical).

mod fmi3_support;

use fmi3_support::*;
use omega_cable::fmi::abi::fmi3;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::fmi3::model_description::token_of;
use omega_cable::fmi::fmi3::state::State;
use omega_cable::fmi::tables::Fmu;

fn vr(name: &str) -> (u32, usize) {
    let v = CableFmu::table3().by_name(name).unwrap();
    (v.vr, v.len())
}

/// Run `bad` on a Step Mode instance: fmi3Error, the message contains every `needle`, and
/// the instance is unchanged.
fn rejected(what: &str, needles: &[&str], bad: impl Fn(&Fmu3) -> i32) {
    let f = Fmu3::initialized("misuse");
    let (s, _, _) = f.do_step(0.0, 360.0);
    assert_eq!(s, 0);
    let before = f.snapshot();
    f.sink.clear();
    assert_eq!(bad(&f), 3, "{what}: expected fmi3Error");
    let msg = f.last_message();
    for n in needles {
        assert!(msg.contains(n), "{what}: message {msg:?} lacks {n:?}");
    }
    assert_eq!(f.state(), State::StepMode, "{what}: state changed");
    assert_eq!(f.snapshot(), before, "{what}: instance changed");
}

#[test]
fn wrong_n_values_unknown_vrs_wrong_types_and_nulls_are_rejected() {
    let (force, _) = vr("externalForce");
    let (tension, _) = vr("cable.tension");
    let (feasible, _) = vr("tensionFeasible");
    rejected(
        "nValues too small for an array",
        &["fmi3GetFloat64", "expected nValues = 8", "but was 7"],
        |f| f.get_f64(&[tension], 7).0,
    );
    rejected(
        "nValues too large",
        &["fmi3SetFloat64", "expected nValues = 3", "but was 4"],
        |f| f.set_f64(&[force], &[1.0, 2.0, 3.0, 4.0]),
    );
    rejected(
        "unknown value reference",
        &["fmi3GetFloat64", "unknown value reference 99999"],
        |f| f.get_f64(&[99999], 1).0,
    );
    rejected(
        "Boolean through Float64",
        &[
            "tensionFeasible",
            "is of type Boolean but was accessed as Float64",
        ],
        |f| f.get_f64(&[feasible], 1).0,
    );
    rejected(
        "Float64 through Int32",
        &["fmi3GetInt32", "cable.tension", "Float64", "Int32"],
        |f| {
            let mut out = [0i32; 8];
            // SAFETY: arrays of the given lengths.
            unsafe { fmi3::fmi3GetInt32(f.c, &tension, 1, out.as_mut_ptr(), 8) as i32 }
        },
    );
    rejected(
        "a type without variables",
        &["fmi3SetUInt16", "externalForce", "UInt16"],
        |f| {
            let v = [0u16; 3];
            // SAFETY: arrays of the given lengths.
            unsafe { fmi3::fmi3SetUInt16(f.c, &force, 1, v.as_ptr(), 3) as i32 }
        },
    );
    rejected("NULL values", &["fmi3GetFloat64", "values is NULL"], |f| {
        // SAFETY: NULL with a nonzero length must be refused.
        unsafe { fmi3::fmi3GetFloat64(f.c, &tension, 1, std::ptr::null_mut(), 8) as i32 }
    });
    rejected(
        "NULL value references",
        &["fmi3SetFloat64", "valueReferences is NULL"],
        |f| {
            let x = [0.0; 3];
            // SAFETY: NULL with a nonzero length must be refused.
            unsafe { fmi3::fmi3SetFloat64(f.c, std::ptr::null(), 1, x.as_ptr(), 3) as i32 }
        },
    );
    rejected(
        "output set",
        &["cable.tension", "is an output and cannot be set"],
        |f| f.set_f64(&[tension], &[1.0; 8]),
    );
    rejected(
        "NULL out pointer of fmi3DoStep",
        &["fmi3DoStep", "earlyReturn is NULL"],
        |f| {
            let (mut a, mut b, mut last) = (0u8, 0u8, 0.0);
            // SAFETY: the NULL out pointer must be refused before any write through it.
            unsafe {
                fmi3::fmi3DoStep(
                    f.c,
                    360.0,
                    360.0,
                    1,
                    &mut a,
                    &mut b,
                    std::ptr::null_mut(),
                    &mut last,
                ) as i32
            }
        },
    );
    rejected(
        "wrong communication point",
        &[
            "fmi3DoStep",
            "expected currentCommunicationPoint = 360 but was 0",
        ],
        |f| f.do_step(0.0, 360.0).0,
    );
    rejected(
        "NULL FMU state",
        &["fmi3SetFMUState", "FMUState is NULL"],
        |f| {
            // SAFETY: NULL must be refused.
            unsafe { fmi3::fmi3SetFMUState(f.c, std::ptr::null_mut()) as i32 }
        },
    );
    rejected(
        "corrupted serialized state",
        &["fmi3DeserializeFMUState", "corrupted"],
        |f| {
            let mut bytes = f.snapshot();
            let last = bytes.len() - 1;
            bytes[last] ^= 0xff;
            let mut st = std::ptr::null_mut();
            // SAFETY: a buffer of bytes.len() bytes, a valid out pointer.
            unsafe {
                fmi3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), bytes.len(), &mut st) as i32
            }
        },
    );
}

#[test]
fn non_finite_and_out_of_range_values_name_the_element() {
    let (force, _) = vr("externalForce");
    let (temperature, _) = vr("cableTemperature");
    let (target, _) = vr("tensionTarget");
    rejected(
        "NaN input element",
        &[
            "externalForce",
            "element 2 of externalForce",
            "must be finite but was NaN",
        ],
        |f| f.set_f64(&[force], &[0.0, f64::NAN, 0.0]),
    );
    rejected(
        "infinite tunable",
        &["tensionTarget", "must be finite but was inf"],
        |f| f.set_f64(&[target], &[f64::INFINITY]),
    );
    let mut temps = [293.15; 8];
    temps[5] = -1.0;
    rejected(
        "temperature out of range",
        &["cableTemperature", "element 6", "min/max", "-1"],
        |f| f.set_f64(&[temperature], &temps),
    );
    // a rejected multi-variable set stores nothing (the valid first variable neither)
    rejected("partly bad set", &["externalTorque"], |f| {
        let (torque, _) = vr("externalTorque");
        f.set_f64(&[force, torque], &[1.0, 2.0, 3.0, 0.0, f64::NAN, 0.0])
    });
}

#[test]
fn refused_instantiations_return_null_with_a_message() {
    let token = token_of::<CableFmu>();
    for (name, tok, event, nreq, needle) in [
        ("", token, 0u8, 0usize, "non-empty instanceName"),
        ("   ", token, 0, 0, "non-empty instanceName"),
        (
            "x",
            "{00000000-0000-0000-0000-000000000000}",
            0,
            0,
            "expected instantiationToken",
        ),
        ("x", token, 1, 0, "expected eventModeUsed = false"),
        (
            "x",
            token,
            0,
            1,
            "expected nRequiredIntermediateVariables = 0",
        ),
    ] {
        let f = instantiate_with(name, tok, event, nreq);
        assert!(f.c.is_null(), "{needle}");
        let m = f.last_message();
        assert!(
            m.starts_with("fmi3InstantiateCoSimulation: ") && m.contains(needle),
            "{m:?}"
        );
    }
    // Model Exchange / Scheduled Execution: NULL with a message
    let sink = fmi_importer::LogSink::new(false);
    let name = c"me";
    // SAFETY: valid strings and sink.
    let c = unsafe {
        fmi3::fmi3InstantiateModelExchange(
            name.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
            sink.env_ptr(),
            Some(fmi_importer::logger3),
        )
    };
    assert!(c.is_null());
    assert!(
        sink.contains("Model Exchange is not supported"),
        "{:?}",
        sink.messages()
    );
    // SAFETY: valid strings and sink.
    let c = unsafe {
        fmi3::fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
            sink.env_ptr(),
            Some(fmi_importer::logger3),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        )
    };
    assert!(c.is_null());
    assert!(sink.contains("Scheduled Execution is not supported"));
}

#[test]
fn failed_work_moves_to_terminated() {
    // invalid parameter at fmi3ExitInitializationMode: error, state Terminated (FMI 3.0 §2.3)
    let f = Fmu3::new("bad-parameter");
    assert_eq!(f.enter_init(), 0);
    let (r1, _) = vr("concentratorRadius");
    assert_eq!(
        f.set_f64(&[r1], &[-5.0]),
        0,
        "ranges are checked with the whole set"
    );
    assert_eq!(f.exit_init(), 3);
    assert!(
        f.last_message().contains("concentratorRadius"),
        "{:?}",
        f.messages()
    );
    assert_eq!(f.state(), State::Terminated);
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi3::fmi3Reset(f.c) } as i32, 0);
    assert_eq!(f.state(), State::Instantiated);
}

#[test]
fn do_step_reports_no_event_no_early_return_and_the_time() {
    let f = Fmu3::initialized("step");
    let (s, flags, last) = f.do_step(0.0, 360.0);
    assert_eq!((s, flags, last), (0, [0, 0, 0], 360.0));
    // rejected step: lastSuccessfulTime is the unchanged time
    let (s, flags, last) = f.do_step(0.0, 360.0);
    assert_eq!((s, flags, last), (3, [0, 0, 0], 360.0));
}

#[test]
fn enumerations_are_accessed_as_int64_and_checked_against_their_items() {
    let f = Fmu3::new("enum");
    let (allocator, _) = vr("allocator");
    let mut out = [0i64; 1];
    // SAFETY: arrays of the given lengths.
    unsafe {
        assert_eq!(
            fmi3::fmi3GetInt64(f.c, &allocator, 1, out.as_mut_ptr(), 1) as i32,
            0
        );
        assert_eq!(out, [1], "start value: exact");
        assert_eq!(fmi3::fmi3SetInt64(f.c, &allocator, 1, &2, 1) as i32, 0);
        assert_eq!(
            fmi3::fmi3GetInt64(f.c, &allocator, 1, out.as_mut_ptr(), 1) as i32,
            0
        );
        assert_eq!(out, [2]);
        let before = f.snapshot();
        assert_eq!(fmi3::fmi3SetInt64(f.c, &allocator, 1, &99, 1) as i32, 3);
        assert!(
            f.last_message().contains("allocator: expected one of"),
            "{:?}",
            f.messages()
        );
        assert_eq!(
            fmi3::fmi3SetInt64(f.c, &allocator, 1, &(1i64 << 40), 1) as i32,
            3
        );
        let mut i = 0i32;
        assert_eq!(fmi3::fmi3GetInt32(f.c, &allocator, 1, &mut i, 1) as i32, 3);
        assert!(
            f.last_message()
                .contains("is of type Enumeration but was accessed as Int32")
        );
        assert_eq!(f.snapshot(), before);
    }
}
