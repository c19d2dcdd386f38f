//! Property tests (proptest) of the capacity margin (SPEC §11):
//! - `margin ≥ −τ ⇔ the exact allocator's answer is feasible` (τ = the equality rule's tolerance
//!   in the scaled wrench norm, `CapacityMargin::tolerance`; also `s ≥ 0 ⇒ feasible`);
//! - `W → −W` with symmetric bounds `[−a, a]` gives the same margin;
//! - the directional margin equals the LP `max σ s.t. J_b F = W + σ (d, 0), bounds` (Clarabel).

mod capacity_support;
mod tension_support;

use nalgebra::Vector3;
use omega_cable::model::Wrench;
use omega_cable::model::capacity::{WrenchNorm, WrenchZonotope};
use omega_cable::model::tension::{ExactAllocator, TensionAllocator};
use proptest::prelude::*;
use tension_support::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn margin_sign_is_the_allocators_verdict(seed in any::<u64>(), scale in 0.2..3.0f64, ell in 0.1..5.0f64) {
        let mut rng = tension_support::Rng::new(seed);
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.5) * scale;
        let m = WrenchZonotope::new(&j, b.min, b.max, WrenchNorm::new(ell).unwrap())
            .unwrap()
            .margin(&w)
            .unwrap();
        let feasible = ExactAllocator::default().allocate(&j, &w, &b).is_feasible(&j, &w);
        prop_assert!(m.value.is_finite());
        prop_assert_eq!(m.is_available(), feasible, "s = {}, τ = {}", m.value, m.tolerance);
        if m.value >= 0.0 {
            prop_assert!(feasible);
        }
    }

    #[test]
    fn minus_w_with_symmetric_bounds(seed in any::<u64>(), a in 1.0..2000.0f64, mag in 0.0..3000.0f64) {
        let mut rng = tension_support::Rng::new(seed);
        let j = random_structure::<8>(&mut rng);
        let w = Wrench::from_fn(|_, _| rng.range(-1.0, 1.0) * mag);
        let z = WrenchZonotope::new(&j, -a, a, WrenchNorm::new(1.0).unwrap()).unwrap();
        let p = z.margin(&w).unwrap().value;
        let m = z.margin(&(-w)).unwrap().value;
        prop_assert!((p - m).abs() <= 1e-12 * a * j.norm(), "{} vs {}", p, m);
    }

    #[test]
    fn directional_margin_is_the_lp_optimum(seed in any::<u64>(), dx in -1.0..1.0f64, dy in -1.0..1.0f64, dz in -1.0..1.0f64) {
        prop_assume!(dx * dx + dy * dy + dz * dz > 1e-4);
        let mut rng = tension_support::Rng::new(seed);
        let j = random_structure::<8>(&mut rng);
        let b = random_bounds(&mut rng);
        let w = feasible_wrench(&mut rng, &j, &b, 0.0);
        let d = Vector3::new(dx, dy, dz);
        let z = WrenchZonotope::new(&j, b.min, b.max, WrenchNorm::new(1.0).unwrap()).unwrap();
        let dm = z.directional_margin(&w, &d).unwrap();
        let lp = capacity_support::lp_directional(&j, &w, &d, b.min, b.max, 1.0).unwrap();
        prop_assert!(dm.wrench_available);
        prop_assert!((dm.sigma - lp).abs() <= 1e-6 * lp + 1e-7 * b.max, "σ {} vs LP {}", dm.sigma, lp);
    }
}
