"""Shared fixtures of the fmpy tests: the packaged FMU and the Rust core's prediction.

Missing tools or artefacts FAIL with instructions (never skip)."""

import csv
import io
import math
import os
import shutil
import subprocess
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "fmu" / "OmegaCable.fmu"
RAD_S_TO_DEG_H = 180.0 / math.pi * 3600.0
RAD_S2_TO_DEG_H2 = RAD_S_TO_DEG_H * 3600.0
TENSIONS = [f"cable[{j}].tension" for j in range(1, 9)]
LENGTHS = [f"cable[{j}].length" for j in range(1, 9)]


@pytest.fixture(scope="session")
def fmu_path() -> str:
    if not FMU.exists():
        pytest.fail(f"{FMU} not found: run `cargo run --release -p fmu-build` first")
    return str(FMU)


def predict(**kwargs) -> np.ndarray:
    """Run examples/predict.rs (the Rust core without the FMU); returns a structured array."""
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.fail("cargo not found: install Rust (https://rustup.rs) to compute the prediction")
    args = [f"{k}={v}" for k, v in kwargs.items()]
    out = subprocess.run(
        [cargo, "run", "--quiet", "--example", "predict", "--", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    if out.returncode != 0:
        pytest.fail(f"examples/predict failed: {out.stderr}")
    rows = list(csv.reader(io.StringIO(out.stdout)))
    names = rows[0]
    return np.array(
        [tuple(float(x) for x in r) for r in rows[1:]],
        dtype=[(n, np.float64) for n in names],
    )


def max_abs(result, name: str) -> float:
    return float(np.max(np.abs(result[name])))


# --- omega_cable Python package (tests/test_package*.py) ------------------------------------

TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


@pytest.fixture(scope="session")
def omega_cable_cli() -> str:
    """The `omega-cable` command line (debug build, as `cargo test` leaves it): the
    independent reference of the package's tables (its day.csv and sweep.csv)."""
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.fail("cargo not found: install Rust (https://rustup.rs) to build the omega-cable CLI")
    out = subprocess.run([cargo, "build", "--quiet", "--bin", "omega-cable"], cwd=ROOT,
                         capture_output=True, text=True)
    if out.returncode != 0:
        pytest.fail(f"cargo build --bin omega-cable failed: {out.stderr}")
    exe = TARGET / "debug" / "omega-cable"
    if not exe.exists():
        pytest.fail(f"{exe} not found after cargo build --bin omega-cable")
    return str(exe)


def import_omega_cable():
    """The installed wheel (scripts/test.sh builds it with maturin); fail with how to get it."""
    try:
        import omega_cable  # noqa: F401
    except ImportError as e:
        pytest.fail(f"omega_cable not importable ({e}): build and install the wheel as "
                    "scripts/test.sh's python_wheel does (docs/python.md, "
                    "Install: the FMUs copied into the package, then maturin build --zig "
                    "--compatibility manylinux2014 and pip install target/wheels/omega_cable-*.whl)")
    return omega_cable


def run_cli(exe: str, *args: str, env=None) -> None:
    out = subprocess.run([exe, "--quiet", *args], capture_output=True, text=True, env=env)
    if out.returncode != 0:
        pytest.fail(f"omega-cable {' '.join(args)} failed: {out.stderr}")


def read_csv(path) -> tuple:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_table_equals_csv(table, header, rows) -> None:
    """Every cell of `table` equals the CSV cell bit for bit (numbers parsed from Rust's
    shortest round-trip text; booleans true/false; empty cells = null)."""
    assert table.column_names == header
    assert table.num_rows == len(rows)
    columns = {name: table.column(name).to_pylist() for name in header}
    for c, name in enumerate(header):
        values = columns[name]
        for r, row in enumerate(rows):
            cell, value = row[c], values[r]
            where = f"{name} row {r}: csv {cell!r} vs table {value!r}"
            if cell == "":
                assert value is None, where
            elif isinstance(value, bool):
                assert cell == ("true" if value else "false"), where
            elif isinstance(value, int):
                assert int(cell) == value, where
            elif isinstance(value, float):
                assert float(cell) == value, where  # exact: bit-identical
            else:
                assert cell == value, where


# --- co-simulation engines (tests/test_engines.py, docs/engines.md) -----------------------------

ENGINE_INSTALL = ("pip install -r python/requirements.txt (libcosimpy==0.0.6, ecospy==0.7.2, "
                  "tbb==2023.2.0; scripts/test.sh's python_env does it into .venv/)")


@pytest.fixture(scope="session")
def libcosim():
    """OSP libcosim through libcosimpy (its libcosimc is bundled in the wheel); log level ERROR."""
    try:
        import libcosimpy  # noqa: F401
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    except ImportError as e:
        pytest.fail(f"libcosimpy not importable ({e}): {ENGINE_INSTALL}")
    log_output_level(CosimLogLevel.ERROR)
    return libcosimpy


def tbb_library_dir() -> Path:
    """Directory of libtbb.so.12 from the `tbb` wheel (it installs into <prefix>/lib)."""
    from importlib import metadata
    try:
        files = metadata.distribution("tbb").files or []
    except metadata.PackageNotFoundError:
        pytest.fail(f"the tbb wheel (libtbb.so.12, needed by ecospy) is not installed: {ENGINE_INSTALL}")
    for f in files:
        if f.name == "libtbb.so.12":
            return Path(f.locate()).resolve().parent
    pytest.fail("the tbb wheel carries no libtbb.so.12: pin tbb==2023.2.0 (python/requirements.txt)")


def ecos_binaries() -> Path:
    from importlib import util
    spec = util.find_spec("ecospy")
    if spec is None:
        pytest.fail(f"ecospy not installed: {ENGINE_INSTALL}")
    return Path(spec.origin).parent / "binaries"


@pytest.fixture(scope="session")
def ecos():
    """Ecos through ecospy, set up as docs/engines.md tells a user: libtbb.so.12 loaded from the
    tbb wheel before ecospy loads libecosc.so (LD_LIBRARY_PATH=<venv>/lib does the same for a
    process started with it), and the bundled `ecos`/`proxyfmu` executable (pip drops the bit;
    scripts/test.sh's python_env sets it)."""
    import ctypes
    tbb = tbb_library_dir() / "libtbb.so.12"
    ctypes.CDLL(str(tbb), mode=ctypes.RTLD_GLOBAL)
    binaries = ecos_binaries()
    for exe in ("ecos", "proxyfmu"):
        p = binaries / exe
        if not os.access(p, os.X_OK):
            pytest.fail(f"{p} is not executable (pip does not keep the bit): chmod +x {p} "
                        "(scripts/test.sh's python_env does)")
    try:
        import ecospy
    except (ImportError, OSError) as e:
        pytest.fail(f"ecospy not loadable ({e}): {ENGINE_INSTALL}")
    return SimpleNamespace(
        module=ecospy,
        cli=str(binaries / "ecos"),
        # what the CLI needs to find libtbb.so.12
        cli_env={**os.environ, "LD_LIBRARY_PATH": os.pathsep.join(
            [str(tbb.parent)] + [p for p in os.environ.get("LD_LIBRARY_PATH", "").split(os.pathsep) if p])},
    )
