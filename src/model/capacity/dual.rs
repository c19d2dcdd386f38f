//! The 8-cable facet normals from the 2-D kernel of `J_b` (3-D when `Z` is flat, rank 5) by
//! Gale duality; see [`Dual`].

use super::super::tension::qr::ColPivQr;
use super::{LimitingFacet, Query, SUBSET_RANK_TOL, WrenchZonotope, dot};

/// A facet of the 8-cable path: the complement T of its subset (first `len` entries), `v_T`,
/// `|n_S|` and the outward sign.
#[derive(Debug, Clone, Copy)]
struct DualFacet {
    t: [usize; 4],
    v: [f64; 4],
    len: usize,
    norm: f64,
    sign: f64,
}

/// The 8-cable facet normals through the kernel of `Ĵ_b` (Gale duality), in the range
/// coordinates of `Z` (the scaled wrench space itself when rank `J_b` = 6). With `d` the rank
/// (6, or 5 for a flat `Z`), `N` (8 × (8 − d)) an orthonormal basis of `ker Ĵ_b` and `T` the
/// 9 − d cables *not* in a facet's (d − 1)-subset S, the normal `n_S` is fixed by
/// `v = Ĵ_bᵀ n_S`, which vanishes on S and is orthogonal to `N`: `v_T` is the generalised cross
/// product of the columns of `N_T` — `N_T,0 × N_T,1` in 3-D (d = 6), the signed 3 × 3 minors
/// of `N_T` in 4-D (d = 5). Then `n_S·ĵ_j = v_j`, so `r Σ_j |n_S·ĵ_j| = r Σ_{t∈T} |v_t|`,
/// `n_S = Σ_{t∈T} v_t p_t` with `p_t` the columns of `(Ĵ_bᵀ)⁺`, `|n_S|² = v_Tᵀ K_TT v_T` with
/// `K = Gram(p_t)`, and `n_S·x = v_T·(Pᵀ x)_T`: about 40 flops per facet (d = 6), 100 (d = 5).
#[derive(Debug, Clone, Copy)]
pub(super) struct Dual<const M: usize> {
    /// Kernel dimension 8 − d: 2 or 3.
    kernel: usize,
    /// Rows of `N`: `null[j] = (N_j0, N_j1, N_j2)` (the last 0 when the kernel is 2-D).
    null: [[f64; 3]; M],
    /// `p̂_t`, the columns of `(Ĵ_bᵀ)⁺` in range coordinates.
    p: [[f64; 6]; M],
    /// `K_tt' = p̂_t·p̂_t'`.
    gram: [[f64; M]; M],
}

impl<const M: usize> Dual<M> {
    /// From the pivoted QR of the *unscaled* `J_bᵀ` (the shared rank test's factorisation) of
    /// rank 6: `ker Ĵ_b = ker J_b`, and with `Ĵ_b = S J_b` (S = diag(1, 1, 1, 1/ℓ, 1/ℓ, 1/ℓ)),
    /// `(Ĵ_bᵀ)⁺ = S⁻¹ (J_bᵀ)⁺ = S⁻¹ Π R⁻¹ Q_1ᵀ`. None below the pivot ratio `min_pivot_ratio`
    /// ([`super::MarginAccuracy`]).
    pub(super) fn new(qr: &ColPivQr<M, 6>, ell: f64, min_pivot_ratio: f64) -> Option<Self> {
        if qr.rank < 6 {
            return None;
        }
        Self::from_qr(qr, 6, ell, min_pivot_ratio)
    }

    /// A flat `Z` of rank 5: from the columns `cols` in its range coordinates (first 5
    /// entries, already scaled), whose own QR is as well conditioned as the 5 nonzero singular
    /// values of `J_b` (the lost direction is gone from the coordinates).
    pub(super) fn flat(cols: &[[f64; 6]; M], min_pivot_ratio: f64) -> Option<Self> {
        let mut ct = [[0.0; M]; 6];
        for (j, c) in cols.iter().enumerate() {
            for k in 0..5 {
                ct[k][j] = c[k];
            }
        }
        let qr = ColPivQr::<M, 6>::factor(ct, 5);
        if qr.rank < 5 {
            return None;
        }
        Self::from_qr(&qr, 5, 1.0, min_pivot_ratio)
    }

