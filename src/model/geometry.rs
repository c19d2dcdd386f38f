//! Cable attachment layout (Sec. 4.3, Fig. 6; SPEC §3).
//!
//! Fig. 6 of the paper is missing; SPEC §3 fixes the layout that reproduces every Sec. 4.1/5.3
//! figure:
//! - antenna points (body frame b, disc of radius R_B in the X_bY_b plane):
//!   U = R_B (±sin φ, cos φ, 0), on the rim at angle φ from +Y_b;
//! - concentrator points (frame 1, sphere of radius R_1, central axis Y_1):
//!   V = R_1 (cos λ cos ψ, sin λ, cos λ sin ψ) with ψ = θ, 180°−θ, 180°+θ, 360°−θ for the up
//!   cables 1…4; up cable j uses the antenna point on its own x side (sign of cos ψ_j);
//! - down cables 5…8 are the point reflections: U_{j+4} = −U_j, V_{j+4} = −V_j, hence
//!   L_{j+4} ≡ L_j and F_{j+4} ≡ F_j.
//!
//! Cable index j = 1…8 in the paper is array index j − 1 here.

use nalgebra::Vector3;

use super::parameters::check_field;
use super::{CABLE_COUNT, ParameterError, Parameters};

/// The eight attachment-point pairs of SPEC §3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableGeometry {
    antenna_points: [Vector3<f64>; CABLE_COUNT],
    concentrator_points: [Vector3<f64>; CABLE_COUNT],
}

impl CableGeometry {
    /// Layout from φ, θ (azimuth), λ (latitude) in rad and the radii R_1 (concentrator sphere),
    /// R_B (antenna disc) in m.
    ///
    /// Errors: [`ParameterError::NonFinite`] for NaN/∞, [`ParameterError::OutOfRange`] for an
    /// angle outside the open interval (0, π/2) or a radius ≤ 0; `name` is `phi`, `theta`,
    /// `latitude`, `concentrator_radius` or `antenna_radius` (the [`Parameters`] field names).
    pub fn new(
        phi: f64,
        theta: f64,
        latitude: f64,
        concentrator_radius: f64,
        antenna_radius: f64,
    ) -> Result<Self, ParameterError> {
        check_field("phi", phi)?;
        check_field("theta", theta)?;
        check_field("latitude", latitude)?;
        check_field("concentrator_radius", concentrator_radius)?;
        check_field("antenna_radius", antenna_radius)?;

        let (sin_phi, cos_phi) = phi.sin_cos();
        let (sin_lat, cos_lat) = latitude.sin_cos();
        let (sin_th, cos_th) = theta.sin_cos();
        let mut antenna_points = [Vector3::zeros(); CABLE_COUNT];
        let mut concentrator_points = [Vector3::zeros(); CABLE_COUNT];
        // (cos ψ, sin ψ) for ψ = θ, 180° − θ, 180° + θ, 360° − θ (exact signs, no rounding).
        let azimuths = [
            (cos_th, sin_th),
            (-cos_th, sin_th),
            (-cos_th, -sin_th),
            (cos_th, -sin_th),
        ];
        for (j, (cos_psi, sin_psi)) in azimuths.into_iter().enumerate() {
            let side = cos_psi.signum();
            let u = antenna_radius * Vector3::new(side * sin_phi, cos_phi, 0.0);
            let v =
                concentrator_radius * Vector3::new(cos_lat * cos_psi, sin_lat, cos_lat * sin_psi);
            antenna_points[j] = u;
            concentrator_points[j] = v;
            antenna_points[j + 4] = -u;
            concentrator_points[j + 4] = -v;
        }
        Ok(Self {
            antenna_points,
            concentrator_points,
        })
    }

    /// The layout of a parameter set (`phi`, `theta`, `latitude`, `concentrator_radius`,
    /// `antenna_radius`).
    pub fn from_parameters(parameters: &Parameters) -> Result<Self, ParameterError> {
        Self::new(
            parameters.phi,
            parameters.theta,
            parameters.latitude,
            parameters.concentrator_radius,
            parameters.antenna_radius,
        )
    }

    /// Antenna attachment points U_j, body frame b (m).
    pub fn antenna_points(&self) -> &[Vector3<f64>; CABLE_COUNT] {
        &self.antenna_points
    }

    /// Concentrator attachment points V_j^1, concentrator frame 1 (m).
    pub fn concentrator_points(&self) -> &[Vector3<f64>; CABLE_COUNT] {
        &self.concentrator_points
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn down_cables_are_point_reflections() {
        let g = CableGeometry::from_parameters(&Parameters::default()).unwrap();
        for j in 0..4 {
            assert_eq!(g.antenna_points()[j + 4], -g.antenna_points()[j]);
            assert_eq!(g.concentrator_points()[j + 4], -g.concentrator_points()[j]);
            assert!((g.concentrator_points()[j].norm() - 1500.0).abs() < 1e-9);
            assert!((g.antenna_points()[j].norm() - 500.0).abs() < 1e-9);
            // Up cable j uses the antenna point on its own x side.
            assert_eq!(
                g.antenna_points()[j].x.signum(),
                g.concentrator_points()[j].x.signum()
            );
        }
    }
}
