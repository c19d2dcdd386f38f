"""The FMUs and the station in two more co-simulation engines, OSP libcosim (libcosimpy 0.0.6)
and Ecos (ecospy 0.7.2), each compared with fmpy's FMU2Slave/FMU3Slave driven on the engine's
own schedule (docs/engines.md, docs/coupling.md):

- libcosim (Jacobi): every FMU steps with the inputs transferred after the previous step, and
  the observer records the outputs fmi2DoStep left, so the cable's tension at t_k is
  tension(t_k, env(t_{k-1})).
- Ecos (inputs set, then read again): after the step the connections are transferred, the
  inputs set and every output read again, so the cable's tension at t_k is
  tension(t_k, env(t_k)) (the declared direct feedthrough).

In-process runs must equal fmpy bit for bit (same binary, same calls, same inputs: IEEE
arithmetic leaves no room for a difference); the Ecos CLI writes its CSV with 6 decimals, so it
is compared to 5e-7 absolute. Engine limitations are strict expected failures that run the
engine; a missing engine fails with how to install it (conftest.py)."""

import csv
import subprocess
import sys
import textwrap
import zipfile

import numpy as np
import pytest
from fmpy import extract
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.model_description import read_model_description
from fmpy.ssp.ssd import read_ssd

from conftest import FMU, TARGET

ENV_FMU = TARGET / "fmu" / "OmegaEnvironment.fmu"
SSP = TARGET / "systems" / "OmegaStation.ssp"
FMI3 = TARGET / "fmu" / "fmi3"
STOP, STEP = 86400.0, 360.0
N = int(STOP / STEP)
NS = 1_000_000_000  # libcosim's time unit
TENSIONS = [f"cable[{j}].tension" for j in range(1, 9)]
WRENCH = [f"externalForce[{k}]" for k in (1, 2, 3)] + [f"externalTorque[{k}]" for k in (1, 2, 3)]
ENV_OUT = WRENCH + ["illuminatedFraction"]
FORCE = {"externalForce[1]": 5.0}  # the constant-input case: 5 N along X_b


def need(path):
    if not path.exists():
        pytest.fail(f"{path} not found: run `cargo run --release -p fmu-build` first")
    return str(path)


# --- fmpy on each engine's schedule ------------------------------------------------------------

class Fmu2:
    """One FMI 2.0 CS instance through fmpy's low-level API, addressed by variable name."""

    def __init__(self, path, name, start=None, unzip_dirs=None):
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.ints = {v.name for v in md.modelVariables if v.type in ("Integer", "Enumeration")}
        unzip = extract(path)
        unzip_dirs.append(unzip)
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in (start or {}).items():
            if k in self.ints:
                self.fmu.setInteger([self.vr[k]], [int(v)])
            else:
                self.fmu.setReal([self.vr[k]], [float(v)])
        self.fmu.exitInitializationMode()

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.fmu.setReal([self.vr[n] for n in names], list(values))

    def step(self, t):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture
def fmpy2():
    """Factory of Fmu2 instances, freed and unpacked directories removed after the test."""
    made, dirs = [], []

    def make(path, name, start=None):
        f = Fmu2(path, name, start, dirs)
        made.append(f)
        return f
    yield make
    import shutil
    for f in made:
        f.free()
    for d in dirs:
        shutil.rmtree(d, ignore_errors=True)


def fmpy_alone(make, path, outputs, start=None):
    """One FMU, no connections: the schedule of both engines (inputs fixed at initialization)."""
    f = make(path, "alone", start)
    rows = [f.get(outputs)]
    for k in range(N):
        f.step(k * STEP)
        rows.append(f.get(outputs))
    return np.array(rows)


