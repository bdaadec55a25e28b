"""Figures of runs against their references (matplotlib, written to files).

Command line: ``python -m scoursph.study.plots RUN OUT_PNG [--ref REF_CSV]`` draws the dam-break front
against the packaged Martin & Moyce (1952) data (scoursph.reference) or ``REF_CSV``.
"""
from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np

from .. import reference
from ..measure.dam_break import dambreak_front, dambreak_scales, front_error, load_front_reference
from ..constants import FLUID, G, SOIL, WALL
from ..engine.reader import open_run


def plot_dambreak_front(run_path: str | os.PathLike, ref_csv: str | os.PathLike | None,
                        out_png: str | os.PathLike) -> Path:
    """Surge front Z = z/a against T = t sqrt(g/a) of a dam-break run, with the Martin & Moyce
    (1952) data of ``ref_csv`` (None: the packaged file); the legend gives the largest relative error for 0.4 <= T <= 2.5
    (measure.dam_break.front_error: each reference point with its +-0.05 error bar in T)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    run = open_run(run_path)
    T, Z = dambreak_front(run)
    ref_T, ref_Z = load_front_reference(ref_csv or reference.path(reference.DAM_BREAK_FRONT))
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
        ax.text(0.98, 0.03, f"run status: {run.attrs.get('status', 'not closed (frames folder)')}",
                transform=ax.transAxes, ha="right", va="bottom", color="tab:red", fontsize=8)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    out = Path(out_png)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m scoursph.study.plots",
                                 description="Dam-break surge front against Martin & Moyce (1952).")
    ap.add_argument("run", help="run output (.h5, its frames folder or its directory)")
    ap.add_argument("out_png", help="figure to write")
    ap.add_argument("--ref", metavar="REF_CSV", help="reference CSV with columns T,Z "
                    f"(default: the packaged {reference.DAM_BREAK_FRONT})")
    args = ap.parse_args(argv)
    out = plot_dambreak_front(args.run, args.ref, args.out_png)
    print(f"figure: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())


# -- study figures (the workflow's plot rule) -------------------------------------------------
COST_VARS = ("run_time", "particles", "steps")


def label_from_attrs(da) -> str:
    """Axis label 'long_name [units]' from CF attributes (as xarray.plot.utils.label_from_attrs)."""
    name = da.attrs.get("long_name", da.name)
    units = da.attrs.get("units")
    return f"{name} [{units}]" if units and units != "1" else str(name)


def _scalar_measures(ds) -> list[str]:
    from .reduce import is_statistic
    return [v for v in ds.data_vars if ds[v].dims == ("case",) and v not in COST_VARS
            and ds[v].dtype.kind == "f" and not is_statistic(v)]


def _groups(ds, axis: str) -> dict[str, list[int]]:
    """Cases grouped by the values of the other axes (one curve per group)."""
    others = [a for a in ds.attrs.get("axes", "").split() if a != axis]
    out: dict[str, list[int]] = {}
    for k in range(ds.sizes["case"]):
        key = ", ".join(f"{a} = {ds[a].values[k]}" for a in others) or "all cases"
        out.setdefault(key, []).append(k)
    return out


def _fig(plt, n=1):
    return plt.subplots(1, n, figsize=(5.6 * n, 4.0), dpi=110, squeeze=False)


def _front(plt, ds, ref_csv, out):
    fig, ax = _fig(plt)
    ax = ax[0, 0]
    for k, case in enumerate(ds["case"].values):
        st = str(ds["status"].values[k])
        T, Z = ds["T"].isel(case=k).values, ds["Z"].isel(case=k).values
        ok = np.isfinite(T) & np.isfinite(Z)
        ax.plot(T[ok], Z[ok], "-", lw=1.2, label=str(case) + ("" if st == "completed" else f" ({st})"))
    ref_T, ref_Z = load_front_reference(ref_csv or reference.path(reference.DAM_BREAK_FRONT))
    ax.plot(ref_T, ref_Z, "ko", mfc="none", label="Martin & Moyce (1952)")
    ax.set_xlabel(label_from_attrs(ds["T"]))
    ax.set_ylabel(label_from_attrs(ds["Z"]))
    ax.set_xlim(0, float(np.nanmax(ds["T"].values)) * 1.02)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(f"study {ds.attrs.get('study', '')}: surge front")
    return fig


def _sensitivity(plt, ds, out, log_x=False):
    axes = [a for a in ds.attrs.get("axes", "").split() if len(np.unique(ds[a].values.astype(str))) > 1]
    measures = _scalar_measures(ds)
    fig, grid = plt.subplots(len(measures), len(axes), figsize=(5.0 * len(axes), 3.8 * len(measures)), dpi=110,
                             squeeze=False)
    for i, m in enumerate(measures):
        for j, a in enumerate(axes):
            ax = grid[i, j]
            for key, idx in _groups(ds, a).items():
                x, y = ds[a].values[idx], ds[m].values[idx]
                order = np.argsort(x)
                ax.plot(x[order], y[order], "o-", label=key)
            ax.set_xlabel(label_from_attrs(ds[a]))
            ax.set_ylabel(label_from_attrs(ds[m]), fontsize=8)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7)
    fig.suptitle(f"study {ds.attrs.get('study', '')}: sensitivity to each swept axis")
    return fig


def observed_order(x, y) -> float:
    """Least-squares slope of log y against log x (NaN with fewer than two finite points)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    return float(np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)[0]) if ok.sum() >= 2 else float("nan")


