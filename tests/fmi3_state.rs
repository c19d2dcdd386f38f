//! FMI 3.0 FMU states in process: get/set restore the FMI 3.0 state and the data of every
//! reachable state, serialized states restore bit-identically, corrupted or foreign buffers
//! are refused and never crash; and the fuzz seeds of `scripts/fuzz.sh` (`deserialize_state3`).

mod fmi3_support;

use std::ffi::c_void;

use fmi3_support::*;
use omega_cable::fmi::abi::fmi3;
use omega_cable::fmi::fmi3::state::State;
use omega_cable::fmi::fmu_state::HEADER_LEN;
use proptest::prelude::*;

fn restore(f: &Fmu3, bytes: &[u8]) -> i32 {
    let mut st: *mut c_void = std::ptr::null_mut();
    // SAFETY: a live instance; a buffer of bytes.len() bytes; a valid out pointer.
    unsafe {
        let s = fmi3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), bytes.len(), &mut st) as i32;
        if s != 0 {
            return s;
        }
        let s = fmi3::fmi3SetFMUState(f.c, st) as i32;
        assert_eq!(fmi3::fmi3FreeFMUState(f.c, &mut st) as i32, 0);
        s
    }
}

fn states() -> Vec<(&'static str, State, Vec<u8>)> {
    let fresh = Fmu3::new("fresh");
    let init = Fmu3::new("init");
    assert_eq!(init.enter_init(), 0);
    let stepped = Fmu3::initialized("stepped");
    for k in 0..3 {
        assert_eq!(stepped.do_step(k as f64 * 360.0, 360.0).0, 0);
    }
    let terminated = Fmu3::initialized("terminated");
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi3::fmi3Terminate(terminated.c) } as i32, 0);
    vec![
        ("instantiated", State::Instantiated, fresh.snapshot()),
        ("initialization", State::InitializationMode, init.snapshot()),
        ("stepped", State::StepMode, stepped.snapshot()),
        ("terminated", State::Terminated, terminated.snapshot()),
    ]
}

#[test]
fn every_reachable_state_restores_with_its_fmi3_state() {
    for (name, state, bytes) in states() {
        let f = Fmu3::initialized("target");
        assert_eq!(restore(&f, &bytes), 0, "{name}: {:?}", f.messages());
        assert_eq!(f.state(), state, "{name}");
        assert_eq!(f.snapshot(), bytes, "{name}: bit-identical after restore");
    }
}

#[test]
fn restored_step_mode_continues_identically() {
    let a = Fmu3::initialized("a");
    for k in 0..5 {
        a.do_step(k as f64 * 360.0, 360.0);
    }
    let saved = a.snapshot();
    let (tension, n) = {
        let v = <omega_cable::fmi::cable::CableFmu as omega_cable::fmi::tables::Fmu>::table3();
        let _: &omega_cable::fmi::fmi3::variables::Table3<omega_cable::fmi::cable::CableFmu> = v;
        let t = v.by_name("cable.tension").unwrap();
        (t.vr, t.len())
    };
    a.do_step(1800.0, 360.0);
    let expected = a.get_f64(&[tension], n).1;
    let b = Fmu3::new("b");
    assert_eq!(restore(&b, &saved), 0);
    assert_eq!(b.do_step(1800.0, 360.0).0, 0);
    assert_eq!(b.get_f64(&[tension], n).1, expected);
}

/// Seeds of the `deserialize_state3` fuzz target (`OMEGA_FUZZ_SEED_DIR`): one raw and one
/// payload-only file per reachable state; always checks that they restore.
#[test]
fn fuzz_seed_states_restore() {
    let dir = std::env::var_os("OMEGA_FUZZ_SEED_DIR").map(std::path::PathBuf::from);
    if let Some(d) = &dir {
        std::fs::create_dir_all(d).unwrap();
    }
    for (name, _, bytes) in states() {
        let f = Fmu3::new("check");
        assert_eq!(restore(&f, &bytes), 0, "{name}");
        if let Some(d) = &dir {
            let mut raw = vec![0u8];
            raw.extend_from_slice(&bytes);
            std::fs::write(d.join(format!("{name}_raw")), raw).unwrap();
            let mut wrapped = vec![1u8];
            wrapped.extend_from_slice(&bytes[HEADER_LEN..]);
            std::fs::write(d.join(format!("{name}_payload")), wrapped).unwrap();
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    /// Random buffers and random mutations of a valid state never crash and never restore a
    /// changed state silently (a mutation is either refused or restores to valid data).
    #[test]
    fn random_buffers_never_crash(
        junk in proptest::collection::vec(any::<u8>(), 0..600),
        flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8),
    ) {
        let f = Fmu3::initialized("fuzz");
        let before = f.snapshot();
        prop_assert_eq!(restore(&f, &junk), 3);
        prop_assert_eq!(f.snapshot(), before.clone());
        let mut bytes = before.clone();
        for (at, x) in flips {
            let i = at % bytes.len();
            bytes[i] ^= x | 1;
        }
        // refused by the header checks or the checksum; only the reserved header bytes are
        // not checked, and then the restored data is the same
        let s = restore(&f, &bytes);
        prop_assert!(s == 3 || (s == 0 && bytes[..12] == before[..12] && bytes[16..] == before[16..]), "status {}", s);
        prop_assert_eq!(f.snapshot(), before);
    }
}
