"""Monte Carlo over the packaged FMU (``OmegaCable.fmu``) with fmpy on Dask workers.

:func:`monte_carlo` sends the samples in chunks to a ``dask.distributed`` client. Each worker
process extracts the FMU **once** (cached per process and FMU file), each worker thread
instantiates it **once** and, for every sample, resets the instance (``fmi2Reset``), sets the
sample's start values and simulates the day with fmpy's ``simulate_fmu(...,
fmu_instance=...)`` — the pattern of fmpy's own parameter-variation / efficient-loops
examples. The FMU runs the same Rust core as :func:`omega_cable.day`.

Samples are keyword dicts in the package's vocabulary (``concentrator_mass_kg=…``,
``pv_inertia_kg_m2=[…]``, ``gravity="gradient"``); they are validated by the core's parameter
table before anything is scheduled and converted to the FMU's variables (SI, FMI names) by it.

Reported per sample: peak tension over the 8 cables and the day, whether the tension problem was
feasible at every communication point, the FMU's running criteria at the end (Eq. 30, 31,
33). The minimum capacity margin (SPEC §11) is **not** reported: the FMU has no output for it
yet (``min_capacity_margin_N`` is null and the table says so in its metadata).
"""

from __future__ import annotations

import os
import threading
import time
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np
import pyarrow as pa

from . import _native

__all__ = ["monte_carlo", "uncertain_samples", "CAPACITY_MARGIN_NOTE"]

CAPACITY_MARGIN_NOTE = (
    "minimum capacity margin not available: the FMU has no capacity-margin output yet "
    "(SPEC 11); min_capacity_margin_N is null"
)

TENSIONS = [f"cable[{j}].tension" for j in range(1, 9)]
OUTPUTS = TENSIONS + ["tensionFeasible", "maxTensionStep", "maxTensionSecondDifference", "reservedCableLength"]

# Per worker process: FMU file -> (unzip dir, model description); counters for the tests.
_EXTRACTED: Dict[str, Tuple[str, Any]] = {}
_LOCK = threading.Lock()
_LOCAL = threading.local()
_COUNTS = {"extractions": 0, "instantiations": 0, "simulations": 0}


def _worker_instance(fmu_path: str):
    """This process's extraction and this thread's instance of the FMU (created on first use)."""
    from fmpy import extract, instantiate_fmu, read_model_description

    key = os.path.realpath(fmu_path) + f"@{os.stat(fmu_path).st_mtime_ns}"
    with _LOCK:
        if key not in _EXTRACTED:
            unzipdir = extract(fmu_path)
            _EXTRACTED[key] = (unzipdir, read_model_description(unzipdir))
            _COUNTS["extractions"] += 1
        unzipdir, md = _EXTRACTED[key]
    instances = getattr(_LOCAL, "instances", None)
    if instances is None:
        instances = _LOCAL.instances = {}
    if key not in instances:
        instances[key] = instantiate_fmu(unzipdir, md, "CoSimulation")
        with _LOCK:
            _COUNTS["instantiations"] += 1
    return unzipdir, md, instances[key]


def _run_chunk(fmu_path: str, chunk: List[Tuple[int, Dict[str, Any]]], step_s: float, stop_s: float) -> Dict[str, Any]:
    """On a worker: simulate every (index, start values) of the chunk."""
    from fmpy import simulate_fmu

    unzipdir, md, instance = _worker_instance(fmu_path)
    rows = []
    t0 = time.perf_counter()
    for index, start_values in chunk:
        instance.reset()
        r = simulate_fmu(
            unzipdir,
            model_description=md,
            fmu_instance=instance,
            start_values=start_values,
            stop_time=stop_s,
            output_interval=step_s,
            output=OUTPUTS,
        )
        with _LOCK:
            _COUNTS["simulations"] += 1
        tensions = np.array([r[n] for n in TENSIONS])
        rows.append(
            (
                index,
                float(tensions.max()),
                bool(np.all(r["tensionFeasible"])),
                float(r["maxTensionStep"][-1]),
                float(r["maxTensionSecondDifference"][-1]),
                float(r["reservedCableLength"][-1]),
                len(r),
            )
        )
    with _LOCK:
        counts = dict(_COUNTS)
    return {"rows": rows, "pid": os.getpid(), "thread": threading.get_ident(), "counts": counts,
            "seconds": time.perf_counter() - t0}


