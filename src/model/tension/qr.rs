//! Householder QR with column pivoting on small fixed-size matrices (stack only).
//!
//! The matrix is stored column-major as `[[f64; R]; C]` (`a[c][r]` is row `r` of column `c`);
//! only the first `ncols` columns are used. After [`ColPivQr::factor`], `A Π = Q R` with
//! `Q = H_0 H_1 … H_{k-1}` (Householder reflectors `H_k = I − τ_k w_k w_kᵀ` as in LAPACK
//! `dgeqp3`, `R` upper triangular) and `Π` the column permutation.
//!
//! Pivoting picks, at each step, the remaining column of largest residual norm (ties → lowest
//! index, so the factorisation is deterministic). The numerical rank is the number of steps whose
//! pivot norm exceeds `RANK_TOL · |R_00|`; with column pivoting the `|R_kk|` decrease and
//! `|R_kk|` estimates the k-th singular value within a modest factor.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra

/// Relative pivot threshold below which a column is treated as dependent.
pub(crate) const RANK_TOL: f64 = 1e-10;

/// Column-pivoted Householder QR of an `R × ncols` matrix (`ncols ≤ C`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ColPivQr<const R: usize, const C: usize> {
    /// `R` on/above the diagonal (zeros below), column-major.
    pub a: [[f64; R]; C],
    /// Reflector vectors: `H_k = I − τ_k w_k w_kᵀ` (`w_k = x − β e_k`, zero above row k).
    pub w: [[f64; R]; C],
    /// `τ_k = 1 / (β_k (β_k − α_k)) = 2 / |w_k|²`.
    pub tau: [f64; C],
    /// `1 / R_kk` for `k < rank`.
    pub inv_diag: [f64; C],
    /// `perm[k]` = original index of the column now in position `k`.
    pub perm: [usize; C],
    /// Number of reflectors applied (= numerical rank).
    pub rank: usize,
    /// `|R_{rank-1,rank-1}| / |R_00|` (0 when the matrix is zero): a condition indicator.
    pub pivot_ratio: f64,
    /// Squared norms of the original columns (original order).
    pub column_norm2: [f64; C],
}

impl<const R: usize, const C: usize> ColPivQr<R, C> {
    /// Factor the first `ncols` columns of `a`.
    pub fn factor(mut a: [[f64; R]; C], ncols: usize) -> Self {
        let mut perm = [0usize; C];
        for (k, p) in perm.iter_mut().enumerate() {
            *p = k;
        }
        let mut w = [[0.0; R]; C];
        let mut inv_diag = [0.0; C];
        let mut tau = [0.0; C];
        let steps = R.min(ncols);
        let mut rank = 0;
        let mut first = 0.0;
        let mut last = 0.0;
        // Squared column norms, downdated after each reflector (recomputed when cancellation
        // has eaten most of the value, as in LAPACK dgeqp3).
        let mut norm2 = [0.0f64; C];
        let mut norm2_ref = [0.0f64; C];
        for c in 0..ncols {
            norm2[c] = a[c].iter().map(|v| v * v).sum();
            norm2_ref[c] = norm2[c];
        }
        let column_norm2 = norm2;
        for k in 0..steps {
            // Pivot: largest remaining column norm (ties → lowest index).
            let mut best = k;
            let mut best_norm2 = -1.0;
            for c in k..ncols {
                if norm2[c] < 1e-6 * norm2_ref[c] {
                    norm2[c] = a[c][k..].iter().map(|v| v * v).sum();
                    norm2_ref[c] = norm2[c];
                }
                if norm2[c] > best_norm2 {
                    best_norm2 = norm2[c];
                    best = c;
                }
            }
            let norm = best_norm2.max(0.0).sqrt();
            if k == 0 {
                first = norm;
            }
            if norm == 0.0 || norm <= RANK_TOL * first || norm.is_nan() {
                break;
            }
            if best != k {
                a.swap(best, k);
                perm.swap(best, k);
                norm2.swap(best, k);
                norm2_ref.swap(best, k);
            }
            // Householder reflector H_k = I − τ w wᵀ for column k: w = x − β e_k with
            // β = −sign(α)|x|, |w|² = 2β(β − α), τ = 1/(β(β − α)) (w zero above row k, stored
            // at full length so that every application is a branch-free R-loop).
            let alpha = a[k][k];
            let beta = if alpha >= 0.0 { -norm } else { norm };
            let tk = 1.0 / (beta * (beta - alpha));
            let mut wk = [0.0; R];
            wk[k] = alpha - beta;
            for r in k + 1..R {
                wk[r] = a[k][r];
                a[k][r] = 0.0;
            }
            a[k][k] = beta;
            inv_diag[k] = 1.0 / beta;
            w[k] = wk;
            tau[k] = tk;
            // Apply H_k to the remaining columns.
            for col in a.iter_mut().take(ncols).skip(k + 1) {
                reflect(&wk, tk, col);
            }
            for c in k + 1..ncols {
                norm2[c] -= a[c][k] * a[c][k];
            }
            rank = k + 1;
            last = norm;
        }
        let pivot_ratio = if first > 0.0 { last / first } else { 0.0 };
        Self {
            a,
            w,
            inv_diag,
            tau,
            perm,
            rank,
            pivot_ratio,
            column_norm2,
        }
    }

