"""Read a run's HDF5 output into xarray."""
from __future__ import annotations

import os
from pathlib import Path

import h5py
import numpy as np
import xarray as xr
import yaml

from ..errors import ScourSphError

FIELD_ORDER = ("x", "y", "vx", "vy", "rho", "p", "type", "id", "sxx", "syy", "szz", "sxy", "gamma_max",
               "porosity")  # soil: only with soil; porosity: only with soil and water


# time series of each rigid body (output_hdf5.c /bodies/<name>/...): units, long_name
BODY_SERIES = {
    "fx": ("N m-1", "x contact force of the soil on the body per unit depth"),
    "fy": ("N m-1", "y contact force of the soil on the body per unit depth"),
    "pressure": ("Pa", "mean contact pressure fy / width (compression positive)"),
    "ux": ("m", "x displacement of the body"),
    "uy": ("m", "y displacement of the body"),
}


def bodies_dataset(times, names, data: dict) -> xr.Dataset:
    """Rigid-body time series as a Dataset over (time, body); data[k] is (time, body)."""
    out = {}
    for k, (units, long_name) in BODY_SERIES.items():
        arr = np.asarray(data[k], float).reshape(len(times), len(names))
        out[k] = xr.Variable(("time", "body"), arr, attrs=dict(units=units, long_name=long_name))
    ds = xr.Dataset(out, coords={"time": np.asarray(times, float), "body": list(names)})
    ds["time"].attrs.update(units="s", long_name="simulated time")
    ds["body"].attrs.update(long_name="rigid body name")
    return ds


def _attrs(obj) -> dict:
    out = {}
    for k, v in obj.attrs.items():
        if isinstance(v, bytes):
            v = v.decode()
        out[k] = v.tolist() if isinstance(v, np.ndarray) else v
    return out