def fmpy_station(make, master, mode=2, env_start=None):
    """The station's two FMUs on `master`'s schedule; returns the cable tensions at t_0 … t_N.
    "jacobi" (libcosim): both step, then the environment's outputs go to the cable's inputs for
    the next step; the tension recorded is the one the step left. "feedthrough" (Ecos): after
    the step the cable gets the new inputs and its tensions are read again."""
    env = make(need(ENV_FMU), "environment", {"reactionMode": mode, **(env_start or {})})
    cable = make(need(FMU), "cable")
    cable.set(WRENCH, env.get(WRENCH))
    rows = [cable.get(TENSIONS)]
    for k in range(N):
        env.step(k * STEP)
        cable.step(k * STEP)
        u = env.get(WRENCH)
        if master == "jacobi":
            rows.append(cable.get(TENSIONS))
            cable.set(WRENCH, u)
        else:
            cable.set(WRENCH, u)
            rows.append(cable.get(TENSIONS))
    return np.array(rows)


# --- libcosim ------------------------------------------------------------------------------------

def cosim_vr(path):
    return {v.name: v.valueReference for v in read_model_description(path).modelVariables}


def cosim_series(ex, observed):
    """Runs `ex` to STOP recording observed = [(slave index, vr)]; returns the samples at
    t_1 … t_N. libcosimpy's time-series reader counts step number 0 as an empty slot, so the
    initial sample (step 0) cannot be read back (docs/engines.md)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver
    obs = CosimObserver.create_time_series()
    ex.add_observer(obs)
    for idx, vr in observed:
        assert obs.start_time_series(idx, vr, CosimVariableType.REAL)
    assert ex.simulate_until(int(STOP) * NS), ex.status()
    cols = []
    for idx, vr in observed:
        tp, steps, values = obs.time_series_real_samples(idx, vr, from_step=1, sample_count=N)
        assert list(steps) == list(range(1, N + 1))
        assert list(tp) == [k * int(STEP) * NS for k in range(1, N + 1)]
        cols.append(values)
    return np.array(cols).T


def cosim_alone(path, outputs, start=None):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave
    vr = cosim_vr(path)
    ex = CosimExecution.from_step_size(int(STEP) * NS)
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name="alone"))
    assert idx >= 0
    for k, v in (start or {}).items():
        assert ex.real_initial_value(idx, vr[k], v)
    return cosim_series(ex, [(idx, vr[n]) for n in outputs])


@pytest.mark.parametrize("start", [None, FORCE], ids=["no-input", "5N"])
def test_libcosim_cable_alone_equals_fmpy(libcosim, fmpy2, start):
    got = cosim_alone(need(FMU), TENSIONS, start)
    want = fmpy_alone(fmpy2, need(FMU), TENSIONS, start)
    np.testing.assert_array_equal(got, want[1:])
    if start:  # the input reached the model
        assert not np.array_equal(want, fmpy_alone(fmpy2, need(FMU), TENSIONS))


def test_libcosim_environment_alone_equals_fmpy(libcosim, fmpy2):
    got = cosim_alone(need(ENV_FMU), ENV_OUT)
    np.testing.assert_array_equal(got, fmpy_alone(fmpy2, need(ENV_FMU), ENV_OUT)[1:])


def test_libcosim_station_from_ssp_is_jacobi(libcosim, fmpy2):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    ex = CosimExecution.from_ssp_file(need(SSP), int(STEP) * NS)
    ids = {s.name.decode(): s.index for s in ex.slave_infos()}
    assert set(ids) == {"environment", "cable"}
    cvr = cosim_vr(need(FMU))
    last = CosimObserver.create_last_value()
    ex.add_observer(last)
    got = cosim_series(ex, [(ids["cable"], cvr[n]) for n in TENSIONS])
    # the SSD's parameter set (reaction mode 2) was applied
    assert last.last_integer_values(ids["environment"], [cosim_vr(need(ENV_FMU))["reactionMode"]]) == [2]
    jacobi = fmpy_station(fmpy2, "jacobi")
    np.testing.assert_array_equal(got, jacobi[1:])
    # the coupling matters: the feedthrough schedule gives other tensions (docs/coupling.md)
    assert np.max(np.abs(jacobi - fmpy_station(fmpy2, "feedthrough"))) > 1.0


def test_libcosim_station_from_api_connections(libcosim, fmpy2):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave
    ex = CosimExecution.from_step_size(int(STEP) * NS)
    env = ex.add_local_slave(CosimLocalSlave(fmu_path=need(ENV_FMU), instance_name="environment"))
    cable = ex.add_local_slave(CosimLocalSlave(fmu_path=need(FMU), instance_name="cable"))
    evr, cvr = cosim_vr(need(ENV_FMU)), cosim_vr(need(FMU))
    assert ex.integer_initial_value(env, evr["reactionMode"], 1)
    for n in WRENCH:  # returns libcosimc's status code (0: success), unlike the setters' bool
        assert ex.connect_real_variables(env, evr[n], cable, cvr[n]) == 0
    got = cosim_series(ex, [(cable, cvr[n]) for n in TENSIONS])
    np.testing.assert_array_equal(got, fmpy_station(fmpy2, "jacobi", mode=1)[1:])


LIBCOSIM_FMI3 = textwrap.dedent("""
    import sys
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave
    from libcosimpy._internal import get_last_error_message
    log_output_level(CosimLogLevel.ERROR)
    s = CosimLocalSlave(fmu_path=sys.argv[1], instance_name="m")
    print("created" if s.ptr() else "not created: " + get_last_error_message())
