"""Shared fixtures of the fmpy tests: the packaged FMU and the Rust core's prediction.

Missing tools or artefacts FAIL with instructions (never skip)."""

import csv
import io
import math
import os
import shutil
import subprocess
from pathlib import Path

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
