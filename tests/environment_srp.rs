//! Solar-radiation-pressure forces and the W_ext of each reaction mode (SPEC §10), against
//! the hand formulas and an independent photon-momentum computation.
//!
//! Hand figures at the defaults (absorbing optics, P = 4.56e-6 N/m², R_1 = 1500 m,
//! R_B = 500 m, M_1 + M_2 = 5.54e6 kg, m_antenna = 1.0e6 kg):
//! - mode 2: |W_ext| = P π R_1² = 4.56e-6 · π · 1500² = 32.2327 N whenever lit;
//! - mode 1, antenna edge-on: |W_ext| = (m_antenna/m) P π R_1² = (1e6/6.54e6) · 32.2327 N
//!   = 4.9285 N.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Vector3;
use omega_cable::environment::srp::{plate_force, sphere_force};
use omega_cable::environment::{
    EnvironmentModel, EnvironmentParameters, Optics, ReactionMode, ShadowModel,
};
use omega_cable::model::{Model, Parameters};

const P: f64 = 4.56e-6;

fn env_with(f: impl FnOnce(&mut EnvironmentParameters)) -> EnvironmentModel {
    let mut p = EnvironmentParameters {
        annual_motion: false,
        ..EnvironmentParameters::default()
    };
    f(&mut p);
    EnvironmentModel::new(&Parameters::default(), &p).unwrap()
}

/// Small deterministic generator (SplitMix64) for reproducible random cases.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> Vector3<f64> {
        loop {
            let v =
                Vector3::new(self.next(), self.next(), self.next()) * 2.0 - Vector3::repeat(1.0);
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
    fn optics(&mut self) -> Optics {
        let (x, y) = (self.next(), self.next());
        let (lo, hi) = (x.min(y), x.max(y));
        Optics {
            absorbed: lo,
            specular: hi - lo,
            diffuse: 1.0 - hi,
        }
    }
}

#[test]
fn mode_2_carries_p_pi_r1_squared_whenever_lit() {
    let hand = P * PI * 1500.0 * 1500.0;
    assert!((hand - 32.2327).abs() < 1e-4, "{hand}");
    for longitude in [FRAC_PI_2, 0.3, 1.9] {
        let env = env_with(|p| p.sun_longitude_epoch = longitude);
        for k in 0..=1440 {
            let s = env.evaluate(k as f64 * 60.0);
            if s.eclipse {
                continue;
            }
            let f = s.external_force;
            assert!((f.norm() - hand).abs() < 1e-9 * hand, "{}", f.norm());
            assert!(
                (f / hand + s.sun_direction_b).norm() < 1e-12,
                "away from the Sun"
            );
            assert_eq!(s.external_torque, Vector3::zeros());
            assert_eq!(s.external_force, s.srp_force_assembly);
        }
    }
    // Within 1 % of the hand formula at the defaults (the criterion).
    let s = EnvironmentModel::new(&Parameters::default(), &EnvironmentParameters::default())
        .unwrap()
        .evaluate(3600.0);
    assert!((s.external_force.norm() / 32.23 - 1.0).abs() < 0.01);
}

#[test]
fn mode_1_peaks_at_4_93_n_when_the_antenna_is_edge_on() {
    let env = env_with(|p| p.reaction_mode = ReactionMode::FreeFlying);
    let m_a = 3.53e6 + 2.01e6;
    let m = m_a + 1.0e6;
    let assembly = P * PI * 1500.0 * 1500.0;
    let antenna_area = PI * 500.0 * 500.0;
    let peak_hand = (1.0e6 / m) * assembly;
    assert!((peak_hand - 4.9285).abs() < 1e-4, "{peak_hand}");
    let mut peak = (0.0, 0.0);
    for k in 0..=86_400 {
        let t = k as f64;
        let s = env.evaluate(t);
        // Absorbing: W_ext = −P ŝ [A_1 − (m_a/m)(A_1 + A_B |ŝ_z|)].
        let sun = s.sun_direction_b;
        let hand = -P
            * sun
            * (PI * 1500.0 * 1500.0
                - (m_a / m) * (PI * 1500.0 * 1500.0 + antenna_area * sun.z.abs()));
        assert!((s.external_force - hand).norm() < 1e-12, "t = {t}");
        let antenna_hand = -P * antenna_area * sun.z.abs() * sun;
        assert!((s.srp_force_antenna - antenna_hand).norm() < 1e-12);
        if s.external_force.norm() > peak.0 {
            peak = (s.external_force.norm(), t);
        }
    }
    assert!((peak.0 - peak_hand).abs() < 1e-9, "peak {} N", peak.0);
    // ŝ_z = cos(ω_E t) cos ε = 0 at 6 h and 18 h.
    assert!(
        peak.1 == 21_600.0 || peak.1 == 64_800.0,
        "peak at {} s",
        peak.1
    );
    for t in [21_600.0, 64_800.0] {
        let s = env.evaluate(t);
        assert!(s.srp_force_antenna.norm() < 1e-12);
        assert!((s.external_force.norm() - peak_hand).abs() < 1e-9);
    }
    // Smallest when the antenna faces the Sun most (t = 0: |ŝ_z| = cos ε):
    // P [A_1 m_antenna/m − (m_a/m) A_B cos ε] = 2.15 N.
    let low = env.evaluate(0.0).external_force.norm();
    let low_hand = P
        * (PI * 1500.0 * 1500.0 * 1.0e6 / m
            - (m_a / m) * antenna_area * Parameters::default().obliquity.cos());
    assert!(
        (low - low_hand).abs() < 1e-9 && (low - 2.15).abs() < 0.01,
        "{low}"
    );
}