""")


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="libcosim reads FMI 1.0/2.0 only: 'Unsupported FMI version' for FMI 3.0 "
                          "(libcosimpy then segfaults on the NULL slave, hence the subprocess)")
@pytest.mark.parametrize("name", ["OmegaCable", "OmegaEnvironment"])
def test_libcosim_fmi3(libcosim, name):
    out = subprocess.run([sys.executable, "-c", LIBCOSIM_FMI3, need(FMI3 / f"{name}.fmu")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "created", out.stdout


# --- Ecos ----------------------------------------------------------------------------------------

def ecos_run(ecos, sim, names, getter=None, parameter_set=None):
    """Initialises and steps `sim` to STOP; returns the values of `instance::name` identifiers
    at t_0 … t_N (read after each step, as the engine leaves them)."""
    get = getter or sim.get_real
    rows = []

    class Rec(ecos.module.SimulationListener):
        def post(self, info):
            rows.append([get(n) for n in names])
    sim.add_listener("rec", Rec())
    assert sim.init(parameter_set=parameter_set)
    rows.insert(0, [get(n) for n in names])
    sim.step(N)
    assert sim.get_time() == pytest.approx(STOP)
    sim.terminate()
    sim.free()
    assert len(rows) == N + 1
    return np.array(rows)


def ecos_alone(ecos, uri, outputs, start=None):
    ss = ecos.module.EcosSimulationStructure()
    ss.add_model("m", uri)
    if start:
        ss.add_parameter_set("start", {f"m::{k}": v for k, v in start.items()})
    sim = ecos.module.EcosSimulation(structure=ss, step_size=STEP)
    got = ecos_run(ecos, sim, [f"m::{n}" for n in outputs], parameter_set="start" if start else None)
    ss.free()
    return got


@pytest.mark.parametrize("start", [None, FORCE], ids=["no-input", "5N"])
@pytest.mark.parametrize("process", ["in-process", "proxyfmu"])
def test_ecos_cable_alone_equals_fmpy(ecos, fmpy2, process, start):
    uri = need(FMU) if process == "in-process" else f"proxyfmu://localhost?file={need(FMU)}"
    got = ecos_alone(ecos, uri, TENSIONS, start)
    np.testing.assert_array_equal(got, fmpy_alone(fmpy2, need(FMU), TENSIONS, start))


def test_ecos_environment_alone_equals_fmpy(ecos, fmpy2):
    got = ecos_alone(ecos, need(ENV_FMU), ENV_OUT)
    np.testing.assert_array_equal(got, fmpy_alone(fmpy2, need(ENV_FMU), ENV_OUT))


def test_ecos_station_from_ssp_is_feedthrough(ecos, fmpy2):
    sim = ecos.module.EcosSimulation(ssp_path=need(SSP), step_size=STEP)
    got = ecos_run(ecos, sim, [f"cable::{n}" for n in TENSIONS], parameter_set="reactionMode2")
    np.testing.assert_array_equal(got, fmpy_station(fmpy2, "feedthrough"))


def test_ecos_station_with_the_cable_out_of_process(ecos, fmpy2):
    """The cable through proxyfmu, the environment in process, connected by the API: the
    station's infeasible points (flagged in tensionFeasible, fmi2OK by default: conditionStatus)
    reach the master like the others (proxyfmu drops the values of a non-OK fmi2GetReal)."""
    ss = ecos.module.EcosSimulationStructure()
    ss.add_model("environment", need(ENV_FMU))
    ss.add_model("cable", f"proxyfmu://localhost?file={need(FMU)}")
    for n in WRENCH:
        ss.make_real_connection(f"environment::{n}", f"cable::{n}")
    sim = ecos.module.EcosSimulation(structure=ss, step_size=STEP)
    got = ecos_run(ecos, sim, [f"cable::{n}" for n in TENSIONS + ["tensionFeasible"]],
                   getter=lambda n: sim.get_bool(n) if n.endswith("Feasible") else sim.get_real(n))
    ss.free()
    assert not got[:, 8].all(), "the day has infeasible points (the case this test is about)"
    np.testing.assert_array_equal(got[:, :8], fmpy_station(fmpy2, "feedthrough"))


def read_ecos_csv(path, names):
    with open(path, newline="") as f:
        rows = list(csv.reader(f, skipinitialspace=True))
    head = [h.strip() for h in rows[0]]
    cols = [head.index(n) for n in names]
    assert [float(r[head.index("time")]) for r in rows[1:]] == [k * STEP for k in range(N + 1)]
    return np.array([[float(r[c]) for c in cols] for r in rows[1:]])


def ecos_cli(ecos, tmp_path, path, *args):
    out = subprocess.run([ecos.cli, "simulate", "--path", str(path), "--stepSize", str(STEP),
                          "--stopTime", str(STOP), "-l", "warn", *args],
                         cwd=tmp_path, env=ecos.cli_env, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    (csv_file,) = tmp_path.glob("*.csv")
    return csv_file


def cable_ssp(tmp_path, start):
    """OmegaCable.fmu alone in an SSP whose named parameter set `start` holds the inputs (the
    CLI's way to give an FMU constant inputs)."""
    params = "\n".join(f'    <ssv:Parameter name="{k}"><ssv:Real value="{v!r}"/></ssv:Parameter>'
                       for k, v in start.items())
    ssd = textwrap.dedent("""\
        <?xml version="1.0" encoding="UTF-8"?>
        <ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" name="Cable" version="1.0">
          <ssd:System name="root">
            <ssd:Elements>
              <ssd:Component name="cable" type="application/x-fmu-sharedlibrary" source="resources/OmegaCable.fmu">
                <ssd:ParameterBindings>
                  <ssd:ParameterBinding source="resources/start.ssv"/>
                </ssd:ParameterBindings>
              </ssd:Component>
            </ssd:Elements>
          </ssd:System>
        </ssd:SystemStructureDescription>
        """)
    ssv = ('<?xml version="1.0" encoding="UTF-8"?>\n<ssv:ParameterSet xmlns:ssv="http://ssp-'
           'standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="start">\n'
           f'  <ssv:Parameters>\n{params}\n  </ssv:Parameters>\n</ssv:ParameterSet>\n')
    path = tmp_path / "cable.ssp"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", ssd)
        z.writestr("resources/start.ssv", ssv)
        z.write(need(FMU), "resources/OmegaCable.fmu")
    return path


@pytest.mark.parametrize("start", [None, FORCE], ids=["no-input", "5N"])
def test_ecos_cli_cable_alone_equals_fmpy(ecos, fmpy2, tmp_path, start):
    if start:
        run = tmp_path / "run"
        run.mkdir()
        csv_file = ecos_cli(ecos, run, cable_ssp(tmp_path, start), "--parameterSet", "start")
        names = [f"cable::{n}[REAL]" for n in TENSIONS]
    else:
        csv_file = ecos_cli(ecos, tmp_path, need(FMU))
        names = [f"instance::{n}[REAL]" for n in TENSIONS]  # the CLI's name for a lone FMU
    got = read_ecos_csv(csv_file, names)
    want = fmpy_alone(fmpy2, need(FMU), TENSIONS, start)
    assert np.max(np.abs(got - want)) <= 5e-7  # the CSV's 6 decimals


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="the Ecos 0.7.2 CLI dies of SIGFPE after a run of fewer than 10 steps "
                          "(exit status -8; the CSV is written first)")
