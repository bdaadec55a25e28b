"""scoursph.study.statistics on synthetic members with known mean and spread.

Coverage checks draw many ensembles from a normal distribution with a seeded generator and count
how often the interval holds the true mean (difference).  With D draws the count's standard
error at p = 0.95 is sqrt(p (1 - p) / D) = 0.0034 for D = 4000, so a window of +-0.015 (over 4
standard errors) fails a correct interval about once in 10^4 runs and a 93 %- or 97 %-interval
reliably.  The percentile bootstrap is known to under-cover at small N (Efron & Tibshirani 1993,
ch. 13: its interval is about sqrt((N-1)/N) times too narrow, and uses normal rather than t
quantiles): with 1000 draws (standard error 0.0069) it is held to +-0.025 at N = 40 and only
bounded below at N = 5.
"""
import math

import numpy as np
import pytest

from scoursph.study.statistics import BOOTSTRAP_MIN, ensemble_summary, verdict, welch_difference

DRAWS = 4000


def coverage(n, interval, mu=0.7, sigma=0.2, seed=1, draws=DRAWS):
    rng = np.random.default_rng(seed)
    hits = 0
    for _ in range(draws):
        lo, hi = interval(rng.normal(mu, sigma, n))
        hits += lo <= mu <= hi
    return hits / draws


def test_summary_of_known_members():
    s = ensemble_summary([1.0, 2.0, 3.0, 4.0])
    assert s["n"] == 4 and s["mean"] == 2.5 and s["std"] == pytest.approx(math.sqrt(5 / 3))
    half = 3.182446305284263 * math.sqrt(5 / 3) / 2     # t_{0.975, 3} (tables) x s / sqrt(4)
    assert (s["ci_lo"], s["ci_hi"]) == pytest.approx((2.5 - half, 2.5 + half))
    assert math.isnan(s["boot_lo"]) and BOOTSTRAP_MIN == 5   # no bootstrap below 5 members
    s5 = ensemble_summary([1.0, 2.0, 3.0, 4.0, 5.0, float("nan")])    # a failed member left out
    assert s5["n"] == 5 and s5["mean"] == 3.0 and 1.0 <= s5["boot_lo"] < 3.0 < s5["boot_hi"] <= 5.0
    assert ensemble_summary([1.0, 2.0, 3.0, 4.0, 5.0]) == s5               # the seeded resampling repeats
    one = ensemble_summary([0.3])
    assert one["mean"] == 0.3 and math.isnan(one["std"]) and math.isnan(one["ci_lo"])


@pytest.mark.parametrize("n", [3, 4, 8])
def test_t_interval_covers_the_true_mean_at_its_rate(n):
    c = coverage(n, lambda v: (lambda s: (s["ci_lo"], s["ci_hi"]))(ensemble_summary(v)))
    assert c == pytest.approx(0.95, abs=0.015), c


def test_bootstrap_interval_covers_at_its_rate_for_many_members_and_less_for_few():
    boot = lambda v: (lambda s: (s["boot_lo"], s["boot_hi"]))(ensemble_summary(v))  # noqa: E731
    assert coverage(40, boot, draws=1000) == pytest.approx(0.95, abs=0.025)
    assert 0.8 < coverage(5, boot, draws=1000) < 0.95


def test_welch_interval_covers_the_true_difference_at_its_rate():
    """Unequal spreads and sizes, the case Welch's interval is for."""
    rng = np.random.default_rng(2)
    hits = 0
    for _ in range(DRAWS):
        d = welch_difference(rng.normal(1.0, 0.1, 4), rng.normal(1.3, 0.4, 6))
        hits += d["lo"] <= 0.3 <= d["hi"]
    assert hits / DRAWS == pytest.approx(0.95, abs=0.015)


def test_welch_difference_and_verdicts():
    a, b = [1.0, 1.1, 0.9, 1.0], [2.0, 2.1, 1.9, 2.0]
    d = welch_difference(a, b)
    assert d["diff"] == pytest.approx(1.0) and d["verdict"] == "higher" and d["lo"] > 0
    assert d["dof"] == pytest.approx(6.0)                          # equal spreads and sizes: 2 (n - 1)
    assert welch_difference(b, a)["verdict"] == "lower"
    assert welch_difference(a, [1.05, 0.95, 1.2, 0.85])["verdict"] == "not resolved"
    assert welch_difference(a, [3.0])["verdict"] == "not resolved"          # no spread of b to judge by
    exact = welch_difference([1.0, 1.0], [1.5, 1.5])
    assert (exact["lo"], exact["hi"], exact["verdict"]) == (0.5, 0.5, "higher")
    assert welch_difference([1.0, 1.0], [1.0, 1.0])["verdict"] == "not resolved"
    same = welch_difference([0.005 - 1e-17] * 3, [0.005] * 3)     # equal but for round-off
    assert (same["diff"], same["verdict"]) == (0.0, "not resolved")
    assert [verdict(0.1, 0.2), verdict(-0.2, -0.1), verdict(-0.1, 0.1), verdict(0.0, 0.1)] == [
        "higher", "lower", "not resolved", "not resolved"]
