"""Dam-break benchmark: speed (particle-steps/s) and accuracy (front vs Martin & Moyce 1952).

For each size (fluid particle count N, spacing a / sqrt(N) for the a = 0.6 m column of
config/dam_break.yaml) and thread count, the first ``window`` simulated seconds are timed with
output off.  Particle-steps/s counts every real particle (fluid + wall) per step, over the wall
time of the stepping alone (``Simulation.wall_time``), as PySPH and DualSPHysics count it.  Then, on 2 threads, each size runs to T = t sqrt(g/a) = 2.5 and
the front Z = z/a, sampled every 0.01 in T, is compared with the reference points in
0.4 <= T <= 2.5 (measure.dam_break.front_error, each point with its +-0.05 error bar in T, as in the
validation test): the largest relative error is reported with the wall time of that run.
"""
from __future__ import annotations

import datetime as _dt
import math
import os
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from .. import reference
from ..constants import FLUID, SCREEN, SOIL, WALL
from ..engine.simulation import Simulation, set_threads
from ..errors import SimulationUnstable
from ..measure.dam_break import dambreak_scales, front_error, front_position, load_front_reference
from ..scene.config import load_config
from .common import find, load_average, machine, time_stepping

SIZES = (3600, 14400, 57600)
SEEPAGE_SPACINGS = (0.01, 0.005)   # coupled Darcy permeameter (config/validation/seepage_darcy.yaml)
SEEPAGE_T_END = 1.5                # simulated seconds; k is measured over the second half
QUICK_SIZES = SIZES[:2]
FULL_THREADS = 2
T_SAMPLE = 0.01          # front sampling interval in T
ERR_WINDOW = (0.4, 2.5)  # T range of the reference points compared (measure.dam_break.front_error)


def spacing_for(n_fluid: int, width: float) -> float:
    """Spacing that fills a square column of the given width with about n_fluid particles."""
    return round(width / math.sqrt(n_fluid), 12)


def _make(config: Path, dx: float, threads: int) -> Simulation:
    return Simulation(config, overrides=[f"particles.spacing={dx!r}"], threads=threads)


def time_window(config: Path, dx: float, threads: int, window: float) -> dict:
    """Step the first `window` seconds without output; speed of the stepping."""
    sim = _make(config, dx, threads)
    n_fluid = int(sim.diagnostics()["n_fluid"])
    return dict(spacing=dx, fluid=n_fluid, **time_stepping(sim, window=window))


def full_run(config: Path, dx: float, t_end_T: float, ref: tuple | None) -> dict:
    """Run to T = t_end_T on FULL_THREADS threads, sampling the front; error vs the reference."""
    sim = _make(config, dx, FULL_THREADS)
    a, g, x_wall = dambreak_scales(sim.config)
    scale = math.sqrt(g / a)
    n_fluid = int(sim.diagnostics()["n_fluid"])
    Ts, Zs = [], []
    status = "ok"
    for T in np.arange(0.0, t_end_T + 1e-9, T_SAMPLE):
        try:
            if T > 0:
                sim.advance_to(T / scale)
        except SimulationUnstable as e:
            status = f"unstable: {e}"
            break
        Ts.append(sim.time * scale)
        Zs.append((front_position(sim.x, sim.type) - x_wall) / a)
    err = front_error(np.array(Ts), np.array(Zs), *ref, *ERR_WINDOW) if ref else None
    return dict(spacing=dx, threads=FULL_THREADS, particles=sim.n, fluid=n_fluid, steps=sim.steps,
                T_end=Ts[-1] if Ts else 0.0, wall_s=sim.wall_time,
                particle_steps_per_s=sim.n * sim.steps / sim.wall_time if sim.wall_time else None,
                max_rel_front_error=err, error_window_T=list(ERR_WINDOW), status=status,
                front=dict(T=[round(t, 6) for t in Ts], Z=[round(z, 6) for z in Zs]))


def seepage_run(dx: float, threads: int, t_end: float = SEEPAGE_T_END, config: Path | None = None) -> dict:
    """The coupled falling-head permeameter at spacing dx: particles of each phase, steps, wall
    time of the stepping, particle-steps/s, and the error of k = q / i at the middle section
    (averaged over the second half of the run) against the input k (tests/validation/test_seepage.py)."""
    from ..measure import seepage
    config = config or find(None, "config/validation/seepage_darcy.yaml")
    sim = Simulation(config, overrides=[f"particles.spacing={dx!r}"], threads=threads)
    k = sim.params["seepage_k"]
    counts = {name: int(np.sum(sim.type == t)) for name, t in (("water", FLUID), ("soil", SOIL), ("walls", WALL),
                                                                  ("screens", SCREEN))}
    ks, status = [], "ok"
    for t in np.linspace(t_end / 10, t_end, 10):
        try:
            sim.advance_to(t)
        except SimulationUnstable as e:
            status = f"unstable: {e}"
            break
        if t >= 0.5 * t_end - 1e-9:
            ks.append(seepage.permeameter(sim)["k"])
    wall = sim.wall_time
    return dict(spacing=dx, threads=set_threads(None), particles=sim.n, **counts, steps=sim.steps,
                sim_time=sim.time, wall_s=wall, particle_steps_per_s=sim.n * sim.steps / wall if wall else None,
                k_input=k, k_measured=float(np.mean(ks)) if ks else None,
                k_rel_error=float(np.mean(ks) / k - 1.0) if ks else None, status=status)


