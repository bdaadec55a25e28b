"""Scour measurements (scoursph.measure.scour) on synthetic soil-particle beds with known depth and width
(exact, by construction on the lattice) and on a soil layer at rest (nothing scours)."""
import numpy as np
import pytest

import scoursph
from scoursph.measure import scour

from scenes import soil_column

DX = 0.005
Z0 = 0.13


def lattice_bed(width=0.3, z0=Z0, dx=DX, hole=None):
    """Particle centres of a bed of level z0; ``hole(xc)`` gives the depth removed per column."""
    xs, ys = [], []
    for i in range(int(round(width / dx))):
        xc = (i + 0.5) * dx
        top = z0 - (hole(xc) if hole else 0.0)
        n = int(round(top / dx))
        xs += [xc] * n
        ys += [(j + 0.5) * dx for j in range(n)]
    return np.array(xs), np.array(ys)


def grid(width=0.3, dx=DX):
    return (np.arange(int(round(width / dx))) + 0.5) * dx


X_CAISSON, X_EDGE = 0.1025, 0.2525   # column centres: shoulder columns 20 .. 50


def test_flat_bed_has_its_level_and_no_scour():
    x, y = lattice_bed()
    zs = scour.soil_surface(x, y, grid(), DX)
    assert np.allclose(zs, Z0, atol=1e-12)
    assert scour.scour_depth(grid(), zs, Z0, X_CAISSON, X_EDGE) == 0.0
    assert scour.scour_width(grid(), zs, Z0, X_CAISSON, X_EDGE, DX) == 0.0
    zs_b = scour.soil_surface(x, y, grid(), DX, bed_neighbours=0)
    assert np.allclose(zs_b, Z0, atol=1e-12)


def test_rectangular_hole_at_the_edge_gives_its_depth_and_width():
    depth, ncol = 3 * DX, 8   # columns of the edge and 7 toward the caisson
    hole = lambda xc: depth if X_EDGE - (ncol - 0.5) * DX < xc < X_EDGE + 0.5 * DX else 0.0
    x, y = lattice_bed(hole=hole)
    zs = scour.soil_surface(x, y, grid(), DX)
    assert scour.scour_depth(grid(), zs, Z0, X_CAISSON, X_EDGE) == pytest.approx(depth, abs=1e-12)
    # the edge column is half on the shoulder: the hole covers 7.5 dx of it
    assert scour.scour_width(grid(), zs, Z0, X_CAISSON, X_EDGE, DX) == pytest.approx((ncol - 0.5) * DX, abs=1e-12)
    # without the bed filter the same
    zs_b = scour.soil_surface(x, y, grid(), DX, bed_neighbours=0)
    assert scour.scour_depth(grid(), zs_b, Z0, X_CAISSON, X_EDGE) == pytest.approx(depth, abs=1e-12)


def test_v_shaped_hole_gives_its_deepest_point_and_extent():
    centre, half_width, depth = 0.2, 0.03, 0.02
    hole = lambda xc: max(0.0, depth * (1 - abs(xc - centre) / half_width))
    x, y = lattice_bed(hole=hole)
    zs = scour.soil_surface(x, y, grid(), DX)
    # each column keeps whole particles: its surface is round((Z0 - depth)/dx) dx
    cols = grid()
    expected = max(Z0 - round((Z0 - hole(c)) / DX) * DX for c in cols)
    assert scour.scour_depth(cols, zs, Z0, X_CAISSON, X_EDGE) == pytest.approx(expected, abs=1e-12)
    deep = [c for c in cols if X_CAISSON <= c <= X_EDGE and round((Z0 - hole(c)) / DX) * DX < Z0 - 0.5 * DX]
    assert scour.scour_width(cols, zs, Z0, X_CAISSON, X_EDGE, DX) == pytest.approx(X_EDGE - (min(deep) - 0.5 * DX), abs=1e-12)


def test_countermeasure_layer_is_not_negative_scour():
    x, y = lattice_bed(z0=Z0 + 2 * DX)
    zs = scour.soil_surface(x, y, grid(), DX)
    assert scour.scour_depth(grid(), zs, Z0, X_CAISSON, X_EDGE) == 0.0
    assert scour.scour_width(grid(), zs, Z0, X_CAISSON, X_EDGE, DX) == 0.0


