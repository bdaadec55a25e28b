"""The end of a granular deposit (analysis.deposit_front) on synthetic particle lattices."""
import numpy as np
import pytest

from scoursph.measure.collapse import deposit_front


def lattice(length, height, dx):
    """Particle centres of a rectangle [0, length] x [0, height] on a lattice of spacing dx."""
    x, y = np.meshgrid(np.arange(dx / 2, length, dx), np.arange(dx / 2, height, dx))
    return x.ravel(), y.ravel()


def test_rectangle_ends_at_its_edge():
    # 0.3 m long, 5 mm thick: bins of 1 cm hold 5 mm up to 0.3 m, then nothing.  The crossing
    # of 1 mm between bin centres lies at 0.303; the deposit ends at its last particle + dx/2.
    x, _ = lattice(0.3, 0.005, 0.001)
    assert deposit_front(x, 1e-6) == pytest.approx(0.3, abs=1e-12)


def test_same_deposit_at_two_spacings_gives_the_same_end():
    for dx in (0.0025, 0.00125):
        x, _ = lattice(0.3, 0.01, dx)
        assert deposit_front(x, dx * dx) == pytest.approx(0.3, abs=1e-12)


def test_thinning_deposit_ends_at_the_crossing_between_bin_centres():
    # 5 mm thick to 0.3 m, then a row of particles 2 mm apart (0.5 mm thick at dx = 1 mm) to
    # 0.4 m: t falls from 5 to 0.5 mm between the centres 0.295 and 0.305, and crosses 1 mm at
    # 0.295 + (4 / 4.5) 0.01
    x, _ = lattice(0.3, 0.005, 0.001)
    thin = np.arange(0.3005, 0.4, 0.002)
    assert deposit_front(np.concatenate([x, thin]), 1e-6) == pytest.approx(0.295 + 4.0 / 4.5 * 0.01, abs=1e-12)


def test_isolated_particles_beyond_the_deposit_are_ignored():
    x, _ = lattice(0.3, 0.005, 0.001)
    scatter = np.arange(0.325, 0.5, 0.007)  # one particle every 7 mm: 0.14 mm thick at dx = 1 mm
    assert deposit_front(np.concatenate([x, scatter]), 1e-6) == pytest.approx(deposit_front(x, 1e-6), abs=1e-12)
    # a particle in the first thin bin moves the end by less than that bin
    near = np.concatenate([x, [0.305]])
    assert deposit_front(x, 1e-6) < deposit_front(near, 1e-6) < deposit_front(x, 1e-6) + 0.01
    # the foremost particle follows the scatter
    assert np.concatenate([x, scatter]).max() > 0.49


def test_wedge_ends_where_it_is_one_threshold_thick():
    # a wedge of thickness 0.01 (1 - x/0.4) on a fine lattice: 1 mm thick at x = 0.36
    dx = 0.0002
    x, y = lattice(0.4, 0.01, dx)
    keep = y < 0.01 * (1.0 - x / 0.4)
    assert deposit_front(x[keep], dx * dx) == pytest.approx(0.36, abs=0.002)


def test_particles_behind_the_back_wall_and_bad_arguments():
    x, _ = lattice(0.3, 0.005, 0.001)
    assert deposit_front(np.concatenate([x, [-0.01]]), 1e-6) == deposit_front(x, 1e-6)
    assert deposit_front(np.array([0.5]), 1e-6) == 0.0  # too thin from the first bin on
    assert deposit_front(np.array([]), 1e-6) == 0.0
    for bad in (dict(area=0.0), dict(area=1e-6, thickness=-1.0), dict(area=1e-6, bin_width=0.0)):
        with pytest.raises(ValueError):
            deposit_front(x, **bad)
