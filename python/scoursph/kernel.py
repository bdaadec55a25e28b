"""The SPH cubic spline kernel in 2D (Monaghan 1992) and Shepard-normalised kernel interpolation.

This is the kernel of the engine (core/kernel_cubic.h), written once for Python: the scene
builder's lattice sum (summation-density masses) and every measurement that interpolates
particle values at points use it.

    W(r, h) = sigma w(q),  q = r / h,  sigma = 15 / (7 pi h^2),
    w(q) = 2/3 - q^2 + q^3/2 (q < 1),  (2 - q)^3 / 6 (1 <= q < 2),  0 beyond (support 2h).
"""
from __future__ import annotations

import math
from typing import Iterable, Sequence

import numpy as np


def cubic_shape(q) -> np.ndarray:
    """The dimensionless shape w(q) of the cubic spline at q = r / h."""
    q = np.asarray(q)
    return np.where(q < 1, 2 / 3 - q**2 + 0.5 * q**3, np.where(q < 2, (2 - q) ** 3 / 6, 0.0))


def cubic_norm_2d(h: float) -> float:
    """The 2D normalisation sigma = 15 / (7 pi h^2) [m-2] (h in units of dx: the lattice's)."""
    return 15.0 / (7.0 * math.pi * h**2)


def cubic_spline_2d(r, h: float) -> np.ndarray:
    """2D cubic spline W(r, h) [m-2], the engine's kernel."""
    return cubic_norm_2d(h) * cubic_shape(np.asarray(r) / h)


def shepard(x, y, values, points: Iterable[Sequence[float]], h: float, volume=None) -> np.ndarray:
    """Shepard-normalised kernel interpolation sum_a V_a q_a W_a / sum_a V_a W_a of particle
    values q_a at (x_a, y_a) at each point (NaN where no particle is within 2h); V_a = 1 when
    volume is None."""
    x, y, values = (np.asarray(a, float) for a in (x, y, values))
    vol = np.ones_like(x) if volume is None else np.asarray(volume, float)
    out = []
    for px, py in points:
        w = vol * cubic_spline_2d(np.hypot(x - px, y - py), h)
        s = w.sum()
        out.append((w * values).sum() / s if s > 0 else math.nan)
    return np.array(out)
