//! `Model::evaluate` with the default exact allocator, `Model::mechanics` and
//! `CriteriaMonitor::push` do not touch the heap (SPEC: no heap allocation per evaluation).
//! A counting global allocator records every allocation made by this test binary's thread.

use omega_cable::model::{Model, Parameters, Wrench};

use omega_test_support::alloc_count::{ThreadCountingAllocator, allocations};

#[global_allocator]
static GLOBAL: ThreadCountingAllocator = ThreadCountingAllocator;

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
