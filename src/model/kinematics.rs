//! Cable kinematics (Sec. 4.1, Eqs. 17–23, 26; SPEC §4).
//!
//! CONTRACT (skeleton): implementation by the physics-core owner.

use nalgebra::SMatrix;

/// The structure matrix `J_b` (Eq. 26), 6 × 8: column j = `[l_j ; r_j × l_j]` in body
/// coordinates, moments about O_b. The cable wrench on the concentrator is `J_b F`.
pub type StructureMatrix = SMatrix<f64, 6, { super::CABLE_COUNT }>;
