"""Readers for the published reference data in ../shared/reference (each file names its source)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
REFERENCE = REPO.parent / "shared" / "reference"
CONFIG = REPO / "config"


def load_csv(name: str) -> dict[str, np.ndarray]:
    """Columns of a reference CSV (comment lines start with '#', then one header line)."""
    lines = [ln.strip() for ln in (REFERENCE / name).read_text().splitlines()
             if ln.strip() and not ln.startswith("#")]
    header = lines[0].split(",")
    data = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
    return {h: data[:, k] for k, h in enumerate(header)}


def cubic_shepard(x, y, q, px, py, h):
    """Shepard-normalised cubic-spline interpolation of particle values q at points (px, py)."""
    out = np.empty(len(px))
    for k, (a, b) in enumerate(zip(px, py)):
        r = np.hypot(x - a, y - b) / h
        w = np.where(r < 1, 2 / 3 - r**2 + 0.5 * r**3, np.where(r < 2, (2 - r) ** 3 / 6, 0.0))
        out[k] = (w * q).sum() / w.sum()
    return out
