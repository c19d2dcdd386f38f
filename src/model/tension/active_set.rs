//! Dual active-set QP (Goldfarb & Idnani 1983) in null-space coordinates.
//!
//! Solves `min ½|λ|²` subject to the box constraints of the cables written in the
//! `n`-dimensional null space of `J_b` (`n = M − rank J_b`, `n = 2` for the OMEGA layout):
//!
//! ```text
//!   lo_j ≤ N_j λ ≤ hi_j      (j = 1…M, N_j = row j of the null basis N, M × n)
//! ```
//!
//! i.e. `2M` half-planes `a_iᵀ λ ≥ b_i` with `a_{2j} = N_jᵀ, b_{2j} = lo_j` and
//! `a_{2j+1} = −N_jᵀ, b_{2j+1} = −hi_j`. With `n = 2` this is the exact closest point to the
//! origin of the feasible polygon of SPEC §6.
//!
//! **Why it is exact and finite.** The Hessian is the identity, so Goldfarb–Idnani starts from
//! the unconstrained optimum `λ = 0` and adds, one at a time, the most violated half-plane; each
//! addition strictly increases the dual objective and every intermediate point is the exact
//! optimum of the problem restricted to the current active set (the "S-pair" property), so no
//! active set repeats and the method ends after finitely many steps with either
//! - the optimum: primal feasible (no half-plane violated by more than a round-off threshold
//!   `64 ε · scale`), dual feasible (multipliers `u ≥ 0`), stationary (`λ = Σ u_i a_i` by
//!   construction) and complementary (only active half-planes carry multipliers); or
//! - a certificate of infeasibility: a violated half-plane that is a non-negative combination of
//!   active ones with the wrong sign (the polygon is empty).
//!
//! There is no convergence tolerance: the only threshold is the round-off guard on "violated",
//! and on "parallel" (`|z| ≤ 1e-12 |a|`). Ties in "most violated" go to the lowest index, so the
//! path is deterministic. The optimum itself is unique (strictly convex objective), hence the
//! returned tensions are a Lipschitz function of `(J_b, W, bounds)` wherever the polygon has
//! non-empty interior; the choice of path only affects round-off.
//!
//! All storage is fixed-size (`[f64; M]`, `[[f64; M]; M]`): no heap allocation.

#![allow(clippy::needless_range_loop)] // index loops mirror the matrix algebra

/// Result class of the null-space QP.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum QpExit {
    /// KKT point found.
    Optimal,
    /// The half-planes have empty intersection.
    Infeasible,
    /// Iteration cap reached (never observed; guards against round-off cycling).
    IterationLimit,
}

/// The null-space QP data: `basis[k]` is the k-th null vector (length M, k < n).
pub(crate) struct NullSpaceQp<'a, const M: usize> {
    pub n: usize,
    pub basis: &'a [[f64; M]; M],
    pub lo: &'a [f64; M],
    pub hi: &'a [f64; M],
}

/// Solution of the null-space QP.
#[derive(Debug, Clone, Copy)]
pub(crate) struct QpResult<const M: usize> {
    pub exit: QpExit,
    /// λ (first `n` entries).
    pub x: [f64; M],
    /// Active constraint indices (first `q`): `2j` = lower bound of cable j, `2j+1` = upper.
    pub active: [usize; M],
    /// Their multipliers (≥ 0).
    pub u: [f64; M],
    pub q: usize,
    pub iterations: usize,
}

