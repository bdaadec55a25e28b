"""What the benchmarks share: where their configs are, the machine they ran on, the timing of a
stepping window, the pick of the fastest of repeated timings, and the JSON they write."""
from __future__ import annotations

import json
import os
import platform
import subprocess
from pathlib import Path

from ..engine.simulation import Simulation, set_threads
from ..errors import SimulationUnstable

REPO = Path(__file__).resolve().parents[3]


def find(path: str | os.PathLike | None, default: str) -> Path:
    """A given path as is; the default relative to the working directory, else to the repository."""
    if path is not None:
        return Path(path)
    p = Path(default)
    return p if p.exists() else REPO / default


def time_stepping(sim: Simulation, *, window: float | None = None, steps: int | None = None,
                  warmup: int = 0) -> dict:
    """The one timing of every benchmark: step ``sim`` with output off, either to t = ``window``
    or ``steps`` steps after ``warmup`` untimed ones (first touch of the arrays, caches).
    Threads, particles, timed steps, simulated time, wall time of the timed stepping alone
    (Simulation.wall_time), particle-steps/s = real particles (moving + wall) x steps / wall, as
    PySPH and DualSPHysics count it, its inverse (cost per particle-step) and whether it stayed
    stable."""
    if (window is None) == (steps is None):
        raise ValueError("time_stepping: give either window or steps")
    status = "ok"
    w0 = s0 = 0
    try:
        if warmup:
            sim.step(warmup)
        w0, s0 = sim.wall_time, sim.steps
        sim.advance_to(window) if window is not None else sim.step(steps)
    except SimulationUnstable as e:
        status = f"unstable: {e}"
    wall, n_steps = sim.wall_time - w0, sim.steps - s0
    rate = sim.n * n_steps / wall if wall > 0 else None
    return dict(threads=set_threads(None), particles=sim.n, steps=n_steps, sim_time=sim.time, wall_s=wall,
                particle_steps_per_s=rate, cost_per_particle_step_s=1.0 / rate if rate else None, status=status)


def time_scene(config: str | os.PathLike | dict, overrides: list, threads: int, **how) -> dict:
    """Build the scene ``config`` with ``overrides`` on ``threads`` threads and time it
    (time_stepping with ``how``: window, or steps and warmup)."""
    return time_stepping(Simulation(config, overrides, threads=threads), **how)


def load_average() -> list | None:
    """1, 5 and 15 minute load averages: other work on the cores skews the timings."""
    return [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None


def machine() -> dict:
    """The platform, Python, cores, OpenMP settings and git commit a timing was taken on."""
    info = dict(platform=platform.platform(), python=platform.python_version(), cpus=os.cpu_count(),
                omp_num_threads=os.environ.get("OMP_NUM_THREADS"), omp_wait_policy=os.environ.get("OMP_WAIT_POLICY"))
    try:
        info["git_commit"] = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True,
                                            text=True, timeout=5).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        info["git_commit"] = None
    return info


def best(rows: list) -> dict:
    """The fastest of repeated timings of one run (the least disturbed by other load)."""
    ok = [r for r in rows if r["particle_steps_per_s"]]
    return dict(max(ok, key=lambda r: r["particle_steps_per_s"]) if ok else rows[0], repeats=len(rows))


def write_json(result: dict, path: str | os.PathLike) -> Path:
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps(result, indent=1) + "\n")
    return p
