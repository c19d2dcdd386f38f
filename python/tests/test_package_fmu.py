"""The packaged FMU from Python beyond fmpy's own tests: -z nodelete and dlclose cycles in
exiting threads; the Monte Carlo over the FMU on a Dask LocalCluster of 2 workers, against the
Rust core run directly (omega_cable.day)."""

import json
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT, TARGET, import_omega_cable

oc = import_omega_cable()
try:
    from distributed import Client, LocalCluster
    from omega_cable import fmu as ofmu
except ImportError as e:
    pytest.fail(f"dask.distributed / fmpy not importable ({e}): pip install -r python/requirements.txt",
                pytrace=False)


def _flags_1(path) -> str:
    readelf = shutil.which("readelf")
    if readelf is None:
        pytest.fail("readelf not found: apt-get install binutils")
    out = subprocess.run([readelf, "-d", str(path)], capture_output=True, text=True, check=True).stdout
    lines = [line for line in out.splitlines() if "(FLAGS_1)" in line]
    return lines[0] if lines else ""


def test_the_fmu_binary_is_linked_nodelete(fmu_path, tmp_path):
    with zipfile.ZipFile(fmu_path) as z:
        z.extract("binaries/linux64/OmegaCable.so", tmp_path)
    for so in (tmp_path / "binaries" / "linux64" / "OmegaCable.so", TARGET / "x86_64-unknown-linux-gnu" / "release" / "libomega_cable_fmu.so"):
        flags = _flags_1(so)
        assert "NODELETE" in flags, f"{so}: readelf -d shows no FLAGS_1 NODELETE ({flags!r}); see build.rs"


def _version_needs(path) -> str:
    """The version-needs section of `readelf -V` (an independent reader of what fmu-build's own
    ELF check reads)."""
    readelf = shutil.which("readelf")
    if readelf is None:
        pytest.fail("readelf not found: apt-get install binutils")
    out = subprocess.run([readelf, "-V", "-W", str(path)], capture_output=True, text=True, check=True).stdout
    parts = out.split("Version needs section", 1)
    assert len(parts) == 2, f"{path}: readelf -V shows no version needs section"
    return parts[1]


@pytest.mark.parametrize("model", ["OmegaCable", "OmegaEnvironment"])
def test_the_fmu_binaries_load_on_glibc_2_17(fmu_path, tmp_path, model):
    with zipfile.ZipFile(Path(fmu_path).with_name(f"{model}.fmu")) as z:
        z.extract(f"binaries/linux64/{model}.so", tmp_path)
    so = tmp_path / "binaries" / "linux64" / f"{model}.so"
    needs = _version_needs(so)
    versions = sorted({tuple(int(p) for p in v.split(".")) for v in re.findall(r"Name: GLIBC_([0-9.]+)", needs)})
    assert versions, f"{so}: needs no GLIBC version at all (not linked against glibc?)"
    highest = ".".join(map(str, versions[-1]))
    assert versions[-1] <= (2, 17), f"{so}: needs GLIBC_{highest}, above the 2.17 baseline (built without cargo zigbuild?)"
    assert "GLIBC_PRIVATE" not in needs, f"{so}: needs GLIBC_PRIVATE"


def test_load_step_free_dlclose_in_exiting_threads_many_times(fmu_path):
    out = subprocess.run([sys.executable, str(ROOT / "python" / "tests" / "dlclose_cycles.py"), fmu_path, "300"],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, f"exit {out.returncode} (negative = killed by that signal)\n{out.stdout}\n{out.stderr}"
    assert "cycles 300 ok" in out.stdout
    # the reason it cannot crash: dlclose leaves the library mapped
    assert "mapped-after-dlclose True" in out.stdout


@pytest.fixture(scope="module")
def client():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                      silence_logs=40) as cluster, Client(cluster) as c:
        c.wait_for_workers(2, timeout=60)
        yield c


def _core_peak(sample):
    day = oc.day(**sample)
    return max(max(day.column(f"cable{j}_tension_N").to_pylist()) for j in range(1, 9)), day


def test_monte_carlo_over_the_fmu_on_dask_matches_the_core(client, fmu_path):
    samples = ofmu.uncertain_samples(10, seed=7)
    table = ofmu.monte_carlo(client, fmu_path, samples, chunk_size=2)
    assert table.column("sample").to_pylist() == list(range(10))
    peaks = table.column("peak_tension_N").to_pylist()
    assert max(peaks) - min(peaks) > 1.0, "the samples did not change the peak tension"
    for i, s in enumerate(samples):
        peak, day = _core_peak(s)
        assert peaks[i] == pytest.approx(peak, rel=1e-12), i
        assert table.column("reserved_cable_length_m")[i].as_py() == pytest.approx(
            day.column("reserved_cable_length_m")[-1].as_py(), rel=1e-12)
        assert table.column("feasible")[i].as_py() == all(day.column("feasible").to_pylist())
        assert table.column("points")[i].as_py() == day.num_rows
    # no capacity-margin output in the FMU yet: null, and said so
    assert table.column("min_capacity_margin_N").null_count == 10
    meta = json.loads(table.schema.metadata[b"omega_cable"])
    assert "capacity" in meta["note"]
    # extracted once per worker process, one instance per worker thread, reused for every sample
    assert len(meta["workers"]) == 2, meta["workers"]
    for pid, counts in meta["workers"].items():
        assert counts["extractions"] == 1 and counts["instantiations"] == 1, (pid, counts)
        assert counts["simulations"] >= 2, (pid, counts)
    again = ofmu.monte_carlo(client, fmu_path, samples[:4], chunk_size=1)
    assert again.column("peak_tension_N").to_pylist() == peaks[:4]
    for counts in json.loads(again.schema.metadata[b"omega_cable"])["workers"].values():
        assert counts["extractions"] == 1 and counts["instantiations"] == 1


def test_monte_carlo_rejects_bad_samples_before_scheduling(client, fmu_path):
    with pytest.raises(TypeError, match=r"samples\[1\]: unexpected parameter"):
        ofmu.monte_carlo(client, fmu_path, [{}, {"pv_mass": 1.0}])
    with pytest.raises(ValueError, match=r"samples\[0\]: pv_mass_kg"):
        ofmu.monte_carlo(client, fmu_path, [{"pv_mass_kg": -1.0}])
    with pytest.raises(ValueError, match="not found"):
        ofmu.monte_carlo(client, "/nonexistent.fmu", [{}])


def test_monte_carlo_example(fmu_path):
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "monte_carlo_fmu.py"), "--fmu", fmu_path,
                          "--samples", "12", "--workers", "2"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "12 FMU day runs on 2 worker(s)" in out.stdout
    assert "peak tension over 8 cables" in out.stdout and "median" in out.stdout
    assert "capacity margin: minimum capacity margin not available" in out.stdout
