//! Solar-radiation-pressure forces on a sphere and on a flat plate (SPEC §10;
//! Montenbruck & Gill, *Satellite Orbits*, §3.4.1).

use nalgebra::Vector3;

use super::parameters::Optics;

/// Force on a sphere of projected area `area` (m²) under pressure `pressure` (N/m², already
/// scaled by the illuminated fraction), `sun` the unit vector to the Sun:
/// F = −P A (1 + 4ρ_d/9) ŝ. Specular reflection adds no net force on a sphere.
pub fn sphere_force(pressure: f64, area: f64, optics: &Optics, sun: &Vector3<f64>) -> Vector3<f64> {
    -(pressure * area * (1.0 + 4.0 * optics.diffuse / 9.0)) * sun
}

/// Force on a flat plate of area `area` (m²) with unit normal `normal`; the face toward the
/// Sun is used (both faces share the optics), so with n' = sign(n·ŝ) n and cos θ = |n·ŝ|:
/// F = −P A cos θ [(1 − ρ_s) ŝ + 2(ρ_s cos θ + ρ_d/3) n']; zero edge-on (cos θ = 0).
pub fn plate_force(
    pressure: f64,
    area: f64,
    optics: &Optics,
    normal: &Vector3<f64>,
    sun: &Vector3<f64>,
) -> Vector3<f64> {
    let projection = normal.dot(sun);
    let cos_theta = projection.abs();
    let lit_normal = if projection >= 0.0 { *normal } else { -normal };
    let scale = pressure * area * cos_theta;
    -(scale * (1.0 - optics.specular)) * sun
        - (scale * 2.0 * (optics.specular * cos_theta + optics.diffuse / 3.0)) * lit_normal
}
