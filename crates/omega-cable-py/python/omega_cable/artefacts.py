"""The FMUs and SSP archives the project builds, shipped in the wheel as package data.

``scripts/test.sh`` (``python_wheel``) copies what ``fmu-build`` wrote — ``target/fmu/*.fmu``
(FMI 2.0), ``target/fmu/fmi3/*.fmu`` (FMI 3.0) and ``target/systems/*.ssp`` — into
``omega_cable/data/{fmi2,fmi3,ssp}/`` before maturin builds the wheel (and the sdist), so an
installed wheel runs the FMUs with any importer, no source tree or Rust toolchain needed::

    import fmpy, omega_cable
    fmpy.simulate_fmu(omega_cable.fmu_path("OmegaCable"), stop_time=86400, output_interval=360)
    omega_cable.fmu_path("OmegaEnvironment", fmi_version=3)
    omega_cable.ssp_path("OmegaStation")

The paths point into the installed package (read them, copy them; do not write there).
"""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List

__all__ = ["fmu_path", "ssp_path", "artefacts"]

_DATA = Path(__file__).resolve().parent / "data"
_FMI_DIRS = {2: "fmi2", 3: "fmi3"}


def _listing(folder: str, suffix: str) -> List[str]:
    d = _DATA / folder
    return sorted(p.stem for p in d.glob(f"*{suffix}")) if d.is_dir() else []


def _existing(path: Path, what: str, available: List[str]) -> str:
    if not path.is_file():
        raise FileNotFoundError(
            f"{what} is not in this omega_cable package (available: {', '.join(available) or 'none'}); "
            "the wheel carries what fmu-build built when the wheel was made (scripts/test.sh)")
    return str(path)


def fmu_path(model: str = "OmegaCable", fmi_version: int = 2) -> str:
    """Absolute path of the packaged ``<model>.fmu`` (``"OmegaCable"`` or ``"OmegaEnvironment"``)
    for FMI ``fmi_version`` 2 (co-simulation and Model Exchange) or 3 (co-simulation)."""
    if fmi_version not in _FMI_DIRS:
        raise ValueError(f"fmi_version must be 2 or 3 but was {fmi_version!r}")
    folder = _FMI_DIRS[fmi_version]
    return _existing(_DATA / folder / f"{model}.fmu", f"FMI {fmi_version} FMU {model!r}",
                     _listing(folder, ".fmu"))


def ssp_path(system: str = "OmegaStation") -> str:
    """Absolute path of the packaged SSP 1.0 archive ``<system>.ssp`` (``"OmegaStation"``:
    OmegaEnvironment → OmegaCable)."""
    return _existing(_DATA / "ssp" / f"{system}.ssp", f"SSP {system!r}", _listing("ssp", ".ssp"))


def artefacts() -> Dict[str, List[str]]:
    """What the package carries: ``{"fmi2": [models], "fmi3": [models], "ssp": [systems]}``."""
    return {"fmi2": _listing("fmi2", ".fmu"), "fmi3": _listing("fmi3", ".fmu"),
            "ssp": _listing("ssp", ".ssp")}
