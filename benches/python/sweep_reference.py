#!/usr/bin/env python3
"""Reference per-layout day evaluation of the OMEGA cable mechanism in Python/numpy + Clarabel.

The speed reference of `cargo bench --bench sweep` and an independent cross-check of the
Rust sweep figures. Same conventions as SPEC.md (§1-§7), same work per layout as
`omega_cable::analysis::evaluate_layout` with uniform gravity and no external wrench:
for each instant t_k = k*step (k = 0..n) of the day

  - attitudes A^(1b) (SPEC §2, Eq. 3 solved) and A^(2b) = A^(12)^T A^(1b) (Eqs. 11, 14),
  - attachment points (SPEC §3), lengths and unit vectors (Eq. 17), structure matrix J_b
    (Eq. 26), length rates L_dot = -J_b^T [0; omega^b] (Eq. 23 corrected),
  - required wrench (SPEC §5, uniform gravity: F = 0, T = sum_i I_i^b w_dot_i + w_i x I_i^b w_i),
  - tensions: min (1/m) sum (F_j - F*)^2 s.t. J_b F = W, F_min <= F <= F_max, by Clarabel,
  - criteria: Eq. 30 max step, Eq. 31 max plain second difference, Eq. 33 sum_j max_t L_j.

(The Rust model also computes Euler angles and their analytic derivatives at every instant;
this script does not, which only makes the Python reference faster.)

Usage:
    python3 -m venv .venv-bench
    .venv-bench/bin/pip install -r benches/python/requirements.txt
    .venv-bench/bin/python benches/python/sweep_reference.py --phi 40:60:10 --theta 50:70:10 \
        --latitude 60 --step 360 --json /tmp/reference.json

Prints one line per layout and writes a JSON document
{"layouts": [{"phi_deg", "theta_deg", "latitude_deg", "feasible", "infeasible_steps",
"max_tension_step_n", "max_tension_second_difference_n", "reserved_cable_length_m",
"min_tension_n", "max_tension_n"}...], "seconds_total", "seconds_per_layout", "versions"}.
"""

import argparse
import json
import math
import sys
import time

import clarabel
import numpy as np
from scipy import sparse

# Table 1 / SPEC §9 defaults.
R1 = 1500.0
RB = 500.0
M1, I1 = 3.53e6, np.array([1.68e13, 1.96e13, 1.68e13])
M2, I2 = 2.01e6, np.array([8.61e6, 2.73e4, 8.61e6])
OMEGA = 2.0 * math.pi / 86400.0
EPS = math.radians(23.0 + 26.0 / 60.0)
F_TARGET, F_MIN, F_MAX = 200.0, 1.0, 1000.0
M = 8


def axis(text):
    parts = [float(p) for p in text.split(":")]
    if len(parts) == 1:
        return [parts[0]]
    a, b, s = parts
    n = int(math.floor((b - a) / s + 1e-9))
    return [a + k * s for k in range(n + 1)]


def attachment_points(phi, theta, lat):
    """U_j (body frame) and V_j (frame 1), 3 x 8 each (SPEC §3)."""
    psi = [theta, math.pi - theta, math.pi + theta, 2.0 * math.pi - theta]
    U = np.zeros((3, M))
    V = np.zeros((3, M))
    for j, p in enumerate(psi):
        side = 1.0 if math.cos(p) > 0.0 else -1.0
        U[:, j] = RB * np.array([side * math.sin(phi), math.cos(phi), 0.0])
        V[:, j] = R1 * np.array(
            [math.cos(lat) * math.cos(p), math.sin(lat), math.cos(lat) * math.sin(p)]
        )
    U[:, 4:] = -U[:, :4]
    V[:, 4:] = -V[:, :4]
    return U, V


def solve_tensions(J, W):
    """Eq. 29 with Clarabel; returns (F, feasible)."""
    P = sparse.csc_matrix((2.0 / M) * np.eye(M))
    q = np.full(M, -(2.0 / M) * F_TARGET)
    A = sparse.csc_matrix(np.vstack([J, np.eye(M), -np.eye(M)]))
    b = np.concatenate([W, np.full(M, F_MAX), np.full(M, -F_MIN)])
    cones = [clarabel.ZeroConeT(6), clarabel.NonnegativeConeT(2 * M)]
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = 1e-10
    settings.tol_gap_rel = 1e-10
    settings.tol_feas = 1e-10
    solver = clarabel.DefaultSolver(P, q, A, b, cones, settings)
    sol = solver.solve()
    feasible = str(sol.status) in ("Solved", "SolverStatus.Solved")
    return np.clip(np.array(sol.x), F_MIN, F_MAX), feasible


