//! Householder QR with column pivoting on small fixed-size matrices (stack only).
//!
//! The matrix is stored column-major as `[[f64; R]; C]` (`a[c][r]` is row `r` of column `c`);
//! only the first `ncols` columns are used. After [`ColPivQr::factor`], `A Π = Q R` with
//! `Q = H_0 H_1 … H_{k-1}` (Householder reflectors, LAPACK `dgeqp3` layout: the reflector
//! vectors below the diagonal, `R` on and above it) and `Π` the column permutation.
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
    /// Factored storage: `R` on/above the diagonal, reflector tails below.
    pub a: [[f64; R]; C],
    /// Householder scalars τ_k (`H_k = I − τ_k v_k v_kᵀ`, `v_k[k] = 1`).
    pub tau: [f64; C],
    /// `perm[k]` = original index of the column now in position `k`.
    pub perm: [usize; C],
    /// Number of reflectors applied (= numerical rank).
    pub rank: usize,
    /// `|R_{rank-1,rank-1}| / |R_00|` (0 when the matrix is zero): a condition indicator.
    pub pivot_ratio: f64,
}

impl<const R: usize, const C: usize> ColPivQr<R, C> {
    /// Factor the first `ncols` columns of `a`.
    pub fn factor(mut a: [[f64; R]; C], ncols: usize) -> Self {
        let mut perm = [0usize; C];
        for (k, p) in perm.iter_mut().enumerate() {
            *p = k;
        }
        let mut tau = [0.0; C];
        let steps = R.min(ncols);
        let mut rank = 0;
        let mut first = 0.0;
        let mut last = 0.0;
        for k in 0..steps {
            // Pivot: largest remaining column norm (recomputed, robust for these sizes).
            let mut best = k;
            let mut best_norm2 = -1.0;
            for (c, col) in a.iter().enumerate().take(ncols).skip(k) {
                let n2: f64 = col[k..].iter().map(|v| v * v).sum();
                if n2 > best_norm2 {
                    best_norm2 = n2;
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
            }
            // Householder reflector for column k, rows k.. .
            let alpha = a[k][k];
            let beta = if alpha >= 0.0 { -norm } else { norm };
            let denom = alpha - beta;
            tau[k] = (beta - alpha) / beta;
            for r in k + 1..R {
                a[k][r] /= denom;
            }
            a[k][k] = beta;
            // Apply H_k to the remaining columns.
            let (head, tail) = a.split_at_mut(k + 1);
            let v = &head[k];
            for col in tail.iter_mut().take(ncols - k - 1) {
                let mut s = col[k];
                for r in k + 1..R {
                    s += v[r] * col[r];
                }
                s *= tau[k];
                col[k] -= s;
                for r in k + 1..R {
                    col[r] -= s * v[r];
                }
            }
            rank = k + 1;
            last = norm;
        }
        let pivot_ratio = if first > 0.0 { last / first } else { 0.0 };
        Self {
            a,
            tau,
            perm,
            rank,
            pivot_ratio,
        }
    }

    /// `v ← Qᵀ v`.
    pub fn apply_qt(&self, v: &mut [f64; R]) {
        for k in 0..self.rank {
            self.reflect(k, v);
        }
    }

    /// `v ← Q v`.
    pub fn apply_q(&self, v: &mut [f64; R]) {
        for k in (0..self.rank).rev() {
            self.reflect(k, v);
        }
    }

    fn reflect(&self, k: usize, v: &mut [f64; R]) {
        let h = &self.a[k];
        let mut s = v[k];
        for r in k + 1..R {
            s += h[r] * v[r];
        }
        s *= self.tau[k];
        v[k] -= s;
        for r in k + 1..R {
            v[r] -= s * h[r];
        }
    }

    /// `R_{row,col}` (upper triangle of the factored storage).
    #[inline]
    pub fn r(&self, row: usize, col: usize) -> f64 {
        self.a[col][row]
    }
}
