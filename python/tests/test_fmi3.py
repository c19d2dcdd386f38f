"""fmpy as a real FMI 3.0 importer of target/fmu/fmi3/OmegaCable.fmu: validate_fmu reports
nothing, the model description has the per-cable arrays, and one simulated day (fmpy's own
FMI 3.0 co-simulation master, default experiment 0 … 86400 s at 360 s, a constant external
force and a tunable set as start values) equals the FMI 2.0 co-simulation FMU's results at
every communication point to 1e-9 relative, element by element."""

import os
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import FMU, ROOT

FMU3 = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "fmu" / "fmi3" / "OmegaCable.fmu"


@pytest.fixture(scope="module")
def fmu3_path() -> str:
    if not FMU3.exists():
        pytest.fail(f"{FMU3} not found: run `cargo run --release -p fmu-build` first")
    if not FMU.exists():
        pytest.fail(f"{FMU} not found: run `cargo run --release -p fmu-build` first")
    return str(FMU3)


def test_fmi3_validate_fmu_reports_no_problem(fmu3_path):
    problems = validate_fmu(fmu3_path)
    assert problems == [], "\n".join(problems)


def test_fmi3_environment_fmu_validates_and_simulates(fmu3_path):
    env = str(FMU3.with_name("OmegaEnvironment.fmu"))
    problems = validate_fmu(env)
    assert problems == [], "\n".join(problems)
    r = simulate_fmu(env, stop_time=86400.0, output_interval=360.0)
    assert r["externalForce"].shape == (241, 3)
    assert np.max(np.abs(r["externalForce"])) > 0.0, "solar-radiation pressure while lit"


def test_fmi3_model_description_as_fmpy_reads_it(fmu3_path):
    md = read_model_description(fmu3_path, validate=True)
    assert md.fmiVersion == "3.0"
    assert md.coSimulation.modelIdentifier == "OmegaCable"
    assert md.coSimulation.canGetAndSetFMUstate
    assert md.coSimulation.canSerializeFMUstate
    by_name = {v.name: v for v in md.modelVariables}
    for name, n in [("cable.tension", 8), ("cable.length", 8), ("cableTemperature", 8),
                    ("externalForce", 3), ("wrench.torque", 3)]:
        assert by_name[name].type == "Float64"
        assert by_name[name].shape == (n,), name
    assert by_name["tensionFeasible"].type == "Boolean"
    assert by_name["allocator"].type == "Enumeration"
    assert by_name["allocator"].declaredType.name == "Allocator"
    assert by_name["gravityModel"].type == "Enumeration"


def fmi2_names(name: str, n: int) -> list[str]:
    """The FMI 2.0 scalar names of the elements of an FMI 3.0 array (the tables' rule:
    cable.X → cable[j].X, v → v[k])."""
    if name.startswith("cable."):
        return [f"cable[{j}].{name[len('cable.'):]}" for j in range(1, n + 1)]
    return [f"{name}[{k}]" for k in range(1, n + 1)]


def test_fmi3_day_equals_fmi2_day_at_every_communication_point(fmu3_path):
    force = [0.02, -0.01, 0.05]
    r3 = simulate_fmu(fmu3_path, start_values={"externalForce": np.array(force),
                                               "tensionTarget": 150.0})
    start2 = {f"externalForce[{k}]": f for k, f in enumerate(force, start=1)}
    start2["tensionTarget"] = 150.0
    r2 = simulate_fmu(str(FMU), start_values=start2)
    assert len(r3) == len(r2) == 241
    np.testing.assert_array_equal(r3["time"], r2["time"])
    md = read_model_description(fmu3_path)
    compared = 0
    for v in md.outputs:
        sv = v.variable
        a = np.asarray(r3[sv.name], dtype=np.float64)
        if sv.shape:
            n = int(np.prod(sv.shape))
            a = a.reshape(len(r3), n)
            columns = fmi2_names(sv.name, n)
        else:
            a = a.reshape(len(r3), 1)
            columns = [sv.name]
        for k, c in enumerate(columns):
            b = np.asarray(r2[c], dtype=np.float64)
            np.testing.assert_allclose(a[:, k], b, rtol=1e-9, atol=0.0, err_msg=f"{sv.name}[{k + 1}] vs {c}")
            compared += 1
    assert compared == sum(1 for v in read_model_description(str(FMU)).outputs)
    # the external force entered: the required wrench differs from the free case
    assert np.max(np.abs(np.asarray(r3["wrench.force"])[:, 2] - 0.0)) > 0.0
