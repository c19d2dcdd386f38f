//! Earth's shadow at GEO (SPEC §10): eclipse seasons, durations by root finding, the conical
//! umbra/penumbra model (Montenbruck & Gill §3.4.2) against the cylinder.
//!
//! Hand figures with the defaults (ω_E = 2π/86400 s, μ = 3.986004418e14 m³/s²,
//! R = (μ/ω_E²)^(1/3) = 42 241 km, R_E = 6 378 137 m, ε = 23°26′):
//! - longest eclipse 2 asin(R_E/R)/ω_E = 4168.7 s = 69.48 min;
//! - season: |S sin λ_s| < R_E/R, |λ_s − 0°/180°| < 22.31°, ±22.64 days;
//! - with annual motion the station crosses the shadow at ω_E − C n_s: 69.65 min at most;
//! - cone: a = asin(R_☉/1 AU) = 0.2665°; whole shadow 2(b + a)/ω_E = 71.61 min, umbra
//!   2(b − a)/ω_E = 67.34 min, each + 0.02 min of parallax (71.63, 67.36 min).

use std::f64::consts::{FRAC_PI_2, PI};

use omega_cable::environment::{
    ASTRONOMICAL_UNIT, EARTH_RADIUS, EnvironmentModel, EnvironmentParameters, SUN_MEAN_MOTION,
    SUN_RADIUS, ShadowModel,
};
use omega_cable::model::Parameters;

const DAY: f64 = 86_400.0;

fn orbit_radius() -> f64 {
    let p = Parameters::default();
    (p.mu / (p.orbit_rate * p.orbit_rate)).cbrt()
}

fn environment(longitude: f64, annual: bool, shadow: ShadowModel) -> EnvironmentModel {
    EnvironmentModel::new(
        &Parameters::default(),
        &EnvironmentParameters {
            sun_longitude_epoch: longitude,
            annual_motion: annual,
            shadow_model: shadow,
            ..EnvironmentParameters::default()
        },
    )
    .unwrap()
}

