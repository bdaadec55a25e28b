"""Cell-list neighbour search (core/neighbour_cells.c) and the ghosts that feed it
(core/boundary_ghosts.c), tested through what the engine computes from the neighbours.

* A full lattice with periodic or mirror sides: the summation density is rho0, and a uniform
  background pressure exerts no net force on any particle -- the second only holds when every
  neighbour, periodic images and mirrors included, is present (an open box is the control).
* After stepping a moving, jittered state with jittered masses (with reordering), sim.rho
  equals an O(N^2) brute-force summation over every periodic image / mirror, rho_i = sum_j m_j W_ij
  (core/fluid_wcsph.c, REF1 Eq. 2.3).  After sph_step in summation mode, rho holds that sum
  at the new positions x^{n+1} (integrator_leapfrog.c: kick_drift leaves rho alone,
  evaluate_rates replaces it, kick_and_check does not touch it).
* Physics: a converging flow must raise the density in either density form.  (An earlier
  Shepard-normalised summation, sum m_j W_ij / sum (m_j/rho_j) W_ij, failed this: with equal
  m_j / rho_j it returns rho0 at any spacing.)
"""
import numpy as np
import pytest

import scoursph
from scoursph._core import lib

from scenes import box_scene

RHO0 = 1000.0
H_FACTOR = 1.2  # schema default


@pytest.mark.parametrize("walls", ["periodic", "free_slip"])
def test_full_lattice_density_is_rho0(walls):
    sim = scoursph.Simulation(box_scene(walls=walls))
    assert sim.n == 20 * 10
    assert np.all(sim.type == 0)
    np.testing.assert_allclose(sim.rho, RHO0, rtol=1e-3)


@pytest.mark.parametrize("density", ["continuity", "summation"])
@pytest.mark.parametrize("walls", ["periodic", "free_slip",
                                   dict(left="periodic", right="periodic", bottom="free_slip", top="free_slip")],
                         ids=["periodic", "mirror", "periodic_x_mirror_y"])
def test_background_pressure_exerts_no_force_with_all_neighbours(walls, density):
    # p = p_b everywhere: the pressure force sum_j m_j 2 p_b / rho0^2 grad W_ij cancels pair by
    # pair on a complete lattice; a particle that misses an image feels ~ p_b / (rho0 h).
    pb = 1000.0
    sim = scoursph.Simulation(box_scene(walls=walls, density=density, background_pressure=pb))
    scale = pb / (RHO0 * H_FACTOR * 0.01)
    a = np.hypot(sim.ax, sim.ay)
    assert a.max() < 1e-9 * scale, f"max |a| = {a.max():.3g} m/s2 (one missing image gives ~{scale:.3g})"


def test_background_pressure_pushes_an_open_block_apart():
    # control for the test above: without images the edge particles are pushed outwards
    # (continuity: rho = rho0 at the start, so p = p_b exactly and only the images are missing)
    sim = scoursph.Simulation(box_scene(walls="open", density="continuity", background_pressure=1000.0))
    edge = (sim.x < 0.012) & (sim.y > 0.03) & (sim.y < 0.07)
    assert np.all(sim.ax[edge] < -1.0)


# ---------------------------------------------------------------- brute force

def w_kernel(r, h):
    return np.vectorize(lambda q: lib.sph_kernel_w(float(q), h, 2), otypes=[float])(r)


def images(x, y, m, rho, lo, hi, band, sides):
    """Every particle plus its periodic images / mirrors within `band` of a side, built axis by
    axis (the second axis also images the images of the first, so corners are covered)."""
    X, Y, M, R = [x], [y], [m], [rho]
    for a in (0, 1):
        X, Y, M, R = (np.concatenate(v) for v in (X, Y, M, R))
        c = X if a == 0 else Y
        L = hi[a] - lo[a]
        new = []
        if sides[a] == "periodic":
            new += [(c < lo[a] + band, c + L), (c >= hi[a] - band, c - L)]
        elif sides[a] == "free_slip":
            new += [((c >= lo[a]) & (c < lo[a] + band), 2 * lo[a] - c),
                    ((c <= hi[a]) & (c > hi[a] - band), 2 * hi[a] - c)]
        outs = [[X], [Y], [M], [R]]
        for sel, pos in new:
            outs[0].append(pos[sel] if a == 0 else X[sel])
            outs[1].append(pos[sel] if a == 1 else Y[sel])
            outs[2].append(M[sel])
            outs[3].append(R[sel])
        X, Y, M, R = outs
    return (np.concatenate(v) for v in (X, Y, M, R))


def brute_summation(x, y, m, lo, hi, h, sides):
    X, Y, M, _ = images(x, y, m, np.ones_like(m), lo, hi, 2 * h, sides)
    r = np.hypot(x[:, None] - X[None, :], y[:, None] - Y[None, :])
    w = np.where(r < 2 * h, w_kernel(r, h), 0.0)
    return w @ M


