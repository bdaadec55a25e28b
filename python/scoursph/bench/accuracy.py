"""Accuracy benchmark (workflow target bench_accuracy): error against wall time at several
resolutions for each validation case, with the observed order of convergence.

Cases and error norms (the measurement of the matching test in tests/validation):

* dam break (config/dam_break.yaml): largest relative front error against Martin & Moyce
  (1952) for 0.4 <= T <= 2.5, each point with its +-0.05 error bar in T (bench.dam_break.full_run,
  measure.dam_break.front_error);
* Couette start-up (config/validation/couette.yaml): RMS of u - u_exact over the fluid at five
  times, relative to the plate speed V0, the largest of the five; u_exact the series solution
  of Morris, Fox & Zhu (1997) Eq. (21) (measure.couette.couette_startup);
* lid-driven cavity, Re = 100 (config/validation/cavity.yaml): largest deviation of the
  centreline velocities from Ghia, Ghia & Shin (1982), Shepard-interpolated at their stations
  and averaged over t = 10..15 s, relative to the lid speed;
* bearing capacity of a rough rigid strip footing pushed into cohesive Drucker-Prager soil
  (config/validation/bearing_capacity_cohesive.yaml, c = 30 kPa): |q_u / ((2 + pi) c) - 1|
  against Prandtl (1920), q_u the mean footing pressure over settlement 0.1-0.2 B
  (scoursph.measure.bearing.cohesive_prandtl; half domain where B/2 is a whole number of spacings).
  Each run also records q_u, ratio = q_u / ((2 + pi) c) and depth_corrected (the same window
  with Brinch Hansen's depth factor 1 + 0.4 s/B taken out) in the JSON.  The window's q_u
  includes the footing's embedment of 0.1-0.2 B, which Prandtl's surface footing lacks, so this
  error need not fall with dx and its observed order is not an order of convergence to Prandtl.
  The JSON's ``surface`` is the quantity Prandtl's solution gives, the plastic branch
  extrapolated to zero settlement (scoursph.measure.bearing.surface_pressure), the comparison of
  test_bearing_capacity.py's convergence check.

* Darcy permeameter (config/validation/seepage_darcy.yaml, L = 0.5 m, k = 1 cm/s, water and soil
  coupled): |k/k_input - 1| with k = q / i at mid-column (seepage.permeameter, as
  tests/validation/test_seepage.py) averaged over 1.5-3 s (bench.dam_break.seepage_run, the coupled rows
  of `scoursph bench`).  The discrete steady balance is Darcy's
  law exactly, so this error is the lattice error of the probe gradient and the flux band, not
  a discretisation error that must fall as dx^p.

Wall time is the stepping time of each run on 2 threads (Simulation.wall_time).  The observed
order p is the least-squares slope of log(error) against log(dx).

Adding a case: one function ``name(dx) -> dict`` (keys spacing, particles, steps, wall_s, error,
status, more allowed) decorated with ``@case("name", "error norm")``, and its spacings under
bench.accuracy in the study schema (schemas/study.schema.yaml; a default grid; a study config may set it).
"""
from __future__ import annotations

import datetime as _dt
import math
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from .. import reference
from ..constants import FLUID
from ..engine.simulation import Simulation, set_threads
from ..errors import SimulationUnstable
from ..kernel import shepard
from ..measure import bearing as _bearing
from ..measure.couette import couette_startup
from ..measure.dam_break import load_front_reference
from ..reference import load_reference_csv
from ..study.plots import observed_order
from .common import find, load_average, machine
from .dam_break import full_run, seepage_run

THREADS = 2
COUETTE_TIMES = (0.0225, 0.045, 0.1125, 0.225, 0.6)  # [s], as tests/validation/test_couette_poiseuille.py
CAVITY_TIMES = np.linspace(10.0, 15.0, 11)          # [s], as tests/validation/test_cavity.py
DARCY_T_END = 3.0                                   # [s] simulated; k is averaged over its second half

CASES: dict[str, tuple[Callable[[float], dict], str]] = {}   # name -> (run at dx [m], error norm)


def case(name: str, norm: str):
    """Register the decorated ``fn(dx) -> dict`` as the benchmark case ``name`` (the key of its
    grid under bench.accuracy) with the description ``norm`` of its error."""
    def register(fn):
        CASES[name] = (fn, norm)
        return fn
    return register


@case("dam_break", "max relative front error vs Martin & Moyce (1952), 0.4 <= T <= 2.5")
def dam_break(dx: float) -> dict:
    ref = load_front_reference(reference.path("martin_moyce_1952_front.csv"))
    r = full_run(find(None, "config/dam_break.yaml"), dx, 2.5, ref)
    return dict(spacing=dx, particles=r["particles"], steps=r["steps"], wall_s=r["wall_s"],
                error=r["max_rel_front_error"], status=r["status"])


def _run(config: str, dx: float, sample: Callable[[Simulation, float], float], times) -> dict:
    sim = Simulation(find(None, config), [f"particles.spacing={dx!r}"], threads=THREADS)
    errs, status = [], "ok"
    try:
        for t in times:
            sim.advance_to(t)
            errs.append(sample(sim, t))
    except SimulationUnstable as e:
        status = f"unstable: {e}"
    return dict(spacing=dx, particles=sim.n, steps=sim.steps, wall_s=sim.wall_time, status=status,
                samples=errs)


