//! Wrench capacity margin at one instant (SPEC §11): how far the required wrench is from the
//! boundary of what the cables can supply.
//!
//! # Available wrench set
//!
//! With the structure matrix `J_b` (6 × m, Eq. 26, body frame b, moments about O_b) and the
//! tension bounds of Eq. 28, the available wrench set is the zonotope
//!
//! ```text
//!   Z = { J_b F : F_min ≤ F_j ≤ F_max }  =  ĉ ⊕ Σ_j [−r, r] ĵ_j,    ĉ = J_b F_mid 1,  r = (F_max − F_min)/2,
//! ```
//!
//! written in the **scaled wrench** `ŵ = (F, T/ℓ)` (N): force in N, torque divided by a length ℓ
//! ([`WrenchNorm`]; SPEC §11 takes ℓ = R_1 = `concentratorRadius`), so that the Euclidean norm
//! of `ŵ` is a force. `ĵ_j` are the scaled columns `(l_j, (V_j^b × l_j)/ℓ)`.
//!
//! # Capacity margin (hyperplane shifting)
//!
//! Every facet of `Z` is parallel to 5 linearly independent columns `ĵ_j`, j ∈ S (|S| = 5); with
//! `n_S` the unit normal to them, the two facets are `±n_S · x ≤ b_S^±`,
//! `b_S^± = ±n_S·ĉ + r Σ_j |n_S·ĵ_j|` (Bouchard, Gosselin & Moore's hyperplane shifting). The
//! signed margin is
//!
//! ```text
//!   s = min_{S, ±} ( b_S^± − (±n_S)·ŵ ) = min_S ( r Σ_j |n_S·ĵ_j| − |n_S·(ĉ − ŵ)| )     [N],
//! ```
//!
//! over every 5-subset of rank 5: C(8, 5) = 56 normals for 8 cables, C(m, 5) for m cables
//! (m ≥ 6). Inside `Z`, `s` is the Euclidean distance of `ŵ` to the boundary of `Z`; outside it is
//! negative: the offset of the most violated facet (not the distance to `Z`). Subsets whose
//! columns are dependent (parallel cables, zero columns) define no facet and are skipped; that is
//! safe because `b(n) − n·ŵ` with `b` the support function is an upper bound of `s` for *every*
//! unit `n`, and the facets of a degenerate subset are limits of the others.
//!
//! The normals are computed without determinants. For 8 cables with a well-conditioned `J_b`
//! (pivot ratio ≥ 1e-6) they come from the 2-D kernel of `J_b` (Gale duality, ≈ 40 flops per
//! facet; see `Dual`). Otherwise (any m, or near the singular instants) a depth-first walk over
//! the subsets in lexicographic order keeps an orthonormal basis of the orthogonal complement of
//! the columns chosen so far (one Householder step per added column, shared by all subsets with
//! that prefix), so that at depth 5 one unit vector — the normal — is left. Both give the same
//! facets (tested). Stack arrays only: no heap allocation for any m. A search in time may take
//! the kernel path down to the rank test instead ([`MarginAccuracy::Search`]; its error there
//! is stated and tested), and evaluates the instant it reports at [`MarginAccuracy::Reported`].
//!
//! # Rank-deficient `J_b` (the singular instants of SPEC §6)
//!
//! When the shared rank test ([`super::tension::structure_rank`], the same one the allocators
//! use) finds rank `J_b` = r < 6, `Z` is flat. The margin is then computed within the range of
//! `Ĵ_b` (hyperplane shifting over (r − 1)-subsets in r-dimensional coordinates), giving the
//! in-range margin `s_in`, and `s = min(s_in, 0) − |P_⊥ ŵ|` (≤ 0; `P_⊥` the projection off the
//! range): a flat `Z` has no interior, and a wrench off its range is not available. With 8
//! cables and r = 5 (the singular instants themselves) the 4-subset normals come from the 3-D
//! kernel in `Z`'s range coordinates (`Dual::flat`; ≈ 100 flops per facet), whose
//! conditioning is that of the 5 remaining singular values; tested against a brute force in
//! the range.
//!
//! # Feasibility and the margin
//!
//! [`CapacityMargin::tolerance`] is the tolerance of the shared equality rule
//! ([`super::tension::verify`]) expressed in this norm:
//! `τ = ε_rel ‖ŵ‖ + ‖(ε_floor ‖J_F‖_F F_s, ε_floor ‖J_T‖_F F_s / ℓ)‖`, `F_s = max(|F_min|, |F_max|)`.
//! Then, for the exact allocator and the feasibility rule [`super::tension::is_feasible`]:
//! `s ≥ 0 ⇒ feasible` and `feasible ⇒ s ≥ −τ` (a feasible answer has a scaled residual ≤ τ, and
//! for a point outside `Z` the most violated facet offset is at most its distance to `Z`).
//! [`CapacityMargin::is_available`] is `s ≥ −τ`; only in the band `−τ ≤ s < 0` can it differ
//! from the allocator's verdict.
//!
//! # Directional margin
//!
//! For a force direction d (body frame, zero torque) and `W` available (`s ≥ −τ`), the largest
//! `σ ≥ 0` with `W + σ (d, 0) ∈ Z`:
//! `σ = min_{S, ±: ±n_S·d̂ > 0} (b_S^± − (±n_S)·ŵ) / (±n_S·d̂)` (clamped at 0), `d̂ = (d/|d|, 0)`.
//! It is the largest additional force along d that the cables carry, all of `[0, σ]` included.
//! If `W` itself is not available the answer is `σ = 0` with
//! [`DirectionalMargin::wrench_available`] false. For the Sun use d = −ŝ^b (SRP pushes away
//! from the Sun); for the body axes ±X_b, ±Y_b, ±Z_b.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra

