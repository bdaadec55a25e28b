"""HDF5 + XDMF output (core/output_hdf5.c, Simulation.run) and the reader (reader.py)."""
import os
import re
import signal
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest
import yaml

import scoursph

from scenes import REPO, tank_scene

FRAME_FIELDS = {"x", "y", "vx", "vy", "rho", "p", "type", "id"}


def text(v):
    return v.decode() if isinstance(v, (bytes, np.bytes_)) else str(v)


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """A tiny dam break: spacing 0.05, end 0.1 s, a frame every 0.05 s -> 3 frames."""
    out = tmp_path_factory.mktemp("tiny")
    sim = scoursph.Simulation(tank_scene(spacing=0.05, end=0.1, interval=0.05))
    path = sim.run(out=out)
    return sim, path


def test_files_in_place(tiny_run):
    sim, path = tiny_run
    assert path.name == "tank.h5" and path.exists()
    assert not path.with_name("tank.h5.part").exists()
    assert path.with_suffix(".xdmf").exists()
    assert sorted(p.name for p in path.parent.iterdir()) == ["tank.h5", "tank.xdmf"]


def test_xdmf_lists_the_frames_in_the_h5(tiny_run):
    sim, path = tiny_run
    root = ET.parse(path.with_suffix(".xdmf")).getroot()      # well-formed XML
    assert root.tag == "Xdmf"
    series = root.find("Domain/Grid")
    assert series.get("CollectionType") == "Temporal"
    grids = series.findall("Grid")
    assert len(grids) == 3
    times = [float(g.find("Time").get("Value")) for g in grids]
    assert times == pytest.approx([0.0, 0.05, 0.1], abs=1e-12)
    with h5py.File(path, "r") as f:
        for g in grids:
            n = int(g.find("Topology").get("NumberOfElements"))
            items = g.findall(".//DataItem")
            assert len(items) == 2 + 6   # x, y and the attributes vx vy rho p type id
            for item in items:
                fname, dpath = item.text.strip().split(":", 1)
                assert fname == path.name
                assert dpath in f, dpath
                assert f[dpath].shape == (n,) == (int(item.get("Dimensions")),)
        assert [f["frames"][k].attrs["time"] for k in sorted(f["frames"])] == pytest.approx(times)


def test_datasets_are_labelled(tiny_run):
    sim, path = tiny_run
    with h5py.File(path, "r") as f:
        seen = []

        def check(name, obj):
            if isinstance(obj, h5py.Dataset):
                seen.append(name)
                assert text(obj.attrs["units"]), name
                assert text(obj.attrs["long_name"]), name
        f.visititems(check)
        assert len(seen) >= 3 * 8 + 1
        assert text(f["frames/000000/x"].attrs["units"]) == "m"
        assert text(f["frames/000000/vx"].attrs["units"]) == "m s-1"
        assert text(f["frames/000000/rho"].attrs["units"]) == "kg m-3"
        assert text(f["frames/000000/p"].attrs["units"]) == "Pa"
        assert text(f["diagnostics/time"].attrs["units"]) == "s"


def test_root_attributes(tiny_run):
    sim, path = tiny_run
    with h5py.File(path, "r") as f:
        assert text(f.attrs["status"]) == "completed"
        assert yaml.safe_load(text(f.attrs["config"])) == sim.config
        assert f.attrs["h"] == pytest.approx(sim.params["h"])
        assert f.attrs["c0"] == pytest.approx(sim.params["c0"])


