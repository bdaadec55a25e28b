"""Open boundaries that hold a water level (core/open_boundary.c): hydrostatic buffer bands.

Reference: hydrostatics.  Still water 0.2 m deep between a band at each end of a 0.6 m tank
(config/validation/open_boundary_tank.yaml), each band holding z_s = 0.2 m, must stay at that
level and carry p = rho0 g (z_s - y) for 10 s (the issue's test (a)):
* the free surface at three gauges (near each band and in the middle, the engine's colour-
  function level) within 0.1 dx of z_s at t = 2, 5 and 10 s;
* the pressure at nine probes (three columns, at a quarter, half and three quarters of the
  depth; kernel-interpolated) within 2 % of rho0 g (z_s - y).  The probes stay 2h above the
  floor: the first particle row on a dummy wall carries the wall's own pressure error
  (test_hydrostatic.py bounds it per particle at 3 %), which is not the band's.
Both buffer velocities (zero, extrapolated) at dx = 0.02 m (10 particles deep); the zero band
also at dx = 0.01 m, with the observed order of the pressure error.

Water passing the bands (extrapolated velocity, dx = 0.02 m):
* 2 dx below the bands' level it flows in from both ends, the middle gauge rising by more than
  1 dx in 2 s, and the fluid mass equals the start's plus the bands' mass in minus their mass out
  to round-off (the last few tenths of dx close slowly: docs/validation.md);
* a through-flow of 0.05 m/s between the two bands at one level has no head to drive it and must
  die out, as between two reservoirs at one level: the mean velocity of the water falls below
  0.005 m/s by t = 5 s (a band that let the flow run on, or fed it, fails this);
* the run is bitwise the same on 1 and 2 threads and resumed from a checkpoint.

Darcy's law through the bands (the issue's test (b), config/validation/open_boundary_darcy.yaml):
a channel between a band holding 0.25 m and one holding 0.15 m, joined only through a confined
saturated soil block (k = 1 cm/s, dx = 0.01 m).  k = q / i, with q the Darcy flux at the block's
middle section and i the gradient between two probes in the soil (the measurement of the falling-
head permeameter, tests/validation/test_seepage.py), averaged over t = 1..2 s, within 3 % of the
input k, as the permeameter's; both levels held within 0.1 dx.
"""
import numpy as np
import pytest
import yaml

import scoursph
from scoursph.errors import ConfigError
from scoursph.measure.seepage import darcy_flux, gradient_between

from .reference import CONFIG, report_order

pytestmark = pytest.mark.slow

TANK = CONFIG / "validation" / "open_boundary_tank.yaml"
Z_S, G, RHO0 = 0.2, 9.81, 1000.0
TIMES = (2.0, 5.0, 10.0)


def tank(dx, velocity, threads=2):
    cfg = yaml.safe_load(TANK.read_text())
    cfg["particles"]["spacing"] = dx
    for ob, pos in zip(cfg["open_boundaries"], (3 * dx, 0.6 - 3 * dx)):  # 3 columns = 2h at h = 1.2 dx
        ob.update(position=pos, velocity=velocity)
    return cfg


def still_tank_errors(dx, velocity):
    """Largest |level - z_s| / dx over the gauges and relative probe pressure error, per time."""
    sim = scoursph.Simulation(tank(dx, velocity))
    probes = {q["name"]: q["at"][1] for q in sim.config["probes"]}
    rows = []
    for t in TIMES:
        sim.advance_to(t)
        level = max(abs(z - Z_S) for z in sim.gauge_levels().values()) / dx
        p = max(abs(v["p"] / (RHO0 * G * (Z_S - probes[k])) - 1.0) for k, v in sim.probe_values().items())
        rows.append((t, level, p))
    return rows, sim


@pytest.mark.parametrize("dx, velocity", [(0.02, "zero"), (0.02, "extrapolated"), (0.01, "zero")])
def test_still_water_keeps_level_and_hydrostatic_pressure(dx, velocity, record_property):
    rows, sim = still_tank_errors(dx, velocity)
    for t, level, p in rows:
        assert level < 0.1, (t, level, rows)
        assert p < 0.02, (t, p, rows)
    assert all(v["level"] == Z_S for v in sim.open_boundary_state().values())
    if velocity == "zero":
        report_order("open boundary still tank, max probe |p / rho0 g (z_s - y) - 1|", dx, rows[-1][2],
                     record_property)


def filling(threads=2):
    cfg = tank(0.02, "extrapolated")
    cfg["blocks"][0]["hi"] = [0.6, Z_S - 2 * 0.02]
    return scoursph.Simulation(cfg, threads=threads)


def mean_water_velocity(sim):
    water = (sim.type == 0) & (sim.field("open_boundary") == 0)
    return float(sim.field("vx")[water].mean())


def fluid_state(sim):
    return {k: sim.field(k).copy() for k in ("x", "y", "vx", "vy", "rho", "mass", "type", "id", "open_boundary")}


def test_mass_in_and_out_balance_while_the_bands_fill_the_tank():
    sim = filling()
    fluid = sim.type == 0
    m0 = sim.field("mass")[fluid].sum()
    level0 = sim.gauge_levels()["middle"]
    sim.advance_to(2.0)
    st = sim.open_boundary_state()
    m = sim.field("mass")[sim.type == 0].sum()
    assert m == pytest.approx(m0 + sum(v["mass_in"] - v["mass_out"] for v in st.values()), rel=1e-12)
    assert all(v["inserted"] > 0 for v in st.values()), st
    assert sim.gauge_levels()["middle"] > level0 + 0.02, "the bands let water in to their level"


