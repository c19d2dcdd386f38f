//! FMI 3.0 logging follows `loggingOn` and the categories (FMI 3.0.3 §2.2.4 "Status Returned
//! by Functions and Logging Mechanism"): with logging off (`loggingOn = false` at
//! instantiation, or `fmi3SetDebugLogging(false, 0, NULL)`) the FMU calls `logMessage` only
//! for `fmi3Error`/`fmi3Fatal` (and refused instantiations); with logging on, the debug
//! categories reach the importer; `fmi3SetDebugLogging` with categories switches exactly those.

mod fmi3_support;

use std::ffi::CString;

use fmi3_support::*;
use omega_cable::fmi::abi::fmi3;
use omega_cable::fmi::cable::CableFmu;
use omega_cable::fmi::fmi3::model_description::token_of;
use omega_cable::fmi::tables::Fmu;

/// fmi3Status values as the callback receives them.
const OK: i32 = 0;
const WARNING: i32 = 1;
const ERROR: i32 = 3;
const FATAL: i32 = 4;

fn vr(name: &str) -> u32 {
    CableFmu::table3().by_name(name).unwrap().vr
}

/// `conditionStatus = 2`: infeasible points return fmi3Warning.
fn warn_on_conditions(f: &Fmu3) {
    let vr = vr("conditionStatus");
    // SAFETY: live instance, one value.
    let s = unsafe { fmi3::fmi3SetInt64(f.c, &vr, 1, &2, 1) } as i32;
    assert_eq!(s, OK, "{:?}", f.sink.records());
}

/// Initialize, then step a quarter day under a large external force (infeasible points: with
/// `conditionStatus = 2`, fmi3Warning), reading outputs after each step; the statuses returned.
fn run(f: &Fmu3) -> Vec<i32> {
    warn_on_conditions(f);
    let mut statuses = vec![f.enter_init()];
    statuses.push(f.set_f64(&[vr("externalForce")], &[400.0, -300.0, 250.0]));
    statuses.push(f.exit_init());
    let tension = vr("cable.tension");
    for k in 0..60 {
        let (s, _, _) = f.do_step(f64::from(k) * 360.0, 360.0);
        statuses.push(s);
        statuses.push(f.get_f64(&[tension], 8).0);
    }
    statuses
}

fn set_debug_logging(f: &Fmu3, on: bool, categories: &[&str]) -> i32 {
    let names: Vec<CString> = categories
        .iter()
        .map(|c| CString::new(*c).unwrap())
        .collect();
    let ptrs: Vec<*const std::ffi::c_char> = names.iter().map(|c| c.as_ptr()).collect();
    // SAFETY: live instance, `ptrs.len()` valid strings.
    unsafe { fmi3::fmi3SetDebugLogging(f.c, u8::from(on), ptrs.len(), ptrs.as_ptr()) as i32 }
}

/// Statuses of the messages received.
fn message_statuses(f: &Fmu3) -> Vec<i32> {
    f.sink.records().iter().map(|r| r.status).collect()
}

#[test]
fn logging_off_at_instantiation_delivers_only_errors() {
    let f = instantiate_logging("quiet", token_of::<CableFmu>(), 0, 0, false);
    assert!(!f.c.is_null());
    let statuses = run(&f);
    assert!(
        statuses.iter().all(|&s| s == OK || s == WARNING),
        "{statuses:?}"
    );
    assert!(
        statuses.contains(&WARNING),
        "the run meets infeasible points: {statuses:?}"
    );
    assert!(
        f.sink.records().is_empty(),
        "loggingOn = false: no logMessage for OK or warning statuses (returned {statuses:?}), got {:?}",
        f.sink.records()
    );
    // an error is still reported (FMI 3.0.3 §2.2.4: it should be, regardless of the settings)
    assert_eq!(f.get_f64(&[99_999], 1).0, ERROR);
    assert_eq!(message_statuses(&f), [ERROR], "{:?}", f.sink.records());
    assert!(f.last_message().contains("99999"), "{}", f.last_message());
}

#[test]
fn logging_on_delivers_the_debug_categories_and_every_non_ok_status() {
    let f = instantiate_logging("loud", token_of::<CableFmu>(), 0, 0, true);
    let statuses = run(&f);
    let records = f.sink.records();
    assert!(
        records
            .iter()
            .any(|r| r.status == OK && r.category == "logFmiCalls"),
        "loggingOn = true: the logFmiCalls trace is delivered, got {records:?}"
    );
    let warnings = statuses.iter().filter(|&&s| s == WARNING).count();
    let warning_messages = records.iter().filter(|r| r.status == WARNING).count();
    assert!(warnings > 0, "{statuses:?}");
    assert_eq!(
        warning_messages, warnings,
        "one message per fmi3Warning returned"
    );
    // the same run with logging switched off by fmi3SetDebugLogging(false, 0, NULL)
    let g = instantiate_logging("switched-off", token_of::<CableFmu>(), 0, 0, true);
    assert_eq!(set_debug_logging(&g, false, &[]), OK);
    g.sink.clear();
    let again = run(&g);
    assert_eq!(again, statuses, "logging does not change the results");
    assert!(
        g.sink.records().is_empty(),
        "after fmi3SetDebugLogging(false): {:?}",
        g.sink.records()
    );
    assert_eq!(g.get_f64(&[99_999], 1).0, ERROR);
    assert_eq!(message_statuses(&g), [ERROR]);
}

#[test]
fn set_debug_logging_switches_exactly_the_named_categories() {
    let f = instantiate_logging("traced", token_of::<CableFmu>(), 0, 0, false);
    assert_eq!(set_debug_logging(&f, true, &["logFmiCalls"]), OK);
    run(&f);
    let records = f.sink.records();
    assert!(!records.is_empty(), "logFmiCalls switched on: a trace");
    assert!(
        records.iter().all(|r| r.category == "logFmiCalls"),
        "only the category switched on: {records:?}"
    );
    // switching the category off again: silence, errors and fatal errors excepted
    assert_eq!(set_debug_logging(&f, false, &["logFmiCalls"]), OK);
    f.sink.clear();
    assert_eq!(f.get_f64(&[vr("cable.tension")], 8).0, OK);
    assert!(f.sink.records().is_empty(), "{:?}", f.sink.records());
    // `logAll` off keeps the error categories: an unknown category is an error, logged
    assert_eq!(set_debug_logging(&f, false, &["logAll"]), OK);
    assert_eq!(set_debug_logging(&f, true, &["noSuchCategory"]), ERROR);
    let statuses = message_statuses(&f);
    assert_eq!(statuses.len(), 1, "{:?}", f.sink.records());
    assert!(statuses[0] == ERROR || statuses[0] == FATAL);
}