impl<const M: usize> NullSpaceQp<'_, M> {
    /// Constraint `i` as (a_i, b_i).
    #[inline]
    fn constraint(&self, i: usize) -> ([f64; M], f64) {
        let j = i >> 1;
        let mut a = [0.0; M];
        if i & 1 == 0 {
            for (k, ak) in a.iter_mut().enumerate().take(self.n) {
                *ak = self.basis[k][j];
            }
            (a, self.lo[j])
        } else {
            for (k, ak) in a.iter_mut().enumerate().take(self.n) {
                *ak = -self.basis[k][j];
            }
            (a, -self.hi[j])
        }
    }

    #[inline]
    fn slack(&self, i: usize, x: &[f64; M]) -> f64 {
        let j = i >> 1;
        let mut s = 0.0;
        for (k, xk) in x.iter().enumerate().take(self.n) {
            s += self.basis[k][j] * xk;
        }
        if i & 1 == 0 {
            s - self.lo[j]
        } else {
            self.hi[j] - s
        }
    }

    /// Run Goldfarb–Idnani with identity Hessian from λ = 0.
    pub fn solve(&self) -> QpResult<M> {
        let n = self.n;
        let mut scale = 0.0f64;
        for j in 0..M {
            scale = scale.max(self.lo[j].abs()).max(self.hi[j].abs());
        }
        let tol = 64.0 * f64::EPSILON * scale;
        let cap = 10 * (2 * M + n) + 20;

        let mut x = [0.0; M];
        // Jm = Q (H = I ⇒ L = I); columns jm[c], each an n-vector.
        let mut jm = [[0.0; M]; M];
        for (k, col) in jm.iter_mut().enumerate().take(n) {
            col[k] = 1.0;
        }
        let mut rm = [[0.0; M]; M]; // rm[col][row], upper triangular q × q
        let mut active = [usize::MAX; M];
        let mut u = [0.0; M];
        let mut q = 0usize;
        let mut iterations = 0usize;

        let result = |exit, x, active, u, q, iterations| QpResult {
            exit,
            x,
            active,
            u,
            q,
            iterations,
        };

        loop {
            // Most violated constraint (ties → lowest index).
            let mut p = usize::MAX;
            let mut sp = -tol;
            for i in 0..2 * M {
                let s = self.slack(i, &x);
                if s < sp {
                    sp = s;
                    p = i;
                }
            }
            if p == usize::MAX {
                return result(QpExit::Optimal, x, active, u, q, iterations);
            }
            let (ap, _bp) = self.constraint(p);
            let ap_norm2: f64 = ap.iter().take(n).map(|v| v * v).sum();
            let mut up = 0.0;
            loop {
                iterations += 1;
                if iterations > cap {
                    return result(QpExit::IterationLimit, x, active, u, q, iterations);
                }
                // d = Jᵀ a_p
                let mut d = [0.0; M];
                for (k, dk) in d.iter_mut().enumerate().take(n) {
                    let mut s = 0.0;
                    for r in 0..n {
                        s += jm[k][r] * ap[r];
                    }
                    *dk = s;
                }
                // z = J2 d2 (primal step direction)
                let mut z = [0.0; M];
                for k in q..n {
                    for r in 0..n {
                        z[r] += d[k] * jm[k][r];
                    }
                }
                // r = R⁻¹ d1 (dual step direction)
                let mut rv = [0.0; M];
                for i in (0..q).rev() {
                    let mut s = d[i];
                    for c in i + 1..q {
                        s -= rm[c][i] * rv[c];
                    }
                    rv[i] = s / rm[i][i];
                }
                // Partial (dual) step length.
                let mut t1 = f64::INFINITY;
                let mut kdrop = usize::MAX;
                for i in 0..q {
                    if rv[i] > 0.0 {
                        let ratio = u[i] / rv[i];
                        if ratio < t1 {
                            t1 = ratio;
                            kdrop = i;
                        }
                    }
                }
                // Full (primal) step length.
                let zz: f64 = z.iter().take(n).map(|v| v * v).sum();
                let t2 = if zz > 1e-24 * ap_norm2 && ap_norm2 > 0.0 {
                    let za: f64 = (0..n).map(|r| z[r] * ap[r]).sum();
                    -sp / za
                } else {
                    f64::INFINITY
                };
                let t = t1.min(t2);
                if !t.is_finite() {
                    return result(QpExit::Infeasible, x, active, u, q, iterations);
                }
                for i in 0..q {
                    u[i] -= t * rv[i];
                }
                up += t;
                if t2.is_finite() {
                    for r in 0..n {
                        x[r] += t * z[r];
                    }
                    sp = self.slack(p, &x);
                }
                if t2 <= t1 {
                    // Add p: rotate d so that its components q+1.. vanish.
                    for k in (q + 1..n).rev() {
                        let (a0, b0) = (d[k - 1], d[k]);
                        if b0 == 0.0 {
                            continue;
                        }
                        let h = (a0 * a0 + b0 * b0).sqrt();
                        let (c, s) = (a0 / h, b0 / h);
                        d[k - 1] = h;
                        d[k] = 0.0;
                        for r in 0..n {
                            let (x0, x1) = (jm[k - 1][r], jm[k][r]);
                            jm[k - 1][r] = c * x0 + s * x1;
                            jm[k][r] = -s * x0 + c * x1;
                        }
                    }
                    rm[q][..=q].copy_from_slice(&d[..=q]);
                    active[q] = p;
                    u[q] = up;
                    q += 1;
                    break;
                }
                // Drop the blocking constraint kdrop and retriangularise.
                for c in kdrop..q - 1 {
                    rm[c] = rm[c + 1];
                    active[c] = active[c + 1];
                    u[c] = u[c + 1];
                }
                q -= 1;
                rm[q] = [0.0; M];
                active[q] = usize::MAX;
                u[q] = 0.0;
                for c in kdrop..q {
                    let (a0, b0) = (rm[c][c], rm[c][c + 1]);
                    if b0 == 0.0 {
                        continue;
                    }
                    let h = (a0 * a0 + b0 * b0).sqrt();
                    let (cs, sn) = (a0 / h, b0 / h);
                    for col in rm.iter_mut().take(q).skip(c) {
                        let (x0, x1) = (col[c], col[c + 1]);
                        col[c] = cs * x0 + sn * x1;
                        col[c + 1] = -sn * x0 + cs * x1;
                    }
                    for r in 0..n {
                        let (x0, x1) = (jm[c][r], jm[c + 1][r]);
                        jm[c][r] = cs * x0 + sn * x1;
                        jm[c + 1][r] = -sn * x0 + cs * x1;
                    }
                }
                // After a pure dual step (t2 infinite) x is unchanged: keep trying to add p.
            }
        }
    }
}

