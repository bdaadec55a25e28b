"""Stability benchmark (workflow target bench_stability): sweep the time-step factor (CFL),
the sound-speed factor c0 / v_max, the artificial viscosity alpha and, for soil, the artificial
stress epsilon; classify every run.

Scenes: the dam break (water) and the granular collapse (soil), coarse and short.  Classes:

* ``stable``: the run reached its end and every sampled state passes the independent checks;
* ``stopped``: the engine's own detector stopped it (NaN/Inf, density error above
  stop.max_density_error, a particle leaving the domain; also at sph_prepare) with its
  diagnostic;
* ``silently_wrong``: the run went on although a sampled state fails a check -- must never
  happen.  The checks, made here in Python on the state every ``SAMPLE`` s, independently of
  the engine: all fields finite; water density within stop.max_density_error of rho0; every
  water and soil particle inside the domain (+ dx/2); mechanical energy E_k + E_p not above its
  start by more than ENERGY_TOL of the initial potential energy above the floor (gravity only
  removes energy from a collapse: a gain is a blow-up the density check may miss).
"""
from __future__ import annotations

import datetime as _dt
import math
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from ..constants import FLUID, SOIL
from ..engine.simulation import Simulation, set_threads
from ..errors import ConfigError, SimulationUnstable
from .common import find, load_average, machine

SAMPLE = 0.05        # [s] between independent checks
ENERGY_TOL = 0.05    # [1] allowed gain of E_k + E_p, fraction of the initial E_p above the floor
THREADS = 2
SCENES = {
    "water": dict(config="config/dam_break.yaml",
                  knobs=dict(sound_speed_factor="materials.water.sound_speed_factor",
                             av_alpha="materials.water.artificial_viscosity.alpha")),
    "soil": dict(config="config/validation/granular_collapse.yaml",
                 knobs=dict(av_alpha="materials.soil.artificial_viscosity.alpha",
                            soil_as_eps="materials.soil.artificial_stress.epsilon")),
}
BASE = {"water": dict(sound_speed_factor=10.0, av_alpha=0.1), "soil": dict(av_alpha=0.1, soil_as_eps=0.3)}


def _energy(sim: Simulation, g: float, y0: float) -> tuple[float, float]:
    moving = (sim.type == FLUID) | (sim.type == SOIL)
    m = sim.mass[moving]
    ek = 0.5 * float(np.sum(m * (sim.vx[moving] ** 2 + sim.vy[moving] ** 2)))
    return ek, float(np.sum(m * g * (sim.y[moving] - y0)))


def check_state(sim: Simulation, e0: float, ep0: float, g: float) -> str | None:
    """The first failed independent check of the current state, or None."""
    cfg = sim.config
    moving = (sim.type == FLUID) | (sim.type == SOIL)
    for k in ("x", "y", "vx", "vy", "rho", "p"):
        if not np.all(np.isfinite(sim.field(k)[moving])):
            return f"non-finite {k} at t = {sim.time:.4g} s"
    water = sim.type == FLUID
    if water.any():
        err, bound = float(np.abs(sim.rho[water] / sim.params["rho0"] - 1).max()), sim.params["max_density_error"]
        if err > bound:
            return f"density error {err:.3g} > {bound} at t = {sim.time:.4g} s"
    lo, hi, tol = cfg["domain"]["lo"], cfg["domain"]["hi"], 0.5 * sim.params["dx"]
    x, y = sim.x[moving], sim.y[moving]
    if np.any((x < lo[0] - tol) | (x > hi[0] + tol) | (y < lo[1] - tol) | (y > hi[1] + tol)):
        return f"particle outside the domain at t = {sim.time:.4g} s"
    ek, ep = _energy(sim, g, lo[1])
    if ek + ep > e0 + ENERGY_TOL * ep0:
        return f"mechanical energy grew by {(ek + ep - e0) / ep0:.3g} of E_p0 at t = {sim.time:.4g} s"
    return None


def classify(config: Path, overrides: Sequence[str], t_end: float) -> dict:
    try:
        sim = Simulation(config, list(overrides) + [f"time.end={t_end!r}"], threads=THREADS)
    except ConfigError as e:
        if "<initial state>" in str(e):
            return dict(status="stopped", message=str(e), t_reached=0.0, steps=0, particles=None)
        raise
    g = math.hypot(*sim.config["gravity"])
    ek0, ep0 = _energy(sim, g, sim.config["domain"]["lo"][1])
    out = dict(particles=sim.n)
    try:
        for t in np.arange(SAMPLE, t_end + 1e-12, SAMPLE):
            sim.advance_to(min(t, t_end))
            bad = check_state(sim, ek0 + ep0, ep0, g)
            if bad:
                return dict(out, status="silently_wrong", message=bad, t_reached=sim.time, steps=sim.steps)
    except SimulationUnstable as e:
        return dict(out, status="stopped", message=str(e), t_reached=sim.time, steps=sim.steps)
    return dict(out, status="stable", message="", t_reached=sim.time, steps=sim.steps, wall_s=sim.wall_time)


