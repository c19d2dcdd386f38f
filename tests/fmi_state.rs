//! FMU state: get/set/free semantics, serialization round trips, continued runs bit-identical,
//! malformed buffers rejected, and proptest over random buffers and random call sequences.

mod fmi_support;

use fmi_support::*;
use omega_cable::fmi::abi::*;
use omega_cable::fmi::fmu_state::{FORMAT_VERSION, HEADER_LEN, fnv1a64};
use omega_cable::fmi::state::State;
use proptest::prelude::*;

fn step_n(f: &Fmu, t0: f64, n: usize, h: f64) -> Vec<Vec<u64>> {
    let mut t = t0;
    let mut out = Vec::new();
    for _ in 0..n {
        let s = f.do_step(t, h);
        assert!(
            s == Status::Ok || s == Status::Warning,
            "{:?}",
            f.sink.messages()
        );
        t += h;
        out.push(f.all_reals());
    }
    out
}

#[test]
fn get_step_set_step_is_bit_identical_and_pointers_are_reused() {
    let f = Fmu::initialized("snap");
    step_n(&f, 0.0, 10, 360.0);
    unsafe {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), Status::Ok);
        let first = step_n(&f, 3600.0, 20, 360.0);
        assert_eq!(fmi2SetFMUstate(f.c, s), Status::Ok);
        assert_eq!(f.get_real("time"), 3600.0);
        let again = step_n(&f, 3600.0, 20, 360.0);
        assert_eq!(first, again);
        // reuse the same state pointer for a later snapshot
        let keep = s;
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), Status::Ok);
        assert_eq!(s, keep);
        let later = step_n(&f, 10800.0, 3, 360.0);
        assert_eq!(fmi2SetFMUstate(f.c, s), Status::Ok);
        assert_eq!(step_n(&f, 10800.0, 3, 360.0), later);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), Status::Ok);
        assert!(s.is_null());
        assert_eq!(
            fmi2FreeFMUstate(f.c, &mut s),
            Status::Ok,
            "*FMUstate == NULL is a no-op"
        );
        assert_eq!(
            fmi2FreeFMUstate(f.c, std::ptr::null_mut()),
            Status::Ok,
            "NULL is a no-op"
        );
        assert_eq!(fmi2SetFMUstate(f.c, std::ptr::null_mut()), Status::Error);
    }
}

#[test]
fn set_on_a_fresh_instance_restores_state_machine_and_time_fmpy_pattern() {
    let a = Fmu::initialized("a");
    step_n(&a, 0.0, 5, 360.0);
    let b = Fmu::new("b");
    unsafe {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a.c, &mut s), Status::Ok);
        assert_eq!(fmi2SetFMUstate(b.c, s), Status::Ok);
        assert_eq!(fmi2FreeFMUstate(b.c, &mut s), Status::Ok);
    }
    assert_eq!(b.state(), State::StepComplete);
    assert_eq!(b.get_real("time"), 1800.0);
    assert_eq!(step_n(&a, 1800.0, 5, 360.0), step_n(&b, 1800.0, 5, 360.0));
}

#[test]
fn serialized_state_restores_in_a_fresh_instance_bit_identically() {
    let a = Fmu::initialized("a");
    assert_eq!(a.set_real("externalForce[3]", 0.25), Status::Ok);
    step_n(&a, 0.0, 7, 360.0);
    assert_eq!(a.set_real("tensionTarget", 250.0), Status::Ok); // pending tunable is state too
    let bytes = a.serialize();
    let b = Fmu::new("b");
    assert_eq!(b.restore(&bytes), Status::Ok, "{:?}", b.sink.messages());
    assert_eq!(b.state(), State::StepComplete);
    assert_eq!(a.all_reals(), b.all_reals());
    assert_eq!(step_n(&a, 2520.0, 30, 360.0), step_n(&b, 2520.0, 30, 360.0));
    // serializing the restored instance gives the same bytes as the original did
    let c = Fmu::new("c");
    assert_eq!(c.restore(&bytes), Status::Ok);
    assert_eq!(c.serialize(), bytes);
    // and states of the other lifecycle stages round-trip too
    for f in [Fmu::new("i"), Fmu::initialized("s")] {
        let bytes = f.serialize();
        let g = Fmu::new("g");
        assert_eq!(g.restore(&bytes), Status::Ok);
        assert_eq!(g.state(), f.state());
        assert_eq!(g.serialize(), bytes);
    }
}

