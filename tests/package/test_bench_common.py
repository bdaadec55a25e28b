"""The one timing of every benchmark (scoursph.bench.common.time_stepping): by simulated time or
by a number of steps after untimed warm-up steps, particle-steps/s = particles x timed steps /
timed wall time, and an unstable run reported as a status, not raised."""
import pytest

import scoursph
from scoursph.bench.common import time_scene, time_stepping

from scenes import REPO

DAM_BREAK = REPO / "config" / "dam_break.yaml"
SMALL = ["particles.spacing=0.04"]


def test_steps_after_warmup_count_only_the_timed_steps():
    r = time_scene(DAM_BREAK, SMALL, 1, steps=7, warmup=3)
    assert r["steps"] == 7 and r["status"] == "ok" and r["threads"] == 1
    assert r["particle_steps_per_s"] == pytest.approx(r["particles"] * 7 / r["wall_s"])
    assert r["cost_per_particle_step_s"] == pytest.approx(1.0 / r["particle_steps_per_s"])


def test_window_times_the_stepping_to_that_time():
    sim = scoursph.Simulation(DAM_BREAK, SMALL, threads=1)
    r = time_stepping(sim, window=0.01)
    assert r["sim_time"] == pytest.approx(0.01) and r["steps"] == sim.steps > 0
    assert r["wall_s"] == sim.wall_time


def test_an_unstable_run_is_a_status():
    r = time_scene(DAM_BREAK, SMALL + ["time.cfl=4.0", "materials.water.artificial_viscosity.alpha=0.0"], 1,
                   window=0.5)
    assert r["status"].startswith("unstable:") and r["sim_time"] < 0.5


@pytest.mark.parametrize("how", [{}, {"window": 0.01, "steps": 5}])
def test_window_or_steps_not_both(how):
    with pytest.raises(ValueError, match="either window or steps"):
        time_stepping(scoursph.Simulation(DAM_BREAK, SMALL, threads=1), **how)
