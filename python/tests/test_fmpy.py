"""fmpy as a real importer of target/fmu/OmegaCable.fmu (validate, simulate, inputs, start
values, FMU state, reset). Figures and tolerances are SPEC §8's, read from
reference/spec8.toml."""

import math
import shutil
import tomllib
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import (
    LENGTHS,
    RAD_S2_TO_DEG_H2,
    RAD_S_TO_DEG_H,
    TENSIONS,
    max_abs,
    predict,
)

SPEC8 = {
    f["id"]: f
    for f in tomllib.loads(
        (Path(__file__).resolve().parents[2] / "reference" / "spec8.toml").read_text(encoding="utf-8")
    )["figure"]
}

OUTPUTS = (
    [f"concentrator.{a}{s}" for a in ("alpha", "beta", "gamma") for s in ("", "Rate", "Acc")]
    + [f"pv.{a}{s}" for a in ("alpha", "beta", "gamma") for s in ("", "Rate", "Acc")]
    + TENSIONS
    + LENGTHS
    + [f"cable[{j}].lengthRate" for j in range(1, 9)]
    + [f"wrench.force[{i}]" for i in range(1, 4)]
    + ["tensionFeasible", "tensionResidual", "maxTensionStep", "maxTensionSecondDifference",
       "reservedCableLength"]
)


def test_validate_fmu_reports_no_problem(fmu_path):
    problems = validate_fmu(fmu_path)
    assert problems == [], "\n".join(problems)


def test_model_description_as_fmpy_reads_it(fmu_path):
    md = read_model_description(fmu_path, validate=True)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "OmegaCable"
    assert md.coSimulation.canGetAndSetFMUstate
    assert md.coSimulation.canSerializeFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert float(md.defaultExperiment.stopTime) == 86400.0
    assert float(md.defaultExperiment.stepSize) == 360.0
    names = {v.name for v in md.modelVariables}
    for n in OUTPUTS + ["externalForce[1]", "externalTorque[3]", "phi", "tensionTarget"]:
        assert n in names, n


@pytest.fixture(scope="module")
def default_day(fmu_path):
    return simulate_fmu(fmu_path, fmi_type="CoSimulation", output=OUTPUTS)


def test_default_experiment_reproduces_spec_figures(default_day):
    r = default_day
    assert len(r) == 241 and r["time"][-1] == 86400.0
    deg = 180.0 / math.pi

    def close(what, actual, expected, tol):
        assert abs(actual - expected) <= tol, f"{what}: expected {expected} ± {tol} but was {actual}"

    def spec(figure_id, actual):
        f = SPEC8[figure_id]
        close(f"{f['quantity']} ({f['unit']})", actual, f["exact"], f["tolerance"])

    spec("concentrator_alpha_amplitude", max_abs(r, "concentrator.alpha") * deg)
    spec("concentrator_beta_amplitude", max_abs(r, "concentrator.beta") * deg)
    spec("concentrator_max_rate_alpha", max_abs(r, "concentrator.alphaRate") * RAD_S_TO_DEG_H)
    spec("concentrator_max_acc_gamma", max_abs(r, "concentrator.gammaAcc") * RAD_S2_TO_DEG_H2)
    spec("concentrator_max_rate_beta", max_abs(r, "concentrator.betaRate") * RAD_S_TO_DEG_H)
    spec("concentrator_max_acc_beta", max_abs(r, "concentrator.betaAcc") * RAD_S2_TO_DEG_H2)
    spec("pv_max_rate_alpha", max_abs(r, "pv.alphaRate") * RAD_S_TO_DEG_H)
    spec("pv_max_rate_beta", max_abs(r, "pv.betaRate") * RAD_S_TO_DEG_H)
    spec("pv_min_rate_gamma", float(np.min(r["pv.gammaRate"])) * RAD_S_TO_DEG_H)
    spec("pv_max_rate_gamma", float(np.max(r["pv.gammaRate"])) * RAD_S_TO_DEG_H)
    lengths = np.array([r[n] for n in LENGTHS])
    spec("max_cable_length", float(lengths.max()))
    spec("min_cable_length", float(lengths.min()))
    spec("max_length_change", float((lengths.max(axis=1) - lengths.min(axis=1)).max()))
    rates = np.array([r[f"cable[{j}].lengthRate"] for j in range(1, 9)])
    spec("max_length_rate", float(np.abs(rates).max()) * 3600.0)
    tensions = np.array([r[n] for n in TENSIONS])
    spec("min_tension", float(tensions.min()))
    spec("max_tension", float(tensions.max()))
    step = float(np.abs(np.diff(tensions, axis=1)).max())
    second = float(np.abs(np.diff(tensions, n=2, axis=1)).max())
    spec("max_tension_step", step)
    spec("max_tension_second_difference", second)
    # The FMU's running criteria agree with what we compute from its tensions here.
    close("maxTensionStep output", float(r["maxTensionStep"][-1]), step, 1e-9)
    close("maxTensionSecondDifference output", float(r["maxTensionSecondDifference"][-1]), second, 1e-9)
    close("reservedCableLength output", float(r["reservedCableLength"][-1]),
          float(lengths.max(axis=1).sum()), 1e-6)
    assert np.all(r["tensionFeasible"])


