//! `fmi2DoStep` performs no heap allocation in steady state (exact allocator, feasible path),
//! nor do the Model Exchange steps and `fmi2GetDirectionalDerivative`, measured with a
//! counting global allocator in this test binary (one test: the counter is global).

mod fmi_support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use fmi_support::*;
use omega_cable::fmi::abi::*;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
static COUNTING: AtomicBool = AtomicBool::new(false);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::SeqCst) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::SeqCst) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn do_step_does_not_allocate_in_steady_state() {
    let f = Fmu::initialized("noalloc");
    let input = vr("externalForce[3]");
    let outputs: Vec<u32> = (1..=8)
        .map(|j| vr(&format!("cable[{j}].tension")))
        .collect();
    let mut values = vec![0.0; outputs.len()];
    // warm up (first steps may size internal buffers)
    let h = 360.0;
    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(f.do_step(t, h), Status::Ok);
        t += h;
    }
    // the counter itself works
    COUNTING.store(true, Ordering::SeqCst);
    let probe = std::hint::black_box(vec![1u8; 16]);
    COUNTING.store(false, Ordering::SeqCst);
    drop(probe);
    assert!(
        ALLOCATIONS.swap(0, Ordering::SeqCst) >= 1,
        "counting allocator inactive"
    );
    COUNTING.store(true, Ordering::SeqCst);
    for k in 0..235 {
        let x = 1e-3 * k as f64;
        let s1 = unsafe { fmi2SetReal(f.c, &input, 1, &x) };
        let s2 = f.do_step(t, h);
        let s3 = unsafe { fmi2GetReal(f.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) };
        if s1 != Status::Ok || s2 != Status::Ok || s3 != Status::Ok {
            COUNTING.store(false, Ordering::SeqCst);
            panic!("step {k} failed: {:?}", f.sink.messages());
        }
        t += h;
    }
    COUNTING.store(false, Ordering::SeqCst);
    let n = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(
        n, 0,
        "{n} heap allocations in 235 x (SetReal + DoStep + GetReal)"
    );
    assert!(values.iter().all(|x| x.is_finite() && *x > 0.0));

    // Model Exchange steps and directional derivatives, same rule
    let me = Fmu::initialized_me("noalloc-me");
    let inputs: Vec<u32> = ["externalForce", "externalTorque"]
        .iter()
        .flat_map(|n| (1..=3).map(move |k| vr(&format!("{n}[{k}]"))))
        .collect();
    let seed = [0.3, -0.2, 0.1, 0.05, 0.02, -0.04];
    let mut d = vec![0.0; outputs.len()];
    let mut info = [0u64; 4];
    unsafe {
        assert_eq!(
            fmi2NewDiscreteStates(me.c, info.as_mut_ptr().cast()),
            Status::Ok
        );
        assert_eq!(fmi2EnterContinuousTimeMode(me.c), Status::Ok);
    }
    let mut calls = |t: f64, x: f64| unsafe {
        let (mut event, mut terminate) = (0, 0);
        [
            fmi2SetTime(me.c, t),
            fmi2SetReal(me.c, &input, 1, &x),
            fmi2CompletedIntegratorStep(me.c, 1, &mut event, &mut terminate),
            fmi2GetReal(me.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()),
            fmi2GetDirectionalDerivative(
                me.c,
                outputs.as_ptr(),
                outputs.len(),
                inputs.as_ptr(),
                inputs.len(),
                seed.as_ptr(),
                d.as_mut_ptr(),
            ),
            fmi2GetContinuousStates(me.c, std::ptr::null_mut(), 0),
            fmi2GetDerivatives(me.c, std::ptr::null_mut(), 0),
        ]
    };
    for k in 1..=5 {
        assert!(calls(k as f64 * h, 0.0).iter().all(|s| *s == Status::Ok));
    }
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.store(true, Ordering::SeqCst);
    let mut failed = None;
    for k in 6..200 {
        let st = calls(k as f64 * h, 1e-3 * k as f64);
        if st.iter().any(|s| *s != Status::Ok) {
            failed = Some((k, st));
            break;
        }
    }
    COUNTING.store(false, Ordering::SeqCst);
    assert!(failed.is_none(), "{failed:?}: {:?}", me.sink.messages());
    let n = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(
        n, 0,
        "{n} heap allocations in Model Exchange steps + fmi2GetDirectionalDerivative"
    );
    assert!(d.iter().all(|x| x.is_finite()));
}
