"""FMI 2.0 Model Exchange of the packaged OmegaCable.fmu through fmpy (the same archive as
co-simulation): fmpy's own ME loop with its built-in solvers (CVode, the default, and forward
Euler), one day at output_interval 360 s, equals the co-simulation run at the communication
points to 1e-9 relative — every output, without and with an input table; `validate_fmu` reports
nothing; fmpy's directional-derivative wrapper returns the exact derivative."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model
from fmpy import extract
from fmpy.validation import validate_fmu

DAY = 86400.0


def outputs(fmu_path):
    md = read_model_description(fmu_path)
    return [v.name for v in md.modelVariables if v.causality == "output"]


def assert_equal_runs(cs, me, names, rtol=1e-9):
    assert len(cs) == len(me) == 241
    np.testing.assert_array_equal(cs["time"], me["time"])
    for name in names:
        a = cs[name].astype(float)
        b = me[name].astype(float)
        scale = np.maximum(np.abs(a), np.abs(b))
        bad = np.abs(a - b) > rtol * scale + 1e-300
        assert not bad.any(), f"{name}: ME differs from CS at t = {cs['time'][bad][:3]}"


def test_validate_fmu_is_clean_with_model_exchange(fmu_path):
    assert validate_fmu(fmu_path) == []
    md = read_model_description(fmu_path)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "OmegaCable"
    assert md.modelExchange.providesDirectionalDerivative
    assert md.coSimulation.providesDirectionalDerivative
    assert md.numberOfContinuousStates == 0 and md.numberOfEventIndicators == 0


@pytest.mark.parametrize("solver", ["CVode", "Euler"])
def test_fmpy_model_exchange_day_equals_co_simulation(fmu_path, solver):
    names = outputs(fmu_path)
    cs = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=DAY, output_interval=360.0,
                      output=names)
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver=solver, stop_time=DAY,
                      output_interval=360.0, step_size=360.0 if solver == "Euler" else None,
                      output=names)
    assert_equal_runs(cs, me, names)
    assert abs(me["maxTensionStep"][-1] - 5.25) < 0.01


def test_fmpy_model_exchange_with_constant_inputs_equals_co_simulation(fmu_path):
    names = outputs(fmu_path)
    signal = np.array([(0.0, 0.02, 0.4, 300.0), (DAY, 0.02, 0.4, 300.0)],
                      dtype=[("time", "f8"), ("externalForce[2]", "f8"),
                             ("externalTorque[3]", "f8"), ("cableTemperature[4]", "f8")])
    start = {"thermalExpansion": 1e-5, "cableStiffness": 5e6}
    cs = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=DAY, output_interval=360.0,
                      input=signal, start_values=start, output=names)
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=DAY, output_interval=360.0,
                      input=signal, start_values=start, output=names)
    assert_equal_runs(cs, me, names)


def test_fmpy_model_exchange_with_varying_inputs_equals_co_simulation_with_feedthrough(fmu_path):
    """fmpy's CS loop records the outputs at t + h with the inputs of t (it sets inputs before
    fmi2DoStep only); its ME loop sets them at t. The CS FMU with the inputs set at each
    communication point (direct feedthrough: the get re-evaluates the point) is the reference."""
    from fmpy.fmi2 import FMU2Slave

    names = outputs(fmu_path)
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    types = {v.name: v.type for v in md.modelVariables}
    t = np.arange(0.0, DAY + 1.0, 360.0)
    cols = ["externalForce[2]", "externalTorque[3]", "cableTemperature[4]"]
    u = np.stack([0.01 * np.sin(t / 7200.0), 0.3 * np.cos(t / 5000.0),
                  290.0 + 5.0 * np.sin(t / 9000.0)], axis=1)
    signal = np.array([(ti, *ui) for ti, ui in zip(t, u)],
                      dtype=[("time", "f8")] + [(c, "f8") for c in cols])
    start = {"thermalExpansion": 1e-5, "cableStiffness": 5e6}
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=DAY, output_interval=360.0,
                      input=signal, start_values=start, output=names)

    unzipdir = extract(fmu_path)
    cs = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                   modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cs")
    cs.instantiate()
    cs.setReal([vr[k] for k in start], list(start.values()))
    cs.setupExperiment(startTime=0.0)
    cs.enterInitializationMode()
    cs.setReal([vr[c] for c in cols], list(u[0]))
    cs.exitInitializationMode()
    reals = [n for n in names if types[n] == "Real"]
    bools = [n for n in names if types[n] == "Boolean"]
    rows = []
    for k, tk in enumerate(t):
        if k > 0:
            cs.doStep(currentCommunicationPoint=t[k - 1], communicationStepSize=360.0)
            cs.setReal([vr[c] for c in cols], list(u[k]))
        rows.append((cs.getReal([vr[n] for n in reals]), cs.getBoolean([vr[n] for n in bools])))
    cs.terminate()
    cs.freeInstance()
    for i, n in enumerate(reals):
        a = np.array([r[0][i] for r in rows])
        b = me[n].astype(float)
        bad = np.abs(a - b) > 1e-9 * np.maximum(np.abs(a), np.abs(b)) + 1e-300
        assert not bad.any(), f"{n}: ME differs from CS at t = {t[bad][:3]}"
    for i, n in enumerate(bools):
        assert [bool(r[1][i]) for r in rows] == list(me[n].astype(bool)), n


def test_directional_derivative_through_fmpy(fmu_path):
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(fmu_path)
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="dd")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    fmu.setTime(3600.0)
    fmu.completedIntegratorStep()
    tensions = [vr[f"cable[{j}].tension"] for j in range(1, 9)]
    force = vr["externalForce[3]"]
    d = fmu.getDirectionalDerivative(tensions, [force], [1.0])
    h = 1e-4
    fmu.setReal([force], [h])
    yp = np.array(fmu.getReal(tensions))
    fmu.setReal([force], [-h])
    ym = np.array(fmu.getReal(tensions))
    fd = (yp - ym) / (2 * h)
    np.testing.assert_allclose(d, fd, rtol=1e-6, atol=1e-9 * 1e3 / h)
    assert np.max(np.abs(d)) > 0.01
    fmu.terminate()
    fmu.freeInstance()
