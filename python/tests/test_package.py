"""The omega_cable package (crates/omega-cable-py): parameters(), day(), sweep() against the
`omega-cable` command line's own files (config template, day.csv, sweep.csv) and the FMU's
modelDescription.xml; bad input; zero copy; the GIL released while computing."""

import math
import threading
import time
import tomllib
import xml.etree.ElementTree as ET

import numpy as np
import pyarrow as pa
import pytest
import subprocess

from conftest import ROOT, assert_table_equals_csv, import_omega_cable, read_csv, run_cli

oc = import_omega_cable()
MODEL_DESCRIPTION = ROOT / "modelDescription" / "modelDescription.xml"


def _xml_variables():
    root = ET.parse(MODEL_DESCRIPTION).getroot()
    return {v.get("name"): v for v in root.iter("ScalarVariable")}


def test_parameters_are_the_cli_config_keys_with_its_defaults(omega_cable_cli):
    out = subprocess.run([omega_cable_cli, "config"], capture_output=True, text=True, check=True)
    config = tomllib.loads(out.stdout)
    table = oc.parameters()
    assert list(table) == list(config), "names and order of omega-cable config's keys"
    for name, p in table.items():
        assert p.name == name
        assert p.default == config[name], name


def test_parameters_agree_with_the_fmu_model_description():
    xml = _xml_variables()
    for p in oc.parameters().values():
        names = [p.fmi_name] if p.size == 1 else [f"{p.fmi_name}[{k + 1}]" for k in range(p.size)]
        defaults = [p.default] if p.size == 1 else p.default
        for name, default in zip(names, defaults):
            v = xml[name]
            assert v.get("causality") == "parameter", name
            if p.kind == "real":
                real = v.find("Real")
                assert real.get("unit") == p.si_unit, name
                factor = math.pi / 180.0 if p.unit == "deg" else 1.0
                assert float(real.get("start")) == pytest.approx(default * factor, rel=1e-12), name
                if p.min is not None:
                    xml_min = float(real.get("min"))
                    assert xml_min == pytest.approx(p.min * factor, rel=1e-12, abs=1e-300), name
                    # FMI min is inclusive: an open bound is the next double above.
                    assert (xml_min == p.min * factor) == p.min_inclusive or p.min == 0.0, name
                if p.max is not None:
                    assert float(real.get("max")) == pytest.approx(p.max * factor, rel=1e-12), name
            elif p.kind == "choice":
                assert v.find("Integer") is not None, name
                assert p.choices and p.default in p.choices
    assert "conditionStatus" not in {p.fmi_name for p in oc.parameters().values()}


def test_day_is_the_cli_day_csv_bit_for_bit(omega_cable_cli, tmp_path):
    config = tmp_path / "model.toml"
    config.write_text(
        "pv_offset_m = 12.5\n"
        "concentrator_inertia_kg_m2 = [1.7e13, 2.0e13, 1.6e13]\n"
        "tension_max_n = 900.0\n"
        "obliquity_deg = 20.0\n"
    )
    run_cli(omega_cable_cli, "day", "--phi", "44", "--theta", "50", "--step", "720", "--days", "1.5",
            "--gravity", "gradient", "--config", str(config), "--no-plots", "--out", str(tmp_path / "day"))
    header, rows = read_csv(tmp_path / "day" / "day.csv")
    table = oc.day(phi_deg=44, theta_deg=50.0, step_s=720, days=1.5, gravity="gradient",
                   pv_offset_m=12.5, concentrator_inertia_kg_m2=np.array([1.7e13, 2.0e13, 1.6e13]),
                   tension_max_n=900, obliquity_deg=20.0)
    assert len(rows) == 181
    assert_table_equals_csv(table, header, rows)
    # the parameters changed the result (the comparison is not default vs default)
    default = oc.day(phi_deg=44, theta_deg=50.0, step_s=720, days=1.5)
    assert not table.column("cable1_tension_N").equals(default.column("cable1_tension_N"))


