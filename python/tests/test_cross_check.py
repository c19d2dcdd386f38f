"""FMI Cross-Check artefacts of OmegaCable.fmu (FMI 2.0 CS, linux64; issue 19, item 6):
scripts/cross_check.py writes them under target/cross-check/ in the layout of the FMI
Cross-Check repository, and fmpy's own validator of vendor repositories reports no problem."""

import shutil
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, TARGET

MODEL = "OmegaCable"


@pytest.fixture(scope="module")
def repo():
    out = TARGET / "cross-check"
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "cross_check.py"), "--out", str(out)],
                         capture_output=True, text=True)
    if run.returncode != 0:
        pytest.fail(f"scripts/cross_check.py failed: {run.stdout}{run.stderr}")
    return out


def test_the_layout_is_the_cross_check_repository_s(repo):
    import fmpy

    fmus = sorted((repo / "fmus" / "2.0" / "cs" / "linux64" / "fmu-build").glob(f"*/{MODEL}"))
    assert len(fmus) == 1, fmus
    names = {p.name for p in fmus[0].iterdir()}
    assert {f"{MODEL}.fmu", f"{MODEL}_in.csv", f"{MODEL}_ref.csv", f"{MODEL}_ref.opt",
            "README.md"} == names
    version = fmus[0].parent.name
    result = repo / "results" / "2.0" / "cs" / "linux64" / "FMPy" / fmpy.__version__ / "fmu-build" / version / MODEL
    assert (result / "passed").is_file()
    assert not (result / "failed").exists()
    assert (fmus[0] / f"{MODEL}.fmu").read_bytes() == (TARGET / "fmu" / f"{MODEL}.fmu").read_bytes()


def test_fmpy_s_validator_reports_no_problem(repo):
    from fmpy.cross_check.validate_vendor_repo import validate_repo

    fmu_count, result_count, problems = validate_repo(str(repo))
    assert (fmu_count, result_count, problems) == (1, 1, [])


def test_the_import_run_reproduces_the_core_s_reference(repo):
    from fmpy.cross_check.validate_vendor_repo import read_csv

    fmu_dir = next((repo / "fmus").glob(f"2.0/cs/linux64/fmu-build/*/{MODEL}"))
    out_csv = next((repo / "results").glob(f"2.0/cs/linux64/FMPy/*/fmu-build/*/{MODEL}/{MODEL}_out.csv"))
    ref, out = read_csv(str(fmu_dir / f"{MODEL}_ref.csv")), read_csv(str(out_csv))
    assert ref.dtype.names == out.dtype.names
    assert len(ref) == len(out) == 241
    for name in ref.dtype.names:
        np.testing.assert_allclose(out[name], ref[name], rtol=1e-12, atol=1e-9, err_msg=name)
    # the inputs are not trivial: the tensions move over the day
    assert np.ptp(ref["cable[1].tension"]) > 1.0


def test_the_validator_catches_a_wrong_reference(repo, tmp_path):
    """Control: the same tree with the reference tensions off by 50 % is reported."""
    from fmpy.cross_check.validate_vendor_repo import validate_repo

    copy = tmp_path / "xc"
    shutil.copytree(repo, copy)
    ref = next((copy / "fmus").glob(f"2.0/cs/linux64/fmu-build/*/{MODEL}/{MODEL}_ref.csv"))
    lines = ref.read_text().splitlines()
    scaled = [lines[0]] + [",".join([c.split(",")[0]] + [repr(1.5 * float(x)) for x in c.split(",")[1:]])
                           for c in lines[1:]]
    ref.write_text("\n".join(scaled) + "\n")
    _, _, problems = validate_repo(str(copy))
    assert problems and "outside epsilon band" in problems[0], problems
