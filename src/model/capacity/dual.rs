//! The 8-cable facet normals from the 2-D kernel of `J_b` (Gale duality); see [`Dual`].

use super::super::tension::qr::ColPivQr;
use super::{LimitingFacet, Query, SUBSET_RANK_TOL, WrenchZonotope, dot};

/// A facet of the 8-cable path: complement triple T, `v_T`, `|n_S|`, outward sign.
type DualFacet = ([usize; 3], [f64; 3], f64, f64);

/// The 8-cable facet normals through the kernel of `Ĵ_b` (Gale duality). With `N` (8 × 2) an
/// orthonormal basis of `ker Ĵ_b = ker J_b` and `T` the 3 cables *not* in a 5-subset S, the
/// normal `n_S` is fixed by `v = Ĵ_bᵀ n_S`, which vanishes on S and is orthogonal to `N`:
/// `v_T = N_T,0 × N_T,1` (a 3-D cross product). Then `n_S·ĵ_j = v_j`, so
/// `r Σ_j |n_S·ĵ_j| = r Σ_{t∈T} |v_t|`, `n_S = Σ_{t∈T} v_t p_t` with `p_t` the columns of
/// `(Ĵ_bᵀ)⁺`, `|n_S|² = v_Tᵀ K_TT v_T` with `K = Gram(p_t)`, and `n_S·x = v_T·(Pᵀ x)_T`:
/// about 40 flops per facet.
#[derive(Debug, Clone, Copy)]
pub(super) struct Dual<const M: usize> {
    /// Rows of `N`: `null[j] = (N_j0, N_j1)`.
    null: [[f64; 2]; M],
    /// `p̂_t`, the columns of `(Ĵ_bᵀ)⁺` in scaled wrench coordinates.
    p: [[f64; 6]; M],
    /// `K_tt' = p̂_t·p̂_t'`.
    gram: [[f64; M]; M],
}

impl<const M: usize> Dual<M> {
    /// From the pivoted QR of the *unscaled* `J_bᵀ` (the shared rank test's factorisation):
    /// `ker Ĵ_b = ker J_b`, and with `Ĵ_b = S J_b` (S = diag(1, 1, 1, 1/ℓ, 1/ℓ, 1/ℓ)),
    /// `(Ĵ_bᵀ)⁺ = S⁻¹ (J_bᵀ)⁺ = S⁻¹ Π R⁻¹ Q_1ᵀ`. None below the pivot ratio `min_pivot_ratio`
    /// ([`super::MarginAccuracy`]).
    pub(super) fn new(qr: &ColPivQr<M, 6>, ell: f64, min_pivot_ratio: f64) -> Option<Self> {
        if M != 8 || qr.rank < 6 || qr.pivot_ratio < min_pivot_ratio {
            return None;
        }
        // Q explicitly: column k = Q e_k.
        let mut q = [[0.0; M]; M];
        for (k, col) in q.iter_mut().enumerate() {
            col[k] = 1.0;
        }
        qr.apply_q_many(&mut q, M);
        let mut null = [[0.0; 2]; M];
        let mut p = [[0.0; 6]; M];
        for t in 0..M {
            null[t] = [q[6][t], q[7][t]];
            // y = R⁻¹ q_t (back substitution), p̂_t = S⁻¹ Π y.
            let mut y = [0.0; 6];
            for k in (0..6).rev() {
                let mut acc = q[k][t];
                for c in k + 1..6 {
                    acc -= qr.r(k, c) * y[c];
                }
                y[k] = acc * qr.inv_diag[k];
            }
            for k in 0..6 {
                let i = qr.perm[k];
                p[t][i] = if i < 3 { y[k] } else { y[k] * ell };
            }
        }
        let mut gram = [[0.0; M]; M];
        for a in 0..M {
            for b in a..M {
                let v = dot(&p[a], &p[b], 6);
                gram[a][b] = v;
                gram[b][a] = v;
            }
        }
        Some(Self { null, p, gram })
    }

