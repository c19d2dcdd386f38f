//! `Model::evaluate` with the default exact allocator, `Model::mechanics` and
//! `CriteriaMonitor::push` do not touch the heap (SPEC: no heap allocation per evaluation).
//! A counting global allocator records every allocation made by this test binary's thread.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use omega_cable::model::{Model, Parameters, Wrench};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator unchanged; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn evaluation_does_not_allocate() {
    let mut model = Model::new(Parameters::default()).unwrap();
    let mut monitor = omega_cable::model::CriteriaMonitor::new();
    let external = Wrench::new(0.1, 0.0, -0.2, 5.0, 0.0, 1.0);
    // Warm up (first calls may initialise thread-locals etc.).
    let _ = model.evaluate(0.0, &external);
    let before = allocations();
    let mut sum = 0.0;
    for k in 0..2000 {
        let t = k as f64 * 43.2;
        let s = model.evaluate(t, &external);
        monitor.push_sample(&s);
        sum += s.tensions[0] + model.mechanics(t, &external).wrench[0];
    }
    let after = allocations();
    assert!(sum.is_finite());
    assert_eq!(
        after - before,
        0,
        "evaluate/mechanics/push allocated {} times",
        after - before
    );
    // The counter does see allocations.
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(allocations() > after && v.len() == 16);
}