def test_a_through_flow_between_two_bands_at_one_level_dies_out():
    cfg = tank(0.02, "extrapolated")
    cfg["blocks"][0]["velocity"] = [-0.05, 0.0]
    sim = scoursph.Simulation(cfg)
    u = []
    for t in (1.0, 2.0, 3.0, 4.0, 5.0):
        sim.advance_to(t)
        u.append(mean_water_velocity(sim))
    assert abs(u[-1]) < 0.005, u
    assert sim.open_boundary_state()["left"]["removed"] > 0, "the water left through the band it ran to"


def test_filling_is_bitwise_the_same_on_one_and_two_threads_and_after_a_checkpoint(tmp_path):
    one, two = filling(threads=1), filling(threads=2)
    for s in (one, two):
        s.step(400)
    a, b = fluid_state(one), fluid_state(two)
    assert all(a[k].tobytes() == b[k].tobytes() for k in a)
    p = tmp_path / "ob.ckpt"
    one.write_checkpoint(p)
    one.step(300)
    again = filling(threads=2)
    again.read_checkpoint(p)
    again.step(300)
    a, b = fluid_state(one), fluid_state(again)
    assert all(a[k].tobytes() == b[k].tobytes() for k in a)
    assert one.open_boundary_state() == again.open_boundary_state()


def test_a_scene_without_open_boundaries_has_none():
    sim = scoursph.Simulation(CONFIG / "validation" / "hydrostatic.yaml", ["particles.spacing=0.04"])
    assert sim.params["n_open_boundaries"] == 0 and sim.open_boundary_state() == {}
    with pytest.raises(KeyError):
        sim.field("open_boundary")


@pytest.mark.parametrize("change, key", [
    (lambda c: c["open_boundaries"][0].update(position=0.065), r"open_boundaries\[0\]\.position"),
    (lambda c: c["open_boundaries"][0].update(bottom=0.005), r"open_boundaries\[0\]\.bottom"),
    (lambda c: c["open_boundaries"][0].update(position=0.02), r"open_boundaries\[0\]: the band"),
    (lambda c: c["open_boundaries"][1].update(normal=[1, 0]), r"open_boundaries\[1\]\.normal"),
    (lambda c: c["open_boundaries"][1].update(position=0.04), r"open_boundaries\[0\]\.position|open_boundaries\[1\]\.position"),
    (lambda c: c["open_boundaries"][0].update(level={"t": [0.0, 1.0, 0.5], "z": [0.2, 0.2, 0.2]}),
     r"open_boundaries\[0\]\.level\.t"),
    (lambda c: c["open_boundaries"][0].update(level={"t": [0.0, 1.0], "z": [0.2]}), r"open_boundaries\[0\]\.level"),
    (lambda c: c["open_boundaries"][0].update(level=0.35), r"open_boundaries\[0\]\.level"),
    (lambda c: c["open_boundaries"][0].update(velocity="inflow"), r"open_boundaries\[0\]\.velocity"),
    (lambda c: c["open_boundaries"][0].update(thickness=0.5), r"open_boundaries\[0\]\.thickness"),
], ids=["off_lattice", "bottom_off_lattice", "outside", "same_normal", "crossed", "level_t_order",
        "level_pairs", "level_above_domain", "velocity_mode", "thin"])
def test_bad_open_boundary_is_a_config_error_naming_the_key(change, key):
    cfg = tank(0.02, "zero")
    change(cfg)
    with pytest.raises(ConfigError, match=key):
        scoursph.Simulation(cfg)


def test_darcy_flow_between_two_bands_through_a_porous_block():
    sim = scoursph.Simulation(CONFIG / "validation" / "open_boundary_darcy.yaml")
    h, dx, k0 = sim.params["h"], sim.params["dx"], sim.params["seepage_k"]
    at = {q["name"]: tuple(q["at"]) for q in sim.config["probes"]}
    soil = next(b for b in sim.config["blocks"] if b["name"] == "soil")
    x_mid = 0.5 * (soil["lo"][0] + soil["hi"][0])
    ks = []
    for t in np.arange(1.0, 2.001, 0.25):
        sim.advance_to(t)
        q = darcy_flux(sim.x, sim.field("vx"), sim.type, x_mid, h, (soil["lo"][1], soil["hi"][1]), sim.y)
        i = gradient_between(sim.x, sim.y, sim.p, sim.type, at["up"], at["down"], h)
        ks.append(q / i / k0)
    assert np.mean(ks) == pytest.approx(1.0, abs=0.03), ks
    levels = sim.gauge_levels()
    assert abs(levels["upstream"] - 0.25) < 0.1 * dx and abs(levels["downstream"] - 0.15) < 0.1 * dx, levels
    st = sim.open_boundary_state()
    assert st["upstream"]["inserted"] > 0 and st["downstream"]["removed"] > 0, st


def test_an_outlet_lets_water_out_only():
    """velocity: outflow at both ends of a tank filled 2 dx above the level: the bands take the
    excess out (what they add is only their own rows' refill below the level, under a tenth of
    what they take), the level falling below z_s + 0.5 dx in 3 s.  An outlet gives nothing back:
    the draining water's inertia takes the level on below z_s (about 1 dx here), and only an
    inflow from elsewhere (the overtopping, in the scour scene) raises it again."""
    cfg = tank(0.02, "outflow")
    cfg["blocks"][0]["hi"] = [0.6, Z_S + 2 * 0.02]
    sim = scoursph.Simulation(cfg)
    sim.advance_to(3.0)
    st = sim.open_boundary_state()
    assert all(v["mass_in"] < 0.1 * v["mass_out"] for v in st.values()), st
    assert sim.gauge_levels()["middle"] < Z_S + 0.5 * 0.02, sim.gauge_levels()
