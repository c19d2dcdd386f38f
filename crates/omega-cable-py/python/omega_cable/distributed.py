"""Design sweeps on a Dask cluster: :func:`sweep`.

The grid is cut into chunks of consecutive layouts (grid order); each chunk is one Dask task
that runs the Rust core single-threaded on a worker (``_native.sweep_chunk``: the same
per-layout evaluation and the same shared timeline as the local :func:`omega_cable.sweep`, so
every value is bit-identical whatever the number of workers or the chunk size). Results stream
back as the chunks finish, into one :class:`pyarrow.Table` or, for results larger than memory,
a Parquet dataset written chunk by chunk. The ranks (``sweep.csv``'s ``rank`` and
``robust_rank`` columns) need every layout and are computed at the end by the core's rankings.

Works with any ``dask.distributed`` client: ``Client(LocalCluster(n_workers=2,
threads_per_worker=1))`` on one machine, ``Client("tcp://scheduler:8786")`` on a cluster (the
``omega_cable`` wheel must be installed on the workers).
"""

from __future__ import annotations

import math
import os
import threading
import time
import uuid
from pathlib import Path
from typing import Any, Callable, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np
import pyarrow as pa

from . import Axis, _native, _number, _run_metadata, _sweep_table

__all__ = ["sweep", "SweepStats"]

#: Layouts in the first chunk, which also measures the per-layout cost on a worker.
PROBE_LAYOUTS = 32


class SweepStats(dict):
    """What a distributed sweep did: ``layouts``, ``chunks``, ``chunk_size``,
    ``probe_seconds_per_layout`` (measured on a worker), ``resubmitted`` (chunks lost with a
    worker and submitted again by this function), ``seconds``. Also in the table's schema
    metadata (``omega_cable`` JSON, key ``distributed``)."""


def _run_chunk(spec: Mapping[str, Any], start: int, stop: int) -> Tuple[Dict[str, Any], float]:
    """On a worker: layouts ``start..stop``; returns the native columns and the seconds spent."""
    t0 = time.perf_counter()
    cols = _native.sweep_chunk(
        spec["phi_deg"],
        spec["theta_deg"],
        spec["latitude_deg"],
        spec["timeline_layout"],
        start,
        stop,
        spec["step_s"],
        spec["days"],
        **spec["parameters"],
    )
    return cols, time.perf_counter() - t0


def _merge(parts: List[Tuple[int, Dict[str, Any]]]) -> Dict[str, Any]:
    """Concatenate chunk columns (sorted by first layout), with their missing-cell masks."""
    parts = sorted(parts, key=lambda p: p[0])
    columns: Dict[str, Any] = {}
    missing: Dict[str, Any] = {}
    for name, kind, _description in _native.sweep_columns():
        pieces = [p[1]["columns"][name] for p in parts]
        if kind == "text":
            columns[name] = [v for piece in pieces for v in piece]
            continue
        columns[name] = np.concatenate(pieces)
        if any(name in p[1]["missing"] for p in parts):
            missing[name] = np.concatenate(
                [p[1]["missing"].get(name, np.zeros(int(p[1]["rows"]), dtype=bool)) for p in parts]
            )
    return {"columns": columns, "missing": missing, "rows": sum(int(p[1]["rows"]) for p in parts)}


