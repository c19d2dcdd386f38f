#!/usr/bin/env python3
"""FMI Cross-Check artefacts of OmegaCable.fmu (FMI 2.0 co-simulation, linux64).

Writes, in the layout of the FMI Cross-Check repository (https://github.com/modelica/fmi-cross-check,
FMI-CROSS-CHECK-RULES.md 4.1, §9.1.4-9.1.5 and §9.2.3-9.2.4):

    <out>/fmus/2.0/cs/linux64/fmu-build/<version>/OmegaCable/
        OmegaCable.fmu        the FMU as fmu-build wrote it (target/fmu/OmegaCable.fmu)
        OmegaCable_in.csv     the input signals: every input of the FMU (constant wrench)
        OmegaCable_ref.csv    the reference: the Rust core without the FMU (examples/predict.rs)
        OmegaCable_ref.opt    StartTime, StopTime, StepSize, RelTol
        README.md             what the FMU is, how these files were made, the licence
    <out>/results/2.0/cs/linux64/FMPy/<fmpy version>/fmu-build/<version>/OmegaCable/
        OmegaCable_out.csv    fmpy's import run of the FMU with OmegaCable_in.csv
        passed | failed       fmpy.cross_check.validate_result of the import run vs the reference
        README.md             how the import was run

The reference comes from the exporting tool's own core (the omega-cable physics evaluated
directly, no FMI in the loop), the import result from fmpy running the shipped FMU: two
independent computations that `python -m fmpy.cross_check.validate_vendor_repo <out>` compares.

Usage: scripts/cross_check.py [--out DIR] (default <target dir>/cross-check; run from anywhere).
Needs fmpy (python/requirements.txt), cargo, and target/fmu/OmegaCable.fmu
(`cargo run --release -p fmu-build`).
"""

from __future__ import annotations

import argparse
import csv
import io
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
MODEL = "OmegaCable"
TOOL = "fmu-build"
START, STOP, STEP, REL_TOL = 0.0, 86400.0, 360.0, 1e-4
# The constant external wrench (body frame b, about O_b) of the inputs, N and N.m: a few N as
# the solar-radiation pressure on the station gives (SPEC 10).
FORCE = (2.0, -1.0, 0.5)
TORQUE = (0.5, 0.0, -0.5)
# The compared variables (the rules recommend at most 10): the eight tensions and feasibility.
TENSIONS = [f"cable[{j}].tension" for j in range(1, 9)]
COMPARED = TENSIONS + ["tensionFeasible"]


def fail(message: str) -> None:
    sys.exit(f"scripts/cross_check.py: {message}")


def tool_version() -> str:
    text = (ROOT / "fmu-build" / "Cargo.toml").read_text()
    found = re.search(r'^version\s*=\s*"([^"]+)"', text, re.M)
    if not found:
        fail("no version in fmu-build/Cargo.toml")
    return found[1]


def number(x: float) -> str:
    """A C floating-point literal that reads back to the same double."""
    return repr(float(x))


def write_csv(path: Path, names: list[str], rows: list[list[float]]) -> None:
    with open(path, "w", newline="") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for row in rows:
            f.write(",".join(number(x) for x in row) + "\n")


