"""Scour-case benchmark: the speed of a breakwater case with either way of holding its levels.

Scour case B1 (config/scour/B1.yaml) at the study's spacing dx = 5 mm, its overtopping started
early (scour.seepage_time = ``jet_start``) so that the timed window holds the jet, is stepped
for ``window`` simulated seconds with output off, for each ``reservoirs`` scene (particles: the
emitter-fed reservoir and the basin with their weirs; open: the open boundaries' bands, the
shorter water of scour.sea_length and land_length) and each ``substeps`` count of soil
substeps, on each thread count.  Each timing is repeated (``repeat``, interleaved over scenes and
substeps) and the fastest kept.  Reported: particles, steps, wall time, particle-steps/s,
simulated seconds per wall second, the wall time a whole case (the shipped seepage start-up +
overtopping) takes at that rate, the speed-up over the first scene and first substep count on the
same threads, and the thread scaling.

A peer (``peer_command``, a shell command printing a line ``RESULT {json}`` with
``particle_steps_per_s``, e.g. a PySPH dam break) may be timed in the same sitting, before and
after the scour timings; each row's rate is then also given as a ratio to the peer's best.
What the open scene changes in the results is checked in tests/validation/test_scour_seepage.py
and tests/validation/test_open_reservoirs_scour.py, what the substeps change in
tests/validation/test_soil_substeps.py.
"""
from __future__ import annotations

import datetime as _dt
import json
import subprocess
from typing import Callable, Sequence

from ..engine.simulation import Simulation, set_threads
from ..scene.breakwater import scour_defaults
from .common import best, find, load_average, machine, time_stepping

CASE_SECONDS = scour_defaults()["seepage_time"] + scour_defaults()["overflow_time"]


def time_peer(command: str, timeout: float = 1800) -> dict:
    """The peer's RESULT json (its particle_steps_per_s) from one run of ``command``."""
    r = subprocess.run(command, shell=True, capture_output=True, text=True, timeout=timeout)
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")]
    if r.returncode != 0 or not lines:
        raise RuntimeError(f"peer command {command!r} failed (exit {r.returncode}) or printed no RESULT line: "
                           f"{(r.stderr or r.stdout)[-500:]}")
    res = json.loads(lines[-1][len("RESULT "):])
    if not isinstance(res.get("particle_steps_per_s"), (int, float)):
        raise RuntimeError(f"peer command {command!r}: its RESULT has no particle_steps_per_s")
    return res


def run_scour_bench(case: str = "B1", spacing: float = 0.005, reservoirs: Sequence[str] = ("particles", "open"),
                    substeps: Sequence[int] = (4,), threads: Sequence[int] = (1, 2), window: float = 0.05,
                    jet_start: float = 0.02, repeat: int = 3, peer_command: str | None = None,
                    log: Callable[[str], None] = lambda m: None) -> dict:
    if repeat < 1:
        raise ValueError(f"repeat must be >= 1, got {repeat}")
    if not 0 < jet_start < window:
        raise ValueError(f"jet_start must lie in (0, window = {window}), got {jet_start}")
    config = find(None, f"config/scour/{case}.yaml")
    result = dict(benchmark="scour_case", config=str(config), case=case, spacing=spacing, window_s=window,
                  jet_start_s=jet_start, case_seconds=CASE_SECONDS, repeat=repeat,
                  date=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                  machine=dict(machine(), load_average_start=load_average()), timing=[], peer=None)
    peer_runs = []
    if peer_command:
        log(f"bench --scour: peer {peer_command!r} (before)")
        peer_runs.append(time_peer(peer_command))
    runs = [(r, k) for r in reservoirs for k in substeps]
    before = set_threads(None)
    try:
        for nt in threads:
            rows = {rk: [] for rk in runs}
            for rep in range(repeat):
                for res_mode, k in runs:
                    log(f"bench --scour: {case} dx = {spacing:g} m, reservoirs {res_mode}, {k} soil substep(s), "
                        f"{nt} thread(s), first {window:g} s ({rep + 1}/{repeat})")
                    sim = Simulation(config, [f"scour.spacing={spacing!r}", f"scour.soil_substeps={k}",
                                              f"scour.seepage_time={jet_start!r}", f"scour.reservoirs={res_mode}"],
                                     threads=nt)
                    rows[res_mode, k].append(dict(reservoirs=res_mode, soil_substeps=k,
                                                  water=int(sim.diagnostics()["n_fluid"]),
                                                  **time_stepping(sim, window=window)))
            for rk in runs:
                r = best(rows[rk])
                rate = r["sim_time"] / r["wall_s"] if r["wall_s"] else None
                result["timing"].append(dict(r, sim_s_per_wall_s=rate, case_wall_s=CASE_SECONDS / rate if rate else None,
                                             all=[x["particle_steps_per_s"] for x in rows[rk]]))
    finally:
        set_threads(before)
    if peer_command:
        log(f"bench --scour: peer {peer_command!r} (after)")
        peer_runs.append(time_peer(peer_command))
        result["peer"] = dict(command=peer_command, runs=peer_runs,
                              particle_steps_per_s=max(p["particle_steps_per_s"] for p in peer_runs))
    _ratios(result)
    result["machine"]["load_average_end"] = load_average()
    return result


