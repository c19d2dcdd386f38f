"""fmpy as a real importer of target/fmu/OmegaCable.fmu (validate, simulate, inputs, start
values, FMU state, reset). Figures are SPEC §8 with its tolerances."""

import math
import shutil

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

    close("α1 amplitude", max_abs(r, "concentrator.alpha") * deg, 23.4333, 0.01)
    close("β1 amplitude", max_abs(r, "concentrator.beta") * deg, 2.3635, 0.01)
    close("max |α̇1|", max_abs(r, "concentrator.alphaRate") * RAD_S_TO_DEG_H, 5.9652, 0.01)
    close("max |γ̈1|", max_abs(r, "concentrator.gammaAcc") * RAD_S2_TO_DEG_H2, 1.6905, 0.01)
    close("max |β̇1|", max_abs(r, "concentrator.betaRate") * RAD_S_TO_DEG_H, 1.2371, 0.01)
    close("max |β̈1|", max_abs(r, "concentrator.betaAcc") * RAD_S2_TO_DEG_H2, 0.6483, 0.01)
    close("PV max |α̇2|", max_abs(r, "pv.alphaRate") * RAD_S_TO_DEG_H, 6.5014, 0.01)
    close("PV max |β̇2|", max_abs(r, "pv.betaRate") * RAD_S_TO_DEG_H, 5.9652, 0.01)
    close("PV min γ̇2", float(np.min(r["pv.gammaRate"])) * RAD_S_TO_DEG_H, 13.7629, 0.01)
    close("PV max γ̇2", float(np.max(r["pv.gammaRate"])) * RAD_S_TO_DEG_H, 16.3484, 0.01)
    lengths = np.array([r[n] for n in LENGTHS])
    close("max cable length", float(lengths.max()), 1339.02, 0.1)
    close("min cable length", float(lengths.min()), 1049.93, 0.1)
    close("max daily length change", float((lengths.max(axis=1) - lengths.min(axis=1)).max()), 289.09, 0.1)
    rates = np.array([r[f"cable[{j}].lengthRate"] for j in range(1, 9)])
    close("max |L̇| (m/h)", float(np.abs(rates).max()) * 3600.0, 42.51, 0.05)
    tensions = np.array([r[n] for n in TENSIONS])
    close("min tension", float(tensions.min()), 16.37, 0.05)
    close("max tension", float(tensions.max()), 289.30, 0.05)
    step = float(np.abs(np.diff(tensions, axis=1)).max())
    second = float(np.abs(np.diff(tensions, n=2, axis=1)).max())
    close("max |ΔF| per step", step, 5.25, 0.05)
    close("max 2nd difference", second, 0.214, 0.05)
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