class Run:
    """An scoursph HDF5 output (complete, or the .part file of a run that was killed)."""

    def __init__(self, path: str | os.PathLike):
        p = Path(path)
        if p.is_dir():
            found = sorted(p.glob("*.h5")) or sorted(p.glob("*.h5.part"))
            if not found:
                raise FileNotFoundError(f"no .h5 output in {p}")
            p = found[0]
        if not p.exists() and Path(str(p) + ".part").exists():
            p = Path(str(p) + ".part")
        self.path = p
        with h5py.File(p, "r") as f:
            self.attrs = _attrs(f)
            self.frame_names = sorted(f["frames"].keys())
            self.times = np.array([f["frames"][k].attrs["time"] for k in self.frame_names])
        self.config = yaml.safe_load(self.attrs.get("config", "")) or {}

    @property
    def complete(self) -> bool:
        return self.attrs.get("status") == "completed"

    def __len__(self) -> int:
        return len(self.frame_names)

    def frame(self, k: int) -> xr.Dataset:
        """Frame k (negative counts from the end), particles sorted by id."""
        name = self.frame_names[k]
        with h5py.File(self.path, "r") as f:
            g = f["frames"][name]
            ids = g["id"][...]
            order = np.argsort(ids, kind="stable")
            data = {}
            for fld in FIELD_ORDER:
                if fld in g and fld != "id":
                    ds = g[fld]
                    data[fld] = xr.Variable(("particle",), ds[...][order], attrs=_attrs(ds))
            ds = xr.Dataset(data, coords={"particle": ids[order]},
                            attrs={"time": float(g.attrs["time"]), "step": int(g.attrs["step"])})
        ds["particle"].attrs.update(long_name="particle id", units="1")
        return ds

    def frames(self):
        for k in range(len(self)):
            yield self.frame(k)

    def diagnostics(self) -> xr.Dataset:
        with h5py.File(self.path, "r") as f:
            g = f["diagnostics"]
            t = g["time"][...]
            data = {k: xr.Variable(("time",), g[k][...], attrs=_attrs(g[k])) for k in g if k != "time"}
            tattrs = _attrs(g["time"])
        ds = xr.Dataset(data, coords={"time": t})
        ds["time"].attrs.update(tattrs)
        return ds

    def bodies(self) -> xr.Dataset | None:
        """Contact force, mean contact pressure and displacement of every rigid body at every
        frame, over (time, body), with each body's width [m] and velocity [m s-1] as
        variables; None when the run has no body."""
        with h5py.File(self.path, "r") as f:
            if "bodies" not in f:
                return None
            names = sorted(f["bodies"].keys(), key=lambda nm: int(f["bodies"][nm].attrs["number"]))
            t = f["diagnostics"]["time"][...]
            g = f["bodies"]
            n = min([len(t)] + [len(g[nm][k]) for nm in names for k in BODY_SERIES])
            data = {k: np.stack([g[nm][k][:n] for nm in names], axis=1) for k in BODY_SERIES}
            width = [float(g[nm].attrs["width"]) for nm in names]
            vel = [list(g[nm].attrs["velocity"]) for nm in names]
        ds = bodies_dataset(t[:n], names, data)
        ds["width"] = xr.Variable(("body",), width, attrs=dict(units="m", long_name="contact width"))
        ds["velocity"] = xr.Variable(("body", "component"), vel,
                                     attrs=dict(units="m s-1", long_name="prescribed velocity"))
        return ds
    def probes(self) -> xr.Dataset:
        """The probes' time series as a (time, probe) dataset: water pressure p, soil stress sxx,
        syy, sxy and porosity, with units; coordinates probe (names from the config), x, y; the
        attribute ``sampling`` says whether a frame holds the values at its time or their time mean
        since the previous frame (output.probe_average)."""
        names = [q["name"] for q in self.config.get("probes", [])]
        with h5py.File(self.path, "r") as f:
            if "probes" not in f:
                raise KeyError(f"{self.path} has no probes (the config lists none)")
            g = f["probes"]
            t = f["diagnostics"]["time"][...]
            data = {k: xr.Variable(("time", "probe"), g[k][...], attrs=_attrs(g[k]))
                    for k in g if k not in ("x", "y")}
            coords = dict(time=("time", t[: len(g["p"])], {"units": "s", "long_name": "simulated time"}),
                          probe=("probe", names or [f"probe{k}" for k in range(g["x"].shape[0])]),
                          x=("probe", g["x"][...], _attrs(g["x"])), y=("probe", g["y"][...], _attrs(g["y"])))
            sampling = g.attrs.get("sampling", "instantaneous, at the frame time")
        sampling = sampling.decode() if isinstance(sampling, bytes) else str(sampling)
        return xr.Dataset(data, coords=coords, attrs={"source": "scoursph probes", "path": str(self.path),
                                                      "sampling": sampling})

    def gauges(self) -> xr.Dataset:
        """The water-level gauges' time series as a (time, gauge) dataset: level [m], with
        coordinates gauge (names from the config), x, y_lo, y_hi."""
        names = [q["name"] for q in self.config.get("gauges", [])]
        with h5py.File(self.path, "r") as f:
            if "gauges" not in f:
                raise KeyError(f"{self.path} has no gauges (the config lists none)")
            g = f["gauges"]
            t = f["diagnostics"]["time"][...]
            lvl = g["level"][...]
            coords = dict(time=("time", t[: lvl.shape[0]], {"units": "s", "long_name": "simulated time"}),
                          gauge=("gauge", names or [f"gauge{k}" for k in range(lvl.shape[1])]),
                          **{k: ("gauge", g[k][...], _attrs(g[k])) for k in ("x", "y_lo", "y_hi")})
            data = dict(level=xr.Variable(("time", "gauge"), lvl, attrs=_attrs(g["level"])))
        return xr.Dataset(data, coords=coords, attrs={"source": "scoursph gauges", "path": str(self.path)})

    def to_dataset(self) -> xr.Dataset:
        """All frames stacked as (time, particle); particles missing from a frame are NaN."""
        frames = list(self.frames())
        ds = xr.concat(frames, dim="time", join="outer", combine_attrs="drop")
        ds = ds.assign_coords(time=("time", self.times, {"units": "s", "long_name": "simulated time"}))
        ds.attrs.update({k: v for k, v in self.attrs.items() if k != "config"})
        ds.attrs["config"] = self.attrs.get("config", "")
        return ds


def open_run(path: str | os.PathLike) -> Run:
    """Open a run's output (the .h5 file, its directory, or a killed run's .h5.part)."""
    return Run(path)


class OutputNotFinished(ScourSphError, ValueError):
    """An output that its run did not close: still being written, killed, interrupted or torn."""


def _finished(status: str | None) -> bool:
    """Whether the engine closed the output: 'completed', or 'unstable: <why>' (closed with the
    state at the stop as its last frame; a study reports such a case as failed, with its
    measurement up to the stop)."""
    return status == "completed" or (status or "").startswith("unstable")


def open_finished(path: str | os.PathLike) -> Run:
    """Open a run's output for measuring: like :func:`open_run`, but an output its run has not
    closed (a .part, status 'interrupted', a file another process still writes, an unreadable
    file) raises OutputNotFinished naming the file and the reason."""
    try:
        run = Run(path)
    except (OSError, KeyError) as e:
        raise OutputNotFinished(f"{path}: the output cannot be read ({e}); if a run is still writing "
                                f"it, wait for it to finish") from None
    status = run.attrs.get("status")
    if not _finished(status):
        why = ("no status: its run is still going, or was killed" if status is None
               else f"status {status!r}")
        raise OutputNotFinished(f"{run.path} is not a finished run ({why}); finish it with "
                                f"`scoursph run CONFIG --out {run.path.parent} --resume` and measure the .h5 "
                                f"it leaves")
    return run
