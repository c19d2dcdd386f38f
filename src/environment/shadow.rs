//! Earth's shadow at the station (SPEC §10; Montenbruck & Gill, *Satellite Orbits*, §3.4.2).
//!
//! The station sits at r^b = (0, 0, −R) from the Earth's centre (Z_b points to the Earth).

use nalgebra::Vector3;

/// Cylindrical shadow (SPEC §10): the station is in shadow iff ŝ_z > 0 (the Sun is behind the
/// Earth) and its distance R·√(ŝ_x² + ŝ_y²) from the shadow axis is below R_E.
/// Returns the illuminated fraction, 0.0 or 1.0. `sun` is the geocentric unit Sun direction
/// in b.
pub fn cylindrical_fraction(sun: &Vector3<f64>, orbit_radius: f64, earth_radius: f64) -> f64 {
    let perpendicular_squared = orbit_radius * orbit_radius * (sun.x * sun.x + sun.y * sun.y);
    if sun.z > 0.0 && perpendicular_squared < earth_radius * earth_radius {
        0.0
    } else {
        1.0
    }
}

/// Conical umbra/penumbra shadow (Montenbruck & Gill §3.4.2): the fraction of the solar disc
/// visible from the station, in [0, 1].
///
/// With the Sun at `sun_distance`·ŝ from the Earth's centre and the station at
/// r = (0, 0, −R), the station sees the Sun centre along d = sun_distance·ŝ − r:
/// a = asin(R_☉/|d|) (apparent solar radius), b = asin(R_E/R) (apparent Earth radius,
/// `earth_half_angle`), c = ∠(−r, d) (their separation). Then
/// - c ≥ a + b: fully lit, 1;
/// - c ≤ b − a: umbra, 0;
/// - c ≤ a − b: annular, 1 − b²/a² (impossible at GEO, where b > a);
/// - otherwise partial: x = (c² + a² − b²)/(2c), y = √(a² − x²),
///   A = a² acos(x/a) + b² acos((c − x)/b) − c y, fraction 1 − A/(π a²).
pub fn conical_fraction(
    sun: &Vector3<f64>,
    orbit_radius: f64,
    earth_half_angle: f64,
    sun_radius: f64,
    sun_distance: f64,
) -> f64 {
    // d = sun_distance ŝ + R e_z; the station→Earth direction is +e_z.
    let dx = sun_distance * sun.x;
    let dy = sun_distance * sun.y;
    let dz = sun_distance * sun.z + orbit_radius;
    let lateral = (dx * dx + dy * dy).sqrt();
    let distance = (lateral * lateral + dz * dz).sqrt();
    let c = lateral.atan2(dz);
    let b = earth_half_angle;
    let a = (sun_radius / distance).min(1.0).asin();
    if c >= a + b {
        1.0
    } else if c <= b - a {
        0.0
    } else if c <= a - b {
        1.0 - (b * b) / (a * a)
    } else {
        let x = (c * c + a * a - b * b) / (2.0 * c);
        let y = (a * a - x * x).max(0.0).sqrt();
        let area = a * a * (x / a).clamp(-1.0, 1.0).acos()
            + b * b * ((c - x) / b).clamp(-1.0, 1.0).acos()
            - c * y;
        (1.0 - area / (std::f64::consts::PI * a * a)).clamp(0.0, 1.0)
    }
}