@case("couette", "max over 5 times of RMS(u - u_exact) / V0 (Morris et al. 1997)")
def couette(dx: float) -> dict:
    v0, gap, nu = 2.5e-5, 1e-3, 1e-6  # config/validation/couette.yaml

    def rms(sim, t):
        f = sim.type == FLUID
        return float(np.sqrt(np.mean((sim.vx[f] - couette_startup(sim.y[f], t, v0, gap, nu)) ** 2)) / v0)
    r = _run("config/validation/couette.yaml", dx, rms, COUETTE_TIMES)
    r["error"] = max(r.pop("samples")) if r["status"] == "ok" else math.nan
    return r


@case("cavity", "max |centreline velocity - Ghia et al. (1982)| / U, t = 10..15 s mean")
def cavity(dx: float) -> dict:
    gu = load_reference_csv(reference.path("ghia_1982_re100_u.csv"))
    gv = load_reference_csv(reference.path("ghia_1982_re100_v.csv"))
    iu, iv = (gu["y"] > 0) & (gu["y"] < 1), (gv["x"] > 0) & (gv["x"] < 1)
    h = 1.2 * dx  # particles.h_factor of cavity.yaml

    def centrelines(sim, t):
        f = sim.type == FLUID
        x, y = sim.x[f], sim.y[f]
        u = shepard(x, y, sim.vx[f], zip(np.full(iu.sum(), 0.5), gu["y"][iu]), h)
        v = shepard(x, y, sim.vy[f], zip(gv["x"][iv], np.full(iv.sum(), 0.5)), h)
        return np.concatenate([u, v])
    r = _run("config/validation/cavity.yaml", dx, centrelines, CAVITY_TIMES)
    if r["status"] == "ok":
        mean = np.mean(r.pop("samples"), axis=0)
        ref = np.concatenate([gu["u"][iu], gv["v"][iv]])
        r["error"] = float(np.abs(mean - ref).max())
    else:
        r.pop("samples")
        r["error"] = math.nan
    return r


@case("bearing", "|q_u / ((2 + pi) c) - 1| vs Prandtl (1920), q_u = mean footing pressure at settlement 0.1-0.2 B")
def bearing(dx: float) -> dict:
    try:
        r = _bearing.cohesive_prandtl(dx=dx, threads=THREADS)
    except SimulationUnstable as e:
        return dict(spacing=dx, particles=None, steps=None, wall_s=math.nan, error=math.nan,
                    status=f"unstable: {e}")
    return dict(spacing=dx, particles=r["n"], steps=r["steps"], wall_s=r["wall"], error=r["error"],
                status="ok", half_domain=r["half"], cohesion=r["cohesion"], q_u=r["q_u"],
                ratio=r["ratio"], depth_corrected=r["depth_corrected"], surface=r["surface"])


@case("darcy", "|k / k_input - 1|, k = q / i at mid-column of the falling-head permeameter, 1.5-3 s mean (k = 1 cm/s)")
def darcy(dx: float) -> dict:
    r = seepage_run(dx, THREADS, t_end=DARCY_T_END)
    err = abs(r["k_rel_error"]) if r["k_rel_error"] is not None else math.nan
    return dict(spacing=dx, particles=r["particles"], steps=r["steps"], wall_s=r["wall_s"], status=r["status"],
                error=err, k_input=r["k_input"], k_measured=r["k_measured"])


def run_accuracy(spacings: dict, log: Callable[[str], None] = lambda m: None) -> dict:
    result = dict(benchmark="accuracy", threads=THREADS,
                  date=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                  machine=dict(machine(), load_average_start=load_average()), cases={})
    before = set_threads(None)
    try:
        for case, dxs in spacings.items():
            fn, norm = CASES[case]
            runs = []
            for dx in sorted(dxs, reverse=True):
                log(f"bench_accuracy: {case} dx = {dx:g} m")
                runs.append(fn(dx))
            ok = [r for r in runs if r["status"] == "ok"]
            result["cases"][case] = dict(error_norm=norm, runs=runs,
                                         observed_order=observed_order([r["spacing"] for r in ok],
                                                                       [r["error"] for r in ok]))
    finally:
        set_threads(before)
    result["machine"]["load_average_end"] = load_average()
    return result


def accuracy_rows(result: dict) -> list[dict]:
    return [dict(case=c, spacing=r["spacing"], particles=r["particles"], steps=r["steps"], wall_s=r["wall_s"],
                 error=r["error"], observed_order=d["observed_order"], status=r["status"])
            for c, d in result["cases"].items() for r in d["runs"]]


def accuracy_table(result: dict) -> str:
    rows = ["| case | spacing [m] | particles | steps | wall [s] | error | observed order |",
            "|---|---|---|---|---|---|---|"]
    for r in accuracy_rows(result):
        rows.append(f"| {r['case']} | {r['spacing']:g} | {r['particles']} | {r['steps']} | {r['wall_s']:.2f} | "
                    f"{r['error']:.4g} | {r['observed_order']:.2f} |" + ("" if r["status"] == "ok" else f" {r['status']}"))
    return "\n".join(rows)


def accuracy_figure(result: dict, png: str | Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.6), dpi=110)
    for case, d in result["cases"].items():
        rs = [r for r in d["runs"] if r["status"] == "ok" and r["error"] > 0]
        ax.loglog([r["wall_s"] for r in rs], [r["error"] for r in rs], "o-",
                  label=f"{case} (order {d['observed_order']:.2f} in dx)")
        for r in rs:
            ax.annotate(f"{r['spacing']:g}", (r["wall_s"], r["error"]), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
    ax.set_xlabel(f"wall time on {THREADS} threads [s]")
    ax.set_ylabel("error (each case's norm) [1]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("error against run time (labels: dx [m])")
    fig.tight_layout()
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png)
    plt.close(fig)
    return Path(png)