use nalgebra::{SMatrix, Vector3};
use thiserror::Error;

mod dual;
mod walk;

use self::dual::Dual;
use super::Wrench;
use super::tension::verify::{block_norms, factor_transpose};
use super::tension::{EQUALITY_FLOOR, EQUALITY_TOLERANCE};

/// Wrench components (degrees of freedom of the platform).
const DOF: usize = 6;

/// A 5-subset (in general an (r − 1)-subset) is degenerate when an added column keeps less
/// than this fraction of its norm off the span of the columns before it (walk), or when the
/// two kernel rows of its complement are parallel to this relative tolerance (8-cable path).
const SUBSET_RANK_TOL: f64 = 1e-10;

/// For [`MarginAccuracy::Reported`] the 8-cable path is used when the pivot ratio of `J_bᵀ`
/// (≈ σ_min/σ_max) is at least this; below it the walk (accurate for any conditioning) is used.
const DUAL_MIN_PIVOT_RATIO: f64 = 1e-6;

/// Where a [`WrenchZonotope`] may use the 8-cable kernel path (`Dual`).
///
/// The kernel path forms each normal from the columns of `(Ĵ_bᵀ)⁺`, so its relative error
/// grows like ε/ρ with ρ the pivot ratio of `J_bᵀ` (≈ σ_min/σ_max); the walk's does not grow.
/// Measured on the paper's layout (50°, 60°, λ 60°) around its singular instant t ≈ 1.5581 h,
/// kernel path against walk: relative difference ≤ 1.1e-10 from 100 s down to 0.3 s from the
/// instant, ≤ 4e-9 at 10 ms (ρ near the rank test's 1e-10), while the walk costs ≈ 5× more
/// (6.5 µs against 1.3 µs per instant). The paper's layout has ρ < 1e-6 within ≈ 100 s of each
/// of its four singular instants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MarginAccuracy {
    /// The kernel path only where ρ ≥ 1e-6 (error ≲ 1e-10 relative), else the walk: every
    /// margin the product reports.
    #[default]
    Reported,
    /// The kernel path at every full rank that passes the shared rank test (ρ ≥ 1e-10): only
    /// for locating a minimum in time ([`crate::model::interval`],
    /// [`crate::analysis::continuous`]); the located instant is then evaluated `Reported`.
    Search,
}

impl MarginAccuracy {
    /// The smallest pivot ratio at which the kernel path is used.
    fn dual_min_pivot_ratio(self) -> f64 {
        match self {
            Self::Reported => DUAL_MIN_PIVOT_RATIO,
            Self::Search => 0.0, // every rank-6 factorisation (pivot ratio ≥ RANK_TOL)
        }
    }
}