def test_ecos_cli_short_run(ecos, tmp_path):
    out = subprocess.run([ecos.cli, "simulate", "--path", need(FMU), "--stepSize", str(STEP),
                          "--stopTime", str(9 * STEP), "-l", "warn"],
                         cwd=tmp_path, env=ecos.cli_env, capture_output=True, text=True)
    assert out.returncode == 0, f"exit status {out.returncode}"


def test_ecos_cli_station_equals_fmpy(ecos, fmpy2, tmp_path):
    csv_file = ecos_cli(ecos, tmp_path, need(SSP), "--parameterSet", "reactionMode2")
    got = read_ecos_csv(csv_file, [f"cable::{n}[REAL]" for n in TENSIONS])
    assert np.max(np.abs(got - fmpy_station(fmpy2, "feedthrough"))) <= 5e-7


# --- the SSP's parameter set (an external SSV file, named) --------------------------------------

def ssp_with_mode(tmp_path, mode):
    """The shipped archive with its SSV file replaced by one for `mode` (named reactionMode<mode>)."""
    path = tmp_path / f"station{mode}.ssp"
    with zipfile.ZipFile(need(SSP)) as src, zipfile.ZipFile(path, "w") as dst:
        for name in src.namelist():
            data = src.read(name)
            if name == "SystemStructure.ssd":
                data = data.replace(b"resources/reactionMode2.ssv", f"resources/reactionMode{mode}.ssv".encode())
            if name == "resources/reactionMode2.ssv":
                name = f"resources/reactionMode{mode}.ssv"
                data = data.replace(b'name="reactionMode2"', f'name="reactionMode{mode}"'.encode())
                data = data.replace(b'<ssv:Integer value="2"/>', f'<ssv:Integer value="{mode}"/>'.encode())
            dst.writestr(name, data)
    return path


