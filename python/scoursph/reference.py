"""The published reference data that the package carries (``scoursph/data/reference/``).

Each file opens with its provenance header: the quantity and units, the original publication
(table or figure) and how the numbers were obtained.  The files are package data, found through
``importlib.resources``, so an installed package reads them as well as a source checkout.

- ``martin_moyce_1952_front.csv``, ``martin_moyce_1952_height.csv``: dam-break surge front and
  residual height (Martin & Moyce 1952, square column);
- ``ghia_1982_re100_u.csv``, ``ghia_1982_re100_v.csv``: lid-driven cavity centre-line velocities
  at Re = 100 (Ghia, Ghia & Shin 1982, Tables I and II);
- ``aluminium_rod_collapse.yaml``: run-out laws of planar aluminium-rod column collapses
  (Nguyen, Bui & Fukagawa 2015);
- ``lube_2005_collapse.md``: notes on the published granular-collapse run-out laws.

:func:`load_reference_csv` reads the columns of such a CSV file.
"""
from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

import numpy as np

from .errors import ConfigError

DAM_BREAK_FRONT = "martin_moyce_1952_front.csv"


def _folder():
    return resources.files("scoursph") / "data" / "reference"


def names() -> list[str]:
    """The packaged reference files, sorted."""
    return sorted(p.name for p in _folder().iterdir() if p.is_file())


def path(name: str) -> Path:
    """Filesystem path of the packaged reference file ``name`` (one of :func:`names`).  The
    package carries a compiled extension, so it is installed as files, never imported from a
    zip: its data are real paths that stay valid after this returns."""
    if name not in names():
        raise ConfigError(f"no packaged reference data '{name}' (packaged: {', '.join(names())})")
    return Path(os.fspath(_folder() / name))


def resolve(value: str | os.PathLike, root: str | os.PathLike = ".", key: str = "reference") -> Path:
    """The file a config's reference entry ``value`` means: the name of a packaged reference file
    (:func:`names`), or else a path, relative to ``root`` unless absolute, that must exist.
    A ConfigError names ``key`` when it is neither."""
    text = os.fspath(value)
    if text in names():
        return path(text)
    p = Path(text) if Path(text).is_absolute() else Path(root) / text
    if p.is_file():
        return p.resolve()
    raise ConfigError(f"{key}: '{text}' is neither a packaged reference file ({', '.join(names())}) "
                      f"nor an existing file (looked for {p})")


def load_reference_csv(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Columns of a reference CSV ('#' comment lines, then one header line, then numbers)."""
    lines = [ln.strip() for ln in Path(path).read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    header = [c.strip() for c in lines[0].split(",")]
    data = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]], float).reshape(-1, len(header))
    return {h: data[:, k] for k, h in enumerate(header)}