/// Invalid input of the capacity margin. Every variant names the offending value.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum CapacityError {
    /// Fewer cables than the 6 degrees of freedom: the zonotope has no facets in the sense of
    /// SPEC §11.
    #[error("{cables} cables: the capacity margin needs at least 6 (one per degree of freedom)")]
    TooFewCables { cables: usize },
    /// `F_min > F_max`: the tension box is empty.
    #[error("tension bounds inverted: F_min = {min} N > F_max = {max} N")]
    InvertedBounds { min: f64, max: f64 },
    /// NaN or ±∞ in a tension bound.
    #[error("tension bounds not finite: F_min = {min} N, F_max = {max} N")]
    NonFiniteBounds { min: f64, max: f64 },
    /// NaN or ±∞ in `J_b`.
    #[error("structure matrix entry ({row}, {column}) is not finite: {value}")]
    NonFiniteStructure {
        row: usize,
        column: usize,
        value: f64,
    },
    /// NaN or ±∞ in the wrench.
    #[error("wrench component {index} is not finite: {value}")]
    NonFiniteWrench { index: usize, value: f64 },
    /// NaN or ±∞ in the direction.
    #[error("direction component {index} is not finite: {value}")]
    NonFiniteDirection { index: usize, value: f64 },
    /// The direction is the zero vector.
    #[error("direction is the zero vector")]
    ZeroDirection,
    /// The torque length of the wrench norm is not finite and positive.
    #[error("wrench norm length must be finite and > 0 m, got {length}")]
    InvalidLength { length: f64 },
}

/// The scaled wrench norm: `‖ŵ‖ = ‖(F, T/ℓ)‖` (N) for a wrench `(F, T)` in N, N·m (body frame,
/// about O_b). SPEC §11: ℓ = R_1 (`concentratorRadius`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchNorm {
    length: f64,
}

impl WrenchNorm {
    /// The norm with torque length `length` (m), finite and > 0.
    pub fn new(length: f64) -> Result<Self, CapacityError> {
        if length.is_finite() && length > 0.0 {
            Ok(Self { length })
        } else {
            Err(CapacityError::InvalidLength { length })
        }
    }

    /// ℓ (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// `ŵ = (F, T/ℓ)`.
    pub fn scale(&self, w: &Wrench) -> [f64; 6] {
        let mut s = [0.0; 6];
        for i in 0..6 {
            s[i] = if i < 3 { w[i] } else { w[i] / self.length };
        }
        s
    }

    /// `‖ŵ‖` (N).
    pub fn norm(&self, w: &Wrench) -> f64 {
        self.scale(w).iter().map(|v| v * v).sum::<f64>().sqrt()
    }
}

/// The facet of `Z` that limits a margin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitingFacet {
    /// The cables (0-based) the facet is parallel to; the first `rank − 1` entries are used.
    pub cables: [usize; 5],
    /// Outward unit normal in the scaled wrench space `(F, T/ℓ)` (in the range of `Ĵ_b` when
    /// it is rank deficient).
    pub normal: [f64; 6],
}

/// The capacity margin of one wrench (module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CapacityMargin {
    /// `s` (N, scaled wrench norm): distance to the boundary of `Z` inside, the most violated
    /// facet offset (negative) outside. Never NaN.
    pub value: f64,
    /// `τ`: the equality rule's tolerance in this norm (N); see the module documentation.
    pub tolerance: f64,
    /// The facet attaining the minimum (`None` when `Z` is a point).
    pub limiting: Option<LimitingFacet>,
    /// rank of `J_b` by the shared rank test.
    pub rank: usize,
    /// Facet directions used (5-subsets of rank 5, or (rank − 1)-subsets when flat).
    pub facets: usize,
    /// Subsets skipped as degenerate.
    pub degenerate_subsets: usize,
    /// `|P_⊥ ŵ|`: the part of `ŵ` off the range of `Ĵ_b` (0 when rank 6).
    pub off_range: f64,
}

impl CapacityMargin {
    /// `s ≥ −τ`: the wrench is available up to the equality rule's tolerance.
    pub fn is_available(&self) -> bool {
        self.value >= -self.tolerance
    }
}