/// Momentum per unit time delivered to a plate by the photons it intercepts, from first
/// principles: photons arrive along u = −ŝ with momentum flux P (N/m²) through the beam
/// cross-section A cos θ; absorbed photons deposit their momentum, specular ones leave along
/// the mirror direction, diffuse ones leave with the mean momentum of a Lambertian emitter,
/// computed here by quadrature over the hemisphere.
fn lambert_mean_local() -> Vector3<f64> {
    static MEAN: std::sync::OnceLock<Vector3<f64>> = std::sync::OnceLock::new();
    *MEAN.get_or_init(|| {
        let (nt, np) = (2000, 64);
        let mut sum = Vector3::zeros();
        let mut weight = 0.0;
        for i in 0..nt {
            let th = (i as f64 + 0.5) * FRAC_PI_2 / nt as f64;
            for j in 0..np {
                let ph = (j as f64 + 0.5) * 2.0 * PI / np as f64;
                let dir = Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
                let w = th.cos() * th.sin(); // cos θ' dΩ
                sum += w * dir;
                weight += w;
            }
        }
        sum / weight
    })
}

fn photon_force(
    area: f64,
    optics: &Optics,
    normal: &Vector3<f64>,
    sun: &Vector3<f64>,
) -> Vector3<f64> {
    let u = -sun;
    let cos_theta = normal.dot(sun);
    let n = if cos_theta >= 0.0 { *normal } else { -normal };
    let rate = P * area * cos_theta.abs(); // incident momentum per second (N)
    let incident = rate * u;
    let mirror = u - 2.0 * u.dot(&n) * n;
    // Lambertian: radiance uniform, emitted intensity ∝ cos θ'; mean direction in the local
    // frame (e1, e2, n) by midpoint quadrature in (θ', φ').
    let e1 = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let e1 = (e1 - e1.dot(&n) * n).normalize();
    let e2 = n.cross(&e1);
    let local = lambert_mean_local();
    let lambert_mean = local.x * e1 + local.y * e2 + local.z * n; // → (2/3) n
    optics.absorbed * incident
        + optics.specular * (incident - rate * mirror)
        + optics.diffuse * (incident - rate * lambert_mean)
}

#[test]
fn plate_force_matches_the_photon_momentum_balance() {
    let mut rng = Rng(20_260_915);
    for case in 0..300 {
        let normal = rng.unit();
        let sun = rng.unit();
        let optics = rng.optics();
        let area = 1.0 + 1.0e6 * rng.next();
        let got = plate_force(P, area, &optics, &normal, &sun);
        let want = photon_force(area, &optics, &normal, &sun);
        let scale = P * area;
        assert!(
            (got - want).norm() < 1e-5 * scale,
            "case {case}: {got} vs {want}"
        );
        // Either face: the same force; never toward the Sun.
        assert!((plate_force(P, area, &optics, &-normal, &sun) - got).norm() < 1e-12 * scale);
        assert!(got.dot(&sun) <= 1e-12 * scale);
    }
    // Edge-on: zero.
    let f = plate_force(
        P,
        10.0,
        &Optics {
            absorbed: 0.2,
            specular: 0.5,
            diffuse: 0.3,
        },
        &Vector3::z(),
        &Vector3::x(),
    );
    assert_eq!(f, Vector3::zeros());
}

#[test]
fn sphere_force_is_the_plate_force_integrated_over_the_lit_hemisphere() {
    let mut rng = Rng(7);
    let radius = 3.0;
    for _ in 0..5 {
        let sun = rng.unit();
        let optics = rng.optics();
        // Integrate dF = plate_force(dA, n) over the sphere's lit side (n·ŝ > 0), midpoint rule
        // in polar angle from ŝ.
        let e1 = (if sun.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        } - sun * sun.x.max(0.0))
        .cross(&sun)
        .normalize();
        let e2 = sun.cross(&e1);
        let (nt, np) = (600, 48);
        let mut total = Vector3::zeros();
        for i in 0..nt {
            let th = (i as f64 + 0.5) * FRAC_PI_2 / nt as f64;
            let d_area =
                radius * radius * th.sin() * (FRAC_PI_2 / nt as f64) * (2.0 * PI / np as f64);
            for j in 0..np {
                let ph = (j as f64 + 0.5) * 2.0 * PI / np as f64;
                let n = th.sin() * (ph.cos() * e1 + ph.sin() * e2) + th.cos() * sun;
                total += plate_force(P, d_area, &optics, &n, &sun);
            }
        }
        let got = sphere_force(P, PI * radius * radius, &optics, &sun);
        let hand = -P * PI * radius * radius * (1.0 + 4.0 * optics.diffuse / 9.0) * sun;
        assert!((got - hand).norm() < 1e-18);
        assert!((total - got).norm() < 1e-5 * got.norm(), "{total} vs {got}");
    }
}

