"""Scour-case benchmark: the speed of a breakwater case with and without multi-rate stepping.

Scour case B1 (config/scour/B1.yaml) at the study's spacing dx = 5 mm, its overtopping started
early (scour.seepage_time = ``jet_start``) so that the timed window holds the jet, is stepped
for ``window`` simulated seconds with output off, with ``scour.soil_substeps`` = 1 (every force
at the soil's P-wave limit) and the shipped 4 (the soil's own forces in 4 substeps of the water's
step; integrator_substeps.c), on each thread count.  Each timing is repeated (``repeat``,
interleaved) and the fastest kept.  Reported: particles, steps, wall time, particle-steps/s,
simulated seconds per wall second, the wall time a whole case (the shipped seepage start-up,
0.5 s with the raised start-up permeability, + 2.0 s of overtopping) would take at that rate,
and the speed-up of the substeps.  What the substeps
change in the results is checked in tests/validation/test_soil_substeps.py and
tests/validation/test_scour_trends.py.
"""
from __future__ import annotations

import datetime as _dt
from typing import Callable, Sequence

from ..engine.simulation import Simulation, set_threads
from ..scene.breakwater import scour_defaults
from .common import best, find, load_average, machine, time_stepping

CASE_SECONDS = scour_defaults()["seepage_time"] + scour_defaults()["overflow_time"]


def run_scour_bench(case: str = "B1", spacing: float = 0.005, substeps: Sequence[int] = (1, 4),
                    threads: Sequence[int] = (1, 2), window: float = 0.05, jet_start: float = 0.02, repeat: int = 2,
                    log: Callable[[str], None] = lambda m: None) -> dict:
    if repeat < 1:
        raise ValueError(f"repeat must be >= 1, got {repeat}")
    if not 0 < jet_start < window:
        raise ValueError(f"jet_start must lie in (0, window = {window}), got {jet_start}")
    config = find(None, f"config/scour/{case}.yaml")
    result = dict(benchmark="scour_case", config=str(config), case=case, spacing=spacing, window_s=window,
                  jet_start_s=jet_start, case_seconds=CASE_SECONDS, repeat=repeat,
                  date=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                  machine=dict(machine(), load_average_start=load_average()), timing=[])
    before = set_threads(None)
    try:
        for nt in threads:
            rows = {k: [] for k in substeps}
            for rep in range(repeat):
                for k in substeps:
                    log(f"bench --scour: {case} dx = {spacing:g} m, {k} soil substep(s), {nt} thread(s), "
                        f"first {window:g} s ({rep + 1}/{repeat})")
                    sim = Simulation(config, [f"scour.spacing={spacing!r}", f"scour.soil_substeps={k}",
                                              f"scour.seepage_time={jet_start!r}"], threads=nt)
                    rows[k].append(dict(soil_substeps=k, water=int(sim.diagnostics()["n_fluid"]),
                                        **time_stepping(sim, window=window)))
            for k in substeps:
                r = best(rows[k])
                rate = r["sim_time"] / r["wall_s"] if r["wall_s"] else None
                result["timing"].append(dict(r, sim_s_per_wall_s=rate, case_wall_s=CASE_SECONDS / rate if rate else None,
                                             all=[x["particle_steps_per_s"] for x in rows[k]]))
    finally:
        set_threads(before)
    for r in result["timing"]:
        base = next((b for b in result["timing"] if b["threads"] == r["threads"] and b["soil_substeps"] == 1), None)
        if base and base["sim_s_per_wall_s"] and r["sim_s_per_wall_s"]:
            r["speedup"] = r["sim_s_per_wall_s"] / base["sim_s_per_wall_s"]
    result["machine"]["load_average_end"] = load_average()
    return result


def format_scour_table(result: dict) -> str:
    rows = [f"scour case {result['case']} at dx = {result['spacing']:g} m, output off, first {result['window_s']:g} s "
            f"simulated (jet from {result['jet_start_s']:g} s); the best of {result['repeat']} interleaved timings; "
            f"a case = {result['case_seconds']:g} s simulated",
            f"{'substeps':>8} {'threads':>7} {'particles':>9} {'steps':>6} {'wall [s]':>8} {'p-steps/s':>11} "
            f"{'sim s/wall s':>12} {'case [min]':>10} {'speed-up':>8}"]
    for r in result["timing"]:
        pss, case = r["particle_steps_per_s"], r["case_wall_s"]
        rows.append(f"{r['soil_substeps']:>8} {r['threads']:>7} {r['particles']:>9} {r['steps']:>6} {r['wall_s']:>8.2f} "
                    f"{pss / 1e6 if pss else float('nan'):>9.2f} M {r['sim_s_per_wall_s'] or float('nan'):>12.4f} "
                    f"{case / 60 if case else float('nan'):>10.1f} {r.get('speedup', float('nan')):>8.2f}"
                    + ("" if r["status"] == "ok" else f"  ({r['status']})"))
    return "\n".join(rows)
