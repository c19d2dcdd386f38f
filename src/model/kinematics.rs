//! Cable kinematics (Sec. 4.1, Eqs. 17–23, 26; SPEC §4).
//!
//! All vectors in body coordinates (frame b), moments about O_b:
//! - Eq. 18: V_j^b = r_1^b + A^(b1) V_j^1 (A^(b1) = A^(1b)ᵀ);
//! - Eq. 17: L_j = |U_j − V_j^b|, unit vector l_j = (U_j − V_j^b)/L_j from the concentrator point
//!   to the antenna point (the direction in which cable j pulls the concentrator);
//! - Eq. 26: column j of J_b = [l_j ; V_j^b × l_j]; the cable wrench on the concentrator is J_b F;
//! - Eqs. 19–21 are the paper's derivation of L̇ (time derivative of Eq. 17, projected on l_j);
//!   their result, Eqs. 22–23 corrected: L̇ = −J_bᵀ q̇ with the twist q̇ = [ṙ_1^b ; ω_1/b^b] (concentrator
//!   velocity and angular velocity relative to b, body coordinates). Because J_b takes moments
//!   about O_b, the translational part is, strictly, the velocity of the concentrator point
//!   momentarily at O_b, ṙ_1 − ω_1/b × r_1; it equals ṙ_1 for the model's r_1 = 0.

use nalgebra::{Matrix3, SMatrix, Vector3, Vector6};

use super::CABLE_COUNT;
use super::geometry::CableGeometry;

/// The structure matrix `J_b` (Eq. 26), 6 × 8: column j = `[l_j ; r_j × l_j]` in body
/// coordinates, moments about O_b. The cable wrench on the concentrator is `J_b F`.
pub type StructureMatrix = SMatrix<f64, 6, { super::CABLE_COUNT }>;

/// Cable state at one concentrator pose (Eqs. 17, 18, 26), body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableState {
    /// L_j (m), Eq. 17.
    pub lengths: [f64; CABLE_COUNT],
    /// l_j, unit vectors from the concentrator point towards the antenna point (b frame).
    pub unit_vectors: [Vector3<f64>; CABLE_COUNT],
    /// V_j^b, concentrator attachment points in b (m), Eq. 18.
    pub concentrator_points: [Vector3<f64>; CABLE_COUNT],
    /// J_b (Eq. 26).
    pub structure: StructureMatrix,
}

impl CableState {
    /// Cable state for the concentrator pose `r_1^b` (position of its centre in b, m) and
    /// `A^(1b)` (its attitude relative to b). Allocation free.
    pub fn new(
        geometry: &CableGeometry,
        concentrator_dcm: &Matrix3<f64>,
        concentrator_position: &Vector3<f64>,
    ) -> Self {
        let a_b1 = concentrator_dcm.transpose();
        let mut lengths = [0.0; CABLE_COUNT];
        let mut unit_vectors = [Vector3::zeros(); CABLE_COUNT];
        let mut concentrator_points = [Vector3::zeros(); CABLE_COUNT];
        let mut structure = StructureMatrix::zeros();
        for j in 0..CABLE_COUNT {
            let v = concentrator_position + a_b1 * geometry.concentrator_points()[j];
            let d = geometry.antenna_points()[j] - v;
            let length = d.norm();
            let l = d / length;
            let m = v.cross(&l);
            lengths[j] = length;
            unit_vectors[j] = l;
            concentrator_points[j] = v;
            structure
                .fixed_view_mut::<6, 1>(0, j)
                .copy_from(&Vector6::new(l.x, l.y, l.z, m.x, m.y, m.z));
        }
        Self {
            lengths,
            unit_vectors,
            concentrator_points,
            structure,
        }
    }

    /// L̇ = −J_bᵀ q̇ (Eqs. 22–23 corrected) for the twist q̇ = [ṙ_1^b ; ω_1/b^b] (m/s, rad/s),
    /// referenced at O_b (see the module docs).
    pub fn length_rates(&self, twist: &Vector6<f64>) -> [f64; CABLE_COUNT] {
        length_rates(&self.structure, twist)
    }
}

/// L̇ = −J_bᵀ q̇ (Eqs. 22–23 corrected), q̇ = [ṙ_1^b ; ω_1/b^b] (m/s, rad/s), body frame,
/// twist referenced at O_b.
pub fn length_rates(structure: &StructureMatrix, twist: &Vector6<f64>) -> [f64; CABLE_COUNT] {
    let rates = -(structure.transpose() * twist);
    let mut out = [0.0; CABLE_COUNT];
    out.copy_from_slice(rates.as_slice());
    out
}