def _ratios(result: dict) -> None:
    """speedup: over the first scene and substep count on the same threads (in wall time per
    case); scaling: over the same run on the fewest threads; peer_ratio: particle-steps/s over
    the peer's."""
    t = result["timing"]
    for r in t:
        base = next((b for b in t if b["threads"] == r["threads"]), None)
        if base and base["case_wall_s"] and r["case_wall_s"]:
            r["speedup"] = base["case_wall_s"] / r["case_wall_s"]
        same = [b for b in t if b["reservoirs"] == r["reservoirs"] and b["soil_substeps"] == r["soil_substeps"]]
        one = min(same, key=lambda b: b["threads"])
        if one["case_wall_s"] and r["case_wall_s"]:
            r["scaling"] = one["case_wall_s"] / r["case_wall_s"]
        if result["peer"] and r["particle_steps_per_s"]:
            r["peer_ratio"] = r["particle_steps_per_s"] / result["peer"]["particle_steps_per_s"]


def format_scour_table(result: dict) -> str:
    rows = [f"scour case {result['case']} at dx = {result['spacing']:g} m, output off, first {result['window_s']:g} s "
            f"simulated (jet from {result['jet_start_s']:g} s); the best of {result['repeat']} interleaved timings; "
            f"a case = {result['case_seconds']:g} s simulated",
            f"{'reservoirs':>10} {'substeps':>8} {'threads':>7} {'particles':>9} {'steps':>6} {'wall [s]':>8} "
            f"{'p-steps/s':>11} {'case [min]':>10} {'speed-up':>8} {'scaling':>7} {'/ peer':>6}"]
    nan = float("nan")
    for r in result["timing"]:
        pss, case = r["particle_steps_per_s"], r["case_wall_s"]
        rows.append(f"{r['reservoirs']:>10} {r['soil_substeps']:>8} {r['threads']:>7} {r['particles']:>9} {r['steps']:>6} "
                    f"{r['wall_s']:>8.2f} {pss / 1e6 if pss else nan:>9.2f} M {case / 60 if case else nan:>10.2f} "
                    f"{r.get('speedup', nan):>8.2f} {r.get('scaling', nan):>7.2f} {r.get('peer_ratio', nan):>6.2f}"
                    + ("" if r["status"] == "ok" else f"  ({r['status']})"))
    if result["peer"]:
        p = result["peer"]
        rows.append(f"peer: {p['command']}: {p['particle_steps_per_s'] / 1e6:.3f} M particle-steps/s (best of "
                    f"{len(p['runs'])}, before and after)")
    return "\n".join(rows)