/// The directional margin of one wrench along one force direction (module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionalMargin {
    /// σ ≥ 0 (N): every `W + σ' (d, 0)`, `0 ≤ σ' ≤ σ`, is available. 0 when `W` is not.
    pub sigma: f64,
    /// `W` itself is available (`s ≥ −τ`).
    pub wrench_available: bool,
    /// The facet that stops the ray (`None` when `W` is not available, `Z` is a point, or the
    /// direction leaves the range of a flat `Z`).
    pub limiting: Option<LimitingFacet>,
}

/// The available wrench set `Z = {J_b F : F_min ≤ F ≤ F_max}` of one instant, in the scaled
/// wrench coordinates (module documentation). Build once per instant, query any number of
/// wrenches and directions. Fixed-size, no heap allocation.
#[derive(Debug, Clone, Copy)]
pub struct WrenchZonotope<const M: usize> {
    /// Scaled columns `ĵ_j` in range coordinates (first `dim` entries).
    cols: [[f64; 6]; M],
    /// Orthonormal basis of the range of `Ĵ_b` (rows, first `dim`), identity when rank 6.
    range: [[f64; 6]; 6],
    /// Center `ĉ` in range coordinates.
    center: [f64; 6],
    half_width: f64,
    dim: usize,
    norm: WrenchNorm,
    /// `‖(ε_floor ‖J_F‖_F F_s, ε_floor ‖J_T‖_F F_s / ℓ)‖` (N).
    floor: f64,
    /// Data of the 8-cable path (rank 6, well conditioned).
    dual: Option<Dual<M>>,
}

fn dot(a: &[f64; 6], b: &[f64; 6], n: usize) -> f64 {
    let mut s = 0.0;
    for i in 0..n {
        s += a[i] * b[i];
    }
    s
}

/// Per-query state of the facet walk.
struct Query<'a, const K: usize> {
    /// `ĉ − ŵ` in range coordinates.
    offset: [f64; 6],
    /// Directions `d̂` in range coordinates (unit in 6-D; their range part).
    dirs: &'a [[f64; 6]; K],
    margin: f64,
    margin_facet: Option<LimitingFacet>,
    sigma: [f64; K],
    sigma_facet: [Option<LimitingFacet>; K],
    facets: usize,
}

impl<const M: usize> WrenchZonotope<M> {
    /// `Z` for the structure matrix `structure` (6 × M, body frame, about O_b), tension bounds
    /// `[min, max]` (N) and the wrench norm `norm`, at [`MarginAccuracy::Reported`].
    pub fn new(
        structure: &SMatrix<f64, 6, M>,
        min: f64,
        max: f64,
        norm: WrenchNorm,
    ) -> Result<Self, CapacityError> {
        Self::with_accuracy(structure, min, max, norm, MarginAccuracy::Reported)
    }