def grid(scene: str, cfl: Sequence[float], **axes) -> list[dict]:
    """Runs of one scene: CFL x each knob (the other knobs at BASE)."""
    runs = []
    for knob, values in axes.items():
        for v in values:
            for c in cfl:
                runs.append(dict(BASE[scene], cfl=c, **{knob: v}, swept=knob))
    seen, out = set(), []
    for r in runs:
        key = tuple(sorted((k, v) for k, v in r.items() if k != "swept"))
        if key not in seen:
            seen.add(key)
            out.append(r)
    return out


def run_stability(cfl, sound_speed_factor, av_alpha, soil_as_eps, water_spacing, water_end, soil_spacing,
                  soil_end, log: Callable[[str], None] = lambda m: None) -> dict:
    plan = {"water": (grid("water", cfl, sound_speed_factor=sound_speed_factor, av_alpha=av_alpha),
                      water_spacing, water_end),
            "soil": (grid("soil", cfl, av_alpha=av_alpha, soil_as_eps=soil_as_eps), soil_spacing, soil_end)}
    result = dict(benchmark="stability", threads=THREADS, sample_s=SAMPLE, energy_tol=ENERGY_TOL, base=BASE,
                  date=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                  machine=dict(machine(), load_average_start=load_average()), runs=[])
    before = set_threads(None)
    try:
        for scene, (runs, dx, t_end) in plan.items():
            config = find(None, SCENES[scene]["config"])
            for r in runs:
                over = [f"particles.spacing={dx!r}", f"time.cfl={r['cfl']!r}"]
                over += [f"{SCENES[scene]['knobs'][k]}={r[k]!r}" for k in SCENES[scene]["knobs"]]
                res = classify(config, over, t_end)
                log(f"bench_stability: {scene} {r}: {res['status']} {res['message'][:100]}")
                result["runs"].append(dict(scene=scene, spacing=dx, t_end=t_end, **r, **res))
    finally:
        set_threads(before)
    result["largest_stable_cfl"] = largest_stable_cfl(result)
    result["silently_wrong"] = sum(r["status"] == "silently_wrong" for r in result["runs"])
    result["machine"]["load_average_end"] = load_average()
    return result


def largest_stable_cfl(result: dict) -> dict:
    """Per scene, the largest CFL factor that is stable at the base knobs (and at every smaller
    CFL of the sweep)."""
    out = {}
    for scene in SCENES:
        base = [r for r in result["runs"] if r["scene"] == scene
                and all(r[k] == v for k, v in BASE[scene].items())]
        best = None
        for r in sorted(base, key=lambda r: r["cfl"]):
            if r["status"] != "stable":
                break
            best = r["cfl"]
        out[scene] = best
    return out


def stability_table(result: dict) -> str:
    rows = ["| scene | swept | cfl | c0/v_max | alpha | as eps | class | t reached [s] | diagnostic |",
            "|---|---|---|---|---|---|---|---|---|"]
    for r in result["runs"]:
        msg = r["message"][:90].replace("|", "/")
        rows.append(f"| {r['scene']} | {r['swept']} | {r['cfl']:g} | {r.get('sound_speed_factor', '')} | "
                    f"{r['av_alpha']:g} | {r.get('soil_as_eps', '')} | {r['status']} | {r['t_reached']:.3g} | "
                    f"{msg} |")
    return "\n".join(rows)


CLASSES = ("stable", "stopped", "silently_wrong")
COLOURS = ("tab:green", "tab:orange", "tab:red")


def stability_figure(result: dict, png: str | Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [(s, k) for s in SCENES for k in SCENES[s]["knobs"]]
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.6), dpi=110, squeeze=False)
    for ax, (scene, knob) in zip(axes[0], panels):
        others = {k: v for k, v in BASE[scene].items() if k != knob}  # the other knobs at base
        rs = [r for r in result["runs"] if r["scene"] == scene and all(r[k] == v for k, v in others.items())]
        for cls, col in zip(CLASSES, COLOURS):
            sel = [r for r in rs if r["status"] == cls]
            ax.scatter([r["cfl"] for r in sel], [r[knob] for r in sel], c=col, s=90, marker="s", label=cls)
        ax.set_xlabel("CFL factor [1]")
        ax.set_ylabel({"sound_speed_factor": "c0 / v_max [1]", "av_alpha": "artificial viscosity alpha [1]",
                       "soil_as_eps": "artificial stress epsilon [1]"}[knob])
        ax.set_title(f"{scene}", fontsize=9)
        ax.grid(True, alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper right", fontsize=7, ncol=3)
    fig.suptitle("stability map: each run's class (other knobs at their base values)", fontsize=9, x=0.3)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png)
    plt.close(fig)
    return Path(png)
