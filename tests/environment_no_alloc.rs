//! `EnvironmentModel::evaluate` does not touch the heap (counting global allocator).

use omega_cable::environment::{
    EnvironmentModel, EnvironmentParameters, ReactionMode, ShadowModel,
};
use omega_cable::model::Parameters;

use omega_test_support::alloc_count::{ThreadCountingAllocator, allocations};

#[global_allocator]
static GLOBAL: ThreadCountingAllocator = ThreadCountingAllocator;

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