def _convergence(plt, ds, out):
    measures = _scalar_measures(ds)
    fig, grid = _fig(plt, len(measures))
    for i, m in enumerate(measures):
        ax = grid[0, i]
        for key, idx in _groups(ds, "spacing").items():
            x, y = ds["spacing"].values[idx], ds[m].values[idx]
            order = np.argsort(x)
            ax.loglog(x[order], y[order], "o-", label=f"{key}: order {observed_order(x, y):.2f}")
        ax.set_xlabel(label_from_attrs(ds["spacing"]))
        ax.set_ylabel(label_from_attrs(ds[m]), fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"study {ds.attrs.get('study', '')}: convergence with particle spacing")
    return fig


def _case_label(ds, k) -> str:
    st = str(ds["status"].values[k])
    return str(ds["case"].values[k]) + ("" if st == "completed" else f" ({st})")


def _over(ds, k, var):
    """Time since the start of overtopping (>= 0) and the variable of case k there, finite only."""
    t, v = ds["time"].values, ds[var].isel(case=k).values
    ok = np.isfinite(v) & (t >= 0)
    return t[ok], v[ok]


def _band(ax, ds, k, var, line, scale=1.0, smooth=None, t_from=0.0):
    """The 95 % interval of the ensemble mean of var (var_ci_lo, var_ci_hi) of case k as a band
    in the colour of its mean's line, from t_from (the start of the overtopping), its bounds
    through ``smooth`` if given; nothing where a case has one member."""
    if f"{var}_ci_lo" not in ds:
        return
    t = ds["time"].values
    lo, hi = ds[f"{var}_ci_lo"].isel(case=k).values, ds[f"{var}_ci_hi"].isel(case=k).values
    if smooth is not None:
        lo, hi = smooth(t, lo), smooth(t, hi)
    ok = np.isfinite(lo) & np.isfinite(hi) & (t >= t_from)
    if ok.any():
        ax.fill_between(t[ok], scale * lo[ok], scale * hi[ok], color=line.get_color(), alpha=0.2, lw=0)


def _scour_series(plt, ds, out):
    """SD(t) and SW(t) of every case over the overtopping: the ensemble mean as a line, its 95 %
    interval as a band."""
    fig, grid = _fig(plt, 2)
    for j, var in enumerate(("SD", "SW")):
        ax = grid[0, j]
        for k in range(ds.sizes["case"]):
            t, v = _over(ds, k, var)
            (line,) = ax.plot(t, 100 * v, "-", lw=1.3, label=_case_label(ds, k))
            _band(ax, ds, k, var, line, 100.0)
        ax.set_xlabel(label_from_attrs(ds["time"]))
        ax.set_ylabel(f"{ds[var].attrs.get('long_name', var)} [cm]", fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"study {ds.attrs.get('study', '')}: scour depth and width")
    return fig


def _scour_sd_sw(plt, ds, out):
    """SD against SW, one curve per case (the path of the scour hole's growth)."""
    fig, ax = _fig(plt)
    ax = ax[0, 0]
    for k in range(ds.sizes["case"]):
        t, sd = _over(ds, k, "SD")
        t2, sw = _over(ds, k, "SW")
        n = min(len(sd), len(sw))
        ax.plot(100 * sw[:n], 100 * sd[:n], "o-", ms=2.5, lw=1, label=_case_label(ds, k))
    ax.set_xlabel(f"{ds['SW'].attrs.get('long_name', 'SW')} [cm]")
    ax.set_ylabel(f"{ds['SD'].attrs.get('long_name', 'SD')} [cm]", fontsize=8)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(f"study {ds.attrs.get('study', '')}: scour depth vs width")
    return fig


