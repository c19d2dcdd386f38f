//! Bounded-variable least squares (Stark & Parker 1995) for the infeasible case.
//!
//! Solves `min |A x − y|²` subject to `l ≤ x ≤ u` for `A` 6 × M (here `A = J_b`, `x` the
//! tension deviation from the target). It is a finite primal active-set method: the variables
//! are split into free ones and ones held at a bound; the free ones take the exact
//! least-squares solution (column-pivoted QR, basic solution when the free columns are rank
//! deficient) and, if that leaves the box, the step is cut at the first bound hit and that
//! variable is fixed. A fixed variable is released when its gradient component points into the
//! box (largest first, ties → lowest index). The objective strictly decreases between releases,
//! so no free set repeats and the method stops at a KKT point, which is a global minimiser
//! (convex problem).
//!
//! The image `A x*` of every minimiser is the same (the objective is strictly convex in `A x`),
//! which is what the caller relies on to pick, in a second exact QP, the minimiser closest to
//! the target.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra

use super::qr::ColPivQr;

/// Result of [`bvls`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct BvlsResult<const M: usize> {
    pub x: [f64; M],
    /// Iterations; `> 20 M + 50` means the cap was hit (never observed).
    pub iterations: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum VarState {
    Free,
    Lower,
    Upper,
}

fn residual<const M: usize>(a: &[[f64; 6]; M], x: &[f64; M], y: &[f64; 6]) -> [f64; 6] {
    let mut r = *y;
    for (col, xj) in a.iter().zip(x) {
        for i in 0..6 {
            r[i] -= col[i] * xj;
        }
    }
    r
}

/// Bounded least squares `min |A x − y|², l ≤ x ≤ u` (requires `l ≤ u`, all finite).
pub(crate) fn bvls<const M: usize>(
    a: &[[f64; 6]; M],
    y: &[f64; 6],
    l: &[f64; M],
    u: &[f64; M],
) -> BvlsResult<M> {
    let mut x = [0.0; M];
    let mut state = [VarState::Free; M];
    for j in 0..M {
        x[j] = 0.0f64.clamp(l[j], u[j]);
        if l[j] == u[j] {
            state[j] = VarState::Lower;
        }
    }
    let mut a_norm = 0.0f64;
    for col in a {
        for v in col {
            a_norm = a_norm.max(v.abs());
        }
    }
    let cap = 20 * M + 50;
    let mut iterations = 0;
    // Variable just released: not allowed to be re-fixed at zero step (anti-cycling).
    let mut released = usize::MAX;
    let mut blocked = [false; M];
    loop {
        // Inner loop: least squares on the free set, cut at the box.
        loop {
            iterations += 1;
            if iterations > cap {
                return BvlsResult { x, iterations };
            }
            let mut cols = [[0.0; 6]; M];
            let mut idx = [0usize; M];
            let mut k = 0;
            let mut rhs = *y;
            for j in 0..M {
                if state[j] == VarState::Free {
                    cols[k] = a[j];
                    idx[k] = j;
                    k += 1;
                } else {
                    for i in 0..6 {
                        rhs[i] -= a[j][i] * x[j];
                    }
                }
            }
            if k == 0 {
                break;
            }
            let z = least_squares::<M>(cols, k, rhs);
            // Step from x_F towards z, cut at the first bound.
            let mut alpha = 1.0f64;
            let mut hit = usize::MAX;
            for (p, &j) in idx.iter().enumerate().take(k) {
                let (xj, zj) = (x[j], z[p]);
                let ratio = if zj < l[j] {
                    (l[j] - xj) / (zj - xj)
                } else if zj > u[j] {
                    (u[j] - xj) / (zj - xj)
                } else {
                    continue;
                };
                let ratio = ratio.clamp(0.0, 1.0);
                if ratio < alpha {
                    alpha = ratio;
                    hit = p;
                }
            }
            if hit == usize::MAX {
                for (p, &j) in idx.iter().enumerate().take(k) {
                    x[j] = z[p].clamp(l[j], u[j]);
                }
                if released != usize::MAX {
                    // The release made progress: every fixed variable may be tried again.
                    blocked = [false; M];
                }
                break;
            }
            if alpha == 0.0 && idx[hit] == released {
                // The released variable would leave at once: re-fix it and try another one.
                let j = released;
                state[j] = if z[hit] < l[j] {
                    VarState::Lower
                } else {
                    VarState::Upper
                };
                x[j] = if state[j] == VarState::Lower {
                    l[j]
                } else {
                    u[j]
                };
                blocked[j] = true;
                released = usize::MAX;
                continue;
            }
            for (p, &j) in idx.iter().enumerate().take(k) {
                x[j] = (x[j] + alpha * (z[p] - x[j])).clamp(l[j], u[j]);
            }
            let j = idx[hit];
            if z[hit] < l[j] {
                x[j] = l[j];
                state[j] = VarState::Lower;
            } else {
                x[j] = u[j];
                state[j] = VarState::Upper;
            }
            released = usize::MAX;
            blocked = [false; M];
        }
        // Release the fixed variable whose gradient points most into the box.
        let r = residual(a, &x, y);
        let rnorm = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        let tol = 1e-12 * a_norm * rnorm.max(f64::MIN_POSITIVE) * (M as f64);
        let mut best = usize::MAX;
        let mut best_w = tol;
        for j in 0..M {
            if state[j] == VarState::Free || blocked[j] || l[j] == u[j] {
                continue;
            }
            // w = −½∇ = Aᵀ r.
            let w: f64 = (0..6).map(|i| a[j][i] * r[i]).sum();
            let push = if state[j] == VarState::Lower { w } else { -w };
            if push > best_w {
                best_w = push;
                best = j;
            }
        }
        if best == usize::MAX {
            return BvlsResult { x, iterations };
        }
        state[best] = VarState::Free;
        released = best;
    }
}

/// Basic least-squares solution of `min |B z − rhs|` for the first `k` columns of `B` (6 × k).
fn least_squares<const M: usize>(cols: [[f64; 6]; M], k: usize, rhs: [f64; 6]) -> [f64; M] {
    let qr = ColPivQr::<6, M>::factor(cols, k);
    let mut c = rhs;
    qr.apply_qt(&mut c);
    let rank = qr.rank;
    let mut zp = [0.0; M];
    for i in (0..rank).rev() {
        let mut s = c[i];
        for j in i + 1..rank {
            s -= qr.r(i, j) * zp[j];
        }
        zp[i] = s / qr.r(i, i);
    }
    let mut z = [0.0; M];
    for p in 0..k {
        z[qr.perm[p]] = zp[p];
    }
    z
}
