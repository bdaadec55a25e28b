"""Ensemble statistics of a study's members: what the members of a case say about a quantity,
and whether two cases differ by more than their members scatter.

* :func:`ensemble_summary`: over the member axis, the mean, the standard deviation (ddof = 1),
  a ``CONFIDENCE`` interval for the mean from Student's t, mean +- t_{(1+c)/2, N-1} s / sqrt(N),
  and, with N >= ``BOOTSTRAP_MIN`` members, a bootstrap percentile interval for the mean
  (Efron & Tibshirani 1993, ch. 13; resampled with a fixed seed, so a study's numbers are
  reproducible).  The t interval assumes normal members; the percentile bootstrap makes no such
  assumption but covers less than its nominal rate at small N, so both are given.
* :func:`welch_difference`: the difference of two cases' means, mean(b) - mean(a), with its
  interval from Welch's t (unequal variances; Welch 1947, Biometrika 34:28, the
  Welch-Satterthwaite degrees of freedom) and the verdict ``higher`` (the interval above 0),
  ``lower`` (below 0) or ``not resolved`` (it contains 0, or a case has fewer than 2 members, so
  no spread to judge by).

NaN members (a run that failed to give the quantity) are left out of each statistic.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
BOOTSTRAP_MIN = 5
BOOTSTRAP_RESAMPLES = 4000
BOOTSTRAP_SEED = 20261221
VERDICTS = ("higher", "lower", "not resolved")


@lru_cache(maxsize=256)
def _t_quantile(confidence: float, dof: float) -> float:
    """Student's t quantile of a two-sided ``confidence`` interval at ``dof`` degrees of freedom."""
    return float(stats.t.ppf(0.5 + 0.5 * confidence, dof))


def _members(values) -> np.ndarray:
    v = np.asarray(values, dtype=float).ravel()
    return v[np.isfinite(v)]


def ensemble_summary(values, confidence: float = CONFIDENCE) -> dict:
    """n, mean, std, t interval (ci_lo, ci_hi) and, for n >= BOOTSTRAP_MIN, the bootstrap
    percentile interval (boot_lo, boot_hi; NaN below) of one quantity's member values."""
    v = _members(values)
    n = v.size
    nan = float("nan")
    out = dict(n=n, mean=float(v.mean()) if n else nan, std=float(v.std(ddof=1)) if n > 1 else nan,
               ci_lo=nan, ci_hi=nan, boot_lo=nan, boot_hi=nan)
    if n > 1:
        half = _t_quantile(confidence, n - 1) * out["std"] / math.sqrt(n)
        out["ci_lo"], out["ci_hi"] = out["mean"] - half, out["mean"] + half
    if n >= BOOTSTRAP_MIN:
        rng = np.random.default_rng(BOOTSTRAP_SEED)
        means = v[rng.integers(0, n, size=(BOOTSTRAP_RESAMPLES, n))].mean(axis=1)
        out["boot_lo"], out["boot_hi"] = (float(q) for q in np.quantile(means, [0.5 - 0.5 * confidence,
                                                                                0.5 + 0.5 * confidence]))
    return out


def welch_difference(a, b, confidence: float = CONFIDENCE) -> dict:
    """mean(b) - mean(a) with its Welch interval (lo, hi), the degrees of freedom and the verdict."""
    va, vb = _members(a), _members(b)
    nan = float("nan")
    out = dict(diff=float(vb.mean() - va.mean()) if va.size and vb.size else nan, lo=nan, hi=nan, dof=nan,
               verdict="not resolved")
    if va.size < 2 or vb.size < 2:
        return out
    qa, qb = va.var(ddof=1) / va.size, vb.var(ddof=1) / vb.size
    se = math.sqrt(qa + qb)
    if se == 0.0:   # every member of both cases equal: the difference is exact, 0 to round-off
        if abs(out["diff"]) <= 1e-9 * max(abs(float(va.mean())), abs(float(vb.mean())), 1e-300):
            out["diff"] = 0.0
        out.update(lo=out["diff"], hi=out["diff"], dof=float("inf"))
    else:
        dof = (qa + qb) ** 2 / (qa * qa / (va.size - 1) + qb * qb / (vb.size - 1))
        half = _t_quantile(confidence, dof) * se
        out.update(lo=out["diff"] - half, hi=out["diff"] + half, dof=float(dof))
    out["verdict"] = verdict(out["lo"], out["hi"])
    return out


def verdict(lo: float, hi: float) -> str:
    """``higher`` when the interval [lo, hi] of b - a lies above 0, ``lower`` below, else
    ``not resolved``."""
    if lo > 0.0:
        return "higher"
    if hi < 0.0:
        return "lower"
    return "not resolved"
