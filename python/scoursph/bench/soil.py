"""Soil benchmark: granular collapse speed (particle-steps/s) and runout, against water at the same size.

The granular collapse of config/validation/granular_collapse.yaml (a = H0/L0 = 0.5) at the
spacings ``SPACINGS`` (dx and dx/2).  For each spacing and thread count the first ``window``
simulated seconds are timed with output off; particle-steps/s counts every real particle (soil +
wall) per step over the stepping wall time.  The water figure at the same size is the dam break
(config/dam_break.yaml) with as many fluid particles as the collapse has soil particles, timed
the same way in the same sitting, and the ratio soil / water is reported (target >= 0.6).  Each
soil and water timing is repeated (``repeat``, interleaved) and the fastest of each is kept.
Then, on 2 threads, each spacing runs to ``t_end`` and the normalised runout
(L_inf - L0)/L0 is compared with the planar law 1.2 a (Lube et al. 2005; see
python/scoursph/data/reference/lube_2005_collapse.md and tests/validation/test_granular_collapse.py).
L_inf is the end of the deposit (measure.collapse.deposit_front: where it is thinner than 1 mm); the
foremost particle's runout is reported beside it (it follows the isolated particles beyond
the deposit, and does not converge with dx).
"""
from __future__ import annotations

import datetime as _dt
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from ..constants import SOIL
from ..engine.simulation import Simulation, set_threads
from ..errors import SimulationUnstable
from ..measure.collapse import deposit_front
from ..measure.dam_break import dambreak_scales
from ..scene.config import load_config
from .common import best, find, load_average, machine, time_stepping
from .dam_break import FULL_THREADS, spacing_for

SPACINGS = (0.0025, 0.00125)


def _collapse_geometry(cfg: dict) -> tuple[float, float]:
    """L0, H0 of the (first) soil block."""
    b = cfg["blocks"][0]
    return b["hi"][0] - b["lo"][0], b["hi"][1] - b["lo"][1]


def collapse_full(config: Path, dx: float, t_end: float) -> dict:
    sim = Simulation(config, [f"particles.spacing={dx!r}"], threads=FULL_THREADS)
    L0, H0 = _collapse_geometry(sim.config)
    status = "ok"
    try:
        sim.advance_to(t_end)
    except SimulationUnstable as e:
        status = f"unstable: {e}"
    soil = sim.type == SOIL
    runout = (deposit_front(sim.x[soil], dx * dx) - L0) / L0
    farthest = (float(sim.x[soil].max()) - L0) / L0
    law = 1.2 * H0 / L0
    return dict(spacing=dx, particles=sim.n, soil=int(soil.sum()), steps=sim.steps, t_end=sim.time,
                wall_s=sim.wall_time, particle_steps_per_s=sim.n * sim.steps / sim.wall_time if sim.wall_time else None,
                runout=runout, runout_farthest=farthest, runout_law=law, runout_rel_error=runout / law - 1.0, status=status)


