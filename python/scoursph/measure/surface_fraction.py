"""The soil surface from the kernel-interpolated soil volume fraction (measure.surface:
volume_fraction), a surface that moves continuously rather than in steps of one particle.

    phi(x, y) = sum_j V_j W(|(x, y) - x_j|, h) / S,   V_j = m_j / rho_j,

over the soil particles j, with S = dx^2 sum W over the infinite square lattice (the discrete
kernel integral, scene.builder.lattice_kernel_sum), so that phi = 1 inside a lattice block.  On
each column x_k phi is sampled on a grid of ``cell`` = dx/4 in y, and the surface z_s(x_k) is the
highest level where phi falls through 0.5, linear between grid points.  For a block filled on the
lattice (its particles dx/2 inside its faces), half the kernel's lattice sum lies on each side of
the block's top face, so phi = 0.5 there up to the lattice's ripple: the surface of an undisturbed
bed is its face, at any offset of the lattice.  A single soil particle away from the bed has at
most phi = W(0) dx^2 / S, about 0.3 at h = 1.2 dx: a grain in suspension does not count.  Columns
with no soil within 2h are NaN.
"""
from __future__ import annotations

import numpy as np

from ..kernel import cubic_norm_2d, cubic_shape
from ..scene.builder import lattice_kernel_sum

PHI_SURFACE = 0.5


def volume_fraction_surface(x, y, x_grid, dx: float, h: float, volume=None, cell: float | None = None) -> np.ndarray:
    """z_s on ``x_grid`` of the soil particles at (x, y) with volumes ``volume`` (default dx^2),
    spacing dx and smoothing length h (module doc)."""
    x, y, xg = np.asarray(x, float), np.asarray(y, float), np.asarray(x_grid, float)
    if dx <= 0 or h <= 0:
        raise ValueError(f"dx and h must be > 0, got dx = {dx}, h = {h}")
    vol = np.full(x.shape, dx * dx) if volume is None else np.asarray(volume, float)
    cell = 0.25 * dx if cell is None else float(cell)
    scale = cubic_norm_2d(h) / lattice_kernel_sum(h / dx)
    out = np.full(xg.shape, np.nan)
    order = np.argsort(x)
    xs, ys, vs = x[order], y[order], vol[order]
    lo = np.searchsorted(xs, xg - 2.0 * h, side="left")
    hi = np.searchsorted(xs, xg + 2.0 * h, side="right")
    for k, (a, b) in enumerate(zip(lo, hi)):
        if b <= a:
            continue
        px, py, pv = xs[a:b], ys[a:b], vs[a:b]
        top = py.max() + 2.0 * h
        levels = np.arange(np.floor((py.min() - 2.0 * h) / cell), np.ceil(top / cell) + 1) * cell
        r = np.hypot(px[None, :] - xg[k], py[None, :] - levels[:, None])
        phi = scale * (cubic_shape(r / h) * pv[None, :]).sum(axis=1)
        inside = np.nonzero(phi >= PHI_SURFACE)[0]
        if inside.size == 0:
            continue
        i = inside[-1]                       # the highest level inside; the one above is outside
        if i + 1 >= len(levels):
            out[k] = levels[i]
            continue
        f = (phi[i] - PHI_SURFACE) / (phi[i] - phi[i + 1])
        out[k] = levels[i] + f * cell
    return out