def _rank_keys(cols: Mapping[str, Any]) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The columns the two rankings read (`_native.rank`): class, Eq. 33, Eq. 30, continuous worst margin."""
    c = cols["columns"]
    return (c["class"], c["reserved_cable_length_m"], c["max_tension_step_N"], c["continuous_min_capacity_margin_N"])


def _chunks(n: int, first: int, size: int) -> List[Tuple[int, int]]:
    bounds = [(0, first)] if first else []
    start = first
    while start < n:
        bounds.append((start, min(n, start + size)))
        start += size
    return bounds


def _is_notebook() -> bool:
    try:
        from IPython import get_ipython  # type: ignore

        shell = get_ipython()
        return shell is not None and shell.__class__.__name__ == "ZMQInteractiveShell"
    except Exception:
        return False


def sweep(
    client: Any,
    grid: Mapping[str, Axis],
    *,
    step_s: float = 360.0,
    days: float = 1.0,
    chunk_size: Optional[int] = None,
    target_chunk_seconds: float = 2.0,
    parquet: Union[str, os.PathLike, None] = None,
    progress: bool = True,
    retries: int = 3,
    rank: bool = True,
    on_chunk: Optional[Callable[[int, int, int], None]] = None,
    **parameters: Any,
) -> Any:
    """Evaluate every layout of ``grid`` on the workers of a ``dask.distributed`` ``client``.

    ``grid``, ``step_s``, ``days`` and ``parameters`` are those of :func:`omega_cable.sweep`
    (validated here, before anything is submitted: unknown names and wrong types raise
    :class:`TypeError`, out-of-range values and empty axes :class:`ValueError`).

    ``chunk_size``: layouts per task. By default the first chunk (``PROBE_LAYOUTS`` layouts)
    measures the cost per layout on a worker, and the others get ``target_chunk_seconds`` of
    work each, but at least 4 chunks per worker for balance.

    ``parquet``: a directory (created; must be empty or absent) to write the result to as a
    Parquet dataset, one file per chunk, written as each chunk arrives (memory holds only the
    chunks in flight and the four ranking columns); returns a :class:`pyarrow.dataset.Dataset`.
    Without it, returns one :class:`pyarrow.Table` (grid order).

    ``progress``: Dask's progress bar (a widget in a notebook, text on stdout otherwise).
    ``retries``: each task is retried by Dask on an exception, and a chunk lost with its worker
    (``KilledWorker``, closed connections) is submitted again by this function, up to
    ``retries`` times. ``rank``: compute the ``rank`` and ``robust_rank`` columns (need every layout; with
    ``rank=False`` they are null). ``on_chunk(first_layout, layouts, chunks_done)`` is called in
    the client after each chunk arrives.

    The table's columns and values are those of the local :func:`omega_cable.sweep` and of
    ``omega-cable sweep``'s ``sweep.csv``, bit for bit, whatever the workers and chunks.
    """
    from distributed import as_completed

    t_start = time.perf_counter()
    step_s = _number("step_s", step_s)
    days = _number("days", days)
    target_chunk_seconds = _number("target_chunk_seconds", target_chunk_seconds)
    if not target_chunk_seconds > 0:
        raise ValueError(f"target_chunk_seconds: expected > 0 but was {target_chunk_seconds}")
    if chunk_size is not None:
        if isinstance(chunk_size, bool) or not isinstance(chunk_size, int):
            raise TypeError(f"chunk_size: expected an int but got {type(chunk_size).__name__}")
        if chunk_size < 1:
            raise ValueError(f"chunk_size: expected >= 1 but was {chunk_size}")
    if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
        raise ValueError(f"retries: expected an int >= 0 but was {retries!r}")
    if not hasattr(client, "submit"):
        raise TypeError(f"client: expected a dask.distributed.Client but got {type(client).__name__}")
    plan = _native.plan_sweep(grid, step_s, days, **parameters)
    n = int(plan["layouts"])
    out_dir: Optional[Path] = None
    if parquet is not None:
        out_dir = Path(parquet)
        if out_dir.exists() and (not out_dir.is_dir() or any(out_dir.iterdir())):
            raise ValueError(f"parquet: {out_dir} exists and is not an empty directory")
        out_dir.mkdir(parents=True, exist_ok=True)

    spec = {
        "phi_deg": plan["phi_deg"].tolist(),
        "theta_deg": plan["theta_deg"].tolist(),
        "latitude_deg": plan["latitude_deg"].tolist(),
        "timeline_layout": plan["timeline_layout"],
        "step_s": step_s,
        "days": days,
        "parameters": dict(parameters),
    }
    token = uuid.uuid4().hex[:12]
    workers = max(1, len(client.scheduler_info().get("workers", {})))
    attempts: Dict[int, int] = {}
    resubmitted = 0

    def submit(start: int, stop: int):
        attempts[start] = attempts.get(start, 0) + 1
        key = f"omega_cable-sweep-chunk-{token}-{start}-{attempts[start]}"
        return client.submit(_run_chunk, spec, start, stop, key=key, retries=retries, pure=False)

    # The probe chunk: its own result, and the per-layout cost on a worker.
    if chunk_size is None:
        first = min(n, PROBE_LAYOUTS)
        while True:
            try:
                probe_cols, probe_seconds = submit(0, first).result()
                break
            except Exception as exc:  # the probe's worker died: try again, as for any chunk
                if attempts[0] > retries:
                    raise RuntimeError(f"omega_cable.distributed.sweep: chunk 0..{first} failed: {exc!r}") from exc
                resubmitted += 1
        per_layout = probe_seconds / max(1, first)
        size = max(1, int(target_chunk_seconds / max(per_layout, 1e-9)))
        size = max(1, min(size, math.ceil((n - first) / (4 * workers)) if n > first else 1))
        bounds = _chunks(n, first, size)[1:]
        done_first: List[Tuple[int, int, Dict[str, Any]]] = [(0, first, probe_cols)]
    else:
        size = chunk_size
        per_layout = float("nan")
        bounds = _chunks(n, 0, size)
        done_first = []

    futures = {}
    for start, stop in bounds:
        futures[submit(start, stop)] = (start, stop)
    bar, bar_thread = None, None
    if progress and futures:
        # Dask's own progress bar. It registers its keys on the scheduler when it starts, so
        # finished chunks are held (not released) until it has answered once.
        from distributed.diagnostics.progressbar import ProgressWidget, TextProgressBar

        keys = list(futures)
        address = client.scheduler.address
        if _is_notebook():
            bar = ProgressWidget(keys, scheduler=address, complete=True)
            from IPython.display import display  # type: ignore

            display(bar.widget)
        else:
            bar = TextProgressBar(keys, scheduler=address, complete=True, start=False)
            bar_thread = threading.Thread(target=bar._loop_runner.run_sync, args=(bar.listen,), daemon=True)
            bar_thread.start()
    held: List[Any] = []

    def release(fut: Any) -> None:
        if bar is not None and getattr(bar, "status", None) is None and (bar_thread is None or bar_thread.is_alive()):
            held.append(fut)
            return
        while held:
            held.pop().release()
        fut.release()

    parts: List[Tuple[int, Dict[str, Any]]] = []
    keys: List[Tuple[int, Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]] = []
    files: List[Tuple[int, Path]] = []
    chunks_done = 0

    def accept(start: int, cols: Dict[str, Any]) -> None:
        nonlocal chunks_done
        chunks_done += 1
        if out_dir is None:
            parts.append((start, cols))
        else:
            import pyarrow.parquet as pq

            path = out_dir / f"part-{start:012d}.parquet"
            pq.write_table(_sweep_table(cols, None), path)
            files.append((start, path))
            keys.append((start, _rank_keys(cols)))
        if on_chunk is not None:
            on_chunk(start, int(cols["rows"]), chunks_done)

    for start, _stop, cols in done_first:
        accept(start, cols)
    pending = as_completed(list(futures), with_results=False)
    for fut in pending:
        start, stop = futures.pop(fut)
        try:
            cols, _seconds = fut.result()
        except Exception as exc:  # lost with its worker, or failed after Dask's own retries
            if attempts[start] > retries:
                raise RuntimeError(
                    f"omega_cable.distributed.sweep: chunk {start}..{stop} failed {attempts[start]} times: {exc!r}"
                ) from exc
            resubmitted += 1
            again = submit(start, stop)
            futures[again] = (start, stop)
            pending.add(again)
            continue
        finally:
            release(fut)
        accept(start, cols)
    if bar_thread is not None:
        bar_thread.join(timeout=10)
    for fut in held:
        fut.release()

    stats = SweepStats(
        layouts=n,
        chunks=chunks_done,
        chunk_size=size,
        probe_seconds_per_layout=per_layout,
        resubmitted=resubmitted,
        workers=workers,
        seconds=time.perf_counter() - t_start,
    )
    meta = _run_metadata("sweep", step_s, days, parameters, layouts=n, distributed=dict(stats))

    if out_dir is None:
        merged = _merge(parts)
        ranks = _native.rank(*_rank_keys(merged)) if rank else None
        return _sweep_table(merged, ranks, meta)

    import pyarrow.dataset as ds
    import pyarrow.parquet as pq

    files.sort()
    if rank:
        keys.sort(key=lambda k: k[0])
        ranks = _native.rank(*(np.concatenate([k[1][i] for k in keys]) for i in range(4)))
        robust_nullable = bool(ranks["robust_rank_missing"].any())
        offset = 0
        for _start, path in files:
            t = pq.read_table(path)
            rows = t.num_rows
            at = t.schema.get_field_index("rank")
            field = t.schema.field("rank").with_nullable(False)
            t = t.set_column(at, field, pa.array(ranks["rank"][offset : offset + rows], pa.uint64()))
            at = t.schema.get_field_index("robust_rank")
            field = t.schema.field("robust_rank").with_nullable(robust_nullable)
            mask = ranks["robust_rank_missing"][offset : offset + rows]
            t = t.set_column(at, field, pa.array(ranks["robust_rank"][offset : offset + rows], pa.uint64(), mask=mask))
            offset += rows
            tmp = path.with_suffix(".tmp")
            pq.write_table(t.replace_schema_metadata(meta), tmp)
            os.replace(tmp, path)
    else:
        for _start, path in files:
            t = pq.read_table(path)
            tmp = path.with_suffix(".tmp")
            pq.write_table(t.replace_schema_metadata(meta), tmp)
            os.replace(tmp, path)
    return ds.dataset(str(out_dir), format="parquet")
