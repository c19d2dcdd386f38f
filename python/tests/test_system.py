"""The station system: OmegaEnvironment.fmu + OmegaCable.fmu in target/systems/OmegaStation.ssp
(built by fmu-build), run by fmpy's SSP simulation and compared with the Rust master
examples/station_master.rs (same FMUs through the importer crate, same fixed step)."""

import csv
import io
import math
import shutil
import subprocess
import zipfile
import xml.etree.ElementTree as ET
from types import SimpleNamespace

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.model_description import read_model_description
from fmpy.ssp.ssd import read_ssd
from fmpy.ssp.simulation import simulate_ssp
from fmpy import extract
from fmpy.validation import validate_fmu

from conftest import FMU, ROOT

TARGET = FMU.parent.parent
ENV_FMU = TARGET / "fmu" / "OmegaEnvironment.fmu"
SSP = TARGET / "systems" / "OmegaStation.ssp"
TENSIONS = [f"cable[{j}].tension" for j in range(1, 9)]
WRENCH = [f"externalForce[{k}]" for k in (1, 2, 3)] + [f"externalTorque[{k}]" for k in (1, 2, 3)]


def need(path):
    if not path.exists():
        pytest.fail(f"{path} not found: run `cargo run --release -p fmu-build` first")
    return str(path)


def test_both_fmus_pass_validate_fmu():
    assert validate_fmu(need(ENV_FMU)) == []
    assert validate_fmu(need(FMU)) == []


def test_fmpy_accepts_the_shipped_ssp_with_validation():
    ssd = read_ssd(need(SSP), validate=True)
    assert ssd.version == "1.0"
    names = {c.name for c in ssd.system.elements}
    assert names == {"environment", "cable"}
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    with zipfile.ZipFile(SSP) as z:
        assert {"SystemStructure.ssd", "resources/OmegaEnvironment.fmu",
                "resources/OmegaCable.fmu", "resources/reactionMode2.ssv"} <= set(z.namelist())
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        # the parameter set is an external SSV file (the layout OMSimulator, libcosim and Ecos
        # all read: docs/engines.md), not inline ParameterValues
        assert not list(root.iterfind(".//ssv:Parameter", ns))
        (binding,) = root.iterfind(".//ssd:ParameterBinding", ns)
        ssv = ET.fromstring(z.read(binding.get("source")))
    assert ssv.tag == f"{{{ns['ssv']}}}ParameterSet" and ssv.get("name") == "reactionMode2"
    (p,) = ssv.iterfind(".//ssv:Parameter", ns)
    assert p.get("name") == "reactionMode" and p.find("ssv:Integer", ns).get("value") == "2"
    conns = [(c.get("startConnector"), c.get("endConnector")) for c in root.iterfind(".//ssd:Connection", ns)]
    assert conns == [(n, n) for n in WRENCH]


def test_srp_at_default_parameters_is_the_hand_formula():
    # mode 2 (default): |W_ext| = P * pi * R_1^2 whenever lit
    p, r1 = 4.56e-6, 1500.0
    hand = p * math.pi * r1**2
    assert abs(hand - 32.23) < 0.005, hand
    res = simulate_fmu(need(ENV_FMU), stop_time=86400.0, output_interval=360.0,
                       output=["externalForce[1]", "externalForce[2]", "externalForce[3]", "eclipse"])
    force = np.sqrt(sum(res[f"externalForce[{k}]"] ** 2 for k in (1, 2, 3)))
    lit = ~res["eclipse"].astype(bool)
    assert lit.any()
    assert np.max(np.abs(force[lit] - hand)) / hand < 0.01, (force.max(), hand)


def rust_master(mode, stop, step):
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.fail("cargo not found: install Rust (https://rustup.rs)")
    out = subprocess.run([cargo, "run", "--quiet", "--example", "station_master", "--",
                          str(mode), str(stop), str(step)], cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        pytest.fail(f"examples/station_master failed: {out.stderr}")
    rows = list(csv.reader(io.StringIO(out.stdout)))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.mark.parametrize("mode", [1, 2])
def test_fmpy_ssp_day_equals_the_rust_master(mode):
    # fmpy applies no ParameterBindings itself (notes/ssp-rules.md): pass the reaction mode
    param = SimpleNamespace(name="environment.reactionMode", value=mode)
    res = simulate_ssp(need(SSP), stop_time=86400.0, step_size=360.0,
                       parameter_set=SimpleNamespace(parameters=[param]))
    names, rust = rust_master(mode, 86400.0, 360.0)
    assert len(res) == len(rust) == 240
    np.testing.assert_array_equal(res["time"], rust[:, 0])
    for i, name in enumerate(names[1:], start=1):
        a, b = res[name], rust[:, i]
        scale = max(np.max(np.abs(b)), 1e-300)
        assert np.max(np.abs(a - b)) <= 1e-9 * scale, name
    # the SRP changes the tensions (mode 2 carries the full 32 N)
    f = np.sqrt(sum(res[f"environment.externalForce[{k}]"] ** 2 for k in (1, 2, 3)))
    assert f.max() > (30.0 if mode == 2 else 4.0)


def test_direct_feedthrough_through_fmpy():
    """After fmi2SetReal of an input, fmi2GetReal of a dependent output is the model at the
    current time with the new input (set -> get), and a step uses it (set -> doStep -> get)."""
    md = read_model_description(need(FMU))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(need(FMU))
    try:
        def fresh():
            fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                            modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ft")
            fmu.instantiate()
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            return fmu
        tv = [vr[n] for n in TENSIONS] + [vr["wrench.force[3]"]]
        a = fresh()
        f0 = np.array(a.getReal(tv)[:8])
        a.doStep(0.0, 360.0)
        before = a.getReal(tv)
        a.setReal([vr["externalForce[3]"]], [0.5])
        after = a.getReal(tv)  # set -> get: same time, new input
        assert after[-1] == pytest.approx(before[-1] - 0.5, abs=1e-9)
        assert after[:8] != before[:8]
        # a fresh instance that had the input from the start gives the same values at 360 s
        b = fresh()
        b.setReal([vr["externalForce[3]"]], [0.5])
        b.doStep(0.0, 360.0)
        assert b.getReal(tv) == after
        # set -> doStep -> get: the step uses the input
        a.doStep(360.0, 360.0)
        b.doStep(360.0, 360.0)
        assert a.getReal(tv) == b.getReal(tv)
        # the running criteria use the communication points' samples, the one at 360 s with
        # the input set there
        f1, f2 = np.array(after[:8]), np.array(a.getReal(tv)[:8])
        step, second = a.getReal([vr["maxTensionStep"], vr["maxTensionSecondDifference"]])
        assert step == pytest.approx(max(np.max(np.abs(f1 - f0)), np.max(np.abs(f2 - f1))), rel=1e-12)
        assert second == pytest.approx(np.max(np.abs(f2 - 2 * f1 + f0)), rel=1e-12)
        for f in (a, b):
            f.terminate()
            f.freeInstance()
    finally:
        shutil.rmtree(unzip, ignore_errors=True)