/// The instant in (a, b] where `inside` switches, by bisection (inside(a) != inside(b)).
fn edge(inside: &impl Fn(f64) -> bool, mut a: f64, mut b: f64) -> f64 {
    let at_a = inside(a);
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if inside(m) == at_a {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// Maximal intervals of [t0, t1] where `inside` holds: coarse scan at `step`, edges refined.
fn intervals(inside: impl Fn(f64) -> bool, t0: f64, t1: f64, step: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start = None;
    let mut previous = (t0, inside(t0));
    assert!(!previous.1, "scan must start outside");
    let n = ((t1 - t0) / step).ceil() as usize;
    for k in 1..=n {
        let t = t0 + k as f64 * step;
        let now = inside(t);
        if now != previous.1 {
            let e = edge(&inside, previous.0, t);
            if now {
                start = Some(e);
            } else if let Some(s) = start.take() {
                out.push((s, e));
            }
        }
        previous = (t, now);
    }
    out
}

#[test]
fn equinox_eclipse_lasts_two_asin_re_over_r_over_omega() {
    let w = Parameters::default().orbit_rate;
    let expected = 2.0 * (EARTH_RADIUS / orbit_radius()).asin() / w;
    assert!(
        (expected / 60.0 - 69.48).abs() < 0.01,
        "{}",
        expected / 60.0
    );
    for longitude in [0.0, PI] {
        let env = environment(longitude, false, ShadowModel::Cylindrical);
        let found = intervals(|t| env.evaluate(t).eclipse, 0.0, DAY, 60.0);
        assert_eq!(found.len(), 1, "{found:?}");
        let (start, end) = found[0];
        assert!(
            (end - start - expected).abs() < 1e-6,
            "duration {} s vs {expected} s",
            end - start
        );
        // Centred on local midnight of the body frame: ŝ_x = 0, ŝ_z > 0 (18 h at λ = 0, 6 h at 180°).
        let centre = 0.5 * (start + end);
        let want = if longitude == 0.0 {
            0.75 * DAY
        } else {
            0.25 * DAY
        };
        assert!((centre - want).abs() < 1e-6, "centre {centre}");
        // Inside: zero light; the fraction is exactly 0 or 1 for the cylinder.
        let mid = env.evaluate(centre);
        assert_eq!(mid.illuminated_fraction, 0.0);
        assert!(mid.sun_direction_b.z > 0.99);
    }
}

#[test]
fn no_eclipse_at_the_solstices() {
    for longitude in [FRAC_PI_2, 1.5 * PI] {
        for shadow in [ShadowModel::Cylindrical, ShadowModel::Conical] {
            let env = environment(longitude, false, shadow);
            for k in 0..=8640 {
                let s = env.evaluate(k as f64 * 10.0);
                assert!(
                    !s.eclipse && s.illuminated_fraction == 1.0,
                    "t = {}",
                    s.time
                );
            }
        }
    }
}

/// Scan one year with annual motion at 60 s steps, starting at the June solstice (default).
#[test]
fn eclipse_seasons_sit_around_the_equinoxes_and_last_about_45_days() {
    let env = environment(FRAC_PI_2, true, ShadowModel::Cylindrical);
    let w = Parameters::default().orbit_rate;
    let year = 365.2422 * DAY;
    let found = intervals(|t| env.evaluate(t).eclipse, 0.0, year, 60.0);
    // Every eclipse within 22.4° of an equinox; none near the solstices.
    let half_width = ((EARTH_RADIUS / orbit_radius()) / Parameters::default().obliquity.sin())
        .asin()
        .to_degrees();
    assert!((half_width - 22.31).abs() < 0.01, "{half_width}");
    let mut seasons: [Vec<(f64, f64)>; 2] = [Vec::new(), Vec::new()];
    for &(start, end) in &found {
        let lambda = env
            .sun_longitude(0.5 * (start + end))
            .to_degrees()
            .rem_euclid(360.0);
        let from_equinox = (lambda - 180.0).abs().min(lambda.min(360.0 - lambda));
        assert!(from_equinox < half_width + 0.1, "eclipse at λ = {lambda}°");
        seasons[usize::from(!(90.0..=270.0).contains(&lambda))].push((start, end));
    }
    let expected_days = half_width / (SUN_MEAN_MOTION * DAY).to_degrees();
    assert!((expected_days - 22.64).abs() < 0.01, "{expected_days}");
    // The body frame turns at ω_E inertially while the Sun's right ascension advances at
    // C n_s near the equinox, so with annual motion the station crosses the shadow at
    // ω_E − C n_s: the longest eclipse is 2 asin(R_E/R)/(ω_E − C n_s) = 69.65 min, 0.25 %
    // longer than the frozen-Sun 69.48 min.
    let relative_rate = w - Parameters::default().obliquity.cos() * SUN_MEAN_MOTION;
    let cap = 2.0 * (EARTH_RADIUS / orbit_radius()).asin() / relative_rate;
    for season in &seasons {
        // One eclipse a day: 45 or 46 of them; half-width of the season ±22.6 days.
        assert!(season.len() == 45 || season.len() == 46, "{}", season.len());
        let first = season.first().unwrap().0;
        let last = season.last().unwrap().1;
        let measured = 0.5 * (last - first) / DAY;
        assert!(
            (measured - expected_days).abs() < 0.75,
            "season half-width {measured} days"
        );
        let longest = season.iter().map(|(s, e)| e - s).fold(0.0, f64::max);
        assert!(longest <= cap + 1e-3, "longest {longest} s > {cap} s");
        assert!(
            (longest - cap).abs() < 2.0 && (longest / 60.0 - 69.65).abs() < 0.05,
            "longest daily eclipse {} min",
            longest / 60.0
        );
        // Near the equinox the eclipse comes C·(86400 s/365.2422) = 3.62 min later each day.
        let mid: Vec<f64> = season.iter().map(|(s, e)| 0.5 * (s + e)).collect();
        let centre = mid.len() / 2;
        let shift = (mid[centre + 1] - mid[centre] - DAY) / 60.0;
        let want = Parameters::default().obliquity.cos() * DAY / 365.2422 / 60.0;
        assert!((want - 3.62).abs() < 0.01);
        assert!((shift - want).abs() < 0.02, "daily shift {shift} min");
        for pair in mid.windows(2) {
            let s = (pair[1] - pair[0] - DAY) / 60.0;
            assert!(s > 3.55 && s < 3.75, "daily shift {s} min");
        }
    }
    println!(
        "seasons: {} + {} eclipses; longest {:.3} min",
        seasons[0].len(),
        seasons[1].len(),
        found.iter().map(|(s, e)| e - s).fold(0.0, f64::max) / 60.0
    );
}

#[test]
fn conical_durations_match_the_apparent_radii() {
    let w = Parameters::default().orbit_rate;
    let a = (SUN_RADIUS / ASTRONOMICAL_UNIT).asin();
    let b = (EARTH_RADIUS / orbit_radius()).asin();
    let env = environment(0.0, false, ShadowModel::Conical);
    let shadow = intervals(|t| env.evaluate(t).eclipse, 0.0, DAY, 60.0);
    let umbra = intervals(
        |t| env.evaluate(t).illuminated_fraction == 0.0,
        0.0,
        DAY,
        60.0,
    );
    assert_eq!((shadow.len(), umbra.len()), (1, 1));
    let total = shadow[0].1 - shadow[0].0;
    let dark = umbra[0].1 - umbra[0].0;
    // Contact when the separation c equals a ± b. Seen from the station the Sun is displaced
    // by the parallax (R/1 AU) sin c ≈ 4.4e-5 rad toward the Earth, so the geocentric angle
    // at contact is (a ± b) + (R/AU) sin(a ± b): 0.6 s later per edge.
    let parallax = orbit_radius() / ASTRONOMICAL_UNIT;
    let contact = |x: f64| 2.0 * (x + parallax * x.sin()) / w;
    assert!(
        (total - contact(b + a)).abs() < 0.1,
        "{total} vs {}",
        contact(b + a)
    );
    assert!(
        (dark - contact(b - a)).abs() < 0.1,
        "{dark} vs {}",
        contact(b - a)
    );
    assert!((total / 60.0 - 71.63).abs() < 0.01 && (dark / 60.0 - 67.36).abs() < 0.01);
    println!(
        "conical: shadow {:.3} min, umbra {:.3} min",
        total / 60.0,
        dark / 60.0
    );
}

#[test]
fn conical_fraction_is_continuous_and_equals_the_cylinder_away_from_the_penumbra() {
    let cylinder = environment(0.0, false, ShadowModel::Cylindrical);
    let cone = environment(0.0, false, ShadowModel::Conical);
    let edges = intervals(|t| cylinder.evaluate(t).eclipse, 0.0, DAY, 60.0)[0];
    // Penumbra crossing ≈ 2a/ω_E = 128 s, centred on the cylinder's edge.
    let penumbra_half = (SUN_RADIUS / ASTRONOMICAL_UNIT).asin() / Parameters::default().orbit_rate;
    assert!((penumbra_half - 64.0).abs() < 0.5);
    let mut previous: Option<f64> = None;
    let mut max_jump: f64 = 0.0;
    let step = 0.25;
    for k in 0..(4.0 * 6000.0) as usize {
        let t = edges.0 - 3000.0 + k as f64 * step;
        let nu = cone.evaluate(t).illuminated_fraction;
        assert!((0.0..=1.0).contains(&nu));
        if let Some(p) = previous {
            max_jump = max_jump.max((nu - p).abs());
            // Ingress: never brighter; egress: never darker.
            let entering = (t - edges.0).abs() < (t - edges.1).abs();
            assert!(if entering { nu <= p } else { nu >= p }, "t = {t}");
        }
        previous = Some(nu);
        let far =
            (t - edges.0).abs() > penumbra_half + 1.0 && (t - edges.1).abs() > penumbra_half + 1.0;
        if far {
            assert_eq!(nu, cylinder.evaluate(t).illuminated_fraction, "t = {t}");
        }
    }
    // Steepest slope of a disc occulted by a straight limb: 4/(π · 2a/ω_E) ≈ 1/100 s.
    assert!(max_jump < 0.004, "max jump {max_jump} per {step} s");
    // At the cylinder's edge the Sun's centre is on the Earth's limb: half the disc.
    for t in [edges.0, edges.1] {
        let nu = cone.evaluate(t).illuminated_fraction;
        assert!((nu - 0.5).abs() < 0.02, "ν at the cylinder edge {nu}");
    }
}

#[test]
fn conical_and_cylindrical_differ_only_in_the_penumbra_over_a_season() {
    // Around the March equinox with annual motion: every disagreement is a penumbra sample.
    let start = -30.0 * DAY;
    let cylinder = environment(0.0, true, ShadowModel::Cylindrical);
    let cone = environment(0.0, true, ShadowModel::Conical);
    let mut disagreements = 0;
    let mut cone_eclipse_days = 0.0;
    for k in 0..(60.0 * DAY / 30.0) as usize {
        let t = start + k as f64 * 30.0;
        let a = cylinder.evaluate(t).illuminated_fraction;
        let b = cone.evaluate(t).illuminated_fraction;
        if a != b {
            disagreements += 1;
            assert!(b > 0.0 && b < 1.0, "t = {t}: cylinder {a}, cone {b}");
        }
        if b < 1.0 {
            cone_eclipse_days += 30.0 / DAY;
        }
    }
    assert!(disagreements > 0);
    assert!(cone_eclipse_days > 0.0);
}
