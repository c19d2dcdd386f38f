"""Runs examples/fmpy_day.py (fmpy + matplotlib) and checks the PNG it writes."""

import subprocess
import sys

from conftest import ROOT


def test_fmpy_day_example_writes_tension_plot(fmu_path, tmp_path):
    png = tmp_path / "fmpy_day_tensions.png"
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "fmpy_day.py"), fmu_path, str(png)],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    assert "max tension" in out.stdout
