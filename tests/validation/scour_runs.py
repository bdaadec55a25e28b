"""Runs of the shipped scour cases (config/scour) for the validation modules: each case a
`python -m scoursph run` process on one thread, two side by side (the machine's two cores), its
log beside its output."""
from __future__ import annotations

import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from scoursph.measure.scour import scour_dataset

from .reference import CONFIG


def run_case(out: Path, name: str, case: str, args=(), timeout: float = 2400, surface: str = "particle_top"):
    """Case ``case`` run into out/name with the extra CLI ``args``; its scour dataset, SD and SW
    read from ``surface`` (scour.scour_dataset; the modules' tolerances are argued for the
    particle_top surface's steps of dx)."""
    log = out / f"{name}.log"
    with open(log, "w") as f:
        r = subprocess.run([sys.executable, "-m", "scoursph", "run", str(CONFIG / "scour" / f"{case}.yaml"),
                            "--out", str(out / name), "--threads", "1", *args], stdout=f, stderr=subprocess.STDOUT,
                           env=dict(os.environ, OMP_NUM_THREADS="1"), stdin=subprocess.DEVNULL, timeout=timeout)
    assert r.returncode == 0, log.read_text()[-2000:]
    return scour_dataset(out / name / f"scour_{case}.h5", surface=surface)


def run_cases(out: Path, runs: dict, timeout: float = 2400) -> dict:
    """{name: dataset} of runs = {name: (case, args)}, two at a time, in the given order."""
    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(pool.map(lambda n: (n, run_case(out, n, runs[n][0], runs[n][1], timeout)), runs))


def start_up_mean(ds, var: str) -> float:
    """Mean of var over the last 0.2 s of the seepage start-up (before the overtopping)."""
    return float(ds[var].sel(time=slice(-0.2 - 1e-9, 0.0)).mean())