def test_day_columns_carry_units_from_the_output_table_and_the_fmu():
    table = oc.day()
    xml = _xml_variables()
    for field in table.schema:
        meta = {k.decode(): v.decode() for k, v in (field.metadata or {}).items()}
        if field.name == "time_s":
            assert meta["unit"] == "s"
            continue
        v = xml[meta["fmi_name"]]
        assert v.get("causality") == "output", field.name
        if field.type == pa.bool_():
            assert v.find("Boolean") is not None and "unit" not in meta, field.name
            continue
        real = v.find("Real")
        assert meta["si_unit"] == real.get("unit"), field.name
        assert meta["unit"] == (real.get("displayUnit") or real.get("unit")), field.name
        suffix = meta["unit"].replace("/", "_per_").replace(".", "")
        assert field.name.endswith("_" + suffix), (field.name, meta["unit"])
        assert meta["description"] == v.get("description"), field.name
    # values in the column's unit: SPEC §8 max cable length 1339.02 m, α1 amplitude 23.43°
    lengths = [max(table.column(f"cable{j}_length_m").to_pylist()) for j in range(1, 9)]
    assert max(lengths) == pytest.approx(1339.02, abs=0.1)
    alpha = np.abs(table.column("concentrator_alpha_deg").to_numpy())
    assert alpha.max() == pytest.approx(23.43, abs=0.05)


def test_sweep_is_the_cli_sweep_csv_bit_for_bit(omega_cable_cli, tmp_path):
    # φ 0° and 90° are rejected by the model (open range): rejected rows are compared too.
    run_cli(omega_cable_cli, "sweep", "--phi", "0:90:15", "--theta", "40:70:10", "--latitude", "55:60:5",
            "--step", "1800", "--no-plots", "--out", str(tmp_path / "sweep"))
    header, rows = read_csv(tmp_path / "sweep" / "sweep.csv")
    table = oc.sweep({"phi_deg": "0:90:15", "theta_deg": [40, 50, 60, 70], "latitude_deg": "55:60:5"},
                     step_s=1800)
    assert table.column_names == oc.sweep_columns()
    assert len(rows) == 7 * 4 * 2
    assert sum(1 for r in rows if r[header.index("class")] == "rejected") == 16
    assert_table_equals_csv(table, header, rows)


def test_sweep_default_latitude_and_parameters_follow_the_cli(omega_cable_cli, tmp_path):
    config = tmp_path / "c.json"
    config.write_text('{"latitude_deg": 55, "tension_target_n": 250, "gravity": "gradient"}')
    run_cli(omega_cable_cli, "sweep", "--phi", "40:50:5", "--theta", "50:60:5", "--step", "3600",
            "--config", str(config), "--no-plots", "--out", str(tmp_path / "s"))
    header, rows = read_csv(tmp_path / "s" / "sweep.csv")
    table = oc.sweep({"phi_deg": "40:50:5", "theta_deg": "50:60:5"}, step_s=3600, latitude_deg=55,
                     tension_target_n=250, gravity="gradient")
    assert set(table.column("latitude_deg").to_pylist()) == {55.0}
    assert_table_equals_csv(table, header, rows)


def test_sweep_units_in_field_metadata():
    table = oc.sweep({"phi_deg": [50], "theta_deg": [60]}, step_s=3600)
    units = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in table.schema}
    assert units["phi_deg"] == "deg" and units["latitude_deg"] == "deg"
    assert units["max_tension_step_N"] == "N" and units["min_tension_N"] == "N"
    assert units["reserved_cable_length_m"] == "m"
    assert units["steps"] == "" and units["infeasible_steps"] == "" and units["index"] == ""
    assert table.schema.field("class").type == pa.dictionary(pa.uint8(), pa.string())


def test_numbers_cross_from_rust_without_a_copy():
    native = oc._native.sweep({"phi_deg": [45, 50], "theta_deg": [60]}, 3600.0, 1.0)
    column = native["columns"]["max_tension_N"]
    assert not column.flags.owndata, "the numpy array should own no data: it wraps the Rust Vec"
    table = oc._sweep_table(native, oc._ranks_of(native))
    buf = table.column("max_tension_N").chunk(0).buffers()[1]
    assert buf.address == column.ctypes.data, "pyarrow copied the Rust buffer"
    day_names, day_arrays, _ = oc._native.day(3600.0, 1.0)
    t = oc.day(step_s=3600)
    assert not day_arrays[0].flags.owndata
    assert t.column("time_s").to_numpy().tolist() == day_arrays[0].tolist()


