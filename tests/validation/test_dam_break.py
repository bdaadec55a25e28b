"""Dam break: surge front of a collapsing square water column against Martin & Moyce (1952).

Reference: J. C. Martin & W. J. Moyce (1952), Phil. Trans. R. Soc. A 244:312, square column
(n^2 = 1), data in python/scoursph/data/reference/martin_moyce_1952_front.csv (Z = x_front / a
against T = t sqrt(g / a), a = column width).  Scene: config/dam_break.yaml (a = 0.6 m), run at
dx = 0.02 and 0.01 m (a/30 and a/60).

Compared: the front (the foremost water particle) for 0.4 <= T <= 2.5 within 10 % of the
measurement, the required tolerance.  The front is a particle position, so it is resolved to
dx / a <= 0.033 in Z, at most 3 % of the smallest compared Z (about 1.1).  The data were
digitised from a plot, with an estimated uncertainty of a few hundredths in T (the file's
header), so each measured point (T, Z) is compared with the SPH front anywhere in
[T - 0.05, T + 0.05]: a horizontal error bar of the reference, not a shift of the simulation.
The peak front speed within 15 % of sqrt(2 g H0), the speed the experiment's front settles to
(dZ/dT -> sqrt 2 for H0 = a); because the front moves in particle steps, the speed is a
least-squares slope over windows dT = 0.5 wide rather than a difference of two samples.
"""
import numpy as np
import pytest

import scoursph

from scoursph.measure.dam_break import front_error

from .reference import CONFIG, load_csv, report_order

A, G = 0.6, 9.81


def front_history(spacing, t_values):
    sim = scoursph.Simulation(CONFIG / "dam_break.yaml", overrides=[f"particles.spacing={spacing}"])
    z = []
    for T in t_values:
        sim.advance_to(T / np.sqrt(G / A))
        z.append(sim.x[sim.type == 0].max() / A)
    return np.array(z)


T_BAR = 0.05  # uncertainty of the digitised T


@pytest.mark.parametrize("spacing", [0.02, 0.01])
def test_front_against_martin_moyce(spacing, record_property):
    ref = load_csv("martin_moyce_1952_front.csv")
    keep = ref["T"] <= 2.5
    T_ref, Z_ref = ref["T"][keep], ref["Z"][keep]
    Ts = np.round(np.arange(T_ref[0] - T_BAR, 2.5 + T_BAR + 1e-9, 0.01), 4)
    zs = front_history(spacing, Ts)
    err = front_error(Ts, zs, T_ref, Z_ref, t_min=0.0, t_max=2.5, t_bar=T_BAR)
    report_order("dam_break_front", spacing, err, record_property)
    assert err < 0.10, err
    # peak front speed: least-squares slope of Z(T) over windows of dT = 0.5
    win = [(Ts >= a) & (Ts <= a + 0.5) for a in np.arange(0.5, 2.01, 0.125)]
    speeds = [np.polyfit(Ts[m], zs[m], 1)[0] for m in win]
    assert abs(max(speeds) / np.sqrt(2.0) - 1.0) < 0.15, speeds
