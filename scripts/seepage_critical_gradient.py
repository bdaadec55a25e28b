#!/usr/bin/env python3
"""Scan the imposed hydraulic gradient of the heave U-tube (config/validation/seepage_heave.yaml)
and report where the soil column starts to heave (Terzaghi: i_c = gamma'/gamma_w = 1.008 for
rho_sat = 2008 kg/m3).

For each imposed ratio r = dh / (L i_c) (dh: reservoir level minus the overflow level 0.30 m,
L = 0.1 m) the run lasts T seconds; it prints the gradient measured inside the soil (probes
5 cm apart at mid-column, mean over the first 0.3 s), the rise of the bottom layer (the column
leaving the screen) and of the top layer, and the verdict: heave when the bottom layer has
risen by more than 0.5 dx.  Usage:

    .venv/bin/python scripts/seepage_critical_gradient.py [--ratios 0.8 0.9 1.0 1.1 1.2] [--T 1.0]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))

import scoursph  # noqa: E402
from scoursph.measure import seepage  # noqa: E402

I_C, L, RIGHT, DX, H = 1.008, 0.1, 0.30, 0.01, 0.012


def run(ratio: float, t_end: float) -> dict:
    level = RIGHT + ratio * I_C * L
    sim = scoursph.Simulation(REPO / "config" / "validation" / "seepage_heave.yaml", overrides=[
        f"blocks.5.hi=[0.15, {level}]", f"blocks.0.water_level={level}", f"blocks.2.water_level={level}",
        f"blocks.3.water_level=[{RIGHT}, {level}]"])
    soil = sim.type == 3
    top, bot = sim.id[soil & (sim.y > 0.22 - DX)], sim.id[soil & (sim.y < 0.12 + DX)]
    y_top, y_bot = sim.y[np.isin(sim.id, top)].mean(), sim.y[np.isin(sim.id, bot)].mean()
    grads = []
    for t in np.arange(0.1, t_end + 1e-9, 0.1):
        sim.advance_to(t)
        if t <= 0.3 + 1e-9:
            grads.append(seepage.gradient_between(sim.x, sim.y, sim.p, sim.type, (0.235, 0.145), (0.235, 0.195), H))
    rise_top = sim.y[np.isin(sim.id, top)].mean() - y_top
    rise_bot = sim.y[np.isin(sim.id, bot)].mean() - y_bot
    return dict(ratio=ratio, i_soil=float(np.mean(grads)) / I_C, rise_top=rise_top, rise_bottom=rise_bot,
                heave=bool(rise_bot > 0.5 * DX))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ratios", type=float, nargs="+", default=[0.8, 0.9, 1.0, 1.1, 1.2])
    ap.add_argument("--T", type=float, default=1.0)
    args = ap.parse_args(argv)
    print(f"{'dh/(L i_c)':>10} {'i_soil/i_c':>10} {'top rise [mm]':>14} {'bottom rise [mm]':>16}  verdict")
    for r in args.ratios:
        res = run(r, args.T)
        print(f"{r:>10.3f} {res['i_soil']:>10.3f} {1e3 * res['rise_top']:>14.2f} {1e3 * res['rise_bottom']:>16.2f}  "
              f"{'heave' if res['heave'] else 'no heave'}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
