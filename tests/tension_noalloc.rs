//! The exact allocator never touches the heap: a counting global allocator records every
//! allocation made while it solves feasible (2-D polygon), bound-active, infeasible
//! (bounded least squares), M = 10 (general null space) and non-finite problems.

use omega_test_support::tension_support;

use omega_cable::model::Wrench;
use omega_cable::model::tension::{
    ClarabelAllocator, ExactAllocator, TensionAllocator, TensionBounds,
};
use tension_support::*;

use omega_test_support::alloc_count::{ThreadCountingAllocator, allocations};

#[global_allocator]
static GLOBAL: ThreadCountingAllocator = ThreadCountingAllocator;

#[test]
fn exact_allocator_does_not_allocate() {
    let mut rng = Rng::new(0xA110C);
    let b = TensionBounds {
        min: 1.0,
        target: 200.0,
        max: 1000.0,
    };
    let j8: Vec<_> = (0..50).map(|_| random_structure::<8>(&mut rng)).collect();
    let j10: Vec<_> = (0..50).map(|_| random_structure::<10>(&mut rng)).collect();
    let w8: Vec<_> = j8
        .iter()
        .map(|j| feasible_wrench(&mut rng, j, &b, 0.5))
        .collect();
    let w10: Vec<_> = j10
        .iter()
        .map(|j| feasible_wrench(&mut rng, j, &b, 0.5))
        .collect();
    let huge = Wrench::repeat(1e6);
    let nan = Wrench::repeat(f64::NAN);
    let mut exact = ExactAllocator::default();
    let mut sink = 0.0;
    let before = allocations();
    for (j, w) in j8.iter().zip(&w8) {
        sink += exact.allocate(j, w, &b).tensions[0];
        sink += exact.allocate(j, &huge, &b).tensions[0];
        sink += exact.allocate(j, &nan, &b).tensions[0];
    }
    for (j, w) in j10.iter().zip(&w10) {
        sink += exact.allocate(j, w, &b).tensions[0];
        sink += exact.allocate(j, &Wrench::repeat(1e6), &b).tensions[0];
    }
    let after = allocations();
    assert!(sink.is_finite());
    assert_eq!(
        after - before,
        0,
        "the exact allocator allocated {} times",
        after - before
    );
    // Control: the counter does see allocations (Clarabel allocates).
    let c = ClarabelAllocator::default().allocate(&j8[0], &w8[0], &b);
    assert!(allocations() > after, "counting allocator not active");
    assert!(c.tensions[0].is_finite());
}
