"""Results do not depend on the number of OpenMP threads (fluid_wcsph.c, soil_sph.c,
coupling_seepage.c: every loop is a gather over neighbours in cell order; reductions are max or
serial; a rigid body's contact force is stored per soil particle and summed serially,
rigid_body.c)."""
import numpy as np
import pytest

import scoursph
from scoursph.engine.simulation import set_threads

from scenes import DAM_BREAK_YAML, box_scene, footing_scene

FIELDS = ("x", "y", "vx", "vy", "rho", "p")
EXTRA = ("sxx", "syy", "szz", "sxy", "porosity")


def run_with(threads, cfg, steps):
    assert set_threads(threads) == threads
    sim = scoursph.Simulation(cfg)
    sim.step(steps)
    state = {k: sim.field(k).copy() for k in FIELDS + ("id", "type")}
    for k in EXTRA:   # soil stress and porosity where the scene has them
        if sim.field_or_none(k) is not None:
            state[k] = sim.field(k).copy()
    state["time"], state["diag"] = sim.time, sim.diagnostics()
    return state


def assert_identical(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if k in ("time", "diag"):
            continue
        assert np.array_equal(a[k], b[k]), f"{k} differs between 1 and 2 threads"
    assert a["time"] == b["time"]
    assert a["diag"] == b["diag"]


def dam_break():
    # the shipped dam break at spacing 0.02: 30 x 30 water column, no-slip dummy walls
    return scoursph.load_config(DAM_BREAK_YAML, ["particles.spacing=0.02"])


def periodic_summation():
    # summation density, periodic on x, mirrors on y, gravity and shearing blocks
    blocks = [
        dict(name="a", material="water", shape="rectangle", lo=[0.0, 0.0], hi=[0.2, 0.1], velocity=[0.5, 0.1]),
        dict(name="b", material="water", shape="rectangle", lo=[0.2, 0.0], hi=[0.4, 0.1], velocity=[-0.5, 0.0]),
        dict(name="c", material="water", shape="rectangle", lo=[0.0, 0.1], hi=[0.4, 0.2], velocity=[0.0, -0.2]),
    ]
    return box_scene(hi=(0.4, 0.2), blocks=blocks, gravity=(0.0, -9.81),
                     walls=dict(left="periodic", right="periodic", bottom="free_slip", top="free_slip"))


def seepage_heave():
    # water and soil coupled (core/coupling_seepage.c): saturated soil on a screen in a U-tube
    # with no-slip walls, free-slip mirrors and a constant-level outflow
    return scoursph.load_config(DAM_BREAK_YAML.parent / "validation" / "seepage_heave.yaml")


def seepage_heave_substeps():
    # the same with a stiff soil stepped at 4 substeps per water step (multi-rate stepping)
    return scoursph.load_config(DAM_BREAK_YAML.parent / "validation" / "seepage_heave.yaml",
                                ["materials.soil.young_modulus=1.0e+7", "time.soil_substeps=4"])


@pytest.mark.parametrize("scene, steps, vmin", [(dam_break, 300, 0.1), (periodic_summation, 300, 0.1),
                                               (seepage_heave, 300, 0.01), (seepage_heave_substeps, 300, 0.01)],
                         ids=["dam_break", "periodic_summation", "seepage", "seepage_substeps"])
def test_one_and_two_threads_agree_bitwise(restore_threads, scene, steps, vmin):
    one = run_with(1, scene(), steps)
    two = run_with(2, scene(), steps)
    assert one["diag"]["step"] == steps
    # the run went somewhere: particles moved and were reordered
    assert one["diag"]["max_speed"] > vmin
    assert not np.array_equal(one["id"], np.sort(one["id"]))
    assert_identical(one, two)


def test_footing_force_one_and_two_threads_agree_bitwise(restore_threads):
    # a footing pushed into soil next to a free-slip mirror (so mirrored body particles act
    # too): the particle state and the contact force at every 50 steps must be bitwise equal
    def run(threads):
        assert set_threads(threads) == threads
        cfg = footing_scene()
        cfg["bodies"][0].update(lo=[0.0, 0.06], hi=[0.04, 0.09])
        sim = scoursph.Simulation(cfg)
        forces = []
        for _ in range(8):
            sim.step(50)
            forces.append(sim.body_state("footing"))
        return forces, {k: sim.field(k).copy() for k in FIELDS + ("id", "sxx", "syy", "sxy")}
    f1, s1 = run(1)
    f2, s2 = run(2)
    assert f1[-1]["fy"] > 0 and abs(f1[-1]["fx"]) > 0   # the mirror side pushes sideways
    assert not np.array_equal(s1["id"], np.sort(s1["id"]))
    assert f1 == f2
    for k in s1:
        assert np.array_equal(s1[k], s2[k]), f"{k} differs between 1 and 2 threads"
