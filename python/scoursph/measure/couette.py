"""The Couette start-up flow's exact solution (config/validation/couette.yaml; the accuracy
benchmark and tests/validation/test_couette_poiseuille.py compare the SPH velocity with it)."""
from __future__ import annotations

import numpy as np


def couette_startup(y: np.ndarray, t: float, v0: float, gap: float, nu: float, terms: int = 200) -> np.ndarray:
    """Start-up Couette velocity u(y, t) [m s-1] between a plate at rest (y = 0) and one moving at
    v0 (y = gap) from t = 0; series solution, Morris, Fox & Zhu (1997) Eq. (21)."""
    n = np.arange(1, terms + 1)[:, None]
    series = (2 * v0 / (n * np.pi) * (-1.0) ** n * np.sin(n * np.pi * np.asarray(y) / gap)
              * np.exp(-nu * n**2 * np.pi**2 * t / gap**2))
    return v0 * np.asarray(y) / gap + series.sum(axis=0)
