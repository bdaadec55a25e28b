"""What a run of a prepared :class:`Simulation` will take, before it is run (``scoursph check``).

The particles per kind, the time step and the condition that limits it are read from the
prepared engine, so they are the run's own.  The rest is estimated: the steps to time.end at
the initial time step (the force limit changes as the flow develops), the wall time from the
speed of a short timed burst of steps on this machine, the memory from the measured peak per
particle, and the output size from the particle count and the fields each frame writes.
"""
from __future__ import annotations

import math
import resource
import time as _time

import numpy as np

from ..constants import FLUID, SCREEN, SOIL, WALL, WALL_REPULSIVE
from ..scene.config import BYTES_PER_PARTICLE, section
from .simulation import DT_CONDITIONS, Simulation, set_threads

BURST_STEPS = 20  # steps of the timed burst the wall time is extrapolated from

# what each condition of sph_dt_limits bounds the step by (times time.cfl)
DT_FORMULAS = dict(sound="0.25 h/c0", force="0.25 sqrt(h/|a|max)", viscous="0.125 h^2/nu", elastic="0.25 h/c_p")

ALWAYS_WRITTEN = ("x", "y", "type", "id")  # the fields every frame holds (core/output_hdf5.c)
INT_FIELDS = ("type", "id")                # written as 4-byte integers; the others as 8-byte floats


def particles_by_kind(sim: Simulation) -> dict:
    """{kind: count} of the real particles now, kinds with none left out: water, the buffer
    particles of open boundaries (water the band holds), soil, wall (particle walls and wall
    blocks), body (the wall particles of rigid bodies), repulsive_wall, screen."""
    kind = sim.type
    buffer = sim.field_or_none("open_boundary")
    body = sim.field_or_none("body")
    in_buffer = (buffer > 0) if buffer is not None else np.zeros(len(kind), bool)
    in_body = (body > 0) if body is not None else np.zeros(len(kind), bool)
    masks = dict(water=(kind == FLUID) & ~in_buffer, open_boundary_buffer=(kind == FLUID) & in_buffer,
                 soil=kind == SOIL, wall=(kind == WALL) & ~in_body, body=(kind == WALL) & in_body,
                 repulsive_wall=kind == WALL_REPULSIVE, screen=kind == SCREEN)
    counts = {name: int(np.count_nonzero(m)) for name, m in masks.items()}
    return {name: c for name, c in counts.items() if c}


def time_step(sim: Simulation) -> dict:
    """The time step and what limits it: dt (time.dt when fixed, else the stability limit), the
    four conditions {name: seconds, inf where it does not apply}, the one that binds (the
    smallest: its value is the stability limit) and whether time.dt fixes the step instead."""
    limits = sim.dt_limits
    binding = min(DT_CONDITIONS, key=lambda k: limits[k])
    return dict(dt=sim.dt, dt_limit=sim.dt_limit, limited_by=binding, fixed=bool(sim.params["dt_fixed"]),
                limits=limits, cfl=sim.params["cfl"], soil_substeps=sim.params["soil_substeps"])


def steps_to_end(sim: Simulation, dt: float) -> int:
    """Steps from now to time.end at the step dt (an estimate when the force limit binds later)."""
    return math.ceil((float(sim.config["time"]["end"]) - sim.time) / dt)


def frame_count(t_end: float, interval: float) -> int:
    """Frames run() writes: the initial one and one per interval to t_end, the last landing on
    t_end (the tolerance of Simulation.run's loop)."""
    end = t_end * (1 - 1e-12)
    k = math.ceil(end / interval)
    if k > 1 and (k - 1) * interval >= end:
        k -= 1
    return 1 + k


def output_size(sim: Simulation) -> dict:
    """The HDF5 output's size, estimated from its per-particle data: frames x particles now x
    (8 bytes per float field + 4 per integer field); emitters, outflows and open boundaries
    change the count as the run goes, and HDF5's own overhead is left out."""
    fields = list(ALWAYS_WRITTEN) + [f for f in sim.output_fields() if f not in ALWAYS_WRITTEN]
    per_particle = sum(4 if f in INT_FIELDS else 8 for f in fields)
    t_end = float(sim.config["time"]["end"])
    frames = frame_count(t_end, float(section(sim.config, "output").get("interval", t_end)))
    per_frame = sim.n * per_particle
    return dict(path=str(sim.output_path()), fields=fields, frames=frames, bytes_per_frame=per_frame,
                bytes=frames * per_frame)


def memory() -> dict:
    """Memory of a run: the estimate of limits.max_particles's check (the measured peak per
    particle, here times the particles built) and the peak resident size of this process so far
    (the Python interpreter and the built scene included)."""
    return dict(bytes_per_particle=BYTES_PER_PARTICLE,
                peak_rss_bytes=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)


def timed_burst(sim: Simulation, steps: int) -> dict:
    """Take up to ``steps`` steps (not beyond time.end) and time them: {steps, seconds,
    particle_steps_per_s}.  This advances the simulation: read its state before."""
    t_end = float(sim.config["time"]["end"])
    before, t0 = sim.steps, _time.perf_counter()
    sim.advance_to(t_end, max_steps=steps)
    taken, seconds = sim.steps - before, _time.perf_counter() - t0
    rate = sim.n * taken / seconds if seconds > 0 else math.inf
    return dict(steps=taken, seconds=seconds, particle_steps_per_s=rate)


def preflight(sim: Simulation, burst_steps: int = BURST_STEPS) -> dict:
    """Everything ``scoursph check`` reports of a freshly prepared simulation: name, threads,
    particles, time_step, end, steps, wall, memory, output.  The state is read before the timed
    burst, which then advances the simulation by its steps."""
    n, kinds, step, out = sim.n, particles_by_kind(sim), time_step(sim), output_size(sim)
    steps = steps_to_end(sim, step["dt"])
    burst = timed_burst(sim, burst_steps)
    wall = steps * n / burst["particle_steps_per_s"] if burst["steps"] else None
    mem = dict(memory(), estimate_bytes=n * BYTES_PER_PARTICLE,
               limit_particles=section(sim.config, "limits")["max_particles"])
    return dict(name=sim.config["name"], threads=set_threads(None), particles=dict(total=n, by_kind=kinds),
                time_step=step, end=float(sim.config["time"]["end"]), steps=steps,
                wall=dict(estimate_s=wall, burst=burst), memory=mem, output=out)
