"""Probe time averaging (output.probe_average; core/probes.c): with it every step adds the probes'
values weighted by its dt, and each frame records the time mean over the steps since the previous
frame, a boxcar filter of the output interval's width, in place of one sample at the frame time.
Checked exactly against the same run stepped one step at a time (the engine is deterministic),
with the HDF5 attribute that tells a reader which sampling a file holds, and the refusal of
averaging without probes."""
import h5py
import numpy as np
import pytest

import scoursph
from scoursph.errors import ConfigError

from scenes import still_water_over_soil

INTERVAL = 0.005
PROBES = [dict(name="water", at=[0.05, 0.3]), dict(name="soil", at=[0.05, 0.1])]
QUANTITIES = ("p", "sxx", "syy", "sxy", "porosity")


def scene(average):
    cfg = still_water_over_soil(end=0.02)
    cfg["output"] = dict(interval=INTERVAL, probe_average=average)
    cfg["probes"] = [dict(q) for q in PROBES]
    return cfg


def test_probe_average_is_the_time_mean_since_the_last_frame(tmp_path):
    """Reference: the same scene advanced one step at a time to the same frame times (the steps
    run() takes, so the same trajectory), sum q(t_n) dt_n / sum dt_n over each frame's steps from
    Simulation.probe_values; the first frame, with no step before it, is the value at t = 0.
    Agreement to round-off (1e-12 relative): the same sums in the same order."""
    sim = scoursph.Simulation(scene(True))
    ds = scoursph.open_run(sim.run(out=tmp_path)).probes()
    assert ds.attrs["sampling"].startswith("time mean")

    ref = scoursph.Simulation(scene(False))
    rows = [ref.probe_values()]
    t_end, k = 0.02, 1
    while ref.time < t_end * (1 - 1e-12):
        target = min(k * INTERVAL, t_end)
        acc = {}
        while ref.time < target * (1 - 1e-12):
            t0 = ref.time
            ref.advance_to(target, max_steps=1)
            dt = ref.time - t0
            for name, vals in ref.probe_values().items():
                for q, v in vals.items():
                    s, w = acc.get((name, q), (0.0, 0.0))
                    acc[name, q] = (s + dt * v, w + dt) if np.isfinite(v) else (s, w)
        rows.append({name: {q: (acc[name, q][0] / acc[name, q][1] if acc.get((name, q), (0, 0))[1] > 0 else np.nan)
                            for q in QUANTITIES} for name in ("water", "soil")})
        k += 1
    assert ds.sizes["time"] == len(rows) == 5
    for i, row in enumerate(rows):
        for name in ("water", "soil"):
            for q in QUANTITIES:
                got = float(ds[q].sel(probe=name).values[i])
                want = row[name][q]
                if np.isnan(want):
                    assert np.isnan(got), (i, name, q)
                else:
                    assert got == pytest.approx(want, rel=1e-12, abs=1e-9), (i, name, q)
    # the water probe sees only water and the soil probe both phases (p of the pore water)
    assert np.isnan(ds.syy.sel(probe="water").values).all() and np.isfinite(ds.syy.sel(probe="soil").values).all()


def test_instantaneous_probes_by_default_and_the_file_says_which(tmp_path):
    """Without probe_average the frames hold the values at the frame time (sampling attribute),
    the same as Simulation.probe_values at that time, and differ from the averaged run's means
    (the settling start is not steady)."""
    inst = scoursph.Simulation(scene(False))
    ds = scoursph.open_run(inst.run(out=tmp_path / "inst")).probes()
    assert ds.attrs["sampling"].startswith("instantaneous")
    now = inst.probe_values()
    assert float(ds.p.sel(probe="soil").values[-1]) == pytest.approx(now["soil"]["p"], rel=1e-12)
    avg = scoursph.open_run(scoursph.Simulation(scene(True)).run(out=tmp_path / "avg")).probes()
    assert float(avg.p.values[0, 1]) == float(ds.p.values[0, 1])       # frame 0: the same instant
    assert not np.array_equal(avg.p.values[1:], ds.p.values[1:])
    with h5py.File(tmp_path / "avg" / "still_water.h5") as f:
        sampling = f["probes"].attrs["sampling"]
        assert b"time mean" in (sampling if isinstance(sampling, bytes) else sampling.encode())


def test_probe_average_without_probes_is_refused():
    cfg = scene(True)
    del cfg["probes"]
    with pytest.raises(ConfigError, match="output.probe_average"):
        scoursph.Simulation(cfg)
