"""The dam-break measurement (Martin & Moyce 1952, square column n^2 = 1): the surge front z
is the largest distance of a fluid particle from the back wall, scaled as Z = z / a and
T = t sqrt(g / a) with a the initial column width, and its error against the reference points.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Mapping

import numpy as np

from ..constants import FLUID
from ..engine.reader import Run, open_run


def front_position(x: np.ndarray, kind: np.ndarray) -> float:
    """Largest x of the fluid particles (kind == FLUID) [m]."""
    xf = np.asarray(x)[np.asarray(kind) == FLUID]
    return float(xf.max()) if xf.size else math.nan


def dambreak_scales(cfg: Mapping) -> tuple[float, float, float]:
    """(a, g, x_wall) of a dam-break config: the width of the first water block [m], the
    magnitude of gravity [m s-2] and the x of the back wall (domain.lo x) [m]."""
    water = [b for b in cfg.get("blocks", []) if b.get("material") == "water"]
    if not water:
        raise ValueError("dam break: the config has no water block")
    b = water[0]
    if b.get("shape") == "rectangle":
        xs = [b["lo"][0], b["hi"][0]]
    else:
        xs = [v[0] for v in b["vertices"]]
    x_wall = float(cfg["domain"]["lo"][0])
    a = max(xs) - x_wall
    g = math.hypot(*cfg["gravity"])
    return float(a), float(g), x_wall


def dambreak_front(run: Run | str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Surge front of a dam-break run, one value per frame: (T, Z) with T = t sqrt(g/a) and
    Z = (x_front - x_wall) / a, both dimensionless; a, g and x_wall from the run's config."""
    if not isinstance(run, Run):
        run = open_run(run)
    a, g, x_wall = dambreak_scales(run.config)
    T = np.empty(len(run))
    Z = np.empty(len(run))
    for k, fr in enumerate(run.frames()):
        T[k] = fr.attrs["time"] * math.sqrt(g / a)
        Z[k] = (front_position(fr["x"].values, fr["type"].values) - x_wall) / a
    return T, Z


def load_front_reference(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """(T, Z) columns of a reference CSV: '#' comment lines, a header naming the columns
    (T and Z among them), then comma-separated numbers."""
    lines = [ln.strip() for ln in Path(path).read_text().splitlines()]
    lines = [ln for ln in lines if ln and not ln.startswith("#")]
    if not lines:
        raise ValueError(f"{path}: no header line")
    header = [c.strip() for c in lines[0].split(",")]
    if "T" not in header or "Z" not in header:
        raise ValueError(f"{path}: header {lines[0]!r} has no T and Z columns")
    rows = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]], float).reshape(-1, len(header))
    return rows[:, header.index("T")], rows[:, header.index("Z")]


def front_error(T: np.ndarray, Z: np.ndarray, ref_T: np.ndarray, ref_Z: np.ndarray,
                t_min: float = 0.4, t_max: float = 2.5, t_bar: float = 0.05) -> float:
    """Largest relative error of the simulated front (T, Z) against reference points
    (T_r, Z_r) with t_min <= T_r <= t_max.

    The Martin & Moyce data were digitised from a plot and carry an uncertainty of a few
    hundredths in T (see the reference file's header), so each reference point is compared with
    the simulated front anywhere within its horizontal error bar T_r +- t_bar:
    ``max_r min_{|T - T_r| <= t_bar} |Z(T) - Z_r| / Z_r``, with Z(T) interpolated linearly
    between the samples (so the result does not depend on how often the front was sampled).
    Reference points past the last sample are left out (a shorter run); NaN when no point is
    compared."""
    T, Z = np.asarray(T, float), np.asarray(Z, float)
    if T.size == 0:
        return math.nan
    order = np.argsort(T, kind="stable")
    T, Z = T[order], Z[order]
    worst, compared = 0.0, 0
    for tr, zr in zip(np.asarray(ref_T, float), np.asarray(ref_Z, float)):
        if not t_min <= tr <= min(t_max, T[-1]):
            continue
        compared += 1
        lo, hi = max(tr - t_bar, T[0]), min(tr + t_bar, T[-1])
        tt = np.linspace(lo, hi, 201) if hi > lo else np.array([tr])
        worst = max(worst, float(np.min(np.abs(np.interp(tt, T, Z) - zr)) / zr))
    return worst if compared else math.nan
