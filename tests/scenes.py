"""Scene builders shared by the scoursph tests (imported as `scenes`; conftest.py puts tests/
on sys.path).

Scenes are built as plain config dicts (config/schemas/scene.schema.yaml) so each test sees
exactly the geometry it checks; only tests of the shipped file read config/dam_break.yaml.
"""
from __future__ import annotations

import copy
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DAM_BREAK_YAML = REPO / "config" / "dam_break.yaml"
SIDES = ("left", "right", "bottom", "top")


def box_scene(*, walls="periodic", density="summation", lo=(0.0, 0.0), hi=(0.2, 0.1), spacing=0.01,
              gravity=(0.0, 0.0), blocks=None, sound_speed=20.0, end=0.1, **water):
    """A box filled with water (or with ``blocks``); ``walls`` is one type or a dict per side."""
    if isinstance(walls, str):
        walls = {s: walls for s in SIDES}
    if blocks is None:
        blocks = [dict(name="water", material="water", shape="rectangle", lo=list(lo), hi=list(hi))]
    return dict(
        name="box",
        domain=dict(lo=list(lo), hi=list(hi)),
        particles=dict(spacing=spacing),
        density=density,
        gravity=list(gravity),
        materials=dict(water=dict(density=1000.0, sound_speed=sound_speed, **water)),
        blocks=copy.deepcopy(blocks),
        walls={s: dict(type=walls[s]) for s in SIDES},
        time=dict(end=end),
    )


def tank_scene(spacing=0.05, end=0.1, interval=0.05):
    """A small dam break of our own (independent of the shipped file's geometry)."""
    return dict(
        name="tank",
        domain=dict(lo=[0.0, 0.0], hi=[1.0, 0.5]),
        particles=dict(spacing=spacing),
        materials=dict(water=dict(density=1000.0)),
        blocks=[dict(name="column", material="water", shape="rectangle", lo=[0.0, 0.0], hi=[0.3, 0.3])],
        walls=dict(left=dict(type="no_slip"), right=dict(type="no_slip"), bottom=dict(type="no_slip"),
                   top=dict(type="open")),
        time=dict(end=end),
        output=dict(interval=interval),
    )


def soil_material(**extra):
    """The soil of the soil issue: rho 1800 kg/m3, E = 15 MPa, nu = 0.35, phi = 30 deg."""
    return dict(dict(density=1800.0, young_modulus=15e6, poisson_ratio=0.35, friction_angle=30.0,
                     cohesion=50e3), **extra)


def shear_scene(*, spacing=0.01, rate=0.01, end=0.01, initial_stress=None, **soil):
    """Simple shear of a 30 cm x 30 cm soil layer, periodic in x, no gravity, driven by the
    kinematic driver v = (rate y, 0)."""
    block = dict(name="soil", material="soil", shape="rectangle", lo=[0.0, 0.0], hi=[0.3, 0.3])
    if initial_stress is not None:
        block["initial_stress"] = list(initial_stress)
    return dict(
        name="shear",
        domain=dict(lo=[0.0, 0.0], hi=[0.3, 0.3]),
        particles=dict(spacing=spacing),
        gravity=[0.0, 0.0],
        materials=dict(soil=soil_material(**soil)),
        blocks=[block],
        walls=dict(left=dict(type="periodic"), right=dict(type="periodic"), bottom=dict(type="open"),
                   top=dict(type="open")),
        kinematics=dict(simple_shear_rate=rate),
        time=dict(end=end),
    )


def soil_column(*, spacing=0.01, geostatic=True, velocity=(0.0, 0.0), end=0.05, **soil):
    """A 20 cm soil column under gravity on a no-slip base between free-slip sides, with
    artificial stress on."""
    soil = dict(dict(cohesion=1e3, poisson_ratio=0.3, artificial_stress=dict(epsilon=0.5)), **soil)
    return dict(
        name="column",
        domain=dict(lo=[0.0, 0.0], hi=[0.2, 0.2]),
        particles=dict(spacing=spacing),
        gravity=[0.0, -9.81],
        materials=dict(soil=soil_material(**soil)),
        blocks=[dict(name="soil", material="soil", shape="rectangle", lo=[0.0, 0.0], hi=[0.2, 0.2],
                     geostatic=geostatic, velocity=list(velocity))],
        walls=dict(left=dict(type="free_slip"), right=dict(type="free_slip"), bottom=dict(type="no_slip"),
                   top=dict(type="open")),
        time=dict(end=end),
    )


