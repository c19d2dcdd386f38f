//! The capacity margin never touches the heap: a counting global allocator records every
//! allocation made while the zonotope is built and queried (margin and four directions) for
//! M = 8 and M = 10, inside, outside and rank-deficient.

mod tension_support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::Vector3;
use omega_cable::model::capacity::{WrenchNorm, WrenchZonotope};
use omega_cable::model::tension::TensionBounds;
use tension_support::*;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Only allocations of the test thread are counted (the harness has its own threads).
    static COUNTING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

// SAFETY: forwards to the system allocator, only counting calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn capacity_margin_does_not_allocate() {
    let mut rng = Rng::new(0xCA1);
    let b = TensionBounds {
        min: 1.0,
        target: 200.0,
        max: 1000.0,
    };
    let mut j8: Vec<_> = (0..50).map(|_| random_structure::<8>(&mut rng)).collect();
    for c in 0..8 {
        j8[0][(5, c)] = j8[0][(4, c)]; // one rank-5 case
    }
    let j10: Vec<_> = (0..20).map(|_| random_structure::<10>(&mut rng)).collect();
    let w8: Vec<_> = j8
        .iter()
        .map(|j| feasible_wrench(&mut rng, j, &b, 0.5))
        .collect();
    let w10: Vec<_> = j10
        .iter()
        .map(|j| feasible_wrench(&mut rng, j, &b, 0.5))
        .collect();
    let dirs = [
        Vector3::x(),
        Vector3::y(),
        Vector3::z(),
        Vector3::new(1.0, -2.0, 0.5),
    ];
    let norm = WrenchNorm::new(1500.0).unwrap();
    let mut sink = 0.0;
    COUNTING.with(|c| c.set(true));
    for (j, w) in j8.iter().zip(&w8) {
        let z = WrenchZonotope::new(j, b.min, b.max, norm).unwrap();
        let (m, d) = z.margins(w, &dirs).unwrap();
        sink += m.value + d[0].sigma;
        sink += z.margin(&(w * 3.0)).unwrap().value;
    }
    for (j, w) in j10.iter().zip(&w10) {
        let z = WrenchZonotope::new(j, b.min, b.max, norm).unwrap();
        sink += z.margins(w, &dirs).unwrap().0.value;
    }
    COUNTING.with(|c| c.set(false));
    let n = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(sink.is_finite());
    assert_eq!(n, 0, "the capacity margin allocated {n} times");
    // Control: the counter does see allocations.
    COUNTING.with(|c| c.set(true));
    let v = std::hint::black_box(vec![1u8; 16]);
    COUNTING.with(|c| c.set(false));
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > 0 && v.len() == 16);
}
