#!/usr/bin/env python3
"""Monte Carlo over the packaged FMU on Dask: the distribution of the peak cable tension under
uncertain mass properties.

    .venv/bin/python examples/monte_carlo_fmu.py [--fmu target/fmu/OmegaCable.fmu]
        [--samples 200] [--workers 2 | --scheduler tcp://scheduler:8786] [--seed 0]

Each sample draws the masses and principal inertias of the concentrator and the PV array
(default x (1 + N(0, 2 %))) and the PV centre-of-mass offset (uniform 0 … 20 m), under gradient
gravity (under the paper's uniform gravity the required wrench is zero and the tensions do not
depend on the mass properties). The FMU runs with fmpy on the Dask workers: extracted once per
worker process, one instance per worker thread, reset and reused for every sample
(omega_cable.fmu.monte_carlo). Without --scheduler a LocalCluster of --workers processes is
started. The minimum capacity margin (SPEC §11) is not reported: the FMU has no output for it yet.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from distributed import Client, LocalCluster
from omega_cable import fmu as omega_fmu


def main() -> int:
    root = Path(__file__).resolve().parents[1]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(root / "target" / "fmu" / "OmegaCable.fmu"))
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    if not Path(args.fmu).exists():
        print(f"{args.fmu} not found: build it with `cargo run --release -p fmu-build`", file=sys.stderr)
        return 1
    samples = omega_fmu.uncertain_samples(args.samples, seed=args.seed)
    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=":0")
        client = Client(cluster)
    try:
        t0 = time.perf_counter()
        table = omega_fmu.monte_carlo(client, args.fmu, samples)
        seconds = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    peak = table.column("peak_tension_N").to_numpy()
    feasible = table.column("feasible").to_numpy(zero_copy_only=False)
    print(f"{len(peak)} FMU day runs on {len(set(table.column('worker_pid').to_pylist()))} worker(s) in {seconds:.2f} s")
    q = np.percentile(peak, [0, 5, 50, 95, 100])
    print("peak tension over 8 cables and the day (N): "
          f"min {q[0]:.2f}  p5 {q[1]:.2f}  median {q[2]:.2f}  p95 {q[3]:.2f}  max {q[4]:.2f}  "
          f"mean {peak.mean():.2f}  sd {peak.std(ddof=1) if len(peak) > 1 else 0.0:.2f}")
    counts, edges = np.histogram(peak, bins=min(10, max(1, len(peak) // 5)))
    for c, lo, hi in zip(counts, edges[:-1], edges[1:]):
        print(f"  {lo:8.2f} … {hi:8.2f} N  {'#' * int(round(40 * c / counts.max()))} {c}")
    print(f"feasible at every step: {int(feasible.sum())} of {len(feasible)} samples")
    print(f"capacity margin: {omega_fmu.CAPACITY_MARGIN_NOTE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