    /// [`Self::new`] at the given [`MarginAccuracy`].
    pub fn with_accuracy(
        structure: &SMatrix<f64, 6, M>,
        min: f64,
        max: f64,
        norm: WrenchNorm,
        accuracy: MarginAccuracy,
    ) -> Result<Self, CapacityError> {
        if M < DOF {
            return Err(CapacityError::TooFewCables { cables: M });
        }
        if !min.is_finite() || !max.is_finite() {
            return Err(CapacityError::NonFiniteBounds { min, max });
        }
        if min > max {
            return Err(CapacityError::InvertedBounds { min, max });
        }
        for column in 0..M {
            for row in 0..6 {
                let value = structure[(row, column)];
                if !value.is_finite() {
                    return Err(CapacityError::NonFiniteStructure { row, column, value });
                }
            }
        }
        let ell = norm.length;
        let mut scaled = [[0.0; 6]; M];
        for (j, col) in scaled.iter_mut().enumerate() {
            for i in 0..6 {
                col[i] = if i < 3 {
                    structure[(i, j)]
                } else {
                    structure[(i, j)] / ell
                };
            }
        }
        let qr = factor_transpose(structure); // the shared rank test's factorisation
        let rank = qr.rank;
        let mut range = [[0.0; 6]; 6];
        let mut cols = [[0.0; 6]; M];
        if rank == DOF {
            for (i, r) in range.iter_mut().enumerate() {
                r[i] = 1.0;
            }
            cols = scaled;
        } else {
            // Orthonormal basis of the range: `rank` steps of column-pivoted Gram–Schmidt.
            let mut resid = scaled;
            for k in 0..rank {
                let (mut best, mut best_n2) = (0, -1.0);
                for (j, c) in resid.iter().enumerate() {
                    let n2 = dot(c, c, 6);
                    if n2 > best_n2 {
                        best_n2 = n2;
                        best = j;
                    }
                }
                let nrm = best_n2.max(0.0).sqrt();
                if nrm == 0.0 {
                    break;
                }
                let mut q = resid[best];
                for v in q.iter_mut() {
                    *v /= nrm;
                }
                // Re-orthogonalise against the earlier vectors (twice is enough).
                for _ in 0..2 {
                    for prev in range.iter().take(k) {
                        let p = dot(prev, &q, 6);
                        for i in 0..6 {
                            q[i] -= p * prev[i];
                        }
                    }
                    let n = dot(&q, &q, 6).sqrt();
                    for v in q.iter_mut() {
                        *v /= n;
                    }
                }
                range[k] = q;
                for c in resid.iter_mut() {
                    let p = dot(&q, c, 6);
                    for i in 0..6 {
                        c[i] -= p * q[i];
                    }
                }
            }
            for (c, s) in cols.iter_mut().zip(&scaled) {
                for k in 0..rank {
                    c[k] = dot(&range[k], s, 6);
                }
            }
        }
        let mid = 0.5 * (min + max);
        let mut center = [0.0; 6];
        for c in &cols {
            for k in 0..rank {
                center[k] += c[k] * mid;
            }
        }
        let [jf, jt] = block_norms(structure);
        let fs = min.abs().max(max.abs());
        let floor = (EQUALITY_FLOOR * jf * fs).hypot(EQUALITY_FLOOR * jt * fs / ell);
        let dual = match rank {
            DOF => Dual::new(&qr, ell, accuracy.dual_min_pivot_ratio()),
            5 => Dual::flat(&cols, accuracy.dual_min_pivot_ratio()),
            _ => None,
        };
        Ok(Self {
            cols,
            range,
            center,
            half_width: 0.5 * (max - min),
            dim: rank,
            norm,
            floor,
            dual,
        })
    }

    /// rank of `J_b` by the shared rank test (6 for a full-dimensional `Z`).
    pub fn rank(&self) -> usize {
        self.dim
    }

    /// The wrench norm.
    pub fn norm(&self) -> WrenchNorm {
        self.norm
    }

    /// The capacity margin `s` of the wrench `w` (N, N·m; body frame, about O_b).
    pub fn margin(&self, w: &Wrench) -> Result<CapacityMargin, CapacityError> {
        Ok(self.margins(w, &[])?.0)
    }

    /// The directional margin of `w` along the force direction `d` (body frame; normalised).
    pub fn directional_margin(
        &self,
        w: &Wrench,
        d: &Vector3<f64>,
    ) -> Result<DirectionalMargin, CapacityError> {
        Ok(self.margins(w, &[*d])?.1[0])
    }

