//! `fmi2DoStep` performs no heap allocation in steady state (exact allocator, feasible path),
//! measured with a counting global allocator in this test binary.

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
}
