"""Figures of runs against their references (matplotlib, written to files).

Command line: ``python -m scoursph.plots RUN REF_CSV OUT_PNG`` draws the dam-break front.
"""
from __future__ import annotations

import argparse
import os
from pathlib import Path

from .analysis import dambreak_front, dambreak_scales, front_error, load_front_reference
from .reader import open_run


def plot_dambreak_front(run_path: str | os.PathLike, ref_csv: str | os.PathLike,
                        out_png: str | os.PathLike) -> Path:
    """Surge front Z = z/a against T = t sqrt(g/a) of a dam-break run, with the Martin & Moyce
    (1952) data of ``ref_csv``; the legend gives the largest relative error for 0.4 <= T <= 2.5
    (analysis.front_error: each reference point with its +-0.05 error bar in T)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    run = open_run(run_path)
    T, Z = dambreak_front(run)
    ref_T, ref_Z = load_front_reference(ref_csv)
    err = front_error(T, Z, ref_T, ref_Z)
    a, _, _ = dambreak_scales(run.config)
    dx = run.config.get("particles", {}).get("spacing")
    label = f"scoursph, a = {a:g} m, dx = {dx:g} m" if dx else "scoursph"
    if err == err:  # not NaN
        label += f"\nmax rel. error {100 * err:.1f} % (0.4 ≤ T ≤ 2.5, T ± 0.05)"
    fig, ax = plt.subplots(figsize=(6.0, 4.2), dpi=120)
    ax.plot(T, Z, "-", color="tab:blue", lw=1.8, label=label)
    ax.plot(ref_T, ref_Z, "o", mfc="none", color="k", label="Martin & Moyce (1952), $n^2 = 1$")
    ax.set_xlabel(r"$T = t\,\sqrt{g/a}$")
    ax.set_ylabel(r"$Z = z/a$")
    ax.set_title("2D dam break: surge front")
    ax.set_xlim(0.0, max(float(T.max()) if T.size else 0.0, float(ref_T.max())) * 1.02)
    ax.set_ylim(bottom=0.9)
    ax.grid(True, alpha=0.3)
    if not run.complete:
        ax.text(0.98, 0.03, f"run status: {run.attrs.get('status', 'incomplete (.part)')}",
                transform=ax.transAxes, ha="right", va="bottom", color="tab:red", fontsize=8)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m scoursph.plots",
                                 description="Dam-break surge front against Martin & Moyce (1952).")
    ap.add_argument("run", help="run output (.h5, .h5.part or its directory)")
    ap.add_argument("ref_csv", help="reference CSV with columns T,Z")
    ap.add_argument("out_png", help="figure to write")
    args = ap.parse_args(argv)
    out = plot_dambreak_front(args.run, args.ref_csv, args.out_png)
    print(f"figure: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
