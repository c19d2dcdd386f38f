"""omega_cable — the SSPS-OMEGA eight-cable mechanism from Python.

The Rust core of the ``omega-cable`` project (the same code as the FMU and the ``omega-cable``
command line, no FMU in the loop) behind three functions that return :class:`pyarrow.Table`:

- :func:`day` — one day run: the columns of ``omega-cable day``'s ``day.csv``;
- :func:`sweep` — a design sweep over (φ, θ, λ): the columns of ``omega-cable sweep``'s
  ``sweep.csv`` (ranked the same way);
- :func:`parameters` — the parameter table (names, units, ranges, defaults).

Parameters are keyword arguments in the **config vocabulary** of the command line (the keys of
``omega-cable config``): the unit is part of the name and angles are in degrees —
``phi_deg=44``, ``tension_max_n=800``, ``concentrator_inertia_kg_m2=[1.7e13, 2e13, 1.7e13]``,
``gravity="gradient"``. They come from the one parameter table of the Rust core; an unknown
name or a value of the wrong type raises :class:`TypeError`, a value out of range
:class:`ValueError`, both naming the argument, before any work is done.

Values are bit-identical to the command line's CSV files. Numbers cross from Rust without a copy
(numpy arrays that own the Rust buffers, wrapped by pyarrow); the GIL is released while the
core computes. Units are in each field's metadata (``unit``: the column's unit, ``si_unit``,
``fmi_name``, ``description``). Distributed sweeps on Dask: :mod:`omega_cable.distributed`.

The wheel also carries every FMU and SSP archive the project builds: :func:`fmu_path`
(``fmu_path("OmegaCable", fmi_version=2)``), :func:`ssp_path` (``ssp_path("OmegaStation")``),
:func:`artefacts` (:mod:`omega_cable.artefacts`).
"""

from __future__ import annotations

import json
import numbers
from dataclasses import dataclass
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import pyarrow as pa

from . import _native
from .artefacts import artefacts, fmu_path, ssp_path

__version__: str = _native.__version__

__all__ = ["Parameter", "parameters", "day", "sweep", "sweep_columns", "DAY_COLUMNS_NOTE",
           "fmu_path", "ssp_path", "artefacts"]

#: A grid axis: ``"A:B:STEP"`` (inclusive, degrees — parsed exactly like the command line's
#: ``--phi``), a single number, or a sequence of values in degrees.
Axis = Union[str, float, Sequence[float], np.ndarray]

DAY_COLUMNS_NOTE = (
    "Columns of omega-cable day's day.csv: time_s, then every output in the output table's "
    "order, in the unit named by the column (display units: deg, deg/h, deg/h2, m/h)."
)


@dataclass(frozen=True)
class Parameter:
    """One entry of the parameter table (values in the unit of the name: degrees for angles)."""

    #: Keyword-argument name = config key, unit in the name (``phi_deg``).
    name: str
    #: FMU variable (base) name (``phi``, ``concentratorInertia``).
    fmi_name: str
    #: Symbol in the paper / SPEC (``φ``).
    symbol: str
    #: ``"real"``, ``"choice"`` or ``"flag"``.
    kind: str
    #: Number of components (3 for inertias, which take a sequence).
    size: int
    #: Unit of the keyword argument (``deg``, ``N``, ``kg.m2``; ``""`` for choices).
    unit: str
    #: SI unit of the FMU variable (``rad``).
    si_unit: str
    #: Default (a list for vectors, a label for choices).
    default: Any
    #: Lower bound or None; inclusive?
    min: Optional[float]
    min_inclusive: bool
    #: Upper bound or None; inclusive?
    max: Optional[float]
    max_inclusive: bool
    #: The admissible values in words (``in (0, 90) deg``).
    range: str
    #: Labels of a choice parameter.
    choices: Optional[Tuple[str, ...]]
    #: May change between communication points in the FMU.
    tunable: bool
    description: str


def parameters() -> Dict[str, Parameter]:
    """The parameter table, by keyword-argument name, in the table's order.

    Derived from the Rust core's one parameter table (``src/model/parameters.rs``): the same
    names, units, ranges and defaults as ``omega-cable config`` and the FMU's
    ``modelDescription.xml`` (which uses the ``fmi_name`` and SI units). The FMU-only
    ``conditionStatus`` is not listed (it changes no result here).
    """
    out: Dict[str, Parameter] = {}
    for d in _native.parameter_table():
        choices = d.pop("choices")
        out[d["name"]] = Parameter(choices=tuple(choices) if choices is not None else None, **d)
    return out


def _number(name: str, value: Any) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}: expected a number but got {type(value).__name__} {value!r}")
    return float(value)


def _field(name: str, type_: pa.DataType, meta: Mapping[str, str], nullable: bool = False) -> pa.Field:
    return pa.field(name, type_, nullable=nullable, metadata={k: v for k, v in meta.items() if v})


def _run_metadata(kind: str, step_s: float, days: float, given: Mapping[str, Any], **extra: Any) -> Dict[bytes, bytes]:
    used = {p.name: p.default for p in parameters().values()}
    used.update({k: (list(v) if isinstance(v, (tuple, np.ndarray)) else v) for k, v in given.items()})
    doc = {"kind": kind, "version": __version__, "step_s": step_s, "days": days, "parameters": used}
    doc.update(extra)
    return {b"omega_cable": json.dumps(doc, default=float).encode()}