def test_ssp_parameter_set_is_an_external_named_ssv():
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    import xml.etree.ElementTree as ET
    with zipfile.ZipFile(need(SSP)) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        (binding,) = root.iterfind(".//ssd:Component[@name='environment']//ssd:ParameterBinding", ns)
        assert binding.find("ssd:ParameterValues", ns) is None  # OMSimulator: "deprecated"
        assert binding.get("source") in z.namelist()
    ssd = read_ssd(need(SSP), validate=True)  # fmpy reads the SSV too, validated
    (env,) = [e for e in ssd.system.elements if e.name == "environment"]
    (pb,) = env.parameterBindings
    (ps,) = pb.parameterValues
    assert ps.name == "reactionMode2"
    assert [(p.name, p.type, p.value) for p in ps.parameters] == [("reactionMode", "Integer", "2")]


def test_libcosim_and_ecos_apply_the_ssv(libcosim, ecos, tmp_path):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    path = str(ssp_with_mode(tmp_path, 1))  # the FMU's default is 2
    vr = cosim_vr(need(ENV_FMU))["reactionMode"]
    ex = CosimExecution.from_ssp_file(path, int(STEP) * NS)
    ids = {s.name.decode(): s.index for s in ex.slave_infos()}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.step()
    assert obs.last_integer_values(ids["environment"], [vr]) == [1]  # libcosim: applied by default
    for parameter_set, mode in [("reactionMode1", 1), (None, 2)]:  # Ecos: only when named
        sim = ecos.module.EcosSimulation(ssp_path=path, step_size=STEP)
        assert sim.init(parameter_set=parameter_set)
        assert sim.get_integer("environment::reactionMode") == mode
        sim.terminate()
        sim.free()


# --- FMI 3.0 in Ecos -----------------------------------------------------------------------------

