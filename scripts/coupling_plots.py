#!/usr/bin/env python3
"""The station's coupling, as docs/coupling.md shows it: OmegaEnvironment.fmu -> OmegaCable.fmu
under three masters, all driven through fmpy's FMU2Slave (the schedules test_engines.py checks
libcosim and Ecos against bit for bit), plus fmpy's own simulate_ssp:

  jacobi       libcosim, fmpy simulate_ssp: both FMUs step, the cable's outputs are read right
               after fmi2DoStep, then the environment's outputs become its inputs for the next
               step: tension(t_k, env(t_{k-1})).
  feedthrough  Ecos: after the step the new inputs are set and the outputs read again:
               tension(t_k, env(t_k)).
  ordered      environment first, its outputs set, then the cable steps (Gauss-Seidel): what a
               master without a re-read needs to get tension(t_k, env(t_k)).

Writes docs/coupling_default_day.png (sunLongitudeEpoch 90 deg, the default: lit all day) and
docs/coupling_equinox_day.png (0 deg: two eclipse edges a day) and prints one summary line per
day. Usage: .venv/bin/python scripts/coupling_plots.py [--stop 86400] [--out docs]
(about 5 s for the two days; python/tests/test_coupling_plots.py runs it on a short window)."""

import argparse
import contextlib
import io
import math
import os
import shutil
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
from fmpy import extract
from fmpy.fmi2 import FMU2Slave
from fmpy.model_description import read_model_description
from fmpy.ssp.simulation import simulate_ssp

ROOT = Path(__file__).resolve().parents[1]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
CABLE = TARGET / "fmu" / "OmegaCable.fmu"
ENV = TARGET / "fmu" / "OmegaEnvironment.fmu"
SSP = TARGET / "systems" / "OmegaStation.ssp"
TENSIONS = [f"cable[{j}].tension" for j in range(1, 9)]
WRENCH = [f"externalForce[{k}]" for k in (1, 2, 3)] + [f"externalTorque[{k}]" for k in (1, 2, 3)]


class Fmu:
    def __init__(self, path, start):
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        ints = {v.name for v in md.modelVariables if v.type == "Integer"}
        self.dir = extract(str(path))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=path.stem)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in start.items():
            if k in ints:
                self.fmu.setInteger([self.vr[k]], [int(v)])
            else:
                self.fmu.setReal([self.vr[k]], [float(v)])
        self.fmu.exitInitializationMode()

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.fmu.setReal([self.vr[n] for n in names], list(values))

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run(master, epoch, stop, times):
    """Tensions (len(times) x 8) and |W_ext| at `times` (communication points from 0, any
    spacing: a variable-step master) under `master`."""
    env = Fmu(ENV, {"reactionMode": 2, "sunLongitudeEpoch": epoch})
    cable = Fmu(CABLE, {})
    try:
        u = env.get(WRENCH)
        cable.set(WRENCH, u)
        tens, force = [cable.get(TENSIONS)], [math.hypot(*u[:3])]
        for t0, t1 in zip(times[:-1], times[1:]):
            h = t1 - t0
            if master == "ordered":
                env.fmu.doStep(t0, h)
                u = env.get(WRENCH)
                cable.set(WRENCH, u)
                cable.fmu.doStep(t0, h)
                tens.append(cable.get(TENSIONS))
            else:
                env.fmu.doStep(t0, h)
                cable.fmu.doStep(t0, h)
                u = env.get(WRENCH)
                if master == "jacobi":
                    tens.append(cable.get(TENSIONS))
                    cable.set(WRENCH, u)
                else:
                    cable.set(WRENCH, u)
                    tens.append(cable.get(TENSIONS))
            force.append(math.hypot(*u[:3]))
        return np.array(tens), np.array(force)
    finally:
        env.close()
        cable.close()


def fmpy_ssp(epoch, stop, step):
    """fmpy's own Jacobi master. It labels each row with the step's start time although the
    values are those after the step (at start + step), and feeds 0 to every input in the first
    step; returns the values with their true times t_1 … t_N."""
    params = [SimpleNamespace(name="environment.reactionMode", value=2),
              SimpleNamespace(name="environment.sunLongitudeEpoch", value=epoch)]
    with contextlib.redirect_stdout(io.StringIO()):  # the FMUs' log lines (infeasible points)
        res = simulate_ssp(str(SSP), stop_time=stop, step_size=step,
                           parameter_set=SimpleNamespace(parameters=params))
    return res["time"] + step, np.array([res[f"cable.{n}"] for n in TENSIONS]).T


def edges(times, force):
    """Communication points where the lit/eclipsed state changes (|W_ext| crosses half its max)."""
    lit = force > 0.5 * force.max()
    return [times[i] for i in range(1, len(times)) if lit[i] != lit[i - 1]]