def run_soil_bench(spacings: Sequence[float] = SPACINGS, threads: Sequence[int] = (1, 2), window: float = 0.05,
                   t_end: float = 0.7, config: str | None = None, water_config: str | None = None, repeat: int = 3,
                   log: Callable[[str], None] = lambda m: None) -> dict:
    """Soil vs water timing (each pair timed ``repeat`` times, interleaved, and the fastest of each
    kept: on a shared machine the run to run spread is 10-40 %), then the full runs."""
    if repeat < 1:
        raise ValueError(f"repeat must be >= 1, got {repeat}")
    config = find(config, "config/validation/granular_collapse.yaml")
    water = find(water_config, "config/dam_break.yaml")
    width, _, _ = dambreak_scales(load_config(water))
    result = dict(benchmark="granular_collapse", config=str(config), water_config=str(water), window_s=window,
                  t_end=t_end, repeat=repeat, date=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                  machine=dict(machine(), load_average_start=load_average()), timing=[], full=[])
    before = set_threads(None)
    try:
        for dx in spacings:
            for nt in threads:
                soil_rows, water_rows = [], []
                for k in range(repeat):
                    log(f"bench --soil: timing collapse dx = {dx:g} m on {nt} thread(s), first {window:g} s "
                        f"({k + 1}/{repeat})")
                    sim = Simulation(config, [f"particles.spacing={dx!r}"], threads=nt)
                    n_soil = int(np.sum(sim.type == SOIL))
                    soil_rows.append(dict(spacing=dx, soil=n_soil, **time_stepping(sim, window=window)))
                    log(f"bench --soil: timing dam break with {n_soil} fluid particles on {nt} thread(s)")
                    wsim = Simulation(water, [f"particles.spacing={spacing_for(n_soil, width)!r}"], threads=nt)
                    water_rows.append(dict(time_stepping(wsim, window=2.0 * window), fluid=int(wsim.diagnostics()["n_fluid"])))
                soil_row, water_row = best(soil_rows), best(water_rows)
                s, w = soil_row["particle_steps_per_s"], water_row["particle_steps_per_s"]
                result["timing"].append(dict(soil_row, water=water_row, ratio=s / w if s and w else None,
                                             soil_all=[r["particle_steps_per_s"] for r in soil_rows],
                                             water_all=[r["particle_steps_per_s"] for r in water_rows]))
        for dx in spacings:
            log(f"bench --soil: full collapse run dx = {dx:g} m to t = {t_end:g} s on {FULL_THREADS} threads")
            result["full"].append(collapse_full(config, dx, t_end))
    finally:
        set_threads(before)
    full = result["full"]
    if len(full) >= 2:
        result["runout_change_dx_half"] = full[1]["runout"] / full[0]["runout"] - 1.0
        result["runout_farthest_change_dx_half"] = full[1]["runout_farthest"] / full[0]["runout_farthest"] - 1.0
    result["machine"]["load_average_end"] = load_average()
    return result


def format_soil_table(result: dict) -> str:
    rows = [f"granular collapse (soil), output off, first {result['window_s']:g} s simulated; water = dam break "
            f"with as many fluid particles, same threads (particle-steps/s over the stepping wall time, the best "
            f"of {result.get('repeat', 1)} interleaved timings)",
            f"{'dx [m]':>8} {'soil':>6} {'particles':>9} {'threads':>7} {'steps':>6} {'wall [s]':>8} "
            f"{'soil p-steps/s':>15} {'water p-steps/s':>16} {'soil/water':>10}"]
    for r in result["timing"]:
        s, w = r["particle_steps_per_s"], r["water"]["particle_steps_per_s"]
        rows.append(f"{r['spacing']:>8g} {r['soil']:>6} {r['particles']:>9} {r['threads']:>7} {r['steps']:>6} "
                    f"{r['wall_s']:>8.2f} {s / 1e6 if s else float('nan'):>13.2f} M "
                    f"{w / 1e6 if w else float('nan'):>14.2f} M {r['ratio'] or float('nan'):>10.2f}"
                    + ("" if r["status"] == "ok" else f"  ({r['status']})"))
    rows.append("")
    rows.append(f"full runs to t = {result['t_end']:g} s on {FULL_THREADS} threads: runout (L_inf - L0)/L0 of the "
                f"deposit vs 1.2 a, and of the foremost particle")
    rows.append(f"{'dx [m]':>8} {'particles':>9} {'steps':>6} {'wall [s]':>8} {'p-steps/s':>11} {'runout':>7} "
                f"{'law':>5} {'error':>8} {'foremost':>8}")
    for r in result["full"]:
        pss = r["particle_steps_per_s"]
        rows.append(f"{r['spacing']:>8g} {r['particles']:>9} {r['steps']:>6} {r['wall_s']:>8.2f} "
                    f"{pss / 1e6 if pss else float('nan'):>9.2f} M {r['runout']:>7.3f} {r['runout_law']:>5.2f} "
                    f"{100 * r['runout_rel_error']:>+7.1f}% {r.get('runout_farthest', float('nan')):>8.3f}"
                + ("" if r["status"] == "ok" else f"  ({r['status']})"))
    if "runout_change_dx_half" in result:
        rows.append(f"runout change dx -> dx/2: {100 * result['runout_change_dx_half']:+.1f} % (deposit), "
                    f"{100 * result.get('runout_farthest_change_dx_half', float('nan')):+.1f} % (foremost particle)")
    return "\n".join(rows)
