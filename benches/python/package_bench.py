#!/usr/bin/env python3
"""Benchmarks of the omega_cable Python package (issue 12, Performance), printed next to targets.

    cargo build --release --bin omega-cable      # the CLI compared against
    .venv/bin/python benches/python/package_bench.py [--repeat 3] [--quick]

1. `omega_cable.sweep` on the full 1° grid (φ, θ ∈ [1°, 89°], 7 921 layouts) vs `omega-cable
   sweep` on the same grid, same machine, same thread count: the CLI's own sweep time (printed
   in its summary, excludes writing files) and its wall time with `--no-plots`. Target: Python
   within 10 % of the CLI.
2. `omega_cable.distributed.sweep` on a LocalCluster of 2 worker processes vs 1 (1 thread each)
   on ≥ 20 000 layouts (cluster start-up excluded). Target: ≥ 1.7× (needs 2 idle cores).
3. Per-chunk overhead: the same 2 000 layouts in 2 000 chunks of 1 vs 8 chunks of 250 on the
   2-worker cluster: (extra wall time) / (extra chunks), and × 2 workers per worker.

Best of --repeat runs each (the machine may be shared); the load average is printed with the
figures. Asserts nothing.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def best(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), times


def load():
    a, b, c = os.getloadavg()
    return f"load average {a:.2f} {b:.2f} {c:.2f} on {os.cpu_count()} cores"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="smaller grids (smoke run)")
    args = ap.parse_args()

    import omega_cable as oc
    from distributed import Client, LocalCluster
    from omega_cable import distributed as od

    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    cli = target / "release" / "omega-cable"
    if not cli.exists():
        print(f"{cli} not found: cargo build --release --bin omega-cable", file=sys.stderr)
        return 1
    print(f"omega_cable {oc.__version__}; rayon threads {oc._native.sweep_threads()}; {load()}")

    # 1. local sweep vs the CLI
    axis = "1:89:4" if args.quick else "1:89:1"
    grid = {"phi_deg": axis, "theta_deg": axis}
    n = oc.sweep(grid, step_s=360).num_rows  # warm-up (page cache, rayon pool)
    py_best, py_all = best(lambda: oc.sweep(grid), args.repeat)
    cli_sweep, cli_wall = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            out = subprocess.run([str(cli), "sweep", "--phi", axis, "--theta", axis, "--no-plots", "--out", tmp],
                                 capture_output=True, text=True, check=True)
            cli_wall.append(time.perf_counter() - t0)
            m = re.search(r"([0-9.]+) s on (\d+) threads", out.stdout)
            cli_sweep.append(float(m.group(1)))
    ratio = py_best / min(cli_sweep)
    print(f"\n1. full grid {axis} ({n} layouts x 241 steps)")
    print(f"   omega_cable.sweep        {py_best:7.3f} s  (runs {', '.join(f'{t:.3f}' for t in py_all)})")
    print(f"   omega-cable sweep        {min(cli_sweep):7.3f} s sweep  (its summary), {min(cli_wall):.3f} s wall with CSV+JSON, no plots")
    print(f"   Python / CLI             {ratio:7.3f}   target <= 1.10  -> {'met' if ratio <= 1.10 else 'NOT met'}"
          f"   (vs CLI wall: {py_best / min(cli_wall):.3f})")
    print(f"   {load()}")

    # 2. LocalCluster 2 workers vs 1
    big = {"phi_deg": "1:89:0.5", "theta_deg": "1:89:0.75"} if not args.quick else {"phi_deg": "1:89:2", "theta_deg": "1:89:2"}
    walls = {}
    stats = {}
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                          silence_logs=40) as cluster, Client(cluster) as client:
            client.wait_for_workers(workers)
            od.sweep(client, {"phi_deg": "1:89:8", "theta_deg": "1:89:8"}, progress=False)  # warm-up imports
            result = {}

            def run():
                result["t"] = od.sweep(client, big, progress=False)

            walls[workers], _ = best(run, max(1, args.repeat - 1))
            import json

            stats[workers] = json.loads(result["t"].schema.metadata[b"omega_cable"])["distributed"]
            if workers == 2:
                small = {"phi_deg": "1:89:2", "theta_deg": "1:89:2", "latitude_deg": [60]}  # 2025 layouts
                few, _ = best(lambda: od.sweep(client, small, chunk_size=250, progress=False), args.repeat)
                many, _ = best(lambda: od.sweep(client, small, chunk_size=1, progress=False), args.repeat)
    layouts = stats[2]["layouts"]
    speedup = walls[1] / walls[2]
    print(f"\n2. distributed sweep, {layouts} layouts")
    for w in (1, 2):
        s = stats[w]
        print(f"   {w} worker(s)              {walls[w]:7.3f} s  ({s['chunks']} chunks of {s['chunk_size']}, "
              f"probe {s['probe_seconds_per_layout'] * 1e6:.0f} µs/layout on a worker)")
    print(f"   speed-up 2 vs 1          {speedup:7.3f}   target >= 1.7  -> {'met' if speedup >= 1.7 else 'NOT met'}")
    print(f"   {load()}")
    extra = (many - few) / (2025 - 9)
    print("\n3. per-chunk overhead (2 025 layouts, 2 workers)")
    print(f"   2025 chunks of 1: {many:.3f} s; 9 chunks of 250: {few:.3f} s")
    print(f"   overhead per chunk       {extra * 1e3:7.3f} ms of cluster wall time, {2 * extra * 1e3:.3f} ms per worker")
    print(f"   {load()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
