//! `EnvironmentModel::evaluate` does not touch the heap (counting global allocator).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use omega_cable::environment::{
    EnvironmentModel, EnvironmentParameters, ReactionMode, ShadowModel,
};
use omega_cable::model::Parameters;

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
fn evaluation_does_not_allocate_and_stays_finite() {
    for (shadow, mode) in [
        (
            ShadowModel::Cylindrical,
            ReactionMode::AntennaStationKeeping,
        ),
        (ShadowModel::Conical, ReactionMode::FreeFlying),
    ] {
        let env = EnvironmentModel::new(
            &Parameters::default(),
            &EnvironmentParameters {
                sun_longitude_epoch: 0.0,
                shadow_model: shadow,
                reaction_mode: mode,
                pv_area: 10.0,
                ..EnvironmentParameters::default()
            },
        )
        .unwrap();
        let _ = env.evaluate(0.0);
        let before = allocations();
        let mut sum = 0.0;
        for k in 0..20_000 {
            // Through eclipses (equinox), over years and at negative times.
            let t = -1.0e8 + k as f64 * 1.0e4 + 0.37 * k as f64;
            let s = env.evaluate(t);
            sum += s.external_force.norm() + s.illuminated_fraction + s.external_torque.norm();
        }
        assert_eq!(allocations() - before, 0);
        assert!(sum.is_finite());
    }
}