#[test]
fn state_size_does_not_grow_with_simulated_time() {
    let f = Fmu::initialized("size");
    step_n(&f, 0.0, 10, 360.0);
    let early = f.serialize().len();
    step_n(&f, 3600.0, 200, 360.0);
    let late = f.serialize().len();
    // only varint-encoded counters may grow by a byte or two
    assert!(
        late >= early && late <= early + 4,
        "bounded instance data: {early} -> {late} bytes"
    );
}

fn expect_rejected(f: &Fmu, bytes: &[u8], needle: &str) {
    f.sink.clear();
    assert_eq!(f.restore(bytes), Status::Error, "{needle}");
    let m = f.sink.last().unwrap().message;
    assert!(
        m.contains("fmi2DeSerializeFMUstate") && m.contains(needle),
        "{needle}: {m}"
    );
}

fn with_checksum(mut b: Vec<u8>) -> Vec<u8> {
    let sum = fnv1a64(&b[HEADER_LEN..]);
    b[32..40].copy_from_slice(&sum.to_le_bytes());
    b
}

#[test]
fn malformed_buffers_are_rejected_with_a_message() {
    let a = Fmu::initialized("a");
    step_n(&a, 0.0, 2, 360.0);
    let good = a.serialize();
    let f = Fmu::initialized("target");
    let before = f.all_reals();
    expect_rejected(&f, &good[..good.len() - 1], "wrong state size");
    expect_rejected(&f, &good[..10], "truncated");
    expect_rejected(&f, &[], "truncated");
    let mut bad = good.clone();
    bad[0] ^= 0xff;
    expect_rejected(&f, &bad, "bad magic");
    let mut bad = good.clone();
    bad[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    expect_rejected(&f, &bad, &format!("expected version {FORMAT_VERSION}"));
    let mut bad = good.clone();
    bad[16] ^= 1;
    expect_rejected(&f, &bad, "different FMU");
    let mut bad = good.clone();
    let last = bad.len() - 1;
    bad[last] ^= 0x55;
    expect_rejected(&f, &bad, "checksum");
    let mut longer = good.clone();
    longer.push(0);
    expect_rejected(&f, &longer, "wrong state size");
    // valid checksum but garbage payload
    let mut garbage = good.clone();
    for b in &mut garbage[HEADER_LEN..] {
        *b = 0xff;
    }
    expect_rejected(&f, &with_checksum(garbage), "corrupted");
    // serialize with a wrong size
    unsafe {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), Status::Ok);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), Status::Ok);
        let mut buf = vec![0u8; size + 1];
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), size + 1),
            Status::Error
        );
        assert!(
            f.sink
                .last()
                .unwrap()
                .message
                .contains(&format!("expected size = {size}"))
        );
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), Status::Ok);
    }
    // the target instance is unchanged and usable
    assert_eq!(f.all_reals(), before);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.do_step(0.0, 360.0), Status::Ok);
}