    /// The capacity margin and the directional margins along `K` force directions, in one walk
    /// over the facets.
    pub fn margins<const K: usize>(
        &self,
        w: &Wrench,
        directions: &[Vector3<f64>; K],
    ) -> Result<(CapacityMargin, [DirectionalMargin; K]), CapacityError> {
        for (index, &value) in w.iter().enumerate() {
            if !value.is_finite() {
                return Err(CapacityError::NonFiniteWrench { index, value });
            }
        }
        let mut dirs = [[0.0; 6]; K];
        let mut dir_off_range = [0.0; K];
        for (k, d) in directions.iter().enumerate() {
            for (index, &value) in d.iter().enumerate() {
                if !value.is_finite() {
                    return Err(CapacityError::NonFiniteDirection { index, value });
                }
            }
            let n = d.norm();
            if n == 0.0 {
                return Err(CapacityError::ZeroDirection);
            }
            let full = [d[0] / n, d[1] / n, d[2] / n, 0.0, 0.0, 0.0];
            let (coords, off) = self.range_coordinates(&full);
            dirs[k] = coords;
            dir_off_range[k] = off;
        }
        let what = self.norm.scale(w);
        let w_norm = dot(&what, &what, 6).sqrt();
        let (wc, off_range) = self.range_coordinates(&what);
        let mut offset = [0.0; 6];
        for i in 0..self.dim {
            offset[i] = self.center[i] - wc[i];
        }
        let mut q = Query {
            offset,
            dirs: &dirs,
            margin: f64::INFINITY,
            margin_facet: None,
            sigma: [f64::INFINITY; K],
            sigma_facet: [None; K],
            facets: 0,
        };
        if let Some(dual) = &self.dual {
            self.dual_walk(dual, &mut q);
        } else if self.dim > 0 {
            let mut basis = [[0.0; 6]; 6];
            for (i, b) in basis.iter_mut().enumerate().take(self.dim) {
                b[i] = 1.0;
            }
            let mut subset = [usize::MAX; 5];
            self.descend(0, 0, &basis, &mut subset, &mut q);
        }
        let total = if self.dim == 0 {
            0
        } else {
            binomial(M, self.dim - 1)
        };
        let tolerance = EQUALITY_TOLERANCE * w_norm + self.floor;
        // s_in: no facet at all only when Z is a point (rank 0) — then s_in = 0 (the point).
        let s_in = if q.margin.is_finite() { q.margin } else { 0.0 };
        let value = if self.dim == DOF {
            s_in
        } else {
            s_in.min(0.0) - off_range
        };
        let margin = CapacityMargin {
            value,
            tolerance,
            limiting: q.margin_facet.map(|f| self.lift(f)),
            rank: self.dim,
            facets: q.facets,
            degenerate_subsets: total - q.facets,
            off_range,
        };
        let available = margin.is_available();
        let mut out = [DirectionalMargin {
            sigma: 0.0,
            wrench_available: available,
            limiting: None,
        }; K];
        for k in 0..K {
            let leaves_range = dir_off_range[k] > EQUALITY_TOLERANCE;
            if available && !leaves_range && q.sigma[k].is_finite() {
                out[k].sigma = q.sigma[k].max(0.0);
                out[k].limiting = q.sigma_facet[k].map(|f| self.lift(f));
            }
        }
        Ok((margin, out))
    }

    /// Coordinates of a scaled 6-vector in the range basis and the norm of its part off the
    /// range.
    fn range_coordinates(&self, v: &[f64; 6]) -> ([f64; 6], f64) {
        if self.dim == DOF {
            return (*v, 0.0);
        }
        let mut c = [0.0; 6];
        let mut rest = *v;
        for k in 0..self.dim {
            c[k] = dot(&self.range[k], v, 6);
            for i in 0..6 {
                rest[i] -= c[k] * self.range[k][i];
            }
        }
        (c, dot(&rest, &rest, 6).sqrt())
    }

    /// A facet normal from range coordinates to the scaled 6-D space.
    fn lift(&self, f: LimitingFacet) -> LimitingFacet {
        if self.dim == DOF {
            return f;
        }
        let mut n = [0.0; 6];
        for k in 0..self.dim {
            for i in 0..6 {
                n[i] += f.normal[k] * self.range[k][i];
            }
        }
        LimitingFacet { normal: n, ..f }
    }
}

/// `C(n, k)` (small arguments; saturating).
fn binomial(n: usize, k: usize) -> usize {
    if k > n {
        return 0;
    }
    let k = k.min(n - k);
    let mut c: usize = 1;
    for i in 0..k {
        c = c.saturating_mul(n - i) / (i + 1);
    }
    c
}

/// Convenience: the capacity margin of `w` for `structure`, bounds `[min, max]` and the norm of
/// length `length` (SPEC §11: ℓ = R_1).
pub fn capacity_margin<const M: usize>(
    structure: &SMatrix<f64, 6, M>,
    w: &Wrench,
    min: f64,
    max: f64,
    length: f64,
) -> Result<CapacityMargin, CapacityError> {
    WrenchZonotope::new(structure, min, max, WrenchNorm::new(length)?)?.margin(w)
}