def test_hydraulic_gradient_of_hydrostatic_and_linear_heads():
    z = np.array([0.0, 0.05, 0.1])
    p = 1000.0 * 9.81 * (0.175 - z)                # still water to 0.175 m: head constant
    assert np.allclose(scour.piezometric_head(p, z), 0.175)
    assert scour.hydraulic_gradient(p[0], z[0], p[2], z[2], 0.1) == pytest.approx(0.0, abs=1e-12)
    # head 0.30 m at a, 0.25 m at b, 0.05 m apart: i = 1
    pa, pb = 1000 * 9.81 * (0.30 - 0.02), 1000 * 9.81 * (0.25 - 0.02)
    assert scour.hydraulic_gradient(pa, 0.02, pb, 0.02, 0.05) == pytest.approx(1.0, rel=1e-12)
    with pytest.raises(ValueError, match="distance"):
        scour.hydraulic_gradient(pa, 0.02, pb, 0.02, 0.0)


def test_bad_geometry_is_refused():
    with pytest.raises(ValueError, match="x_edge"):
        scour.scour_depth(grid(), np.zeros(60), Z0, 0.2, 0.1)
    with pytest.raises(ValueError, match="dx"):
        scour.soil_surface([0.0], [0.0], grid(), -DX)


def test_soil_layer_at_rest_does_not_scour():
    """A geostatic soil column simulated for 0.05 s: SD below dx/10 and no width."""
    sim = scoursph.Simulation(soil_column())
    dx = sim.config["particles"]["spacing"]
    soil = sim.type == 3
    xg = np.unique(np.round(sim.x[soil], 9))
    z0 = float(scour.soil_surface(sim.x[soil], sim.y[soil], xg, dx).max())
    sim.advance_to(0.05)
    soil = sim.type == 3
    zs = scour.soil_surface(sim.x[soil], sim.y[soil], xg, dx)
    assert scour.scour_depth(xg, zs, z0, xg[0], xg[-1]) < 0.1 * dx
    assert scour.scour_width(xg, zs, z0, xg[0], xg[-1], dx) == 0.0


def test_lifted_grains_do_not_count_and_the_edge_stays_sharp():
    """A single grain above a scour hole is not bed (the hole keeps its depth); a shoulder
    ending in a 1:1.5 slope inside the grid reads no scour at its edge."""
    depth = 3 * DX
    hole = lambda xc: depth if 0.2 < xc < 0.23 else 0.0
    x, y = lattice_bed(hole=hole)
    x = np.append(x, 0.2125)
    y = np.append(y, Z0 + 0.5 * DX)                   # a grain in suspension over the hole
    zs = scour.soil_surface(x, y, grid(), DX)
    assert scour.scour_depth(grid(), zs, Z0, X_CAISSON, X_EDGE) == pytest.approx(depth, abs=1e-12)
    assert scour.soil_surface(x, y, grid(), DX, bed_neighbours=0)[42] == pytest.approx(Z0 + DX)
    slope = lambda xc: max(0.0, (xc - X_EDGE) / 1.5)  # the bed drops beyond the edge
    x, y = lattice_bed(hole=lambda xc: min(Z0, slope(xc)))
    zs = scour.soil_surface(x, y, grid(), DX)
    assert scour.scour_depth(grid(), zs, Z0, X_CAISSON, X_EDGE) == 0.0
    assert scour.scour_width(grid(), zs, Z0, X_CAISSON, X_EDGE, DX) == 0.0


def test_width_is_capped_at_the_shoulder():
    """A hole over the whole shoulder and beyond reads SW = x_edge - x_caisson."""
    x, y = lattice_bed(hole=lambda xc: 2 * DX)
    zs = scour.soil_surface(x, y, grid(), DX)
    assert scour.scour_width(grid(), zs, Z0, X_CAISSON, X_EDGE, DX) == pytest.approx(X_EDGE - X_CAISSON, abs=1e-12)
