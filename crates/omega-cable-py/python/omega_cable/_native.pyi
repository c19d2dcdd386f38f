"""Type stubs of the PyO3 extension module `omega_cable._native` (crates/omega-cable-py/src/lib.rs).

Use the `omega_cable` functions; these are their building blocks. Keyword parameters are the
config keys of the parameter table (`omega_cable.parameters()`)."""

from typing import Any, Dict, List, Mapping, Optional, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

def parameter_table() -> List[Dict[str, Any]]:
    """One dict per parameter (the fields of `omega_cable.Parameter`)."""

def fmi_start_values(**parameters: Any) -> Dict[str, float | int | bool]:
    """Validated parameters as FMU start values: every parameter by FMI component name, SI."""

def day(step_s: float, days: float, **parameters: Any) -> Tuple[List[str], List[npt.NDArray[Any]], List[Dict[str, str]]]:
    """One day: column names (day.csv's), arrays (float64 or bool, owning the Rust buffers), metadata."""

def class_labels() -> List[str]:
    """Labels of the ranking classes by code (`meets_eq32`, `feasible`, `infeasible`, `rejected`)."""

def sweep_columns() -> List[Tuple[str, str, str]]:
    """The columns of sweep.csv: (name, kind, description), kind `count`, `real`, `flag`,
    `class` or `text`."""

def column_unit(name: str) -> Optional[Tuple[str, str]]:
    """(unit, SI unit) of a column named `..._<unit suffix>`, or None."""

def plan_sweep(grid: Mapping[str, Any], step_s: float, days: float, **parameters: Any) -> Dict[str, Any]:
    """Validate a sweep: axis values (`phi_deg`, `theta_deg`, `latitude_deg`), `layouts`, `timeline_layout`."""

def sweep(grid: Mapping[str, Any], step_s: float, days: float, **parameters: Any) -> Dict[str, Any]:
    """The whole sweep on rayon's pool, ranked: `columns` {sweep.csv name: array (list of
    str/None for text)}, `missing` {name: bool array} for columns with empty cells, `rows`."""

def sweep_chunk(
    phi_deg: List[float],
    theta_deg: List[float],
    latitude_deg: List[float],
    timeline_layout: Optional[int],
    start: int,
    stop: int,
    step_s: float,
    days: float,
    **parameters: Any,
) -> Dict[str, Any]:
    """Layouts start..stop on this thread (no rank column)."""

def rank(
    class_: npt.NDArray[np.uint8],
    reserved_cable_length_m: npt.NDArray[np.float64],
    max_tension_step_n: npt.NDArray[np.float64],
    min_capacity_margin_n: npt.NDArray[np.float64],
) -> Dict[str, npt.NDArray[Any]]:
    """Places (1 = best) of every layout in the core's two rankings: `rank`, `robust_rank`,
    `robust_rank_missing` (layouts without margins: NaN worst margin)."""

def sweep_threads() -> int:
    """Threads of rayon's global pool (RAYON_NUM_THREADS)."""