def reference_rows() -> list[list[float]]:
    """The Rust core's day (examples/predict.rs) under the constant wrench: time + COMPARED."""
    cargo = shutil.which("cargo")
    if cargo is None:
        fail("cargo not found: install Rust (https://rustup.rs)")
    args = [f"stop={STOP}", f"step={STEP}", "force=" + ",".join(map(number, FORCE)),
            "torque=" + ",".join(map(number, TORQUE))]
    out = subprocess.run([cargo, "run", "--quiet", "--example", "predict", "--", *args],
                         cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        fail(f"examples/predict failed: {out.stderr}")
    table = list(csv.reader(io.StringIO(out.stdout)))
    col = {name: i for i, name in enumerate(table[0])}
    missing = [n for n in ["time", "feasible", *TENSIONS] if n not in col]
    if missing:
        fail(f"examples/predict printed no column {missing}")
    return [[float(r[col["time"]]), *(float(r[col[n]]) for n in TENSIONS), float(r[col["feasible"]])]
            for r in table[1:]]


def fmu_readme(version: str, inputs: list[str]) -> str:
    return f"""# {MODEL}.fmu — SSPS-OMEGA eight-cable mechanism (FMI 2.0 co-simulation, linux64)

Exported by `fmu-build` {version} of the omega-cable project (Rust; the FMI 2.0 C ABI is
implemented by the model crate itself and linked against the glibc 2.17 baseline). The FMU
reports the relative attitude of concentrator and PV array, the lengths and length rates of the
eight cables, the wrench they must supply, and the cable tensions of the minimum-variance
distribution with tension bounds, during one orbit day of the OMEGA space solar power station.

- `{MODEL}_in.csv`: every input of the FMU ({", ".join(inputs)}), held constant: the external
  force {FORCE} N and torque {TORQUE} N·m (body frame, about the body origin), the other inputs
  at their start values.
- `{MODEL}_ref.csv`: the tensions `cable[1..8].tension` (N) and `tensionFeasible` (0/1) at every
  communication point, computed by the project's physics core directly (`cargo run --example
  predict -- stop={STOP} step={STEP} force=... torque=...`, no FMI in the loop), i.e. the exporting
  tool's own solution.
- `{MODEL}_ref.opt`: start {START} s, stop {STOP} s, communication step {STEP} s (the FMU has no
  internal solver: each step evaluates the model at the communication point), RelTol {REL_TOL}.

Generated by `scripts/cross_check.py` (run by the project's test command); checked with
`python -m fmpy.cross_check.validate_vendor_repo`. FMU Compliance Checker log: not included (the
checker is not installable on the generating machine; the project runs fmpy's and its own
strict importers instead).

Licence: MIT OR Apache-2.0; the licences of every crate linked into the binary are in the FMU's
`documentation/licenses/license.txt`.
"""


def result_readme(fmpy_version: str, passed: bool, problem: str | None) -> str:
    verdict = "passed" if passed else f"failed: {problem}"
    return f"""# Import of {MODEL}.fmu with FMPy {fmpy_version}

`fmpy.simulate_fmu('{MODEL}.fmu', start_time={START}, stop_time={STOP}, step_size={STEP},
output_interval={STEP}, input=<{MODEL}_in.csv>, output=<the columns of {MODEL}_ref.csv>)`
(co-simulation, fixed communication step). Compared with `{MODEL}_ref.csv` by
`fmpy.cross_check.validate_result`: {verdict}.
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=TARGET / "cross-check")
    args = parser.parse_args()
    try:
        import fmpy
        from fmpy import read_model_description, simulate_fmu
        from fmpy.cross_check import validate_result
        from fmpy.cross_check.validate_vendor_repo import read_csv
    except ImportError as e:
        fail(f"fmpy not importable ({e}): pip install -r python/requirements.txt")
    fmu = TARGET / "fmu" / f"{MODEL}.fmu"
    if not fmu.exists():
        fail(f"{fmu} not found: run `cargo run --release -p fmu-build` first")
    version = tool_version()
    out = args.out.resolve()
    fmu_dir = out / "fmus" / "2.0" / "cs" / "linux64" / TOOL / version / MODEL
    result_dir = (out / "results" / "2.0" / "cs" / "linux64" / "FMPy" / fmpy.__version__ / TOOL
                  / version / MODEL)
    for d in (fmu_dir, result_dir):
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)

    shutil.copyfile(fmu, fmu_dir / f"{MODEL}.fmu")
    md = read_model_description(str(fmu), validate=True)
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    values = dict(zip([f"externalForce[{k}]" for k in (1, 2, 3)], FORCE))
    values.update(zip([f"externalTorque[{k}]" for k in (1, 2, 3)], TORQUE))
    # the other inputs (cable temperatures) at their start values, which the core's defaults are
    for v in md.modelVariables:
        if v.causality == "input" and v.name not in values:
            if v.start is None:
                fail(f"input {v.name} has no start value and no signal here")
            values[v.name] = float(v.start)
    write_csv(fmu_dir / f"{MODEL}_in.csv", ["time", *inputs],
              [[t, *(values[n] for n in inputs)] for t in (START, STOP)])
    write_csv(fmu_dir / f"{MODEL}_ref.csv", ["time", *COMPARED], reference_rows())
    (fmu_dir / f"{MODEL}_ref.opt").write_text(
        f"StartTime,{START}\nStopTime,{STOP}\nStepSize,{STEP}\nRelTol,{REL_TOL}\n")
    (fmu_dir / "README.md").write_text(fmu_readme(version, inputs))

    # The import run: fmpy with the published files only.
    signals = read_csv(str(fmu_dir / f"{MODEL}_in.csv"))
    reference = read_csv(str(fmu_dir / f"{MODEL}_ref.csv"))
    result = simulate_fmu(str(fmu_dir / f"{MODEL}.fmu"), start_time=START, stop_time=STOP,
                          step_size=STEP, output_interval=STEP, input=signals,
                          output=list(reference.dtype.names[1:]))
    rows = [[float(r["time"]), *(float(r[n]) for n in COMPARED)] for r in result]
    write_csv(result_dir / f"{MODEL}_out.csv", ["time", *COMPARED], rows)
    problem = validate_result(result=read_csv(str(result_dir / f"{MODEL}_out.csv")),
                              reference=reference, t_start=START, t_stop=STOP)
    (result_dir / ("passed" if problem is None else "failed")).write_text("")
    (result_dir / "README.md").write_text(result_readme(fmpy.__version__, problem is None, problem))
    print(f"scripts/cross_check.py: wrote {fmu_dir} and {result_dir} "
          f"({'passed' if problem is None else 'failed: ' + problem})")


if __name__ == "__main__":
    main()