def day(label, epoch, stop, step, out, plt):
    times = np.arange(0.0, stop + step / 2, step)
    jac, force = run("jacobi", epoch, stop, times)
    ft, _ = run("feedthrough", epoch, stop, times)
    ordered, _ = run("ordered", epoch, stop, times)
    ssp_t, ssp = fmpy_ssp(epoch, stop, step)
    d = np.max(np.abs(jac - ft), axis=1)
    k = int(np.argmax(d))
    d_ssp = np.max(np.abs(ssp - ft[1:]), axis=1)
    ssp_is_jacobi = np.array_equal(ssp[1:], jac[2:])
    same = np.array_equal(ordered, ft)
    # smaller steps around the edges (10 s within one 360 s step of each), for the Jacobi master
    fine = np.unique(np.concatenate(
        [times] + [np.arange(max(e - 2 * step, 0.0), min(e + step, stop), 10.0) for e in edges(times, force)]))
    jac_fine, _ = run("jacobi", epoch, stop, fine)
    ft_fine, force_fine = run("feedthrough", epoch, stop, fine)
    at = np.isin(fine, times)
    # ten times smaller steps all day, for the Jacobi master (compared at the 360 s points)
    small = np.linspace(0.0, times[-1], 10 * (len(times) - 1) + 1)
    jac_small, _ = run("jacobi", epoch, stop, small)
    d_small = np.max(np.abs(jac_small[::10] - ft), axis=1)
    d_fine = np.max(np.abs(jac_fine - ft_fine), axis=1)
    print(f"{label}: sunLongitudeEpoch {math.degrees(epoch):g} deg, {len(times) - 1} steps of {step:g} s: "
          f"max |jacobi - feedthrough| = {d[k]:.3f} N at t = {times[k]:g} s (cable {np.argmax(np.abs(jac[k] - ft[k])) + 1}); "
          f"simulate_ssp at t = {ssp_t[0]:g} s (zero inputs): {d_ssp[0]:.3f} N from feedthrough, {np.max(np.abs(ssp[0] - jac[1])):.3f} N from jacobi; simulate_ssp == jacobi after it: {ssp_is_jacobi}; "
          f"ordered == feedthrough bit for bit: {same}; edges at {[float(e) for e in edges(times, force)]} s; "
          f"jacobi with 10 s steps at the edges: max diff {d_fine.max():.3f} N (at the 360 s points {d_fine[at].max():.3f} N); "
          f"jacobi with {step / 10:g} s steps: max diff at the {step:g} s points {d_small.max():.3f} N")
    fig, ax = plt.subplots(3, 1, figsize=(10, 10))
    h = times / 3600.0
    for j, c in ((0, "C0"), (4, "C1")):
        ax[0].plot(h, ft[:, j], c, label=f"cable[{j + 1}] feedthrough (Ecos) = ordered")
        ax[0].plot(h, jac[:, j], c + "--", label=f"cable[{j + 1}] Jacobi (libcosim)")
    ax[0].set_ylabel("tension [N]")
    ax[0].legend(fontsize=7, ncol=2)
    ax[0].set_title(f"{label}: sunLongitudeEpoch = {math.degrees(epoch):g}°, 360 s steps")
    ax[1].semilogy(h, np.maximum(d, 1e-12), label="max over cables |Jacobi − feedthrough|")
    ax[1].semilogy(ssp_t / 3600.0, np.maximum(d_ssp, 1e-12), ".", ms=3,
                   label="max over cables |fmpy simulate_ssp − feedthrough| (first step: zero inputs)")
    if edges(times, force):
        ax[1].semilogy(fine / 3600.0, np.maximum(d_fine, 1e-12), lw=0.8,
                       label="Jacobi with 10 s steps at the eclipse edges − feedthrough")
    ax[1].semilogy(h, np.maximum(d_small, 1e-12), lw=0.8,
                   label=f"Jacobi with {step / 10:g} s steps all day − feedthrough (at the {step:g} s points)")
    ax[1].set_ylabel("difference [N]")
    ax[1].set_xlabel("time [h]")
    ax[1].legend(fontsize=7)
    # zoom: the first eclipse edge, or the largest difference on a day without edges
    centre = edges(times, force)[0] if edges(times, force) else times[k]
    j = int(np.argmax(np.abs(jac[int(np.searchsorted(times, centre))] - ft[int(np.searchsorted(times, centre))])))
    w = (fine >= centre - 4 * step) & (fine <= centre + 3 * step)
    v = (times >= centre - 4 * step) & (times <= centre + 3 * step)
    ax[2].plot(times[v] / 3600.0, ft[v, j], "o-", color="C0", label=f"cable[{j + 1}] feedthrough, 360 s")
    ax[2].plot(times[v] / 3600.0, jac[v, j], "s--", color="C1", label=f"cable[{j + 1}] Jacobi, 360 s")
    if edges(times, force):
        ax[2].plot(fine[w] / 3600.0, jac_fine[w, j], "-", color="C2", lw=0.8,
                   label=f"cable[{j + 1}] Jacobi, 10 s steps at the edges")
        ax[2].plot(fine[w] / 3600.0, ft_fine[w, j], ":", color="C0", lw=0.8,
                   label=f"cable[{j + 1}] feedthrough, 10 s steps at the edges")
    u = (small >= centre - 4 * step) & (small <= centre + 3 * step)
    ax[2].plot(small[u] / 3600.0, jac_small[u, j], "-", color="C3", lw=0.8,
               label=f"cable[{j + 1}] Jacobi, {step / 10:g} s steps")
    ax[2].set_ylabel("tension [N]")
    ax[2].set_xlabel("time [h]")
    ax[2].legend(fontsize=7, loc="upper left")
    ax2 = ax[2].twinx()
    ax2.plot(fine[w] / 3600.0, force_fine[w], "k", lw=0.6)
    ax2.set_ylabel("|F_ext| [N] (black)")
    ax[2].set_title("zoom: " + ("the first eclipse edge" if edges(times, force) else "the largest difference"),
                    fontsize=9)
    fig.tight_layout()
    path = out / f"coupling_{label.replace(' ', '_')}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--stop", type=float, default=86400.0)
    p.add_argument("--step", type=float, default=360.0)
    p.add_argument("--out", type=Path, default=ROOT / "docs")
    a = p.parse_args()
    for f in (CABLE, ENV, SSP):
        if not f.exists():
            sys.exit(f"{f} not found: run `cargo run --release -p fmu-build` first")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    a.out.mkdir(parents=True, exist_ok=True)
    for label, epoch in (("default day", math.pi / 2), ("equinox day", 0.0)):
        print("wrote", day(label, epoch, a.stop, a.step, a.out, plt))


if __name__ == "__main__":
    main()