def run_bench(sizes: Sequence[int] | None = None, threads: Sequence[int] = (1, 2), quick: bool = False,
              config: str | os.PathLike | None = None, ref_csv: str | os.PathLike | None = None,
              window: float = 0.1, t_full: float = 2.5, log: Callable[[str], None] = lambda m: None,
              partial: Callable[[dict], None] | None = None, seepage: bool = True) -> dict:
    """Timing runs for every (size, threads) and a full accuracy run per size (see module doc).
    ``partial`` is called with the result so far after every run (to save long benchmarks)."""
    config = find(config, "config/dam_break.yaml")
    ref_path = Path(ref_csv) if ref_csv is not None else reference.path(reference.DAM_BREAK_FRONT)
    ref = load_front_reference(ref_path)
    sizes = list(sizes) if sizes else list(QUICK_SIZES if quick else SIZES)
    width, _, _ = dambreak_scales(load_config(config))
    result = dict(benchmark="dam_break", config=str(config), reference=str(ref_path) if ref else None,
                  window_s=window, column_width_m=width, T_full=t_full,
                  date=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                  machine=dict(machine(), load_average_start=load_average()), timing=[], full=[])
    before = set_threads(None)
    try:
        for n in sizes:
            dx = spacing_for(n, width)
            for nt in threads:
                log(f"bench: timing N = {n} (dx = {dx:g} m) on {nt} thread(s), first {window:g} s")
                result["timing"].append(dict(size=n, **time_window(config, dx, nt, window)))
                if partial:
                    partial(result)
        for n in sizes:
            dx = spacing_for(n, width)
            log(f"bench: full run N = {n} (dx = {dx:g} m) to T = {t_full:g} on {FULL_THREADS} threads")
            result["full"].append(dict(size=n, **full_run(config, dx, t_full, ref)))
            if partial:
                partial(result)
        result["seepage"] = []
        for dx in (SEEPAGE_SPACINGS[:1] if quick else SEEPAGE_SPACINGS) if seepage else ():
            for nt in threads:
                log(f"bench: coupled Darcy permeameter dx = {dx:g} m on {nt} thread(s), {SEEPAGE_T_END:g} s")
                result["seepage"].append(seepage_run(dx, nt))
                if partial:
                    partial(result)
    finally:
        set_threads(before)
    result["machine"]["load_average_end"] = load_average()
    return result


def format_table(result: dict) -> str:
    rows = [f"dam break, output off, first {result['window_s']:g} s simulated "
            f"(particles = fluid + wall; particle-steps/s over the stepping wall time)",
            f"{'fluid':>7} {'dx [m]':>8} {'particles':>9} {'threads':>7} {'steps':>6} {'wall [s]':>9} "
            f"{'particle-steps/s':>16}"]
    for r in result["timing"]:
        pss = r["particle_steps_per_s"]
        rows.append(f"{r['fluid']:>7} {r['spacing']:>8g} {r['particles']:>9} {r['threads']:>7} {r['steps']:>6} "
                    f"{r['wall_s']:>9.2f} {pss / 1e6 if pss else float('nan'):>14.2f} M"
                    + ("" if r["status"] == "ok" else f"  ({r['status']})"))
    rows.append("")
    lo, hi = ERR_WINDOW
    rows.append(f"full runs to T = {result['T_full']:g} on {FULL_THREADS} threads: front vs Martin & Moyce (1952)")
    rows.append(f"{'fluid':>7} {'dx [m]':>8} {'particles':>9} {'steps':>6} {'wall [s]':>9} "
                f"{'particle-steps/s':>16} {f'max rel err {lo:g}<=T<={hi:g}':>24}")
    for r in result["full"]:
        err = r["max_rel_front_error"]
        e = f"{100 * err:.2f} %" if err is not None and err == err else "n/a"
        pss = r["particle_steps_per_s"]
        rows.append(f"{r['fluid']:>7} {r['spacing']:>8g} {r['particles']:>9} {r['steps']:>6} {r['wall_s']:>9.2f} "
                    f"{pss / 1e6 if pss else float('nan'):>14.2f} M {e:>24}"
                    + ("" if r["status"] == "ok" else f"  ({r['status']})"))
    rows += _seepage_table(result)
    return "\n".join(rows)


def _seepage_table(result: dict) -> list:
    """Coupled Darcy rows, with the cost of a coupled particle-step over a water-only one (the
    dam-break timing at the same thread count and the nearest size)."""
    if not result.get("seepage"):
        return []
    rows = ["", f"coupled Darcy permeameter (config/validation/seepage_darcy.yaml), {SEEPAGE_T_END:g} s, output off; "
                "k error = k(q/i at mid-column) / k_input - 1",
            f"{'dx [m]':>8} {'water':>6} {'soil':>5} {'particles':>9} {'threads':>7} {'steps':>6} {'wall [s]':>9} "
            f"{'particle-steps/s':>16} {'cost/water-only':>15} {'k error':>8}"]
    for r in result["seepage"]:
        pss = r["particle_steps_per_s"]
        w = min((x for x in result["timing"] if x["threads"] == r["threads"] and x["particle_steps_per_s"]),
                key=lambda x: abs(x["particles"] - r["particles"]), default=None)
        ratio = w["particle_steps_per_s"] / pss if (w and pss) else float("nan")
        err = r["k_rel_error"]
        rows.append(f"{r['spacing']:>8g} {r['water']:>6} {r['soil']:>5} {r['particles']:>9} {r['threads']:>7} "
                    f"{r['steps']:>6} {r['wall_s']:>9.2f} {pss / 1e6 if pss else float('nan'):>14.2f} M "
                    f"{ratio:>14.2f}x {100 * err if err is not None else float('nan'):>7.2f}%"
                    + ("" if r["status"] == "ok" else f"  ({r['status']})"))
    return rows