def day(*, step_s: float = 360.0, days: float = 1.0, **parameters: Any) -> pa.Table:
    """Run the model over a day and return one row per communication point.

    ``step_s``: time step (s, default 360); ``days``: duration (default 1); ``parameters``:
    any of :func:`parameters` by name (``phi_deg=44``, ``gravity="gradient"``).

    The columns are those of ``omega-cable day``'s ``day.csv`` — ``time_s``, then every output
    (``concentrator_alpha_deg`` … ``cable1_tension_N`` … ``feasible`` …
    ``reserved_cable_length_m``) in the unit its name ends with; booleans are ``bool``
    columns. Each field's metadata holds ``unit``, ``si_unit``, ``fmi_name`` (the FMU output)
    and ``description``; the schema's ``omega_cable`` metadata the run (JSON).

    Raises :class:`TypeError` (unknown name, wrong type) or :class:`ValueError` (out of range,
    inconsistent tension bounds, bad ``step_s``/``days``) naming the argument.
    """
    step_s = _number("step_s", step_s)
    days = _number("days", days)
    names, arrays, metas = _native.day(step_s, days, **parameters)
    fields = []
    columns = []
    for name, array, meta in zip(names, arrays, metas):
        arr = pa.array(array)
        columns.append(arr)
        fields.append(_field(name, arr.type, meta))
    schema = pa.schema(fields, metadata=_run_metadata("day", step_s, days, parameters))
    return pa.Table.from_arrays(columns, schema=schema)


def sweep_columns() -> List[str]:
    """The columns of a sweep table: those of ``omega-cable sweep``'s ``sweep.csv``."""
    return [name for name, _kind, _description in _native.sweep_columns()]


_CLASS_TYPE = pa.dictionary(pa.uint8(), pa.string())
_RANKS = ("rank", "robust_rank")


def _sweep_table(chunk: Mapping[str, Any], ranks: Optional[Mapping[str, Any]], metadata: Optional[Dict[bytes, bytes]] = None) -> pa.Table:
    """A sweep table from the native columns (`_native.sweep` / `sweep_chunk`); ``ranks``: the
    ``rank`` and ``robust_rank`` arrays of the whole sweep (`_native.rank`), or None (null)."""
    n = int(chunk["rows"])
    values = chunk["columns"]
    missing = dict(chunk["missing"])
    if ranks is not None:
        values = dict(values, rank=ranks["rank"], robust_rank=ranks["robust_rank"])
        missing.pop("rank", None)
        missing.pop("robust_rank", None)
        if bool(ranks["robust_rank_missing"].any()):
            missing["robust_rank"] = ranks["robust_rank_missing"]
    labels = pa.array(_native.class_labels(), pa.string())
    columns = []
    fields = []
    for name, kind, description in _native.sweep_columns():
        unit = _native.column_unit(name) if kind == "real" else None
        meta = {"unit": unit[0], "si_unit": unit[1]} if unit else {}
        meta["description"] = description
        if kind == "class":
            arr = pa.DictionaryArray.from_arrays(pa.array(values[name], pa.uint8()), labels)
        elif kind == "text":
            arr = pa.array(values[name], pa.string())
        elif name in _RANKS and ranks is None:
            arr = pa.nulls(n, pa.uint64())
        else:
            mask = missing.get(name)
            arr = pa.array(values[name], mask=mask)
        nullable = arr.null_count > 0 or kind == "text" or name in missing or (name in _RANKS and ranks is None)
        columns.append(arr)
        fields.append(_field(name, arr.type, meta, nullable))
    return pa.Table.from_arrays(columns, schema=pa.schema(fields, metadata=metadata))


def sweep(grid: Mapping[str, Axis], *, step_s: float = 360.0, days: float = 1.0, **parameters: Any) -> pa.Table:
    """Evaluate every layout of a (φ, θ, λ) grid over a day, on all cores of this machine.

    ``grid``: a mapping with any of ``"phi_deg"``, ``"theta_deg"``, ``"latitude_deg"``; each
    axis is ``"A:B:STEP"`` (inclusive, as the command line's ``--phi``), a number, or a sequence
    of degrees. A missing axis takes the value of ``parameters`` (default: the paper's 50°,
    60°, 60°); an angle may not be both in the grid and a keyword. Layouts are φ-major, then θ,
    then λ (grid order, the ``index`` column).

    Returns one row per layout with the columns of ``omega-cable sweep``'s ``sweep.csv`` (same
    values, same rank; rejected layouts have null figures and the reason in ``rejected``).
    Runs the core's sweep (the CLI's) on rayon's pool (``RAYON_NUM_THREADS`` limits it)
    with the GIL released; bit-identical whatever the thread count.
    """
    step_s = _number("step_s", step_s)
    days = _number("days", days)
    chunk = _native.sweep(grid, step_s, days, **parameters)
    meta = _run_metadata("sweep", step_s, days, parameters, layouts=int(chunk["rows"]))
    return _sweep_table(chunk, None if "rank" in chunk["missing"] else _ranks_of(chunk), meta)


def _ranks_of(chunk: Mapping[str, Any]) -> Dict[str, Any]:
    """The rank columns of a whole native sweep, in `_native.rank`'s form."""
    robust_missing = chunk["missing"].get("robust_rank")
    if robust_missing is None:
        robust_missing = np.zeros(int(chunk["rows"]), dtype=bool)
    return {
        "rank": chunk["columns"]["rank"],
        "robust_rank": chunk["columns"]["robust_rank"],
        "robust_rank_missing": robust_missing,
    }
