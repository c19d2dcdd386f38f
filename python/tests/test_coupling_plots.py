"""scripts/coupling_plots.py (the plots of docs/coupling.md) on a short window: it runs, writes
both PNGs, and its own cross-checks hold (the ordered master equals the feedthrough master bit
for bit; fmpy's simulate_ssp equals the Jacobi schedule after its zero-input first step)."""

import subprocess
import sys

from conftest import ROOT


def test_coupling_plots_script_on_two_hours(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "scripts" / "coupling_plots.py"),
                          "--stop", "7200", "--out", str(tmp_path)],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    lines = [l for l in out.stdout.splitlines() if "sunLongitudeEpoch" in l]
    assert len(lines) == 2, out.stdout
    for line in lines:
        assert "ordered == feedthrough bit for bit: True" in line, line
        assert "simulate_ssp == jacobi after it: True" in line, line
    for name in ("coupling_default_day.png", "coupling_equinox_day.png"):
        png = tmp_path / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