def test_open_run(tiny_run):
    sim, path = tiny_run
    run = scoursph.open_run(path)
    assert run.complete and len(run) == 3
    assert run.config == sim.config
    for k, fr in enumerate(run.frames()):
        assert {"x", "y", "vx", "vy", "rho", "p", "type"} <= set(fr.data_vars)
        assert fr.sizes["particle"] == sim.n
        assert np.array_equal(fr["particle"].values, np.arange(sim.n))   # sorted by id
        assert fr.attrs["time"] == pytest.approx(0.05 * k, abs=1e-12)
        assert fr["x"].attrs["units"] == "m"
    # the last frame is the final state
    last = run.frame(-1)
    order = np.argsort(sim.id)
    for name in ("x", "y", "vx", "vy", "rho"):
        assert np.array_equal(last[name].values, sim.field(name)[order]), name
    diag = run.diagnostics()
    assert "time" in diag.coords
    assert diag["time"].values == pytest.approx([0.0, 0.05, 0.1], abs=1e-12)
    assert list(diag["step"].values) == sorted(diag["step"].values) and diag["step"].values[-1] == sim.steps
    assert {"ekin", "max_rho_err", "max_speed", "dt"} <= set(diag.data_vars)
    # by directory too
    assert len(scoursph.open_run(path.parent)) == 3


def test_selected_fields_only(tmp_path):
    cfg = tank_scene(spacing=0.05, end=0.1, interval=0.05)
    cfg["output"]["fields"] = ["rho"]
    path = scoursph.Simulation(cfg).run(out=tmp_path)
    with h5py.File(path, "r") as f:
        for k in f["frames"]:
            assert set(f["frames"][k]) == {"x", "y", "type", "id", "rho"}
    root = ET.parse(path.with_suffix(".xdmf")).getroot()
    names = {a.get("Name") for a in root.iter("Attribute")}
    assert names == {"rho", "type", "id"}
    fr = scoursph.open_run(path).frame(0)
    assert set(fr.data_vars) == {"x", "y", "type", "rho"}


KILL_SCRIPT = textwrap.dedent("""
    import os, signal, sys
    sys.path.insert(0, {tests!r})
    import scoursph
    from scenes import tank_scene
    sim = scoursph.Simulation(tank_scene(spacing=0.05, end=1.0, interval=0.01))

    def progress(info):
        # after the frames at t = 0, 0.01, 0.02 were written, die before the one at 0.03
        if info["time"] >= 0.03 - 1e-9:
            os.kill(os.getpid(), signal.SIGKILL)

    sim.run(out=sys.argv[1], progress=progress)
""")


def test_killed_run_keeps_finished_frames(tmp_path):
    """A run killed with SIGKILL leaves its frames folder tank.frames: a header and a file per
    finished frame, each readable (written whole, then renamed), read by open_run as the file
    they would be combined into, and an XDMF sidecar that points into them."""
    script = tmp_path / "killme.py"
    script.write_text(KILL_SCRIPT.format(tests=str(REPO / "tests")))
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, str(script), str(out)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    folder = out / "tank.frames"
    assert folder.is_dir() and not (out / "tank.h5").exists()
    assert sorted(p.name for p in folder.iterdir()) == ["000000.h5", "000001.h5", "000002.h5", "header.h5"]
    for run in (scoursph.open_run(out), scoursph.open_run(out / "tank.h5"), scoursph.open_run(folder)):
        assert run.path == folder and len(run) == 3
        assert run.times == pytest.approx([0.0, 0.01, 0.02], abs=1e-12)
        assert not run.complete and "status" not in run.attrs
        for fr in run.frames():
            assert np.all(np.isfinite(fr["x"].values)) and fr.sizes["particle"] > 0
        assert len(run.diagnostics()["time"]) == 3
    xdmf = ET.parse(out / "tank.xdmf").getroot()
    items = [d.text.strip() for d in xdmf.iter("DataItem")]
    assert items and all(re.fullmatch(r"tank\.frames/00000[0-2]\.h5:/frames/00000[0-2]/\w+", t) for t in items)
    for t in items:
        fname, dpath = t.split(":")
        with h5py.File(out / fname, "r") as f:
            assert dpath in f


