"""Bearing capacity of a rigid strip footing pushed into soil at a prescribed velocity
(config/validation/bearing_capacity_*.yaml, tests/validation/test_bearing_capacity.py).

Measurement: the footing (rigid body ``footing``) moves down at constant speed; its mean
contact pressure q = F_y / B (rigid_body.c) is sampled every ``sample`` seconds of simulated
time against its settlement s.  The ultimate pressure is the mean of q over the samples with
settlement in [0.1 B, 0.2 B], the plastic branch of the pressure-settlement curve (the
footing's whole-body contact force: base and, once it has sunk in, its sides).

The cohesive case against Prandtl (``cohesive_prandtl``; tests/validation/test_bearing_capacity.py
and the accuracy benchmark, scoursph.bench.accuracy, measure it so): q_u at cohesion c and
spacing dx over (2 + pi) c and the error |q_u / ((2 + pi) c) - 1|; on the half domain (below)
where B/2 is a whole number of spacings (half_fits: dx = 0.005, 0.0025 m), on the full domain
otherwise (dx = 0.01 m, B = 7 dx).

Convergence study (``python -m scoursph.measure.bearing``): the cohesive case (Prandtl 1920,
q_u = (2 + pi) c) for each cohesion at dx = 0.01 m and 0.005 m, and the frictional case
(N_gamma = 2 q_u / (gamma B)), printed as a table and written as JSON.  Each row also gives the
window mean with the embedment of the settled footing (depth D = s) taken out, to compare with
the surface-footing references: Brinch Hansen's depth factor 1 + 0.4 D/B for the cohesive
case, the surcharge term gamma D N_q (Terzaghi's superposition) for the frictional one; and the
plastic branch extrapolated to zero settlement (``surface_pressure``), which needs no such factor.  The runs at
dx = 0.005 m use the half domain x >= 0 with the free-slip (symmetric) wall at the footing's
centre line (B/2 = 7 dx there; at dx = 0.01 m B/2 is not on the lattice, so the full domain).
"""
from __future__ import annotations

import argparse
import copy
import json
import math
import time
from pathlib import Path

import numpy as np

from ..engine.simulation import Simulation
from ..scene.config import load_config

REPO = Path(__file__).resolve().parents[3]
CONFIG = REPO / "config" / "validation"
COHESIVE = CONFIG / "bearing_capacity_cohesive.yaml"
WINDOW = (0.1, 0.2)   # settlement range of the ultimate pressure [B]
PRANDTL_NC = 2.0 + math.pi   # Prandtl (1920): q_u = (2 + pi) c, strip footing on Tresca soil [1]


def footing_width(cfg) -> float:
    """Width B of the body named footing (the full footing, also in a half-domain run) [m]."""
    b = next(b for b in cfg["bodies"] if b["name"] == "footing")
    lo_x, hi_x = b["lo"][0], b["hi"][0]
    return 2.0 * (hi_x - lo_x) if _is_half(cfg) else hi_x - lo_x


def _is_half(cfg) -> bool:
    b = next(b for b in cfg["bodies"] if b["name"] == "footing")
    return b["lo"][0] == cfg["domain"]["lo"][0] and cfg["walls"]["left"]["type"] == "free_slip"


def half_fits(cfg: dict) -> bool:
    """Whether the half domain of ``cfg`` (half_domain: cut at the footing's centre line x = 0)
    puts the footing on the lattice: its half width a whole number of spacings."""
    b = next(b for b in cfg["bodies"] if b["name"] == "footing")
    n = b["hi"][0] / cfg["particles"]["spacing"]
    return abs(n - round(n)) < 1e-9


def half_domain(cfg: dict) -> dict:
    """The same scene cut at the footing's centre line x = 0, with the left side a free-slip
    (symmetric) wall: half the particles, the same mean pressure."""
    cfg = copy.deepcopy(cfg)
    cfg["domain"]["lo"][0] = 0.0
    for blk in cfg["blocks"] + cfg["bodies"]:
        blk["lo"][0] = max(blk["lo"][0], 0.0)
    cfg["walls"]["left"] = dict(type="free_slip")
    return cfg


