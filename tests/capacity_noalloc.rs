//! The capacity margin never touches the heap: a counting global allocator records every
//! allocation made while the zonotope is built and queried (margin and four directions) for
//! M = 8 and M = 10, inside, outside and rank-deficient.

use omega_test_support::tension_support;

use nalgebra::Vector3;
use omega_cable::model::capacity::{WrenchNorm, WrenchZonotope};
use omega_cable::model::tension::TensionBounds;
use tension_support::*;

use omega_test_support::alloc_count::{ThreadCountingAllocator, allocations};

#[global_allocator]
static GLOBAL: ThreadCountingAllocator = ThreadCountingAllocator;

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
    let before = allocations();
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
    let n = allocations() - before;
    assert!(sink.is_finite());
    assert_eq!(n, 0, "the capacity margin allocated {n} times");
    // Control: the counter does see allocations.
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(allocations() > before && v.len() == 16);
}