def brute_minimum_image(x, y, m, lo, hi, h):
    """Independent check for fully periodic boxes: minimum-image distances (L > 4h)."""
    L = np.asarray(hi) - np.asarray(lo)
    dx = x[:, None] - x[None, :]
    dy = y[:, None] - y[None, :]
    dx -= L[0] * np.round(dx / L[0])
    dy -= L[1] * np.round(dy / L[1])
    return w_kernel(np.hypot(dx, dy), h) @ m


MOVING = [
    dict(name="a", material="water", shape="rectangle", lo=[0.0, 0.0], hi=[0.1, 0.1], velocity=[0.8, 0.3]),
    dict(name="b", material="water", shape="rectangle", lo=[0.1, 0.0], hi=[0.2, 0.1], velocity=[-0.8, -0.2]),
]

CASES = {
    # periodic everywhere, hydrostatic start (non-uniform rho, hence m/rho varies after a step)
    "periodic": dict(walls="periodic", gravity=(0.0, -9.81)),
    # periodic x, mirror y: images of images at the corners
    "periodic_x_mirror_y": dict(walls=dict(left="periodic", right="periodic", bottom="free_slip",
                                           top="free_slip"), gravity=(0.0, -9.81)),
    "mirror": dict(walls="free_slip", gravity=(0.0, -9.81)),
}


@pytest.mark.parametrize("h_factor", [1.2, 1.5])
@pytest.mark.parametrize("case", sorted(CASES))
def test_summation_matches_brute_force_after_steps(case, h_factor):
    kw = CASES[case]
    cfg = box_scene(blocks=MOVING, **kw)
    cfg["particles"].update(reorder_every=3, h_factor=h_factor)
    cfg["stop"] = dict(max_density_error=10.0)   # the jitter below changes rho by ~40 %
    sim = scoursph.Simulation(cfg)
    lo, hi, h, dx = cfg["domain"]["lo"], cfg["domain"]["hi"], sim.params["h"], cfg["particles"]["spacing"]
    sides = [cfg["walls"]["left"]["type"], cfg["walls"]["bottom"]["type"]]
    sim.step(8)
    # Jitter positions and masses through the zero-copy views, so that neighbour distances
    # sample the whole support and the band of every ghost side (a lattice only samples
    # a few distances).  Positions stay inside the domain; the next step rebuilds ghosts and
    # cells from them.
    rng = np.random.default_rng(2024)
    n = sim.n
    sim.x[:] = np.clip(sim.x + rng.uniform(-0.4, 0.4, n) * dx, lo[0] + 0.05 * dx, hi[0] - 0.05 * dx)
    sim.y[:] = np.clip(sim.y + rng.uniform(-0.4, 0.4, n) * dx, lo[1] + 0.05 * dx, hi[1] - 0.05 * dx)
    sim.mass[:] = sim.mass * (1.0 + 0.05 * rng.uniform(-1.0, 1.0, n))
    sim.step(1)                        # step 9 reorders (9 % 3 == 0) before the summation
    ids = sim.id.copy()
    x, y, m, rho = sim.x.copy(), sim.y.copy(), sim.mass.copy(), sim.rho.copy()
    assert not np.array_equal(ids, np.arange(sim.n)), "the scene should have been reordered"
    assert np.std(rho) > 1e-3 * RHO0
    ref = brute_summation(x, y, m, lo, hi, h, sides)
    np.testing.assert_allclose(rho, ref, rtol=1e-10, atol=0)
    if case == "periodic":
        np.testing.assert_allclose(rho, brute_minimum_image(x, y, m, lo, hi, h), rtol=1e-10, atol=0)


# ---------------------------------------------------------------- physics

@pytest.mark.parametrize("density", ["continuity", "summation"])
def test_converging_flow_compresses_the_fluid(density):
    """Two blocks filling a periodic channel, driven into each other at 1 m/s (c0 = 20 m/s):
    the fluid must compress where they meet, |rho/rho0 - 1| of order v/c0 = 5 %, and the
    collision must turn kinetic energy into compression, whatever the density form.  (A
    Shepard-normalised summation with equal m_j / rho_j returns rho0 at any spacing: no
    pressure, the blocks pass through each other.)"""
    blocks = [
        dict(name="a", material="water", shape="rectangle", lo=[0.0, 0.0], hi=[0.1, 0.1], velocity=[1.0, 0.0]),
        dict(name="b", material="water", shape="rectangle", lo=[0.1, 0.0], hi=[0.2, 0.1], velocity=[-1.0, 0.0]),
    ]
    cfg = box_scene(blocks=blocks, density=density,
                    walls=dict(left="periodic", right="periodic", bottom="free_slip", top="free_slip"))
    sim = scoursph.Simulation(cfg)
    ek0 = sim.diagnostics()["ekin"]
    sim.step(40)
    fluid = sim.type == 0
    err = np.abs(sim.rho[fluid] / RHO0 - 1.0).max()
    assert err > 0.01, f"max |rho/rho0 - 1| = {err:.3g} after {sim.steps} steps of head-on collision"
    assert sim.diagnostics()["ekin"] < 0.9 * ek0