impl<const M: usize> NullSpaceQp<'_, M> {
    /// The same Goldfarb–Idnani method written out for `n = 2` (the OMEGA case): the active
    /// set is empty, one edge of the polygon, or one vertex; every step is a closed-form 2-D
    /// formula (projection onto a line, intersection of two lines, 2 × 2 solve for the dual
    /// direction). Same thresholds, same tie-breaking and same result as [`Self::solve`].
    pub fn solve_2d(&self) -> QpResult<M> {
        debug_assert_eq!(self.n, 2);
        let (n0, n1) = (&self.basis[0], &self.basis[1]);
        let mut scale = [0.0f64; 2];
        for j in 0..M {
            scale[j & 1] = scale[j & 1].max(self.lo[j].abs().max(self.hi[j].abs()));
        }
        let tol = 64.0 * f64::EPSILON * scale[0].max(scale[1]);
        let cap = 10 * (2 * M + 2) + 20;
        let normal = |i: usize| -> [f64; 2] {
            let j = i >> 1;
            if i & 1 == 0 {
                [n0[j], n1[j]]
            } else {
                [-n0[j], -n1[j]]
            }
        };
        let slack = |i: usize, x: [f64; 2]| -> f64 {
            let j = i >> 1;
            let s = n0[j] * x[0] + n1[j] * x[1];
            if i & 1 == 0 {
                s - self.lo[j]
            } else {
                self.hi[j] - s
            }
        };
        let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];

        let mut x = [0.0f64; 2];
        let mut act = [usize::MAX; 2];
        let mut u = [0.0f64; 2];
        let mut q = 0usize;
        let mut iterations = 0usize;
        let pack = |exit, x: [f64; 2], act: [usize; 2], u: [f64; 2], q, iterations| {
            let mut xx = [0.0; M];
            xx[0] = x[0];
            xx[1] = x[1];
            let mut aa = [usize::MAX; M];
            let mut uu = [0.0; M];
            aa[..q].copy_from_slice(&act[..q]);
            uu[..q].copy_from_slice(&u[..q]);
            QpResult {
                exit,
                x: xx,
                active: aa,
                u: uu,
                q,
                iterations,
            }
        };
        loop {
            // Most violated half-plane (ties → lowest index).
            // Branch-free first pass (the common exit is "nothing violated").
            let mut slacks = [0.0f64; M];
            let mut worst = f64::INFINITY;
            for j in 0..M {
                let s = n0[j] * x[0] + n1[j] * x[1];
                let m = (s - self.lo[j]).min(self.hi[j] - s);
                slacks[j] = m;
                worst = worst.min(m);
            }
            let mut p = usize::MAX;
            let mut sp = -tol;
            if worst < -tol {
                for (j, &m) in slacks.iter().enumerate() {
                    if m < sp {
                        let s = n0[j] * x[0] + n1[j] * x[1];
                        sp = m;
                        p = if s - self.lo[j] <= self.hi[j] - s {
                            2 * j
                        } else {
                            2 * j + 1
                        };
                    }
                }
            }
            if p == usize::MAX {
                return pack(QpExit::Optimal, x, act, u, q, iterations);
            }
            let ap = normal(p);
            let ap2 = dot(ap, ap);
            let mut up = 0.0;
            loop {
                iterations += 1;
                if iterations > cap {
                    return pack(QpExit::IterationLimit, x, act, u, q, iterations);
                }
                // Primal direction z (projection of a_p off the active normals) and dual
                // direction r (a_p = Σ r_k a_k + z).
                let (z, r): ([f64; 2], [f64; 2]) = match q {
                    0 => (ap, [0.0; 2]),
                    1 => {
                        let a0 = normal(act[0]);
                        let r0 = dot(ap, a0) / dot(a0, a0);
                        ([ap[0] - r0 * a0[0], ap[1] - r0 * a0[1]], [r0, 0.0])
                    }
                    _ => {
                        let (a0, a1) = (normal(act[0]), normal(act[1]));
                        let det = a0[0] * a1[1] - a0[1] * a1[0];
                        let r0 = (ap[0] * a1[1] - ap[1] * a1[0]) / det;
                        let r1 = (a0[0] * ap[1] - a0[1] * ap[0]) / det;
                        ([0.0; 2], [r0, r1])
                    }
                };
                let mut t1 = f64::INFINITY;
                let mut kdrop = usize::MAX;
                for k in 0..q {
                    if r[k] > 0.0 {
                        let ratio = u[k] / r[k];
                        if ratio < t1 {
                            t1 = ratio;
                            kdrop = k;
                        }
                    }
                }
                let zz = dot(z, z);
                let t2 = if zz > 1e-24 * ap2 && ap2 > 0.0 {
                    -sp / dot(z, ap)
                } else {
                    f64::INFINITY
                };
                let t = t1.min(t2);
                if !t.is_finite() {
                    return pack(QpExit::Infeasible, x, act, u, q, iterations);
                }
                for k in 0..q {
                    u[k] -= t * r[k];
                }
                up += t;
                if t2.is_finite() {
                    x[0] += t * z[0];
                    x[1] += t * z[1];
                    sp = slack(p, x);
                }
                if t2 <= t1 {
                    act[q] = p;
                    u[q] = up;
                    q += 1;
                    break;
                }
                // Drop the blocking constraint, keep the order of the other one.
                if kdrop == 0 && q == 2 {
                    act[0] = act[1];
                    u[0] = u[1];
                }
                q -= 1;
                act[q] = usize::MAX;
                u[q] = 0.0;
            }
        }
    }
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

    /// Brute force over all candidate active sets of the 2-D problem (origin, projections on
    /// each line, all vertices): the feasible candidate of least norm is the optimum.
    fn brute_force(basis: &[[f64; 8]; 8], lo: &[f64; 8], hi: &[f64; 8]) -> Option<[f64; 2]> {
        let lines: Vec<([f64; 2], f64)> = (0..8)
            .flat_map(|j| {
                let a = [basis[0][j], basis[1][j]];
                [(a, lo[j]), (a, hi[j])]
            })
            .collect();
        let feasible = |x: [f64; 2]| {
            (0..8).all(|j| {
                let s = basis[0][j] * x[0] + basis[1][j] * x[1];
                s >= lo[j] - 1e-9 && s <= hi[j] + 1e-9
            })
        };
        let mut cands = vec![[0.0, 0.0]];
        for (a, b) in &lines {
            let n2 = a[0] * a[0] + a[1] * a[1];
            cands.push([a[0] * b / n2, a[1] * b / n2]);
        }
        for (i, (a, b)) in lines.iter().enumerate() {
            for (c, d) in lines.iter().skip(i + 1) {
                let det = a[0] * c[1] - a[1] * c[0];
                if det.abs() > 1e-12 {
                    cands.push([(b * c[1] - a[1] * d) / det, (a[0] * d - b * c[0]) / det]);
                }
            }
        }
        cands
            .into_iter()
            .filter(|x| feasible(*x))
            .min_by(|x, y| (x[0].hypot(x[1])).total_cmp(&y[0].hypot(y[1])))
    }

    #[test]
    fn two_d_path_matches_general_path_and_brute_force() {
        let mut s = 3u64;
        let (mut feasible, mut infeasible) = (0, 0);
        for _ in 0..2000 {
            // Random orthonormal 2-column basis in R^8 and random bounds around it.
            let mut basis = [[0.0; 8]; 8];
            for k in 0..2 {
                for r in 0..8 {
                    basis[k][r] = lcg(&mut s);
                }
            }
            let n0: f64 = basis[0].iter().map(|v| v * v).sum::<f64>().sqrt();
            for r in 0..8 {
                basis[0][r] /= n0;
            }
            let d: f64 = (0..8).map(|r| basis[0][r] * basis[1][r]).sum();
            for r in 0..8 {
                basis[1][r] -= d * basis[0][r];
            }
            let n1: f64 = basis[1].iter().map(|v| v * v).sum::<f64>().sqrt();
            for r in 0..8 {
                basis[1][r] /= n1;
            }
            let mut lo = [0.0; 8];
            let mut hi = [0.0; 8];
            for j in 0..8 {
                let c = 3.0 * lcg(&mut s);
                let w = 4.0 * (lcg(&mut s) + 1.0);
                lo[j] = c - w;
                hi[j] = c + w * 0.5;
            }
            let qp = NullSpaceQp {
                n: 2,
                basis: &basis,
                lo: &lo,
                hi: &hi,
            };
            let a = qp.solve_2d();
            let g = qp.solve();
            assert_eq!(a.exit, g.exit);
            match brute_force(&basis, &lo, &hi) {
                Some(x) => {
                    feasible += 1;
                    assert_eq!(a.exit, QpExit::Optimal);
                    for k in 0..2 {
                        assert!((a.x[k] - x[k]).abs() < 1e-8, "{:?} vs {:?}", a.x, x);
                        assert!((a.x[k] - g.x[k]).abs() < 1e-10);
                    }
                    // Multipliers: non-negative and λ = Σ u_i a_i (stationarity).
                    let mut lam = [0.0; 2];
                    for (&i, &u) in a.active.iter().zip(&a.u).take(a.q) {
                        assert!(u >= -1e-12);
                        let sign = if i & 1 == 0 { 1.0 } else { -1.0 };
                        for k in 0..2 {
                            lam[k] += u * sign * basis[k][i >> 1];
                        }
                    }
                    for k in 0..2 {
                        assert!((lam[k] - a.x[k]).abs() < 1e-9);
                    }
                }
                None => {
                    infeasible += 1;
                    assert_eq!(a.exit, QpExit::Infeasible);
                }
            }
        }
        assert!(
            feasible > 200 && infeasible > 200,
            "{feasible} / {infeasible}"
        );
    }
}