    /// `N` and `P̂` from the QR of a rank-`dim` transpose (`ell` scales its torque rows back
    /// when it is the unscaled `J_bᵀ`; 1 in range coordinates).
    fn from_qr(qr: &ColPivQr<M, 6>, dim: usize, ell: f64, min_pivot_ratio: f64) -> Option<Self> {
        if M != 8 || qr.pivot_ratio < min_pivot_ratio {
            return None;
        }
        // Q explicitly: column k = Q e_k.
        let mut q = [[0.0; M]; M];
        for (k, col) in q.iter_mut().enumerate() {
            col[k] = 1.0;
        }
        qr.apply_q_many(&mut q, M);
        let kernel = M - dim;
        let mut null = [[0.0; 3]; M];
        let mut p = [[0.0; 6]; M];
        for t in 0..M {
            for (k, n) in null[t].iter_mut().enumerate().take(kernel) {
                *n = q[dim + k][t];
            }
            // y = R⁻¹ q_t (back substitution), p̂_t = S⁻¹ Π y.
            let mut y = [0.0; 6];
            for k in (0..dim).rev() {
                let mut acc = q[k][t];
                for c in k + 1..dim {
                    acc -= qr.r(k, c) * y[c];
                }
                y[k] = acc * qr.inv_diag[k];
            }
            for k in 0..dim {
                let i = qr.perm[k];
                p[t][i] = if dim == 6 && i >= 3 { y[k] * ell } else { y[k] };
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
        Some(Self {
            kernel,
            null,
            p,
            gram,
        })
    }

    /// `(P̂ᵀ x)_t = p̂_t · x` for all t.
    fn coefficients(&self, x: &[f64; 6]) -> [f64; M] {
        let mut out = [0.0; M];
        for (o, p) in out.iter_mut().zip(&self.p) {
            *o = dot(p, x, 6);
        }
        out
    }

    /// The unit normal `n_S` (range coordinates) of the facet `f`, and `S`.
    fn facet(&self, f: &DualFacet) -> LimitingFacet {
        let t = &f.t[..f.len];
        let mut normal = [0.0; 6];
        for (vt, &ti) in f.v.iter().zip(t) {
            for (n, pk) in normal.iter_mut().zip(&self.p[ti]) {
                *n += vt * pk;
            }
        }
        for x in normal.iter_mut() {
            *x *= f.sign / f.norm;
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

/// The running minima of one dual walk.
struct DualBest<const K: usize> {
    margin: Option<DualFacet>,
    sigma: [Option<DualFacet>; K],
}

impl<const M: usize> WrenchZonotope<M> {
    /// All facets of the 8-cable path ([`Dual`]): one complement `T` each.
    pub(super) fn dual_walk<const K: usize>(&self, dual: &Dual<M>, q: &mut Query<'_, K>) {
        let z = dual.coefficients(&q.offset);
        let mut u = [[0.0; M]; K];
        for k in 0..K {
            u[k] = dual.coefficients(&q.dirs[k]);
        }
        let nl = &dual.null;
        let mut best = DualBest {
            margin: None,
            sigma: [None; K],
        };
        if dual.kernel == 2 {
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
                        let scale = dot3(&x, &x) * dot3(&y, &y);
                        self.dual_facet(dual, [a, b, c], v, scale, (&z, &u), q, &mut best);
                    }
                }
            }
        } else {
            for a in 0..M {
                for b in a + 1..M {
                    for c in b + 1..M {
                        for d in c + 1..M {
                            let rows = [nl[a], nl[b], nl[c], nl[d]];
                            // v_i = (−1)^i det(N_T without row i): orthogonal to N_T's columns.
                            let minor = |i: usize| {
                                let mut m = [[0.0; 3]; 3];
                                let mut r = 0;
                                for (k, row) in rows.iter().enumerate() {
                                    if k != i {
                                        m[r] = *row;
                                        r += 1;
                                    }
                                }
                                det3(&m)
                            };
                            let v = [minor(0), -minor(1), minor(2), -minor(3)];
                            let mut scale = 1.0;
                            for k in 0..3 {
                                scale *= rows.iter().map(|r| r[k] * r[k]).sum::<f64>();
                            }
                            self.dual_facet(dual, [a, b, c, d], v, scale, (&z, &u), q, &mut best);
                        }
                    }
                }
            }
        }
        q.margin_facet = best.margin.map(|f| dual.facet(&f));
        for k in 0..K {
            q.sigma_facet[k] = best.sigma[k].map(|f| dual.facet(&f));
        }
    }

    /// One facet pair of the dual walk: complement `t`, `v_T = v`; `scale` the product of the
    /// squared norms of `N_T`'s columns (the subset is degenerate when `|v|² ≤ tol² scale`).
    #[allow(clippy::too_many_arguments)] // the walk's state, passed by reference in the hot loop
    #[inline(always)]
    fn dual_facet<const T: usize, const K: usize>(
        &self,
        dual: &Dual<M>,
        t: [usize; T],
        v: [f64; T],
        scale: f64,
        (z, u): (&[f64; M], &[[f64; M]; K]),
        q: &mut Query<'_, K>,
        best: &mut DualBest<K>,
    ) {
        let vv: f64 = v.iter().map(|x| x * x).sum();
        if vv.is_nan() || vv <= SUBSET_RANK_TOL * SUBSET_RANK_TOL * scale {
            return;
        }
        let gm = &dual.gram;
        let mut n2 = 0.0;
        for i in 0..T {
            n2 += v[i] * v[i] * gm[t[i]][t[i]];
            for k in i + 1..T {
                n2 += 2.0 * v[i] * v[k] * gm[t[i]][t[k]];
            }
        }
        let norm = n2.max(0.0).sqrt();
        if norm.is_nan() || norm <= 0.0 {
            return;
        }
        q.facets += 1;
        let mut spread = 0.0;
        let mut ad = 0.0;
        for i in 0..T {
            spread += v[i].abs();
            ad += v[i] * z[t[i]];
        }
        let reach = self.half_width * spread;
        let facet = |sign: f64| {
            let (mut tt, mut vt) = ([0usize; 4], [0.0; 4]);
            tt[..T].copy_from_slice(&t);
            vt[..T].copy_from_slice(&v);
            DualFacet {
                t: tt,
                v: vt,
                len: T,
                norm,
                sign,
            }
        };
        let gap = (reach - ad.abs()) / norm;
        if gap < q.margin {
            q.margin = gap;
            best.margin = Some(facet(if ad <= 0.0 { 1.0 } else { -1.0 }));
        }
        for k in 0..K {
            let mut delta = 0.0;
            for i in 0..T {
                delta += v[i] * u[k][t[i]];
            }
            let (room, sign) = if delta > 0.0 {
                ((reach + ad) / delta, 1.0)
            } else if delta < 0.0 {
                ((reach - ad) / -delta, -1.0)
            } else {
                continue;
            };
            if room < q.sigma[k] {
                q.sigma[k] = room;
                best.sigma[k] = Some(facet(sign));
            }
        }
    }
}

fn dot3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn det3(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}
