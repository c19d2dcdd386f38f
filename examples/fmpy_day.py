"""Simulate OmegaCable.fmu with fmpy over its default experiment (one day, 360 s steps) and plot
the eight cable tensions to a PNG.

    python examples/fmpy_day.py [target/fmu/OmegaCable.fmu] [out/fmpy_day_tensions.png]
"""

import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    fmu = sys.argv[1] if len(sys.argv) > 1 else str(target / "fmu" / "OmegaCable.fmu")
    png = Path(sys.argv[2]) if len(sys.argv) > 2 else ROOT / "out" / "fmpy_day_tensions.png"
    names = [f"cable[{j}].tension" for j in range(1, 9)]
    result = simulate_fmu(fmu, fmi_type="CoSimulation", output=names + ["tensionFeasible"])
    hours = result["time"] / 3600.0
    fig, ax = plt.subplots(figsize=(9, 5))
    for j, n in enumerate(names, start=1):
        ax.plot(hours, result[n], label=n, linestyle="-" if j <= 4 else "--")
    ax.set_xlabel("time (h)")
    ax.set_ylabel("tension (N)")
    ax.set_title("OmegaCable.fmu through fmpy: cable tensions over one day (cables j+4 ≡ j)")
    ax.set_xlim(0, 24)
    ax.grid(True)
    ax.legend(ncol=4, fontsize="small")
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=100)
    tensions = np.array([result[n] for n in names])
    print(f"fmpy_day: {len(result)} points, min tension {tensions.min():.3f} N, "
          f"max tension {tensions.max():.3f} N, all feasible: {bool(np.all(result['tensionFeasible']))}")
    print(f"fmpy_day: wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