    /// `v ← Qᵀ v`.
    pub fn apply_qt(&self, v: &mut [f64; R]) {
        for k in 0..self.rank {
            self.reflect(k, v);
        }
    }

    /// `v_i ← Q v_i` for the first `count` vectors, all in one pass over the reflectors (the
    /// independent dot products overlap).
    pub fn apply_q_many<const K: usize>(&self, v: &mut [[f64; R]; K], count: usize) {
        for k in (0..self.rank).rev() {
            let w = &self.w[k];
            let t = self.tau[k];
            let mut s = [0.0f64; K];
            for (si, vi) in s.iter_mut().zip(v.iter()).take(count) {
                *si = t * dot(w, vi);
            }
            for (si, vi) in s.iter().zip(v.iter_mut()).take(count) {
                for r in 0..R {
                    vi[r] -= si * w[r];
                }
            }
        }
    }

    /// `v ← Q v`.
    pub fn apply_q(&self, v: &mut [f64; R]) {
        for k in (0..self.rank).rev() {
            self.reflect(k, v);
        }
    }

    #[inline]
    fn reflect(&self, k: usize, v: &mut [f64; R]) {
        reflect(&self.w[k], self.tau[k], v);
    }

    /// `R_{row,col}` (upper triangle of the factored storage).
    #[inline]
    pub fn r(&self, row: usize, col: usize) -> f64 {
        self.a[col][row]
    }
}

/// `v ← (I − τ w wᵀ) v`. The dot product uses four interleaved partial sums: the factorisation
/// is a chain of short dot products whose latency, not their flops, sets the solve time.
#[inline(always)]
fn reflect<const R: usize>(w: &[f64; R], tau: f64, v: &mut [f64; R]) {
    let s = tau * dot(w, v);
    for r in 0..R {
        v[r] -= s * w[r];
    }
}

/// Dot product with four interleaved partial sums.
#[inline(always)]
fn dot<const R: usize>(w: &[f64; R], v: &[f64; R]) -> f64 {
    let mut acc = [0.0f64; 4];
    for r in 0..R {
        acc[r % 4] += w[r] * v[r];
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    #[test]
    fn reconstructs_a_pi_and_q_is_orthogonal() {
        let mut s = 7u64;
        for _ in 0..200 {
            let mut a = [[0.0; 8]; 6];
            for col in a.iter_mut() {
                for v in col.iter_mut() {
                    *v = lcg(&mut s);
                }
            }
            let qr = ColPivQr::<8, 6>::factor(a, 6);
            assert_eq!(qr.rank, 6);
            // Q R e_k = A e_{perm[k]}
            for k in 0..6 {
                let mut v = [0.0; 8];
                for i in 0..=k {
                    v[i] = qr.r(i, k);
                }
                qr.apply_q(&mut v);
                for r in 0..8 {
                    assert!((v[r] - a[qr.perm[k]][r]).abs() < 1e-13, "col {k} row {r}");
                }
            }
            // Qᵀ Q = I on unit vectors.
            for e in 0..8 {
                let mut v = [0.0; 8];
                v[e] = 1.0;
                qr.apply_q(&mut v);
                qr.apply_qt(&mut v);
                for r in 0..8 {
                    let want = if r == e { 1.0 } else { 0.0 };
                    assert!((v[r] - want).abs() < 1e-13);
                }
            }
            // Pivots are non-increasing in magnitude.
            for k in 1..6 {
                assert!(qr.r(k, k).abs() <= qr.r(k - 1, k - 1).abs() * (1.0 + 1e-12));
            }
        }
    }

    #[test]
    fn reveals_rank_of_dependent_columns() {
        let mut s = 11u64;
        let mut a = [[0.0; 8]; 6];
        for col in a.iter_mut().take(4) {
            for v in col.iter_mut() {
                *v = lcg(&mut s);
            }
        }
        for r in 0..8 {
            a[4][r] = a[0][r] - 2.0 * a[1][r];
            a[5][r] = 0.5 * a[3][r];
        }
        let qr = ColPivQr::<8, 6>::factor(a, 6);
        assert_eq!(qr.rank, 4);
        assert_eq!(ColPivQr::<8, 6>::factor([[0.0; 8]; 6], 6).rank, 0);
    }
}