def footing_scene(*, velocity=(0.0, -0.02), width=0.06, end=0.01, interval=None, **soil):
    """A 0.12 m x 0.06 m weightless Tresca soil layer (phi = 0, c = 30 kPa) between free-slip
    sides on a no-slip base, with a footing 3 layers thick resting on its top."""
    x0 = 0.06 - width / 2
    cfg = dict(
        name="footing",
        domain=dict(lo=[0.0, 0.0], hi=[0.12, 0.12]),
        particles=dict(spacing=0.01),
        gravity=[0.0, 0.0],
        materials=dict(soil=soil_material(**dict(dict(friction_angle=0.0, cohesion=30e3), **soil))),
        blocks=[dict(name="soil", material="soil", shape="rectangle", lo=[0.0, 0.0], hi=[0.12, 0.06])],
        bodies=[dict(name="footing", shape="rectangle", lo=[x0, 0.06], hi=[x0 + width, 0.09],
                     velocity=list(velocity))],
        walls=dict(left=dict(type="free_slip"), right=dict(type="free_slip"), bottom=dict(type="no_slip"),
                   top=dict(type="open")),
        time=dict(end=end),
    )
    if interval:
        cfg["output"] = dict(interval=interval)
    return cfg


def seepage_soil(k_cm_s=1.0, **extra):
    """Sand of the seepage tests: rho_sat = 2008 kg/m3, n = 0.4, c = 0, phi = 30 deg, E = 0.5 MPa
    (P-wave speed ~ 20 m/s, about the water's c0, so the soil does not shorten the step)."""
    return dict(dict(density=2008.0, young_modulus=5e5, poisson_ratio=0.3, friction_angle=30.0, cohesion=0.0,
                     porosity=0.4, permeability=dict(value=k_cm_s, unit="cm/s")), **extra)


def seepage_box(*, k_cm_s=1.0, spacing=0.01, size=0.08, body_force=(0.0, 0.0), gravity=(0.0, 0.0), end=0.1):
    """A periodic box (both axes) of saturated soil: soil and water particles on one lattice,
    no walls; the water may be driven by a body force of its own."""
    water = dict(density=1000.0, sound_speed=20.0)
    if any(body_force):
        water["body_force"] = list(body_force)
    return dict(
        name="seepage_box",
        domain=dict(lo=[0.0, 0.0], hi=[size, size]),
        particles=dict(spacing=spacing),
        gravity=list(gravity),
        materials=dict(water=water, soil=seepage_soil(k_cm_s)),
        blocks=[dict(name="soil", material="soil", shape="rectangle", lo=[0.0, 0.0], hi=[size, size],
                     saturated=True)],
        walls={s: dict(type="periodic") for s in SIDES},
        time=dict(end=end),
    )


def still_water_over_soil(*, k_cm_s=1.0, spacing=0.01, soil_depth=0.2, water_depth=0.2, width=0.1, end=0.5):
    """A saturated soil layer (geostatic effective stress) under still water, no-slip base,
    free-slip sides."""
    top = soil_depth + water_depth
    return dict(
        name="still_water",
        domain=dict(lo=[0.0, 0.0], hi=[width, top + 0.05]),
        particles=dict(spacing=spacing),
        gravity=[0.0, -9.81],
        materials=dict(water=dict(density=1000.0, sound_speed=20.0), soil=seepage_soil(k_cm_s)),
        blocks=[dict(name="soil", material="soil", shape="rectangle", lo=[0.0, 0.0], hi=[width, soil_depth],
                     saturated=True, geostatic=True),
                dict(name="water", material="water", shape="rectangle", lo=[0.0, soil_depth], hi=[width, top])],
        walls=dict(left=dict(type="free_slip"), right=dict(type="free_slip"), bottom=dict(type="no_slip"),
                   top=dict(type="open")),
        time=dict(end=end),
    )
def h5_frames(h5):
    """Every frame's datasets (as bytes) and the diagnostics of an HDF5 output, to compare runs bitwise."""
    import h5py

    with h5py.File(h5, "r") as f:
        return ({k: {d: f["frames"][k][d][...].tobytes() for d in f["frames"][k]} for k in f["frames"]},
                {k: f["diagnostics"][k][...].tolist() for k in f["diagnostics"]})


def run_state(sim):
    """Every allocated particle field (copied), time, steps, dt limit and diagnostics of a
    simulation, to compare runs bitwise (assert_bitwise)."""
    from scoursph.engine.simulation import F64_FIELDS, I32_FIELDS

    out = {}
    for k in F64_FIELDS + I32_FIELDS:
        try:
            out[k] = sim.field(k).copy()
        except KeyError:
            continue
    out.update(time=sim.time, steps=sim.steps, dt_limit=sim.dt_limit, diag=sim.diagnostics())
    return out


def assert_bitwise(a, b):
    """Two run_state results are equal bit for bit."""
    import numpy as np

    assert a.keys() == b.keys()
    for k in a:
        if isinstance(a[k], np.ndarray):
            assert a[k].tobytes() == b[k].tobytes(), f"{k} differs"
        else:
            assert a[k] == b[k], f"{k}: {a[k]} != {b[k]}"