def _gradients(plt, ds, out):
    """i_x against i_y (running means over scour.GRADIENT_WINDOW), one curve per case, and
    i_y over time (the ensemble mean, with its 95 % interval's bounds, running-meaned, as a band)."""
    from ..measure.scour import GRADIENT_WINDOW, running_mean
    fig, grid = _fig(plt, 2)
    for k in range(ds.sizes["case"]):
        t = ds["time"].values
        ix = running_mean(t, ds["i_x"].isel(case=k).values, GRADIENT_WINDOW)
        iy = running_mean(t, ds["i_y"].isel(case=k).values, GRADIENT_WINDOW)
        ok = np.isfinite(ix) & np.isfinite(iy)
        grid[0, 0].plot(ix[ok], iy[ok], "-", lw=1, label=_case_label(ds, k))
        (line,) = grid[0, 1].plot(t[ok], iy[ok], "-", lw=1, label=_case_label(ds, k))
        _band(grid[0, 1], ds, k, "i_y", line, smooth=lambda t_, v: running_mean(t_, v, GRADIENT_WINDOW),
              t_from=-np.inf)
    grid[0, 0].set_xlabel(label_from_attrs(ds["i_x"]))
    grid[0, 0].set_ylabel(label_from_attrs(ds["i_y"]))
    grid[0, 1].set_xlabel(label_from_attrs(ds["time"]))
    grid[0, 1].set_ylabel(label_from_attrs(ds["i_y"]))
    grid[0, 1].axvline(0.0, color="k", lw=0.8, ls=":")
    for ax in grid[0]:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"study {ds.attrs.get('study', '')}: hydraulic gradients (running mean over {GRADIENT_WINDOW} s)")
    return fig


EXTREMES = ("SD_max", "SW_max", "i_x_max", "i_y_max")


def _scour_extremes(plt, ds, out):
    """SD_max, SW_max, (i_x)_max and (i_y)_max by case: the ensemble mean as a point, its 95 %
    interval as an error bar (none with one member), the members as small marks."""
    present = [v for v in EXTREMES if v in ds]
    fig, grid = _fig(plt, len(present))
    x = np.arange(ds.sizes["case"])
    for j, var in enumerate(present):
        ax = grid[0, j]
        scale, unit = (100.0, "cm") if ds[var].attrs.get("units") == "m" else (1.0, "")
        m = scale * ds[var].values
        if f"{var}_ci_lo" in ds:
            lo, hi = scale * ds[f"{var}_ci_lo"].values, scale * ds[f"{var}_ci_hi"].values
            err = np.where(np.isfinite(lo) & np.isfinite(hi), np.vstack([m - lo, hi - m]), 0.0)
            ax.errorbar(x, m, yerr=err, fmt="o", capsize=4, lw=1.2)
        else:
            ax.plot(x, m, "o")
        if out.get("members") is not None and var in out["members"]:
            mem = scale * out["members"][var]
            for k in range(mem.shape[0]):
                ax.plot(np.full(mem.shape[1], x[k]) + 0.12, mem[k], "_", color="0.4", ms=7)
        ax.set_xticks(x, [_case_label(ds, k) for k in range(ds.sizes["case"])], fontsize=7)
        ax.set_ylabel(f"{ds[var].attrs.get('long_name', var)}" + (f" [{unit}]" if unit else ""), fontsize=8)
        ax.grid(True, alpha=0.3)
    n = int(out.get("n_members", 1))
    fig.suptitle(f"study {ds.attrs.get('study', '')}: extremes by case, mean of {n} member(s)"
                 + (" with 95 % intervals" if n > 1 else ""))
    return fig