def pressure_settlement(sim: Simulation, sample: float, until: float | None = None) -> dict:
    """Run to ``until`` (default time.end) without file output, sampling the footing's state
    every ``sample`` seconds: arrays t [s], s (settlement, downward) [m], q (mean pressure) [Pa]."""
    sim.run(until=until, write=False, interval=sample)
    h = sim.body_history.sel(body="footing")
    return dict(t=h["time"].values, s=-h["uy"].values, q=h["pressure"].values)


def _in_window(settlement, width: float, window):
    """settlement / B, and the mask of the samples with it in [window[0], window[1]]."""
    s = np.asarray(settlement) / width
    return s, (s >= window[0] - 1e-9) & (s <= window[1] + 1e-9)


def ultimate_pressure(settlement, pressure, width: float, window=WINDOW) -> float:
    """Mean pressure [Pa] over the samples with settlement in [window[0] B, window[1] B]."""
    s, sel = _in_window(settlement, width, window)
    if not sel.any():
        raise ValueError(f"no sample with settlement in {window} B (reached {s.max():.3g} B)")
    return float(np.mean(np.asarray(pressure)[sel]))


def surface_pressure(settlement, pressure, width: float, window=WINDOW) -> float:
    """Pressure [Pa] of the plastic branch extrapolated to zero settlement: the intercept at s = 0
    of the least-squares line q = q_0 + k s through the samples with settlement in
    [window[0] B, window[1] B].  A footing sunk by s is embedded by D = s, which the
    surface-footing solutions (Prandtl) do not have; on the plastic branch q grows linearly with
    D/B (Brinch Hansen's depth factor 1 + 0.4 D/B for the cohesive case), so q_0 is the capacity
    of the footing at the surface, the quantity those solutions give."""
    s, sel = _in_window(settlement, width, window)
    if np.count_nonzero(sel) < 2:
        raise ValueError(f"fewer than 2 samples with settlement in {window} B (reached {s.max():.3g} B)")
    slope, q0 = np.polyfit(s[sel], np.asarray(pressure)[sel], 1)
    return float(q0)


def measure(config: Path, overrides=(), half: bool = False, sample: float = 0.0025, threads=None) -> dict:
    """Run one bearing-capacity config; q_u and the pressure-settlement curve."""
    cfg = load_config(config, overrides)
    if half:
        cfg = half_domain(cfg)
    sim = Simulation(cfg, threads=threads)
    width = footing_width(cfg)
    curve = pressure_settlement(sim, sample)
    return dict(q_u=ultimate_pressure(curve["s"], curve["q"], width), width=width, n=sim.n, steps=sim.steps,
                wall=sim.wall_time, curve=curve, config=cfg)


def cohesive_prandtl(cohesion: float | None = None, dx: float | None = None, overrides=(), threads=None,
                     config: Path = COHESIVE) -> dict:
    """The cohesive case (config/validation/bearing_capacity_cohesive.yaml) against Prandtl.

    ``cohesion`` c [Pa] and spacing ``dx`` [m] override the config's (None: the config's, 30 kPa
    and 0.01 m); further ``overrides`` are applied after them.  The run is on the half domain
    where half_fits, else on the full one.  Returns measure()'s dict (q_u [Pa], width [m], n,
    steps, wall [s], curve, config) with cohesion [Pa], half (bool), prandtl = (2 + pi) c [Pa],
    ratio = q_u / prandtl [1], error = |ratio - 1| [1], depth_corrected [1]: the window mean
    of q - (2 + pi) c 0.4 s / B (Brinch Hansen's depth factor 1 + 0.4 D/B, D = s) over prandtl,
    and surface [1]: surface_pressure (the plastic branch at zero settlement) over prandtl, with
    surface_error = |surface - 1| [1].
    """
    ovr = ([] if dx is None else [f"particles.spacing={dx!r}"]) + \
        ([] if cohesion is None else [f"materials.soil.cohesion={cohesion!r}"]) + list(overrides)
    cfg = load_config(config, ovr)
    half = half_fits(cfg)
    res = measure(config, ovr, half=half, threads=threads)
    c = float(res["config"]["materials"]["soil"]["cohesion"])
    qp = PRANDTL_NC * c
    s, q = res["curve"]["s"], res["curve"]["q"]
    depth = ultimate_pressure(s, q - qp * 0.4 * s / res["width"], res["width"])
    ratio = res["q_u"] / qp
    surface = surface_pressure(s, q, res["width"]) / qp
    return dict(res, cohesion=c, half=half, prandtl=qp, ratio=ratio, error=abs(ratio - 1.0),
                depth_corrected=depth / qp, surface=surface, surface_error=abs(surface - 1.0))