def test_external_force_input_changes_tensions_as_the_rust_core_predicts(fmu_path, default_day):
    # 0.05 N along Y_b, constant over the day (well conditioned, unlike X_b near 0 h/12 h).
    force = 0.05
    signal = np.array([(0.0, force), (86400.0, force)],
                      dtype=[("time", np.float64), ("externalForce[2]", np.float64)])
    r = simulate_fmu(fmu_path, fmi_type="CoSimulation", input=signal, output=OUTPUTS)
    p = predict(force=f"0,{force},0")
    assert len(p) == len(r)
    np.testing.assert_array_equal(r["time"], p["time"])
    changed = max(float(np.abs(r[n] - default_day[n]).max()) for n in TENSIONS)
    assert changed > 1e-3, f"a 0.05 N force along Y_b changed the tensions by only {changed} N"
    for n in TENSIONS:
        np.testing.assert_allclose(r[n], p[n], rtol=0, atol=1e-6, err_msg=n)
    # The wrench output is what the cables must supply: the external force subtracted.
    np.testing.assert_allclose(r["wrench.force[2]"], p["wrench.force[2]"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["wrench.force[2]"], -force, rtol=0, atol=1e-3)


def test_start_values_set_through_fmpy_take_effect(fmu_path, default_day):
    phi_deg, target = 55.0, 300.0
    r = simulate_fmu(
        fmu_path,
        fmi_type="CoSimulation",
        start_values={"tensionTarget": target, "phi": math.radians(phi_deg)},
        output=OUTPUTS,
    )
    p = predict(tensionTarget=target, phi=phi_deg)
    for n in TENSIONS:
        np.testing.assert_allclose(r[n], p[n], rtol=0, atol=1e-6, err_msg=n)
    assert float(np.abs(r["cable[1].tension"] - default_day["cable[1].tension"]).max()) > 1.0
    assert float(np.abs(r["cable[1].length"] - default_day["cable[1].length"]).max()) > 1.0


def _slave(fmu_path, name):
    md = read_model_description(fmu_path)
    unzipdir = extract(fmu_path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, unzipdir, [vrs[n] for n in TENSIONS]


def _init(fmu):
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0, stopTime=86400.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def _steps(fmu, vrs, k0, n, h=360.0):
    out = []
    for k in range(k0, k0 + n):
        fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        out.append(fmu.getReal(vrs))
    return out


def test_fmu_state_get_set_serialize_and_reset_through_fmpy(fmu_path):
    fmu, unzipdir, vrs = _slave(fmu_path, "fmpyState")
    other, unzipdir2, _ = _slave(fmu_path, "fmpyRestored")
    try:
        _init(fmu)
        _steps(fmu, vrs, 0, 50)
        state = fmu.getFMUstate()
        first = _steps(fmu, vrs, 50, 30)
        fmu.setFMUstate(state)
        assert _steps(fmu, vrs, 50, 30) == first
        blob = fmu.serializeFMUstate(state)
        assert len(blob) > 0
        fmu.freeFMUstate(state)
        # Restore the serialized state in a second, fresh instance.
        _init(other)
        restored = other.deSerializeFMUstate(blob)
        other.setFMUstate(restored)
        other.freeFMUstate(restored)
        assert _steps(other, vrs, 50, 30) == first
        # Reset → identical rerun.
        fmu.reset()
        fmu.setupExperiment(startTime=0.0, stopTime=86400.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        assert _steps(fmu, vrs, 0, 80)[50:] == first
        fmu.terminate()
        other.terminate()
    finally:
        fmu.freeInstance()
        other.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
        shutil.rmtree(unzipdir2, ignore_errors=True)
