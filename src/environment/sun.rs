//! Sun direction in body coordinates (SPEC §1, §2, §10).

use nalgebra::Vector3;

/// Unit vector from the Earth's centre to the Sun in body coordinates,
/// ŝ^b = A^(bE) A^(ES) ŝ^S with ŝ^S = (cos λ_s, sin λ_s, 0) (SPEC §10):
///
/// ŝ^b = (c cos λ_s + s C sin λ_s, −S sin λ_s, −s cos λ_s + c C sin λ_s),
///
/// c = cos Φ, s = sin Φ of the orbit phase Φ = ω_E (t − t_0), C = cos ε, S = sin ε.
/// It has unit length for any finite inputs (to round-off).
pub fn sun_direction_body(
    orbit_phase: f64,
    sun_longitude: f64,
    cos_obliquity: f64,
    sin_obliquity: f64,
) -> Vector3<f64> {
    let (s, c) = orbit_phase.sin_cos();
    let (sl, cl) = sun_longitude.sin_cos();
    Vector3::new(
        c * cl + s * cos_obliquity * sl,
        -sin_obliquity * sl,
        -s * cl + c * cos_obliquity * sl,
    )
}