def test_the_gil_is_released_while_the_core_computes():
    grid = {"phi_deg": "1:89:1", "theta_deg": "1:89:2"}
    result = {}

    def work():
        t0 = time.perf_counter()
        result["table"] = oc.sweep(grid)
        result["seconds"] = time.perf_counter() - t0

    thread = threading.Thread(target=work)
    thread.start()
    ticks, last, longest = 0, time.perf_counter(), 0.0
    while thread.is_alive():
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
        ticks += 1
        time.sleep(0.001)
    thread.join()
    assert result["table"].num_rows == 89 * 45
    assert result["seconds"] > 0.3, "sweep too short to tell"
    # Holding the GIL the main thread would stall for the whole sweep.
    assert longest < 0.25 * result["seconds"], (longest, result["seconds"])
    assert ticks > 50


@pytest.mark.parametrize(
    "kwargs, error, words",
    [
        (dict(phi=50), TypeError, ["phi", "phi_deg"]),
        (dict(tension_max=900), TypeError, ["tension_max", "tension_max_n"]),
        (dict(nonsense_m=1), TypeError, ["nonsense_m"]),
        (dict(phi_deg="50"), TypeError, ["phi_deg", "number"]),
        (dict(phi_deg=True), TypeError, ["phi_deg"]),
        (dict(pv_mass_kg=[1.0]), TypeError, ["pv_mass_kg"]),
        (dict(concentrator_inertia_kg_m2=5.0), TypeError, ["concentrator_inertia_kg_m2", "3"]),
        (dict(concentrator_inertia_kg_m2=[1e13, 1e13]), ValueError, ["concentrator_inertia_kg_m2", "3"]),
        (dict(concentrator_inertia_kg_m2=[1e13, -1.0, 1e13]), ValueError, ["concentrator_inertia_kg_m2[1]"]),
        (dict(gravity=2), TypeError, ["gravity", "uniform", "gradient"]),
        (dict(gravity="strong"), ValueError, ["gravity", "strong"]),
        (dict(phi_deg=95), ValueError, ["phi_deg", "(0, 90) deg", "95"]),
        (dict(phi_deg=0), ValueError, ["phi_deg"]),
        (dict(pv_mass_kg=-1), ValueError, ["pv_mass_kg", "-1"]),
        (dict(concentrator_radius_m=float("nan")), ValueError, ["concentrator_radius_m", "finite"]),
        (dict(tension_min_n=300), ValueError, ["tension_min_n", "tension_target_n", "tension_max_n"]),
        (dict(step_s=0), ValueError, ["step_s"]),
        (dict(step_s="360"), TypeError, ["step_s"]),
        (dict(days=-1), ValueError, ["days"]),
        (dict(step_s=0.001, days=1), ValueError, ["step_s", "1e7"]),
    ],
)
def test_bad_parameters_raise_naming_the_argument(kwargs, error, words):
    for call in (lambda: oc.day(**kwargs), lambda: oc.sweep({"phi_deg": [50]}, **kwargs)):
        with pytest.raises(error) as e:
            call()
        for w in words:
            assert w in str(e.value), (w, str(e.value))


@pytest.mark.parametrize(
    "grid, error, words",
    [
        ({"phi_deg": []}, ValueError, ["phi_deg", "empty"]),
        ({"phi_deg": "60:50:1"}, ValueError, ["phi_deg"]),
        ({"theta_deg": "1:2:0"}, ValueError, ["theta_deg", "STEP"]),
        ({"theta_deg": "a:b:c"}, ValueError, ["theta_deg"]),
        ({"latitude_deg": [50, float("inf")]}, ValueError, ["latitude_deg", "finite"]),
        ({"phi_deg": ["50"]}, TypeError, ["phi_deg"]),
        ({"phi_deg": True}, TypeError, ["phi_deg"]),
        ({"phi": [50]}, ValueError, ["phi", "phi_deg"]),
        ([50, 60], TypeError, ["grid", "mapping"]),
    ],
)
def test_bad_grids_raise_naming_the_axis(grid, error, words):
    with pytest.raises(error) as e:
        oc.sweep(grid)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_an_angle_in_the_grid_and_as_a_keyword_is_an_error():
    with pytest.raises(TypeError, match="phi_deg given both"):
        oc.sweep({"phi_deg": [50]}, phi_deg=50)


def test_errors_come_before_any_work():
    # An out-of-range value with a huge grid: rejected at once, not after evaluating layouts.
    t0 = time.perf_counter()
    with pytest.raises(ValueError):
        oc.sweep({"phi_deg": "1:89:0.01", "theta_deg": "1:89:0.01"}, tension_min_n=-1)
    assert time.perf_counter() - t0 < 1.0