def evaluate_layout(phi_deg, theta_deg, lat_deg, step):
    U, V1 = attachment_points(
        math.radians(phi_deg), math.radians(theta_deg), math.radians(lat_deg)
    )
    C, S = math.cos(EPS), math.sin(EPS)
    n = int(math.floor(86400.0 / step * (1.0 + 1e-12)))
    omega_b = np.array([0.0, -OMEGA, 0.0])
    tensions = []
    lengths = []
    infeasible = 0
    for k in range(n + 1):
        t = k * step
        c, s = math.cos(OMEGA * t), math.sin(OMEGA * t)
        A1b = np.array(
            [
                [c * c + C * s * s, -S * s, -(1.0 - C) * s * c],
                [S * s, C, S * c],
                [-(1.0 - C) * s * c, -S * c, s * s + C * c * c],
            ]
        )
        A12 = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
        A2b = A12.T @ A1b
        Vb = A1b.T @ V1
        d = U - Vb
        L = np.linalg.norm(d, axis=0)
        ell = d / L
        J = np.vstack([ell, np.cross(Vb.T, ell.T).T])
        w1_rel = OMEGA * np.array([-S * s, 1.0 - C, -S * c])
        w1_rel_dot = OMEGA * OMEGA * np.array([-S * c, 0.0, S * s])
        _length_rates = -J[3:, :].T @ w1_rel
        # Required wrench, uniform gravity (SPEC §5): F = 0 (r_1 = r_2 = 0).
        w1 = omega_b + w1_rel
        w1_dot = w1_rel_dot + np.cross(omega_b, w1_rel)
        I1b = A1b.T @ np.diag(I1) @ A1b
        w2_rel = np.array([0.0, OMEGA, 0.0])
        w2 = omega_b + w2_rel
        w2_dot = np.cross(omega_b, w2_rel)
        I2b = A2b.T @ np.diag(I2) @ A2b
        T = I1b @ w1_dot + np.cross(w1, I1b @ w1) + I2b @ w2_dot + np.cross(w2, I2b @ w2)
        W = np.concatenate([np.zeros(3), T])
        F, ok = solve_tensions(J, W)
        infeasible += 0 if ok else 1
        tensions.append(F)
        lengths.append(L)
    F = np.array(tensions)
    L = np.array(lengths)
    step1 = np.abs(np.diff(F, axis=0)).max() if len(F) > 1 else 0.0
    step2 = np.abs(F[2:] - 2.0 * F[1:-1] + F[:-2]).max() if len(F) > 2 else 0.0
    return {
        "phi_deg": phi_deg,
        "theta_deg": theta_deg,
        "latitude_deg": lat_deg,
        "steps": n + 1,
        "feasible": infeasible == 0,
        "infeasible_steps": infeasible,
        "max_tension_step_n": float(step1),
        "max_tension_second_difference_n": float(step2),
        "reserved_cable_length_m": float(L.max(axis=0).sum()),
        "min_tension_n": float(F.min()),
        "max_tension_n": float(F.max()),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--phi", default="40:60:10", help="A:B:STEP or DEG")
    ap.add_argument("--theta", default="50:70:10", help="A:B:STEP or DEG")
    ap.add_argument("--latitude", default="60", help="A:B:STEP or DEG")
    ap.add_argument("--step", type=float, default=360.0, help="time step (s)")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()
    grid = [
        (p, t, l)
        for p in axis(args.phi)
        for t in axis(args.theta)
        for l in axis(args.latitude)
    ]
    start = time.perf_counter()
    layouts = [evaluate_layout(p, t, l, args.step) for (p, t, l) in grid]
    total = time.perf_counter() - start
    for s in layouts:
        print(
            "phi {phi_deg:6.2f} theta {theta_deg:6.2f} lat {latitude_deg:6.2f}  feasible {feasible}"
            "  Eq.30 {max_tension_step_n:.4f} N  Eq.31 {max_tension_second_difference_n:.4f} N"
            "  Eq.33 {reserved_cable_length_m:.2f} m  F {min_tension_n:.2f}..{max_tension_n:.2f} N".format(
                **s
            )
        )
    per = total / max(len(layouts), 1)
    print(f"{len(layouts)} layouts in {total:.3f} s: {per * 1e3:.1f} ms per layout")
    doc = {
        "layouts": layouts,
        "seconds_total": total,
        "seconds_per_layout": per,
        "versions": {
            "python": sys.version.split()[0],
            "numpy": np.__version__,
            "clarabel": getattr(clarabel, "__version__", "?"),
        },
    }
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(doc, f, indent=1)


if __name__ == "__main__":
    main()
