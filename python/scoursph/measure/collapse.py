"""The granular-collapse measurement: the end of the deposit (its run-out), from the particles'
thickness profile (config/validation/granular_collapse.yaml, tests/validation/test_granular_collapse.py,
the soil benchmark)."""
from __future__ import annotations

import numpy as np


def deposit_front(x: np.ndarray, area: float, x_back: float = 0.0, thickness: float = 1e-3,
                  bin_width: float = 0.01) -> float:
    """End of a granular deposit [m]: where its thickness first falls below ``thickness``.

    The thickness profile is the particles' area per unit length, t_k = N_k area / bin_width,
    over bins of ``bin_width`` from ``x_back`` (area: one particle's area, dx^2 for a lattice
    of spacing dx, i.e. its mass over the initial density).  Scanning from the back, the first
    bin thinner than ``thickness`` ends the deposit; the front is where t crosses
    ``thickness``, linear between that bin's centre and the one behind it (x_back when the
    first bin is already thinner), but not beyond the particles up to that bin (the foremost of
    them plus half a spacing, sqrt(area)): a deposit with a sharp end (a block) ends there, not
    half a bin further on.  Unlike the foremost particle, it does not follow the
    isolated particles beyond the deposit, whose number and reach grow as dx shrinks (a layer of
    one particle every few spacings has a thickness of a fraction of dx).
    """
    x = np.asarray(x, float)
    if area <= 0.0 or thickness <= 0.0 or bin_width <= 0.0:
        raise ValueError(f"deposit_front: area, thickness and bin_width must be > 0, got {area}, {thickness}, "
                         f"{bin_width}")
    x = x[x >= x_back]
    if x.size == 0:
        return float(x_back)
    nb = int(np.floor((x.max() - x_back) / bin_width)) + 2  # the last bin lies beyond every particle
    b = ((x - x_back) // bin_width).astype(int)
    t = np.bincount(b, minlength=nb) * area / bin_width
    k = int(np.argmax(t < thickness))
    if k == 0:
        return float(x_back)
    c0 = x_back + (k - 0.5) * bin_width  # centre of bin k - 1
    crossing = c0 + (t[k - 1] - thickness) / (t[k - 1] - t[k]) * bin_width
    return float(min(crossing, x[b <= k].max() + 0.5 * np.sqrt(area)))
