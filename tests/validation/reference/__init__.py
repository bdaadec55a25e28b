"""The validations' references: readers for the published reference data that the package
carries (scoursph.reference; each file names its source in its header), the observed-order
report, and (modules beside this one) the finite-volume Laplace solvers of the seepage cases."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from scoursph import reference
from scoursph.reference import load_reference_csv
from scoursph.kernel import shepard  # noqa: F401

REPO = Path(__file__).resolve().parents[3]
CONFIG = REPO / "config"


def load_csv(name: str) -> dict[str, np.ndarray]:
    """Columns of the packaged reference CSV ``name``."""
    return load_reference_csv(reference.path(name))


def power_law(name: str, quantity: str, a: float, extrapolate: bool = False) -> float:
    """prefactor * a ** exponent of the law for ``quantity`` in the packaged YAML file ``name``
    whose range holds a (file format: aluminium_rod_collapse.yaml).  Outside
    every range a ValueError, unless ``extrapolate``: then the law of the nearest range."""
    import yaml

    laws = yaml.safe_load(reference.path(name).read_text())["laws"][quantity]

    def dist(law):
        lo, hi = law["a_min"], law["a_max"]
        return max(lo - a, 0.0, a - hi if hi is not None else 0.0)

    law = min(laws, key=dist)
    if dist(law) > 0.0 and not extrapolate:
        raise ValueError(f"{name}: no {quantity} law holds at a = {a} (ranges: "
                         f"{[(v['a_min'], v['a_max']) for v in laws]})")
    return law["prefactor"] * a ** law["exponent"]


_ERRORS: dict[str, dict[float, float]] = {}


def report_order(case: str, spacing: float, error: float, record_property=None) -> float | None:
    """Collect the error of validation case ``case`` at ``spacing`` (its parametrized runs, in
    any order); once two spacings are in, report the observed order of the finest two,
    p = ln(e_coarse / e_fine) / ln(dx_coarse / dx_fine): printed (``pytest -s``) and recorded
    as the test's property ``observed_order``.  Returns p, or None with one spacing so far."""
    import math

    errs = _ERRORS.setdefault(case, {})
    errs[float(spacing)] = float(error)
    if len(errs) < 2:
        return None
    (dc, ec), (df, ef) = sorted(errs.items(), reverse=True)[-2:]
    p = math.log(ec / ef) / math.log(dc / df) if ec > 0 and ef > 0 else math.nan
    print(f"{case}: error {ec:.4g} at dx = {dc:g}, {ef:.4g} at dx = {df:g}: observed order {p:.2f}")
    if record_property is not None:
        record_property("observed_order", p)
    return p
