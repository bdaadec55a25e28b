"""Speed benchmark (workflow target bench_speed): particle-steps/s of a water scene (the dam
break, config/dam_break.yaml), a soil scene (the granular collapse,
config/validation/granular_collapse.yaml) and a coupled water-soil scene (the falling-head
permeameter, config/validation/seepage_darcy.yaml) at several sizes on each thread count.

Each run builds the scene at one spacing, takes WARMUP steps untimed, then times ``steps``
steps with output off (bench.common.time_stepping, the timing of every benchmark).
"""
from __future__ import annotations

import datetime as _dt
from pathlib import Path
from typing import Callable, Sequence

from ..engine.simulation import set_threads
from .common import find, load_average, machine, time_scene

WARMUP = 10
SCENES = {"water": "config/dam_break.yaml", "soil": "config/validation/granular_collapse.yaml",
          "coupled": "config/validation/seepage_darcy.yaml"}


def run_speed(water_spacings: Sequence[float], soil_spacings: Sequence[float], threads: Sequence[int] = (1, 2),
              steps: int = 300, log: Callable[[str], None] = lambda m: None,
              coupled_spacings: Sequence[float] = ()) -> dict:
    result = dict(benchmark="speed", steps=steps, warmup=WARMUP,
                  date=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                  machine=dict(machine(), load_average_start=load_average()), runs=[])
    before = set_threads(None)
    try:
        for scene, spacings in (("water", water_spacings), ("soil", soil_spacings), ("coupled", coupled_spacings)):
            config = find(None, SCENES[scene])
            for dx in spacings:
                for nt in threads:
                    log(f"bench_speed: {scene} dx = {dx:g} m on {nt} thread(s), {steps} steps")
                    result["runs"].append(dict(scene=scene, config=str(config), spacing=dx,
                                               **time_scene(config, [f"particles.spacing={dx!r}"], nt,
                                                            steps=steps, warmup=WARMUP)))
    finally:
        set_threads(before)
    result["machine"]["load_average_end"] = load_average()
    return result


def speed_table(result: dict) -> str:
    rows = ["| scene | spacing [m] | particles | threads | steps | wall [s] | particle-steps/s | cost [ns/particle-step] |",
            "|---|---|---|---|---|---|---|---|"]
    for r in result["runs"]:
        rate = r.get("particle_steps_per_s")
        rows.append(f"| {r['scene']} | {r['spacing']:g} | {r['particles']} | {r['threads']} | {r.get('steps', '')} | "
                    f"{r.get('wall_s', float('nan')):.3f} | {rate / 1e6 if rate else float('nan'):.2f} M | "
                    f"{1e9 / rate if rate else float('nan'):.0f} |" + ("" if r["status"] == "ok" else f" {r['status']}"))
    return "\n".join(rows)


def speed_figure(result: dict, png: str | Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 4.2), dpi=110)
    keys = sorted({(r["scene"], r["threads"]) for r in result["runs"] if r.get("particle_steps_per_s")})
    for scene, nt in keys:
        rs = sorted((r for r in result["runs"] if r["scene"] == scene and r["threads"] == nt
                     and r.get("particle_steps_per_s")), key=lambda r: r["particles"])
        ax.plot([r["particles"] for r in rs], [1e9 / r["particle_steps_per_s"] for r in rs],
                {"water": "o-", "soil": "s--"}.get(scene, "^:"), label=f"{scene}, {nt} thread(s)")
    ax.set_xscale("log")
    ax.set_xlabel("particles [1]")
    ax.set_ylabel("cost per particle-step [ns]")
    ax.set_ylim(bottom=0)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"stepping cost, {result['steps']} steps per run, output off")
    fig.tight_layout()
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png)
    plt.close(fig)
    return Path(png)


__all__ = ["run_speed", "speed_table", "speed_figure"]