    /// `(P̂ᵀ x)_t = p̂_t · x` for all t.
    fn coefficients(&self, x: &[f64; 6]) -> [f64; M] {
        let mut out = [0.0; M];
        for (o, p) in out.iter_mut().zip(&self.p) {
            *o = dot(p, x, 6);
        }
        out
    }

    /// The unit normal `n_S` (scaled space) of the facet whose complement is `t`, and `S`.
    fn facet(&self, t: [usize; 3], v: [f64; 3], norm: f64, sign: f64) -> LimitingFacet {
        let mut normal = [0.0; 6];
        for (vt, &ti) in v.iter().zip(&t) {
            for (n, pk) in normal.iter_mut().zip(&self.p[ti]) {
                *n += vt * pk;
            }
        }
        for x in normal.iter_mut() {
            *x *= sign / norm;
        }
        let mut cables = [0usize; 5];
        let mut n = 0;
        for j in 0..M {
            if !t.contains(&j) && n < 5 {
                cables[n] = j;
                n += 1;
            }
        }
        LimitingFacet { cables, normal }
    }
}

impl<const M: usize> WrenchZonotope<M> {
    /// All facets of the 8-cable path ([`Dual`]): one triple `T` (the complement of S) each.
    pub(super) fn dual_walk<const K: usize>(&self, dual: &Dual<M>, q: &mut Query<'_, K>) {
        let z = dual.coefficients(&q.offset);
        let mut u = [[0.0; M]; K];
        for k in 0..K {
            u[k] = dual.coefficients(&q.dirs[k]);
        }
        let nl = &dual.null;
        let mut best: Option<DualFacet> = None;
        let mut best_sigma: [Option<DualFacet>; K] = [None; K];
        for a in 0..M {
            for b in a + 1..M {
                for c in b + 1..M {
                    let (x, y) = (
                        [nl[a][0], nl[b][0], nl[c][0]],
                        [nl[a][1], nl[b][1], nl[c][1]],
                    );
                    let v = [
                        x[1] * y[2] - x[2] * y[1],
                        x[2] * y[0] - x[0] * y[2],
                        x[0] * y[1] - x[1] * y[0],
                    ];
                    let vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                    let xx = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
                    let yy = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
                    if vv.is_nan() || vv <= SUBSET_RANK_TOL * SUBSET_RANK_TOL * xx * yy {
                        continue;
                    }
                    let t = [a, b, c];
                    let gm = &dual.gram;
                    let n2 = v[0] * v[0] * gm[a][a]
                        + v[1] * v[1] * gm[b][b]
                        + v[2] * v[2] * gm[c][c]
                        + 2.0
                            * (v[0] * v[1] * gm[a][b]
                                + v[0] * v[2] * gm[a][c]
                                + v[1] * v[2] * gm[b][c]);
                    let norm = n2.max(0.0).sqrt();
                    if norm.is_nan() || norm <= 0.0 {
                        continue;
                    }
                    q.facets += 1;
                    let reach = self.half_width * (v[0].abs() + v[1].abs() + v[2].abs());
                    let ad = v[0] * z[a] + v[1] * z[b] + v[2] * z[c];
                    let gap = (reach - ad.abs()) / norm;
                    if gap < q.margin {
                        q.margin = gap;
                        best = Some((t, v, norm, if ad <= 0.0 { 1.0 } else { -1.0 }));
                    }
                    for k in 0..K {
                        let delta = v[0] * u[k][a] + v[1] * u[k][b] + v[2] * u[k][c];
                        let (room, sign) = if delta > 0.0 {
                            ((reach + ad) / delta, 1.0)
                        } else if delta < 0.0 {
                            ((reach - ad) / -delta, -1.0)
                        } else {
                            continue;
                        };
                        if room < q.sigma[k] {
                            q.sigma[k] = room;
                            best_sigma[k] = Some((t, v, norm, sign));
                        }
                    }
                }
            }
        }
        q.margin_facet = best.map(|(t, v, n, s)| dual.facet(t, v, n, s));
        for k in 0..K {
            q.sigma_facet[k] = best_sigma[k].map(|(t, v, n, s)| dual.facet(t, v, n, s));
        }
    }
}
