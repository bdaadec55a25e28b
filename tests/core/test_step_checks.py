"""The engine's blow-up detector (step_checks.c, after each second kick) stops runs that would
otherwise go on silently wrong (bench_stability's class: energy gain without a stop):
a closed scene whose mechanical energy E_k + E_p grows by more than stop.max_energy_gain of its
start (gravity and walls at rest can only take energy out), and any particle faster than the
scene's signal speed.  Open scenes (emitters, outflows, bodies, moving walls, body forces) are
not held to the energy bound."""
import pytest

import scoursph
from scoursph.errors import SimulationUnstable
from scoursph.scene.builder import is_closed

from scenes import REPO

CONFIG = REPO / "config"


@pytest.mark.parametrize("config,overrides", [
    ("dam_break.yaml", ["particles.spacing=0.03", "time.cfl=2.0", "materials.water.artificial_viscosity.alpha=0.0"]),
    ("validation/granular_collapse.yaml", ["particles.spacing=0.005", "time.cfl=4.0"]),
], ids=["dam_break_alpha0_cfl2", "collapse_cfl4"])
def test_energy_growth_stops_a_closed_scene(config, overrides):
    sim = scoursph.Simulation(CONFIG / config, overrides)
    assert sim.params["max_energy_gain"] == 0.05
    with pytest.raises(SimulationUnstable, match="mechanical energy E_k \\+ E_p grew by"):
        sim.advance_to(0.3)
    assert sim.time < 0.3


def test_a_stable_closed_scene_is_not_stopped():
    """The dam break as validated (alpha = 0.1, cfl 1) runs to its end: its energy only falls."""
    sim = scoursph.Simulation(CONFIG / "dam_break.yaml", ["particles.spacing=0.03", "time.end=0.3"])
    sim.advance_to(0.3)
    assert sim.time == pytest.approx(0.3)


def test_open_scenes_are_not_held_to_the_energy_bound():
    open_scene = scoursph.Simulation(CONFIG / "scour" / "B1.yaml", ["scour.spacing=0.02", "scour.sea_length=0.3"])
    assert not is_closed(open_scene.config) and open_scene.params["max_energy_gain"] == 0.0
    lid = scoursph.Simulation(CONFIG / "validation" / "cavity.yaml")
    assert not is_closed(lid.config) and lid.params["max_energy_gain"] == 0.0
    off = scoursph.Simulation(CONFIG / "dam_break.yaml", ["stop.max_energy_gain=0"])
    assert off.params["max_energy_gain"] == 0.0


def _drop_past_the_left_side(left):
    """A drop of two particles without gravity, put 0.4 dx beyond the left side (where no mirror
    ghost is made) and moving out at 1 m/s: it crosses dx/2 within ~1 ms."""
    sim = scoursph.Simulation(dict(
        name="drop", domain=dict(lo=[0.0, 0.0], hi=[0.2, 0.2]), particles=dict(spacing=0.01), gravity=[0.0, 0.0],
        materials=dict(water=dict(density=1000.0, sound_speed=20.0)),
        blocks=[dict(name="drop", material="water", shape="rectangle", lo=[0.08, 0.09], hi=[0.09, 0.11])],
        walls=dict(left=dict(type=left), right=dict(type="free_slip"), bottom=dict(type="free_slip"),
                   top=dict(type="free_slip")),
        time=dict(end=0.02), output=dict(interval=0.02)))
    lib = scoursph._core.lib
    x, vx = lib.sph_field_f64(sim._sim, b"x"), lib.sph_field_f64(sim._sim, b"vx")
    for i in range(sim.n):
        x[i] = -0.004
        vx[i] = -1.0
    return sim


def test_a_particle_through_a_free_slip_side_is_reflected():
    """A free-slip side is a symmetry plane: a particle that crosses it past dx/2 (where no
    mirror ghost holds it back) is reflected, position and velocity (boundary_ghosts.h,
    boundary_reflect_at_mirror_sides); through an open side the run stops, naming the particle."""
    sim = _drop_past_the_left_side("free_slip")
    assert sim.field("x").min() < 0.0
    sim.advance_to(0.02)                      # past -dx/2 within ~1 ms, then 19 mm back in
    x, vx = sim.field("x"), sim.field("vx")
    assert (x > 0.0).all() and (vx > 0.5).all(), (x, vx)
    with pytest.raises(SimulationUnstable, match="left the domain"):
        _drop_past_the_left_side("open").advance_to(0.02)
