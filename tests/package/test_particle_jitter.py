"""particles.jitter (scene/builder.py): the water and soil particles of one realization moved
from their lattice sites, the walls kept; scour.lattice_jitter passes it on."""
import numpy as np
import pytest

import scoursph
from scoursph import ConfigError
from scoursph.constants import FLUID, SOIL, WALL
from scenes import REPO, still_water_over_soil


def jittered(amplitude, seed, spacing=0.01):
    cfg = still_water_over_soil(spacing=spacing, end=0.002)
    cfg["particles"]["jitter"] = dict(amplitude=amplitude, seed=seed)
    return scoursph.Simulation(cfg)


def by_id(sim, name):
    return sim.field(name)[np.argsort(sim.field("id"))]


def test_jitter_moves_water_and_soil_within_the_amplitude_and_keeps_walls():
    base, sim = scoursph.Simulation(still_water_over_soil(spacing=0.01, end=0.002)), jittered(0.2, 7)
    t = by_id(base, "type")
    assert np.array_equal(t, by_id(sim, "type"))
    dx, dy = by_id(sim, "x") - by_id(base, "x"), by_id(sim, "y") - by_id(base, "y")
    moving = (t == FLUID) | (t == SOIL)
    assert np.all(dx[t == WALL] == 0) and np.all(dy[t == WALL] == 0)
    assert np.abs(dx[moving]).max() <= 0.2 * 0.01 and np.abs(dy[moving]).max() <= 0.2 * 0.01
    assert np.abs(dx[moving]).max() > 0.15 * 0.01             # uniform offsets reach near the bound
    assert np.all(dx[moving] != 0)


def test_jitter_is_reproducible_from_its_seed_and_a_run_steps():
    a, b, c = jittered(0.1, 1), jittered(0.1, 1), jittered(0.1, 2)
    assert np.array_equal(by_id(a, "x"), by_id(b, "x"))
    assert not np.array_equal(by_id(a, "x"), by_id(c, "x"))
    a.advance_to(0.002)
    assert np.all(np.isfinite(a.field("x"))) and a.time == pytest.approx(0.002)
    zero = jittered(0.0, 5)
    assert np.array_equal(by_id(zero, "x"), by_id(scoursph.Simulation(still_water_over_soil(spacing=0.01, end=0.002)), "x"))


def test_bad_jitter_names_its_key():
    with pytest.raises(ConfigError, match="particles.jitter.amplitude"):
        jittered(0.3, 1)
    with pytest.raises(ConfigError, match="particles.jitter.seed"):
        jittered(0.1, -1)


def test_scour_lattice_jitter_is_the_scenes_particles_jitter():
    sim = scoursph.Simulation(REPO / "config" / "scour" / "B1.yaml",
                              ["scour.spacing=0.01", "scour.lattice_jitter={amplitude: 0.1, seed: 3}"])
    assert sim.config["particles"]["jitter"] == dict(amplitude=0.1, seed=3)
    plain = scoursph.Simulation(REPO / "config" / "scour" / "B1.yaml", ["scour.spacing=0.01"])
    assert "jitter" not in plain.config["particles"]
