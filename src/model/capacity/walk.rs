//! The facet walk for any m and any rank: depth-first over the (r − 1)-subsets with an
//! orthonormal complement basis (module documentation of [`super`]).

use super::{LimitingFacet, Query, SUBSET_RANK_TOL, WrenchZonotope, dot};

impl<const M: usize> WrenchZonotope<M> {
    /// Depth-first walk over the (dim − 1)-subsets: `basis` holds `dim − depth` orthonormal
    /// vectors spanning the complement of the columns in `subset[..depth]`.
    pub(super) fn descend<const K: usize>(
        &self,
        depth: usize,
        start: usize,
        basis: &[[f64; 6]; 6],
        subset: &mut [usize; 5],
        q: &mut Query<'_, K>,
    ) {
        let dim = self.dim;
        if depth + 1 == dim {
            self.visit(&basis[0], subset, q);
            return;
        }
        let remaining = dim - 1 - depth; // columns still to choose, this one included
        let width = dim - depth; // vectors in `basis`
        for idx in start..=(M - remaining) {
            let y = &self.cols[idx];
            let mut c = [0.0; 6];
            let mut c2 = 0.0;
            for i in 0..width {
                c[i] = dot(&basis[i], y, dim);
                c2 += c[i] * c[i];
            }
            let y2 = dot(y, y, dim);
            if c2.is_nan() || c2 <= SUBSET_RANK_TOL * SUBSET_RANK_TOL * y2 {
                continue; // dependent on the prefix: every subset with this prefix is degenerate
            }
            // Householder v = c + sign(c_0)|c| e_0; the complement of c within `basis` is
            // b'_k = b_k − (2 v_k / vᵀv) Σ_i v_i b_i, k = 1…width−1.
            let cn = c2.sqrt();
            let mut v = c;
            v[0] += if c[0] >= 0.0 { cn } else { -cn };
            let vv = 2.0 * (c2 + cn * c[0].abs()); // vᵀv
            let mut s = [0.0; 6];
            for i in 0..width {
                for r in 0..dim {
                    s[r] += v[i] * basis[i][r];
                }
            }
            let mut next = [[0.0; 6]; 6];
            for k in 1..width {
                let f = 2.0 * v[k] / vv;
                for r in 0..dim {
                    next[k - 1][r] = basis[k][r] - f * s[r];
                }
            }
            subset[depth] = idx;
            self.descend(depth + 1, idx + 1, &next, subset, q);
        }
    }

    /// One facet pair with unit normal `n` (range coordinates).
    fn visit<const K: usize>(&self, n: &[f64; 6], subset: &[usize; 5], q: &mut Query<'_, K>) {
        let dim = self.dim;
        let mut spread = 0.0;
        for c in &self.cols {
            spread += dot(n, c, dim).abs();
        }
        let reach = self.half_width * spread; // r Σ |n·ĵ_j|
        let a = dot(n, &q.offset, dim); // n·(ĉ − ŵ)
        q.facets += 1;
        let gap = reach - a.abs();
        // Outward normal of the nearer facet: +n when a < 0 (ŵ beyond ĉ along n).
        let facet = |sign: f64| {
            let mut normal = [0.0; 6];
            for i in 0..dim {
                normal[i] = sign * n[i];
            }
            LimitingFacet {
                cables: *subset,
                normal,
            }
        };
        if gap < q.margin {
            q.margin = gap;
            q.margin_facet = Some(facet(if a <= 0.0 { 1.0 } else { -1.0 }));
        }
        for k in 0..K {
            let delta = dot(n, &q.dirs[k], dim);
            let (room, sign) = if delta > 0.0 {
                ((reach + a) / delta, 1.0)
            } else if delta < 0.0 {
                ((reach - a) / -delta, -1.0)
            } else {
                continue;
            };
            if room < q.sigma[k] {
                q.sigma[k] = room;
                q.sigma_facet[k] = Some(facet(sign));
            }
        }
    }
}
