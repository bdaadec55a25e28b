"""The volume-fraction soil surface (measure/surface_fraction.py) on lattices with known faces:
a flat bed at sub-dx offsets, a step of 0.3 dx, a one-particle notch, a lifted grain.  The
tolerances are the issue's: 0.05 dx for a flat bed (the lattice's ripple is far smaller), 0.1 dx
for the step (the kernel smooths a step over about 2h, so the columns 2h away from it read it)."""
import numpy as np
import pytest

from scoursph.measure.surface_fraction import volume_fraction_surface

DX, H = 0.01, 0.012


def bed(top_face, x0=0.0, nx=30, ny=10):
    """A lattice block, columns at x0 + (i + 1/2) dx, its top face at ``top_face``."""
    i, j = np.meshgrid(np.arange(nx), np.arange(ny))
    return (x0 + (i.ravel() + 0.5) * DX), (top_face - (j.ravel() + 0.5) * DX)


def columns(nx=30, x0=0.0):
    return x0 + (np.arange(nx) + 0.5) * DX


@pytest.mark.parametrize("offset", [0.0, 0.13, 0.37, 0.5, 0.81])
def test_flat_bed_reads_its_face_at_any_offset(offset):
    face = 0.1 + offset * DX
    x, y = bed(face)
    zs = volume_fraction_surface(x, y, columns()[8:22], DX, H)     # away from the block's sides
    assert np.abs(zs - face).max() < 0.05 * DX, (zs - face) / DX
    xs = columns()[8:22] + 0.3 * DX                                 # between the particle columns too
    assert np.abs(volume_fraction_surface(x, y, xs, DX, H) - face).max() < 0.05 * DX


def test_step_of_a_third_of_a_particle():
    xa, ya = bed(0.1, nx=20)
    xb, yb = bed(0.1 + 0.3 * DX, x0=20 * DX, nx=20)
    x, y = np.concatenate([xa, xb]), np.concatenate([ya, yb])
    cols = columns(40)
    zs = volume_fraction_surface(x, y, cols, DX, H)
    far_low, far_high = (cols > 0.05) & (cols < 0.2 - 2 * H), (cols > 0.2 + 2 * H) & (cols < 0.35)
    step = zs[far_high].mean() - zs[far_low].mean()
    assert step == pytest.approx(0.3 * DX, abs=0.1 * DX)
    assert np.abs(zs[far_low] - 0.1).max() < 0.1 * DX and np.abs(zs[far_high] - 0.1 - 0.3 * DX).max() < 0.1 * DX


def test_one_particle_notch_reads_part_of_a_particle():
    x, y = bed(0.1)
    notch = (np.abs(x - columns()[15]) < 1e-9) & (np.abs(y - (0.1 - 0.5 * DX)) < 1e-9)
    assert notch.sum() == 1
    zs = volume_fraction_surface(x[~notch], y[~notch], columns(), DX, H)
    depth = 0.1 - zs[15]
    assert 0.5 * DX < depth < 1.0 * DX, depth / DX
    assert zs.argmin() == 15


def test_lifted_grain_does_not_count_and_empty_columns_are_nan():
    x, y = bed(0.1)
    zs = volume_fraction_surface(x, y, columns(), DX, H)
    xg, yg = np.append(x, columns()[15]), np.append(y, 0.1 + 3 * DX)   # a grain 3 dx above the bed
    assert np.allclose(volume_fraction_surface(xg, yg, columns(), DX, H), zs, rtol=0, atol=1e-12)  # round-off
    assert np.isnan(volume_fraction_surface(x, y, [1.0], DX, H)[0])
    with pytest.raises(ValueError):
        volume_fraction_surface(x, y, columns(), -DX, H)
