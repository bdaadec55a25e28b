"""Water-level gauges (core/gauges.c, scene key `gauges`): the free-surface elevation on a
vertical line from the water's colour function, recorded every output frame into
/gauges/level; seepage.head_difference of two gauges."""
import numpy as np
import pytest

import scoursph
from scoursph.measure import seepage
from scoursph.errors import ConfigError


def basin(level_left=0.20, level_right=0.12, dx=0.01, end=0.0, interval=0.05):
    """Two basins of still water, 0.2 m wide each, split by a wall; free-slip outer walls."""
    return dict(
        name="basins", domain=dict(lo=[0.0, 0.0], hi=[0.46, 0.4]), particles=dict(spacing=dx),
        gravity=[0.0, -9.81],
        materials=dict(water=dict(density=1000.0, sound_speed=20.0)),
        blocks=[dict(name="left", material="water", shape="rectangle", lo=[0.0, 0.0], hi=[0.2, level_left]),
                dict(name="wall", material="wall", shape="rectangle", lo=[0.2, 0.0], hi=[0.26, 0.4]),
                dict(name="right", material="water", shape="rectangle", lo=[0.26, 0.0], hi=[0.46, level_right])],
        walls=dict(left=dict(type="free_slip"), right=dict(type="free_slip"), bottom=dict(type="no_slip"),
                   top=dict(type="open")),
        gauges=[dict(name="up", x=0.1, y=[0.05, 0.35]), dict(name="down", x=0.36, y=[0.05, 0.35])],
        time=dict(end=end if end else 0.1), output=dict(interval=interval))


@pytest.mark.parametrize("dx", [0.01, 0.005])
def test_gauge_reads_the_level_of_a_filled_lattice(dx):
    """Reference: the filled height.  A block filled to y = L on a lattice of spacing dx holds
    water up to L (its top row sits at L - dx/2); the kernel integral over the line returns it
    to 1e-3 dx (the midpoint rule of 8 samples per dx on a kernel smooth at that scale, and the
    lattice sum of the 1D-integrated kernel, which is 1 to that order for h = 1.2 dx)."""
    sim = scoursph.Simulation(basin(dx=dx))
    lv = sim.gauge_levels()
    assert lv["up"] == pytest.approx(0.20, abs=1e-3 * dx)
    assert lv["down"] == pytest.approx(0.12, abs=1e-3 * dx)


def test_gauges_are_recorded_every_frame_and_give_the_head_difference(tmp_path):
    """The output's /gauges/level has a row per frame with units; in still water the levels stay
    at their filled heights (the water compresses hydrostatically by rho g H / (rho c0^2) ~ 1 %,
    which the colour function's V = m / rho undoes to first order: within 0.05 dx), and
    head_difference is up - down = 8 cm."""
    sim = scoursph.Simulation(basin(end=0.2, interval=0.05))
    sim.run(out=tmp_path)
    ds = scoursph.open_run(tmp_path / "basins.h5").gauges()
    assert list(ds.gauge.values) == ["up", "down"]
    assert ds["level"].attrs["units"] == "m" and ds["x"].values.tolist() == [0.1, 0.36]
    assert ds.sizes["time"] == 5 and np.all(np.isfinite(ds["level"]))
    dh = seepage.head_difference(ds, "up", "down")
    assert dh.attrs["units"] == "m"
    assert np.allclose(dh.values, 0.08, atol=0.05 * 0.01), dh.values
    assert np.allclose(ds["level"].sel(gauge="up"), 0.20, atol=0.05 * 0.01)


def test_gauge_follows_a_falling_level_continuously():
    """A gauge near the back wall of a collapsing column follows its surface.  Reference: the
    surface particles themselves, top particle within dx of the line + dx/2 (the filled
    height), within 0.3 dx (the surface there is curved over the kernel's width)."""
    cfg = basin(level_left=0.30, level_right=0.05)
    cfg["blocks"] = [b for b in cfg["blocks"] if b["name"] != "wall"]
    cfg["blocks"][0]["hi"] = [0.1, 0.3]
    cfg["gauges"] = [dict(name="back", x=0.03, y=[0.05, 0.38])]
    sim = scoursph.Simulation(cfg)
    lv, top = [], []
    for t in np.arange(0.0, 0.1, 0.005):
        sim.advance_to(t)
        lv.append(sim.gauge_levels()["back"])
        near = (sim.type == 0) & (np.abs(sim.x - 0.03) < 0.01)
        top.append(sim.y[near].max() + 0.005)
    lv, top = np.array(lv), np.array(top)
    assert lv[-1] < lv[0] - 0.03                              # the surface falls 4 cm
    assert np.max(np.abs(lv - top)) < 0.3 * 0.01, lv - top


@pytest.mark.parametrize("gauge, match", [
    (dict(name="g", x=0.1, y=[0.3, 0.1]), r"gauges\[0\]\.y: g: the top"),
    (dict(name="g", x=0.9, y=[0.1, 0.3]), r"gauges\[0\]: g .* outside the domain"),
    (dict(name="g", x=0.1, y=[0.1, 0.3], at=[0, 0]), r"gauges"),
])
def test_bad_gauges_fail_with_the_key(gauge, match):
    cfg = basin()
    cfg["gauges"] = [gauge]
    with pytest.raises(ConfigError, match=match):
        scoursph.Simulation(cfg)


def test_gauge_names_must_be_unique():
    cfg = basin()
    cfg["gauges"][1]["name"] = "up"
    with pytest.raises(ConfigError, match="gauges: gauge names must be unique"):
        scoursph.Simulation(cfg)
