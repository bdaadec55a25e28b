"""Breakwater scene geometry (scoursph.scene.breakwater): the issue's documented default dimensions,
countermeasures, probes, parameter checks and the figure."""
import numpy as np
import pytest

from scoursph.scene import breakwater as bwm
from scoursph.scene.breakwater import Breakwater, polygon_area


def test_default_mound_has_the_documented_dimensions():
    b = Breakwater()
    m = b.mound()
    crest = b.berm + b.caisson_width + b.shoulder
    assert crest == pytest.approx(0.21)
    assert m[:, 1].max() == pytest.approx(0.13)
    base = m[1, 0] - m[0, 0]
    assert base == pytest.approx(crest + 2 * 1.5 * 0.13)
    assert polygon_area(m) == pytest.approx(0.5 * (base + crest) * 0.13)   # trapezoid, CCW
    c = b.caisson()
    assert c[1, 0] - c[0, 0] == pytest.approx(0.10) and c[2, 1] - c[1, 1] == pytest.approx(0.125)
    assert c[0, 1] == pytest.approx(0.13)                                  # rests on the crest
    assert b.x_edge - b.x_caisson_land == pytest.approx(0.06)
    assert b.layer() is None and b.sheet_pile() is None


def test_default_layer_covers_the_landside_without_a_width_of_its_own():
    """The default layer is the study's 1 cm only: the shoulder raised by it, the slope covered
    (the mound 1.5 x 1 cm wider at every height), the top's edge where it was, so the overtopping
    jet (the scour defaults' q and z_f, free fall at the critical velocity) lands beyond it."""
    from scoursph.scene.breakwater import scour_defaults
    d = scour_defaults()
    g, q, zf = 9.81, d["overflow_flux"], d["fall_height"]
    x_jet = (g * q) ** (1 / 3) * np.sqrt(2 * zf / g)
    R = g ** -0.25 * q ** 0.5 * zf ** 0.25
    assert R == pytest.approx(0.042, abs=5e-4)                            # the whirlpool scale
    c = Breakwater(countermeasure="widen_raise")
    assert c.layer_widen == 0.0 and c.x_edge_effective == c.x_edge
    assert c.x_edge_effective - c.x_caisson_land < x_jet                 # the jet lands beyond the edge
    lay = c.layer()
    assert lay[:, 0].max() == pytest.approx(c.x_toe_land + 1.5 * 0.01)    # the slope's cover at the floor


@pytest.mark.parametrize("widen", [0.0, 0.01, 0.07])
def test_countermeasures(widen):
    c = Breakwater(countermeasure="widen_raise", layer_widen=widen)
    lay = c.layer()
    assert polygon_area(lay) > 0
    assert lay[:, 1].max() == pytest.approx(0.14)                         # raised by 1 cm
    assert c.x_edge_effective == pytest.approx(c.x_edge + widen)
    assert c.shoulder_level() == pytest.approx(0.13)                      # z0 without the layer
    # layer area = integral of (new surface - old surface), both piecewise linear, on a fine grid
    H, t, s = 0.13, 0.01, 1.5
    x_floor = c.x_edge_effective + s * (H + t)
    xs = np.linspace(c.x_caisson_land, x_floor, 200001)
    old = np.interp(xs, [c.x_caisson_land, c.x_edge, c.x_toe_land, x_floor + 1], [H, H, 0, 0])
    new = np.interp(xs, [c.x_caisson_land, c.x_edge_effective, x_floor], [H + t, H + t, 0])
    assert polygon_area(lay) == pytest.approx(np.trapezoid(new - old, xs), rel=1e-6)
    d = Breakwater(countermeasure="widen_raise_sheetpile")
    p = d.sheet_pile()
    assert p[1, 0] == pytest.approx(d.x_caisson_land)                     # under the landside edge
    assert p[1, 0] - p[0, 0] == pytest.approx(0.012)
    assert p[2, 1] - p[0, 1] == pytest.approx(0.065)                      # half the mound height
    assert Breakwater(countermeasure="widen_raise_sheetpile", pile_depth=0.1).sheet_pile()[0, 1] == pytest.approx(0.03)


def test_probes_lie_inside_the_mound_where_documented():
    b = Breakwater()
    pr = b.probes()
    from scoursph.scene.builder import point_in_polygon
    for name, (x, y) in pr.items():
        assert point_in_polygon(np.array([x]), np.array([y]), b.mound())[0], name
    assert pr["CH2"][1] == pytest.approx(0.065)
    assert b.x_caisson_land < pr["CH2"][0] < b.x_edge
    assert pr["CH2"][0] - pr["CH1"][0] == pytest.approx(0.05)
    assert pr["CH3"][1] - pr["CH2"][1] == pytest.approx(0.03)
    assert b.crest_lo < pr["CH4"][0] < b.x_caisson_sea


@pytest.mark.parametrize("kw,key", [(dict(mound_height=-0.1), "mound_height"), (dict(slope=0), "slope"),
                                    (dict(countermeasure="dyke"), "countermeasure"),
                                    (dict(pile_depth=0.5), "pile_depth"), (dict(probe_dy=0.1), "probe_dy")])
def test_bad_parameters_name_the_key(kw, key):
    with pytest.raises(ValueError, match=f"breakwater.{key}"):
        Breakwater(**kw)


def test_figure_is_written(tmp_path):
    out = bwm.draw(Breakwater(countermeasure="widen_raise_sheetpile"), tmp_path / "geom.png", (0.225, 0.175))
    assert out.stat().st_size > 10_000