def test_frames_folder_reads_as_the_file_it_is_combined_into(tmp_path):
    """open_run of a stopped run's frames folder gives the frames, diagnostics, probes and
    gauges (datasets and their labels) that the combined file of the same frames holds."""
    cfg = yaml.safe_load((REPO / "config" / "validation" / "seepage_darcy.yaml").read_text())
    cfg.update(particles=dict(spacing=0.02, h_factor=1.2), time=dict(end=0.02), output=dict(interval=0.005))
    ref = scoursph.open_run(scoursph.Simulation(cfg).run(out=tmp_path / "ref"))

    def stop(st):
        if st["steps"] >= 40:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        scoursph.Simulation(cfg).run(out=tmp_path / "cut", checkpoint_every=20, progress=stop)
    run = scoursph.open_run(tmp_path / "cut")
    assert run.path == tmp_path / "cut" / "seepage_darcy.frames" and 0 < len(run) < len(ref)
    n = len(run)
    assert run.attrs == {k: v for k, v in ref.attrs.items() if k != "status"}
    for k in range(n):
        a, b = run.frame(k), ref.frame(k)
        assert a.identical(b), k
    for get in ("diagnostics", "probes", "gauges"):
        a, b = getattr(run, get)(), getattr(ref, get)().isel(time=slice(0, n))
        a.attrs.pop("path", None), b.attrs.pop("path", None)
        assert a.identical(b), get


def unstable_scene():
    """Two water blocks in a periodic channel driven into each other at 2 m/s closing speed with
    c0 = 20 m/s: |rho/rho0 - 1| passes stop.max_density_error = 1 % long before time.end."""
    return dict(
        name="collide",
        domain=dict(lo=[0.0, 0.0], hi=[0.4, 0.2]),
        particles=dict(spacing=0.02),
        gravity=[0.0, 0.0],
        materials=dict(water=dict(density=1000.0, sound_speed=20.0)),
        blocks=[dict(name="a", material="water", shape="rectangle", lo=[0.02, 0.0], hi=[0.18, 0.2],
                     velocity=[1.0, 0.0]),
                dict(name="b", material="water", shape="rectangle", lo=[0.22, 0.0], hi=[0.38, 0.2],
                     velocity=[-1.0, 0.0])],
        walls=dict(left=dict(type="periodic"), right=dict(type="periodic"),
                   bottom=dict(type="free_slip"), top=dict(type="free_slip")),
        time=dict(end=0.5),
        output=dict(interval=0.005),
        stop=dict(max_density_error=0.01),
    )


def test_unstable_run_closes_its_output(tmp_path):
    sim = scoursph.Simulation(unstable_scene())
    with pytest.raises(scoursph.SimulationUnstable, match="max_density_error"):
        sim.run(out=tmp_path)
    t_stop = sim.time
    assert 0.0 < t_stop < 0.5
    path = tmp_path / "collide.h5"
    assert path.exists() and not (tmp_path / "collide.h5.part").exists()
    run = scoursph.open_run(path)
    status = run.attrs["status"]
    assert status.startswith("unstable") and "max_density_error" in status
    assert not run.complete
    # frames every 0.005 s up to the stop, then the state at the stop
    assert len(run) >= 3
    assert np.all(np.diff(run.times) > 0)
    assert run.times[-1] == t_stop and run.times[-2] < t_stop
    last = run.frame(-1)
    order = np.argsort(sim.id)
    for name in ("x", "y", "vx", "vy", "rho"):
        assert np.array_equal(last[name].values, sim.field(name)[order]), name
    fluid = last["type"].values == 0
    err = np.abs(last["rho"].values[fluid] / 1000.0 - 1.0).max()
    assert err > 0.01
    diag = run.diagnostics()
    assert diag["max_rho_err"].values[-1] == pytest.approx(err, rel=1e-12)
    assert diag["step"].values[-1] == sim.steps
    # the XDMF sidecar lists every frame, the last one included
    grids = ET.parse(path.with_suffix(".xdmf")).getroot().findall("Domain/Grid/Grid")
    assert len(grids) == len(run)