def scour_snapshots(h5: str | os.PathLike, out: str | os.PathLike, times=(0.5, 1.0, 2.0),
                    window: float = 0.12) -> Path:
    """Snapshots of a scour run at ``times`` after the start of overtopping: the soil coloured by
    its maximum shear strain gamma_max, the water velocity vectors, and the seepage force on the
    soil, f = gamma_w n (v_w - v_s)/k (coupling issue), with v_w the SPH (Shepard) interpolation
    of the water velocity at each soil particle.  ``window``: half-width of the view around
    the shoulder [m]."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..kernel import shepard

    run = open_run(h5)
    cfg = run.config
    meta = (cfg.get("metadata") or {}).get("scour") or {}
    dx = float(cfg["particles"]["spacing"])
    h = float(cfg["particles"]["h_factor"]) * dx
    soil_cfg = cfg["materials"]["soil"]
    perm = soil_cfg["permeability"]
    k_m_s = perm["value"] * (0.01 if perm.get("unit") == "cm/s" else 1.0)
    n_por = float(soil_cfg["porosity"])
    t0 = float(meta.get("overflow_start", 0.0))
    xc = 0.5 * (float(meta.get("x_caisson", 0.0)) + float(meta.get("x_edge", 0.0)))
    z0 = float(meta.get("z0", 0.0))
    frames = [int(np.argmin(np.abs(run.times - t0 - t))) for t in times]
    fig, axes = plt.subplots(len(frames), 2, figsize=(11, 3.0 * len(frames)), dpi=110, squeeze=False)
    for row, k in enumerate(frames):
        fr = run.frame(k)
        typ, x, y = fr["type"].values, fr["x"].values, fr["y"].values
        vx, vy = fr["vx"].values, fr["vy"].values
        soil, water, wall = typ == SOIL, typ == FLUID, typ == WALL
        view = (np.abs(x - xc) < window + 0.05) & (y < z0 + 0.15)
        ax = axes[row, 0]
        ax.scatter(x[wall & view], y[wall & view], s=3, c="0.3", marker="s")
        g = fr["gamma_max"].values if "gamma_max" in fr else np.zeros_like(x)
        sc = ax.scatter(x[soil & view], y[soil & view], s=5, c=g[soil & view], cmap="magma_r", vmin=0,
                        vmax=max(0.05, float(np.nanpercentile(g[soil & view], 99))) if (soil & view).any() else 1)
        fig.colorbar(sc, ax=ax, label="max shear strain [1]", fraction=0.04)
        wv = water & view
        ax.quiver(x[wv], y[wv], vx[wv], vy[wv], color="tab:blue", scale=20, width=0.002, alpha=0.6)
        ax.set_title(f"t = {run.times[k] - t0:.2f} s after overtopping starts: gamma_max, water velocity", fontsize=8)
        ax = axes[row, 1]
        ax.scatter(x[wall & view], y[wall & view], s=3, c="0.3", marker="s")
        ax.scatter(x[soil & view], y[soil & view], s=5, c="tan")
        sv = soil & view
        if sv.any() and water.any():
            pts = list(zip(x[sv], y[sv]))
            uw = shepard(x[water], y[water], vx[water], pts, h)
            vw = shepard(x[water], y[water], vy[water], pts, h)
            fx = 1000.0 * G * n_por * (uw - vx[sv]) / k_m_s
            fy = 1000.0 * G * n_por * (vw - vy[sv]) / k_m_s
            ok = np.isfinite(fx) & np.isfinite(fy)
            ax.quiver(x[sv][ok], y[sv][ok], fx[ok], fy[ok], color="tab:red", width=0.002,
                      scale=40 * 1000.0 * G)
        ax.set_title("seepage force on the soil, f = gamma_w n (v_w - v_s)/k (arrow of gamma_w = 1/40 cell)",
                     fontsize=8)
        for ax in axes[row]:
            ax.set_xlim(xc - window, xc + window)
            ax.set_ylim(max(0.0, z0 - 0.08), z0 + 0.12)
            ax.set_aspect("equal")
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
    fig.tight_layout()
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    return Path(out)


def study_figures(study_nc: str | os.PathLike, ref_csv: str | os.PathLike | None, outputs: dict) -> list[Path]:
    """Draw the named study figures into outputs[name]; ``ref_csv`` is the front figure's
    reference (None: the packaged Martin & Moyce data; the scour figures take none)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from .reduce import case_means
    with xr.open_dataset(study_nc, engine="h5netcdf") as f:
        full = f.load()
    ds = case_means(full)      # a case's members shown by their mean
    members = dict(n_members=full.sizes.get("member", 1),
                   members={v: full[v].values for v in EXTREMES if v in full and "member" in full[v].dims})
    draw = {"front": lambda o: _front(plt, ds, ref_csv, o), "sensitivity": lambda o: _sensitivity(plt, ds, o),
            "convergence": lambda o: _convergence(plt, ds, o),
            "scour_series": lambda o: _scour_series(plt, ds, o), "scour_sd_sw": lambda o: _scour_sd_sw(plt, ds, o),
            "gradients": lambda o: _gradients(plt, ds, o),
            "scour_extremes": lambda o: _scour_extremes(plt, ds, members)}
    written = []
    for name, path in outputs.items():
        fig = draw[name](path)
        fig.tight_layout()
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path)
        plt.close(fig)
        written.append(Path(path))
    return written