def uncertain_samples(
    n: int,
    *,
    seed: int = 0,
    mass_sd: float = 0.02,
    inertia_sd: float = 0.02,
    pv_offset_max_m: float = 20.0,
    gravity: str = "gradient",
) -> List[Dict[str, Any]]:
    """``n`` parameter dicts with uncertain mass properties (reproducible for a ``seed``).

    Masses and each principal inertia of the concentrator and the PV array: the table's default
    times a normal factor 1 + N(0, sd) (``mass_sd``, ``inertia_sd``, relative); PV centre-of-mass
    offset d2 uniform in [0, ``pv_offset_max_m``]; ``gravity`` "gradient" by default — under the
    paper's uniform gravity the required wrench is zero and the tensions do not depend on the
    mass properties at all (SPEC §5), so a Monte Carlo over them would be degenerate.
    """
    from . import parameters

    table = parameters()
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        s: Dict[str, Any] = {"gravity": gravity}
        for body in ("concentrator", "pv"):
            mass = table[f"{body}_mass_kg"].default
            inertia = table[f"{body}_inertia_kg_m2"].default
            s[f"{body}_mass_kg"] = float(mass * (1.0 + mass_sd * rng.standard_normal()))
            s[f"{body}_inertia_kg_m2"] = [float(i * (1.0 + inertia_sd * rng.standard_normal())) for i in inertia]
        s["pv_offset_m"] = float(rng.uniform(0.0, pv_offset_max_m))
        out.append(s)
    return out


def monte_carlo(
    client: Any,
    fmu: "os.PathLike[str] | str",
    samples: Sequence[Mapping[str, Any]],
    *,
    step_s: float = 360.0,
    days: float = 1.0,
    chunk_size: Optional[int] = None,
    retries: int = 3,
) -> pa.Table:
    """Simulate the FMU once per sample on the workers of ``client``; one row per sample.

    ``samples``: parameter dicts (names of :func:`omega_cable.parameters`); each is validated
    here and becomes the FMU's start values (every parameter, SI). ``chunk_size``: samples per
    task (default: about 4 tasks per worker).

    Columns: ``sample``, ``peak_tension_N`` (max over cables and communication points),
    ``feasible`` (at every point), ``max_tension_step_N``, ``max_tension_second_difference_N``,
    ``reserved_cable_length_m`` (the FMU's running criteria at the end), ``points``,
    ``min_capacity_margin_N`` (null: no such FMU output yet, see :data:`CAPACITY_MARGIN_NOTE`),
    ``worker_pid``. The schema metadata ``omega_cable`` records, per worker process, how many
    times it extracted the FMU and instantiated it.
    """
    import json

    fmu = os.fspath(fmu)
    if not os.path.isfile(fmu):
        raise ValueError(f"fmu: {fmu} not found (build it with `cargo run --release -p fmu-build`)")
    if not isinstance(samples, Sequence) or isinstance(samples, (str, bytes)) or not samples:
        raise ValueError("samples: expected a non-empty sequence of parameter dicts")
    starts = []
    for i, s in enumerate(samples):
        if not isinstance(s, Mapping):
            raise TypeError(f"samples[{i}]: expected a dict of parameters but got {type(s).__name__}")
        try:
            starts.append((i, dict(_native.fmi_start_values(**s))))
        except (TypeError, ValueError) as e:
            raise type(e)(f"samples[{i}]: {e}") from None
    if not (isinstance(step_s, (int, float)) and step_s > 0):
        raise ValueError(f"step_s: expected a time step > 0 s but was {step_s!r}")
    if not (isinstance(days, (int, float)) and days > 0):
        raise ValueError(f"days: expected a duration > 0 days but was {days!r}")
    workers = max(1, len(client.scheduler_info().get("workers", {})))
    size = chunk_size or max(1, -(-len(starts) // (4 * workers)))
    chunks = [starts[k : k + size] for k in range(0, len(starts), size)]
    futures = [
        client.submit(_run_chunk, fmu, c, float(step_s), float(days) * 86400.0, retries=retries, pure=False,
                      key=f"omega_cable-fmu-chunk-{os.getpid()}-{time.time_ns()}-{k}")
        for k, c in enumerate(chunks)
    ]
    results = client.gather(futures)
    rows = sorted((r + (res["pid"],) for res in results for r in res["rows"]), key=lambda r: r[0])
    per_worker: Dict[int, Dict[str, int]] = {}
    for res in results:
        seen = per_worker.get(res["pid"])
        if seen is None or res["counts"]["simulations"] > seen["simulations"]:
            per_worker[res["pid"]] = res["counts"]
    cols = list(zip(*rows))
    n = len(rows)
    table = pa.table(
        {
            "sample": pa.array(cols[0], pa.int64()),
            "peak_tension_N": pa.array(cols[1], pa.float64()),
            "feasible": pa.array(cols[2], pa.bool_()),
            "max_tension_step_N": pa.array(cols[3], pa.float64()),
            "max_tension_second_difference_N": pa.array(cols[4], pa.float64()),
            "reserved_cable_length_m": pa.array(cols[5], pa.float64()),
            "points": pa.array(cols[6], pa.int64()),
            "min_capacity_margin_N": pa.nulls(n, pa.float64()),
            "worker_pid": pa.array(cols[7], pa.int64()),
        }
    )
    meta = {"kind": "fmu_monte_carlo", "fmu": fmu, "samples": n, "chunks": len(chunks), "step_s": step_s,
            "days": days, "workers": {str(k): v for k, v in per_worker.items()}, "note": CAPACITY_MARGIN_NOTE}
    return table.replace_schema_metadata({b"omega_cable": json.dumps(meta).encode()})