/// Seed inputs of the `deserialize_state` fuzz target (`fuzz/`): valid states of every
/// lifecycle stage, raw (mode byte 0) and as wrapped payloads (mode byte 1). They are checked
/// to restore here; `scripts/fuzz.sh` sets `OMEGA_FUZZ_SEED_DIR` to write them.
#[test]
fn fuzz_seed_states_restore() {
    let stepped = Fmu::initialized("stepped");
    step_n(&stepped, 0.0, 3, 360.0);
    let terminated = Fmu::initialized("terminated");
    assert_eq!(terminated.terminate(), Status::Ok);
    let init = Fmu::new("init");
    init.setup(0.0, Some(86400.0));
    init.enter_init();
    let states = [
        ("instantiated", Fmu::new("fresh").serialize()),
        ("initialization", init.serialize()),
        ("stepped", stepped.serialize()),
        ("terminated", terminated.serialize()),
    ];
    let dir = std::env::var_os("OMEGA_FUZZ_SEED_DIR").map(std::path::PathBuf::from);
    if let Some(d) = &dir {
        std::fs::create_dir_all(d).unwrap();
    }
    for (name, bytes) in &states {
        let f = Fmu::new("check");
        assert_eq!(f.restore(bytes), Status::Ok, "{name}");
        if let Some(d) = &dir {
            let mut raw = vec![0u8];
            raw.extend_from_slice(bytes);
            std::fs::write(d.join(format!("{name}_raw")), raw).unwrap();
            let mut wrapped = vec![1u8];
            wrapped.extend_from_slice(&bytes[HEADER_LEN..]);
            std::fs::write(d.join(format!("{name}_payload")), wrapped).unwrap();
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    /// Random buffers (and random mutations of a valid one) never crash and never restore.
    #[test]
    fn random_buffers_never_crash(
        junk in proptest::collection::vec(any::<u8>(), 0..600),
        flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8),
    ) {
        let f = Fmu::new("fuzz");
        let s = f.restore(&junk);
        prop_assert_eq!(s, Status::Error);
        let mut good = Fmu::new("good").serialize();
        for (at, x) in flips {
            let i = at % good.len();
            good[i] ^= x.max(1);
        }
        let s = f.restore(&good);
        prop_assert!(s == Status::Error || s == Status::Ok);
        prop_assert_eq!(f.state(), State::Instantiated);
    }

    /// Random call sequences through the C ABI: statuses are always valid fmi2Status values,
    /// illegal calls return fmi2Error without changing the state, and nothing panics across
    /// the boundary.
    #[test]
    fn random_call_sequences_are_contained(ops in proptest::collection::vec(0u8..16, 1..40)) {
        let f = Fmu::new("seq");
        let mut snapshot: Fmi2FmuState = std::ptr::null_mut();
        for op in ops {
            let before = f.state();
            let t = {
                let mut t = 0.0;
                let r = vr("time");
                unsafe { fmi2GetReal(f.c, &r, 1, &mut t) };
                t
            };
            let s: Status = unsafe {
                match op {
                    0 => f.setup(0.0, Some(7200.0)),
                    1 => f.enter_init(),
                    2 => f.exit_init(),
                    3 => f.do_step(t, 360.0),
                    4 => f.do_step(t + 5.0, 360.0),
                    5 => f.terminate(),
                    6 => f.reset(),
                    7 => f.set_real("externalForce[1]", 1e3),
                    8 => f.set_real("phi", 0.7),
                    9 => f.set_real("tensionMin", 500.0),
                    10 => fmi2GetFMUstate(f.c, &mut snapshot),
                    11 => if snapshot.is_null() { Status::Ok } else { fmi2SetFMUstate(f.c, snapshot) },
                    12 => fmi2CancelStep(f.c),
                    13 => f.set_real("tensionMin", 1.0),
                    14 => { let mut x = 0.0; let r = vr("cable[2].tension"); fmi2GetReal(f.c, &r, 1, &mut x) }
                    _ => fmi2SetTime(f.c, 1.0),
                }
            };
            prop_assert!(s != Status::Pending, "status {}: this FMU is synchronous", s);
            if s == Status::Error && f.state() != State::Error {
                prop_assert_eq!(f.state(), before, "rejected call changed the state");
            }
        }
        if !snapshot.is_null() {
            let g = Fmu::new("free");
            unsafe { fmi2FreeFMUstate(g.c, &mut snapshot) };
        }
    }
}

/// The winch part of a crafted [`CriteriaMonitor`] (SPEC 12): last time, temperatures, Ḟ, Ṫ,
/// last powers, energies.
#[allow(clippy::type_complexity)]
const WINCH_PART: (f64, [f64; 8], [f64; 8], [f64; 8], (f64, f64), f64, f64) =
    (0.0, [0.0; 8], [0.0; 8], [0.0; 8], (0.0, 0.0), 0.0, 0.0);

/// The interval-minimum part (issue 13, `model::interval::IntervalMinimum`): started, last
/// time, last capacity, last slope, min, min time, below, passes, refined.
#[allow(clippy::type_complexity)]
const INTERVAL_PART: (bool, f64, f64, f64, f64, f64, bool, u64, u64) =
    (false, 0.0, 0.0, 0.0, 0.0, 0.0, false, 0, 0);

/// Regression (found by the `deserialize_state` fuzz target): a crafted payload with a valid
/// checksum and a criteria sample count of u64::MAX made the next step overflow inside the
/// model; such states are now rejected at deserialization.
#[test]
fn crafted_states_violating_invariants_are_rejected() {
    use omega_cable::fmi::fmu_state::{decode, encode};
    use omega_cable::model::criteria::CriteriaMonitor;
    let f = Fmu::initialized("crafted");
    step_n(&f, 0.0, 2, 360.0);
    let good = f.serialize();
    let mut data = decode::<omega_cable::fmi::cable::CableFmu>(&good).unwrap();
    // postcard encodes a struct as the tuple of its fields (nested tuples are flattened)
    let fields = (
        (
            u64::MAX,
            [0.0f64; 8],
            [0.0f64; 8],
            0.0f64,
            0.0f64,
            [0.0f64; 8],
        ),
        WINCH_PART,
        (
            (0.0f64, 0.0f64, [0.0f64; 3], [0.0f64; 3]),
            (0.0f64, 0.0f64, [0.0f64; 3], [0.0f64; 3]),
            0u64,
            0u64,
        ),
        INTERVAL_PART,
    );
    let monitor: CriteriaMonitor =
        postcard::from_bytes(&postcard::to_stdvec(&fields).unwrap()).unwrap();
    data.force_running(monitor);
    let g = Fmu::new("target");
    g.sink.clear();
    assert_eq!(g.restore(&encode(&data).unwrap()), Status::Error);
    assert!(g.sink.last().unwrap().message.contains("implausible"));
    let mut data = decode::<omega_cable::fmi::cable::CableFmu>(&good).unwrap();
    data.force_time(f64::NAN);
    assert_eq!(g.restore(&encode(&data).unwrap()), Status::Error);
    assert!(g.sink.last().unwrap().message.contains("non-finite time"));
    let mut data = decode::<omega_cable::fmi::cable::CableFmu>(&good).unwrap();
    data.force_input(4, f64::INFINITY);
    assert_eq!(g.restore(&encode(&data).unwrap()), Status::Error);
    assert_eq!(g.state(), State::Instantiated);
    // a NaN margin in the running minima would reach minCapacityMargin: rejected
    let nan_margin = (
        (0u64, [0.0f64; 8], [0.0f64; 8], 0.0f64, 0.0f64, [0.0f64; 8]),
        WINCH_PART,
        (
            (0.0f64, 0.0f64, [0.0f64; 3], [0.0f64; 3]),
            (f64::NAN, 0.0f64, [0.0f64; 3], [0.0f64; 3]),
            1u64,
            0u64,
        ),
        INTERVAL_PART,
    );
    let mut data = decode::<omega_cable::fmi::cable::CableFmu>(&good).unwrap();
    data.force_running(postcard::from_bytes(&postcard::to_stdvec(&nan_margin).unwrap()).unwrap());
    assert_eq!(g.restore(&encode(&data).unwrap()), Status::Error);
    assert!(g.sink.last().unwrap().message.contains("non-finite margin"));
    // a NaN interval minimum would reach intervalMinCapacityMargin: rejected
    let mut nan_interval = INTERVAL_PART;
    nan_interval.4 = f64::NAN;
    let fields = (
        (0u64, [0.0f64; 8], [0.0f64; 8], 0.0f64, 0.0f64, [0.0f64; 8]),
        WINCH_PART,
        (
            (0.0f64, 0.0f64, [0.0f64; 3], [0.0f64; 3]),
            (0.0f64, 0.0f64, [0.0f64; 3], [0.0f64; 3]),
            1u64,
            0u64,
        ),
        nan_interval,
    );
    let mut data = decode::<omega_cable::fmi::cable::CableFmu>(&good).unwrap();
    data.force_running(postcard::from_bytes(&postcard::to_stdvec(&fields).unwrap()).unwrap());
    assert_eq!(g.restore(&encode(&data).unwrap()), Status::Error);
    assert!(
        g.sink
            .last()
            .unwrap()
            .message
            .contains("non-finite interval minimum")
    );
}