def fmi3_variables(path):
    md = read_model_description(path)
    scalars = [v for v in md.modelVariables if not v.dimensions and v.type != "Enumeration"
               and v.causality != "independent"]
    arrays = [v for v in md.modelVariables if v.dimensions]
    enums = [v for v in md.modelVariables if v.type == "Enumeration"]
    return md, scalars, arrays, enums


def size(v):
    """Element count of an FMI 3.0 variable (the FMUs' arrays have fixed dimensions)."""
    return int(np.prod([int(d.start) for d in v.dimensions])) if v.dimensions else 1


def fmpy3_values(path, variables):
    """FMU3Slave: initialise, then doStep over the day; each variable's value(s) at t_0 … t_N."""
    import shutil
    md = read_model_description(path)
    unzip = extract(path)
    try:
        fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzip,
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName="m")
        fmu.instantiate()
        fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()
        get = {"Float64": fmu.getFloat64, "Int32": fmu.getInt32, "Boolean": fmu.getBoolean,
               "Enumeration": fmu.getInt64}
        rows = []
        for k in range(N + 1):
            if k:
                fmu.doStep(currentCommunicationPoint=(k - 1) * STEP, communicationStepSize=STEP)
            rows.append([get[v.type]([v.valueReference], nValues=size(v)) for v in variables])
        fmu.terminate()
        fmu.freeInstance()
    finally:
        shutil.rmtree(unzip, ignore_errors=True)
    return rows


def ecos3_values(ecos, path, variables):
    ss = ecos.module.EcosSimulationStructure()
    ss.add_model("m", path)
    sim = ecos.module.EcosSimulation(structure=ss, step_size=STEP)
    get = {"Float64": sim.get_real, "Int32": sim.get_integer, "Boolean": sim.get_bool,
           "Enumeration": sim.get_integer}
    names = [f"m::{v.name}" for v in variables]
    types = {f"m::{v.name}": v.type for v in variables}
    rows = ecos_run(ecos, sim, names, getter=lambda n: get[types[n]](n)).tolist()
    ss.free()
    return rows


@pytest.mark.parametrize("name", ["OmegaCable", "OmegaEnvironment"])
def test_ecos_fmi3_scalar_variables_equal_fmpy(ecos, name):
    path = need(FMI3 / f"{name}.fmu")
    _, scalars, _, _ = fmi3_variables(path)
    assert len(scalars) > 20
    got = ecos3_values(ecos, path, scalars)
    want = fmpy3_values(path, scalars)
    for j, v in enumerate(scalars):
        a = [row[j] for row in got]
        b = [row[j][0] for row in want]
        assert a == b, v.name  # bit for bit (Booleans as bools)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="Ecos 0.7.2 reads an FMI 3.0 array as a scalar: fmi3GetFloat64 with "
                          "nValues = 1 for an 8-element array, the FMU returns fmi3Error (logged at "
                          "Ecos' debug level), Ecos ignores the status and shows element 1; "
                          "elements 2..n are unreachable")
def test_ecos_fmi3_array_variables(ecos):
    path = need(FMI3 / "OmegaCable.fmu")
    _, _, arrays, _ = fmi3_variables(path)
    outputs = [v for v in arrays if v.causality == "output"]
    got = ecos3_values(ecos, path, outputs)
    want = fmpy3_values(path, outputs)
    for j, v in enumerate(outputs):
        assert np.shape(got[N][j]) == np.shape(want[N][j]), (
            f"{v.name}: Ecos gives {got[N][j]!r}, fmpy {want[N][j]!r}")


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="Ecos 0.7.2 skips FMI 3.0 Enumeration variables ('of unsupported type, "
                          "skipping'): no property to read or set")
@pytest.mark.parametrize("name", ["OmegaCable", "OmegaEnvironment"])
def test_ecos_fmi3_enumerations(ecos, name):
    path = need(FMI3 / f"{name}.fmu")
    _, _, _, enums = fmi3_variables(path)
    assert enums
    want = fmpy3_values(path, enums)
    try:
        got = ecos3_values(ecos, path, enums)
    except Exception as e:  # ecospy raises a bare Exception with the engine's message
        raise AssertionError(f"Ecos: {e}") from e
    assert got == [[x[0] for x in row] for row in want]