#[test]
fn nothing_in_the_shadow_and_scaled_by_the_fraction_in_the_penumbra() {
    for mode in [
        ReactionMode::FreeFlying,
        ReactionMode::AntennaStationKeeping,
    ] {
        let env = env_with(|p| {
            p.sun_longitude_epoch = 0.0;
            p.reaction_mode = mode;
            p.pv_area = 100.0;
            p.pressure_centre = [1.0, 2.0, 3.0];
        });
        let s = env.evaluate(64_800.0); // equinox midnight of the body frame
        assert!(s.eclipse && s.illuminated_fraction == 0.0);
        for v in [
            s.srp_force_assembly,
            s.srp_force_antenna,
            s.srp_torque_assembly,
            s.external_force,
            s.external_torque,
        ] {
            assert!(v.iter().all(|x| *x == 0.0), "{v}");
        }
    }
    // Penumbra: forces = ν × the lit forces (same Sun direction).
    let cone = env_with(|p| {
        p.sun_longitude_epoch = 0.0;
        p.shadow_model = ShadowModel::Conical;
        p.reaction_mode = ReactionMode::FreeFlying;
    });
    let lit = env_with(|p| {
        p.sun_longitude_epoch = 0.0;
        p.solar_pressure = P;
        p.earth_radius = 1.0; // a pin-point Earth casts (almost) no shadow
        p.reaction_mode = ReactionMode::FreeFlying;
    });
    let mut partial = 0;
    for k in 0..4000 {
        let t = 64_800.0 - 2_300.0 + k as f64 * 0.25;
        let s = cone.evaluate(t);
        let l = lit.evaluate(t);
        assert_eq!(l.illuminated_fraction, 1.0);
        if s.illuminated_fraction > 0.0 && s.illuminated_fraction < 1.0 {
            partial += 1;
            let nu = s.illuminated_fraction;
            assert!((s.external_force - nu * l.external_force).norm() < 1e-12);
            assert!((s.srp_force_antenna - nu * l.srp_force_antenna).norm() < 1e-12);
        }
    }
    assert!(partial > 100, "{partial} penumbra samples");
}

#[test]
fn pv_plate_and_pressure_centre() {
    // Sun-pointing PV plate: F_PV = −P A (1 + ρ_s + 2ρ_d/3) ŝ; with the orb area set to 0 it is
    // the whole assembly force; T_a = r_cp × F_a.
    let optics = Optics {
        absorbed: 0.1,
        specular: 0.6,
        diffuse: 0.3,
    };
    let env = env_with(|p| {
        p.concentrator_area = 0.0;
        p.pv_area = 2.0e5;
        p.pv_optics = optics;
        p.pressure_centre = [0.0, 10.0, -4.0];
    });
    for t in [0.0, 10_000.0, 50_000.0] {
        let s = env.evaluate(t);
        let hand = -P * 2.0e5 * (1.0 + 0.6 + 0.2) * s.sun_direction_b;
        assert!((s.srp_force_assembly - hand).norm() < 1e-12);
        let torque = Vector3::new(0.0, 10.0, -4.0).cross(&hand);
        assert!((s.external_torque - torque).norm() < 1e-10);
        assert_eq!(s.external_torque, s.srp_torque_assembly);
    }
    // Diffuse orb: (1 + 4ρ_d/9); specular adds nothing.
    let orb = env_with(|p| {
        p.concentrator_optics = Optics {
            absorbed: 0.0,
            specular: 0.1,
            diffuse: 0.9,
        }
    });
    let f = orb.evaluate(1_000.0).external_force.norm();
    assert!((f - P * PI * 1500.0 * 1500.0 * 1.4).abs() < 1e-9, "{f}");
}

#[test]
fn the_output_plugs_into_omega_cable_external_wrench_with_the_right_sign() {
    // Uniform gravity: W = [F; T] − W_ext with [F; T] ≡ 0, so the cables must supply −W_ext:
    // a pull toward the Sun that holds the assembly against the pressure.
    let model = Model::new(Parameters::default()).unwrap();
    for mode in [
        ReactionMode::FreeFlying,
        ReactionMode::AntennaStationKeeping,
    ] {
        let env = env_with(|p| {
            p.reaction_mode = mode;
            p.pressure_centre = [0.0, 0.0, 5.0];
        });
        for k in 0..24 {
            let t = k as f64 * 3_600.0;
            let s = env.evaluate(t);
            let w = model.mechanics(t, &s.external_wrench()).wrench;
            assert!((w + s.external_wrench()).norm() < 1e-6, "{w}");
            assert!(w.fixed_rows::<3>(0).dot(&s.sun_direction_b) > 0.0);
        }
    }
}
