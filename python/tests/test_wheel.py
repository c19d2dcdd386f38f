"""The omega_cable wheel and sdist as a user gets them (issue 19, item 5).

scripts/test.sh (python_wheel) copies the FMUs and SSP archives into the package, makes the sdist
with maturin, builds the wheel from the unpacked sdist alone (outside the source tree, cargo
offline) with zig against glibc 2.17, and installs it into .venv/. Here: the wheel's tag and its
extension module's glibc symbol versions (fmu-build's ELF reader, the FMUs' check), the package
data, the sdist's content, and a fresh venv that installs the wheel and runs the FMU it ships
with fmpy, from a directory outside the source tree, without the source tree on sys.path."""

import json
import re
import shutil
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, TARGET, TENSIONS, predict

WHEELS = TARGET / "wheels"
DATA = {  # folder in the package -> the files fmu-build wrote
    "fmi2": sorted((TARGET / "fmu").glob("*.fmu")),
    "fmi3": sorted((TARGET / "fmu" / "fmi3").glob("*.fmu")),
    "ssp": sorted((TARGET / "systems").glob("*.ssp")),
}


def one(pattern: str) -> Path:
    found = sorted(WHEELS.glob(pattern))
    if len(found) != 1:
        pytest.fail(f"expected one {WHEELS / pattern} but found {found}: run scripts/test.sh's "
                    "python_wheel (maturin sdist + build --zig)")
    return found[0]


def glibc_check(*files) -> subprocess.CompletedProcess:
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.fail("cargo not found: install Rust (https://rustup.rs) for fmu-build's glibc check")
    return subprocess.run([cargo, "run", "--release", "--quiet", "-p", "fmu-build", "--bin",
                           "glibc-check", "--", *map(str, files)], cwd=ROOT, capture_output=True,
                          text=True)


def test_the_wheel_is_manylinux2014_and_its_module_needs_at_most_glibc_2_17(tmp_path):
    wheel = one("omega_cable-*.whl")
    platforms = set(wheel.name.removesuffix(".whl").split("-")[-1].split("."))
    assert wheel.name.split("-")[2:4] == ["cp39", "abi3"], wheel.name
    assert platforms == {"manylinux2014_x86_64", "manylinux_2_17_x86_64"}, wheel.name
    with zipfile.ZipFile(wheel) as z:
        modules = [n for n in z.namelist() if re.fullmatch(r"omega_cable/_native\..*so", n)]
        assert len(modules) == 1, z.namelist()
        so = Path(z.extract(modules[0], tmp_path))
        tags = [line for line in z.read(f"omega_cable-{wheel.name.split('-')[1]}.dist-info/WHEEL")
                .decode().splitlines() if line.startswith("Tag:")]
    assert sorted(tags) == sorted(f"Tag: cp39-abi3-{p}" for p in platforms), tags
    checked = glibc_check(so)
    assert checked.returncode == 0, checked.stderr
    found = re.search(r"highest GLIBC symbol version required: GLIBC_2\.(\d+) \(baseline GLIBC_2\.17\)",
                      checked.stdout)
    assert found and int(found[1]) <= 17, checked.stdout
    # control: a binary linked against this machine's glibc is refused by the same check
    host = shutil.which("ls")
    refused = glibc_check(host)
    assert refused.returncode == 1 and "expected symbol versions up to GLIBC_2.17" in refused.stderr, \
        (refused.stdout, refused.stderr)


def test_the_wheel_carries_every_fmu_and_ssp_the_project_builds():
    assert all(DATA.values()), f"fmu-build has not written every archive: {DATA}"
    with zipfile.ZipFile(one("omega_cable-*.whl")) as z:
        shipped = {n for n in z.namelist() if n.startswith("omega_cable/data/")}
        expected = {f"omega_cable/data/{folder}/{p.name}" for folder, files in DATA.items() for p in files}
        assert shipped == expected
        for folder, files in DATA.items():
            for p in files:
                assert z.read(f"omega_cable/data/{folder}/{p.name}") == p.read_bytes(), p


def test_the_sdist_carries_the_rust_crates_the_lock_file_and_the_data():
    with tarfile.open(one("omega_cable-*.tar.gz")) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    for needed in ["pyproject.toml", "Cargo.toml", "Cargo.lock", "src/lib.rs",
                   "crates/omega-cable-py/Cargo.toml", "crates/omega-cable-py/src/lib.rs",
                   "python/omega_cable/__init__.py", "python/omega_cable/artefacts.py"]:
        assert needed in names, needed
    for folder, files in DATA.items():
        for p in files:
            assert f"python/omega_cable/data/{folder}/{p.name}" in names


def pinned(requirement: str) -> str:
    """`name==version` of `requirement` from python/requirements.txt (what .venv/ has)."""
    text = (ROOT / "python" / "requirements.txt").read_text()
    found = re.search(rf"^{re.escape(requirement)}==\S+", text, re.M)
    assert found, requirement
    return found[0]


SCRIPT = """
import json, sys
import fmpy, omega_cable
fmu = omega_cable.fmu_path("OmegaCable", fmi_version=2)
result = fmpy.simulate_fmu(fmu, stop_time=86400.0, output_interval=360.0, output=%r)
print(json.dumps({
    "package": omega_cable.__file__, "sys_path": sys.path, "fmu": fmu,
    "fmi3": omega_cable.fmu_path("OmegaEnvironment", fmi_version=3),
    "ssp": omega_cable.ssp_path("OmegaStation"), "artefacts": omega_cable.artefacts(),
    "time": result["time"].tolist(),
    "tensions": [result[name].tolist() for name in %r],
}))
"""


def test_a_fresh_venv_installs_the_wheel_and_runs_its_fmu_with_fmpy(tmp_path):
    wheel = one("omega_cable-*.whl")
    venv = TARGET / "wheel-venv"
    shutil.rmtree(venv, ignore_errors=True)
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    install = subprocess.run([str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                              str(wheel), pinned("fmpy"), pinned("numpy"), pinned("pyarrow")],
                             capture_output=True, text=True)
    assert install.returncode == 0, install.stderr
    work = tmp_path / "elsewhere"
    work.mkdir()
    # -I: isolated mode (no PYTHONPATH, no user site, not even the script's directory)
    run = subprocess.run([str(python), "-I", "-c", SCRIPT % (TENSIONS, TENSIONS)], cwd=work,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout.splitlines()[-1])
    site = venv.resolve()
    for key in ["package", "fmu", "fmi3", "ssp"]:
        assert Path(out[key]).resolve().is_relative_to(site), (key, out[key])
    source = [ROOT, ROOT / "python", ROOT / "crates" / "omega-cable-py" / "python"]
    assert not [p for p in out["sys_path"] if p and Path(p).resolve() in source], out["sys_path"]
    assert out["artefacts"] == {folder: [p.stem for p in files] for folder, files in DATA.items()}
    with zipfile.ZipFile(wheel) as z:
        assert Path(out["fmu"]).read_bytes() == z.read("omega_cable/data/fmi2/OmegaCable.fmu")
    # the shipped FMU computes what the Rust core computes (examples/predict.rs, no FMU)
    reference = predict()
    assert out["time"] == pytest.approx(list(reference["time"]), abs=1e-9)
    for name, values in zip(TENSIONS, out["tensions"]):
        np.testing.assert_allclose(values, reference[name], rtol=1e-9, atol=1e-9, err_msg=name)