def _row(name, dx, res, ref, ref_name, q_depth):
    """A result row; ``q_depth`` is the pressure the embedment adds at settlement s (array), so
    depth_corrected is the window mean of (q - q_depth) / ref."""
    c = res["curve"]
    q_surface = ultimate_pressure(c["s"], c["q"] - q_depth(c["s"]), res["width"])
    return dict(case=name, dx=dx, particles=res["n"], steps=res["steps"], wall_s=round(res["wall"], 1),
                q_u=res["q_u"], reference=ref_name, ratio=res["q_u"] / ref, depth_corrected=q_surface / ref,
                surface=surface_pressure(c["s"], c["q"], res["width"]) / ref)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m scoursph.measure.bearing", description=__doc__.split("\n\n")[0])
    ap.add_argument("--dx", type=float, nargs="+", default=[0.01, 0.005], help="spacings [m] (default 0.01 0.005)")
    ap.add_argument("--cohesion", type=float, nargs="+", default=[10e3, 30e3, 100e3], help="cohesions [Pa]")
    ap.add_argument("--no-frictional", action="store_true", help="only the cohesive case")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--json", default="results/bench/bearing_capacity.json")
    a = ap.parse_args(argv)
    rows = []
    for dx in a.dx:
        half = half_fits(load_config(COHESIVE, [f"particles.spacing={dx!r}"]))
        for c in a.cohesion:
            res = cohesive_prandtl(c, dx, threads=a.threads)
            qp = res["prandtl"]   # Hansen's depth factor 1 + 0.4 D/B, D = s
            rows.append(_row(f"cohesive c={c / 1e3:g} kPa", dx, res, qp, "(2+pi) c",
                             lambda s, qp=qp, b=res["width"]: qp * 0.4 * s / b))
            print(json.dumps(rows[-1]), flush=True)
        if not a.no_frictional:
            cfg = load_config(CONFIG / "bearing_capacity_frictional.yaml")
            gamma = cfg["materials"]["soil"]["density"] * -cfg["gravity"][1]
            res = measure(CONFIG / "bearing_capacity_frictional.yaml", [f"particles.spacing={dx}"], half,
                          sample=0.005, threads=a.threads)
            phi = math.radians(cfg["materials"]["soil"]["friction_angle"])
            nq = math.exp(math.pi * math.tan(phi)) * math.tan(math.pi / 4 + phi / 2) ** 2
            row = _row("frictional phi=35", dx, res, 0.5 * gamma * res["width"], "gamma B / 2",
                       lambda s: gamma * s * nq)   # surcharge of the settled footing, gamma s N_q
            row["N_gamma"] = row.pop("ratio")
            rows.append(row)
            print(json.dumps(rows[-1]), flush=True)
    out = Path(a.json)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(dict(created=time.strftime("%Y-%m-%dT%H:%M:%S"), window_B=WINDOW, rows=rows),
                              indent=1))
    print(f"{'case':24s} {'dx':>7s} {'N':>6s} {'wall s':>7s} {'q_u [kPa]':>10s}  q_u / reference  "
          f"(depth-corrected)  [at zero settlement]")
    for r in rows:
        v = r.get("ratio", r.get("N_gamma"))
        print(f"{r['case']:24s} {r['dx']:7.4f} {r['particles']:6d} {r['wall_s']:7.1f} {r['q_u'] / 1e3:10.2f}  "
              f"{v:.4f} ({r['reference']})  ({r['depth_corrected']:.4f})  [{r['surface']:.4f}]")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
