"""Restart checkpoints (core/checkpoint.c, Simulation.run(checkpoint_every, resume)): a run
stopped and resumed from its last checkpoint ends in bitwise the same state, with the same
frames, as one that ran through; every allocated field of the field table is in the file."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

import scoursph
from scoursph.errors import ConfigError

from scenes import DAM_BREAK_YAML, REPO, assert_bitwise, h5_frames as frames, run_state as state

GRANULAR = REPO / "config" / "validation" / "granular_collapse.yaml"


class Stop(Exception):
    pass


def stop_after(step):
    def progress(st):
        if st["steps"] >= step:
            raise Stop
    return progress


@pytest.mark.parametrize("config, over, every, stop", [
    (DAM_BREAK_YAML, ["particles.spacing=0.04", "time.end=0.2", "output.interval=0.02"], 70, 333),
    (GRANULAR, ["particles.spacing=0.01", "time.end=0.05", "output.interval=0.01"], 40, 150),
], ids=["dam_break", "granular_collapse"])
def test_resumed_run_is_bitwise_identical(tmp_path, config, over, every, stop):
    ref = scoursph.Simulation(config, over)
    ref.run(out=tmp_path / "ref", checkpoint_every=every)
    name = ref.config["name"]
    assert not (tmp_path / "ref" / f"{name}.ckpt").exists(), "a finished run removes its checkpoint"

    first = scoursph.Simulation(config, over)
    with pytest.raises(Stop):
        first.run(out=tmp_path / "cut", checkpoint_every=every, progress=stop_after(stop))
    ckpt = tmp_path / "cut" / f"{name}.ckpt"
    assert ckpt.exists() and (tmp_path / "cut" / f"{name}.frames").is_dir()
    del first
    again = scoursph.Simulation(config, over)
    again.run(out=tmp_path / "cut", checkpoint_every=every, resume=True)
    assert again.resumed_from_step == (stop // every) * every
    assert_bitwise(state(ref), state(again))
    assert frames(tmp_path / "ref" / f"{name}.h5") == frames(tmp_path / "cut" / f"{name}.h5")


def test_checkpoint_holds_every_allocated_field(tmp_path):
    """The file lists the arrays by the member names of the field table."""
    sim = scoursph.Simulation(GRANULAR, ["particles.spacing=0.02"])
    sim.step(3)
    p = tmp_path / "c.ckpt"
    sim.write_checkpoint(p)
    blob = p.read_bytes()
    for key in ("x", "vxh", "rhoh", "sxx", "sxxh", "dsxx", "exx", "gamma_max", "dexx", "wall_nx", "t", "dt",
                "dt_prev", "step", "max_accel"):
        assert key.encode() in blob, key


def test_checkpoint_of_another_config_or_truncated_is_refused(tmp_path):
    over = ["particles.spacing=0.06"]
    sim = scoursph.Simulation(DAM_BREAK_YAML, over)
    sim.step(5)
    p = tmp_path / "c.ckpt"
    sim.write_checkpoint(p)
    other = scoursph.Simulation(DAM_BREAK_YAML, over + ["materials.water.artificial_viscosity.alpha=0.2"])
    with pytest.raises(ConfigError, match="another config"):
        other.read_checkpoint(p)
    assert sim.checkpoint_meta(p)["step"] == 5 and sim.checkpoint_meta(tmp_path / "none") == {}
    p.write_bytes(p.read_bytes()[:-100])
    fresh = scoursph.Simulation(DAM_BREAK_YAML, over)
    with pytest.raises(ConfigError, match="truncated or corrupt|does not fit"):
        fresh.read_checkpoint(p)
    with pytest.raises(scoursph.ScourSphError, match="prepare"):
        fresh.step(1)  # a failed read leaves no half-restored state to step


def test_cli_resume_after_sigkill(tmp_path):
    """`scoursph run --resume` after the process was killed (SIGKILL) mid-run."""
    cfg = scoursph.load_config(DAM_BREAK_YAML, ["particles.spacing=0.04", "time.end=0.6", "output.interval=0.05"])
    p = tmp_path / "db.yaml"
    p.write_text(yaml.safe_dump(cfg))
    args = [sys.executable, "-m", "scoursph", "run", p, "--threads", "1", "--checkpoint-every", "100"]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    ref = subprocess.run(args + ["--out", tmp_path / "ref"], capture_output=True, text=True, env=env, timeout=300)
    assert ref.returncode == 0, ref.stderr
    proc = subprocess.Popen(args + ["--out", tmp_path / "cut"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=env)
    ckpt = tmp_path / "cut" / "dam_break.ckpt"
    deadline = time.time() + 120
    while not ckpt.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    if not (tmp_path / "cut" / "dam_break.frames").exists():
        pytest.skip("the run finished before it could be killed")
    r = subprocess.run(args + ["--out", tmp_path / "cut", "--resume", "--summary", tmp_path / "s.json"],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "resuming from the checkpoint" in r.stderr
    assert frames(tmp_path / "ref" / "dam_break.h5") == frames(tmp_path / "cut" / "dam_break.h5")


@pytest.mark.parametrize("damage", ["header", "frame", "folder"])
def test_output_without_the_checkpoints_frames_starts_afresh(tmp_path, damage):
    """A checkpoint whose frames folder lacks what it needs (an unreadable header, a frame file
    before the checkpoint gone, no folder) is not resumed: the run starts again from t = 0 and
    completes."""
    import shutil
    over = ["particles.spacing=0.06", "time.end=0.05", "output.interval=0.01"]
    first = scoursph.Simulation(DAM_BREAK_YAML, over)
    with pytest.raises(Stop):
        first.run(out=tmp_path, checkpoint_every=20, progress=stop_after(50))
    folder = tmp_path / "dam_break.frames"
    if damage == "header":
        (folder / "header.h5").write_bytes(b"not an HDF5 file")
    elif damage == "frame":
        (folder / "000001.h5").unlink()
    else:
        shutil.rmtree(folder)
    again = scoursph.Simulation(DAM_BREAK_YAML, over)
    assert not again.can_resume(tmp_path)
    again.run(out=tmp_path, checkpoint_every=20, resume=True)
    assert again.resumed_from_step is None and scoursph.open_run(tmp_path / "dam_break.h5").complete


def test_checkpoint_of_another_config_is_not_resumed(tmp_path):
    """A study whose case changed reruns it: --resume starts afresh instead of mixing states."""
    over = ["particles.spacing=0.06", "time.end=0.05", "output.interval=0.01"]
    first = scoursph.Simulation(DAM_BREAK_YAML, over)
    with pytest.raises(Stop):
        first.run(out=tmp_path, checkpoint_every=20, progress=stop_after(50))
    changed = scoursph.Simulation(DAM_BREAK_YAML, over + ["time.end=0.04"])
    assert not changed.can_resume(tmp_path) and first.can_resume(tmp_path)
    changed.run(out=tmp_path, checkpoint_every=20, resume=True)
    assert changed.resumed_from_step is None and scoursph.open_run(tmp_path / "dam_break.h5").times[-1] == 0.04


def _jet():
    from test_emitter import jet_scene
    cfg = jet_scene()
    cfg["time"]["end"] = 0.15
    cfg["output"] = dict(interval=0.03)
    return cfg


def _footing():
    from scenes import footing_scene
    return footing_scene(end=0.01, interval=0.002)


def _seepage():
    from scenes import still_water_over_soil
    cfg = still_water_over_soil(end=0.02)
    cfg["output"] = dict(interval=0.005)
    cfg["probes"] = [dict(name="mid", at=[0.05, 0.1])]
    return cfg


def _seepage_averaged():
    """The coupling scene with time-averaged probes: the sums of the interval in progress ride in
    the checkpoint (the cut at step 130 falls inside an output interval)."""
    cfg = _seepage()
    cfg["output"]["probe_average"] = True
    return cfg


def _scour():
    """Scour case B1 at 0.02 m: coupling, geostatic soil, reservoir feed, weirs and the overflow
    emitter, which starts at 0.02 s, before the cut."""
    cfg = yaml.safe_load((REPO / "config" / "scour" / "B1.yaml").read_text())
    cfg["scour"].update(spacing=0.02, sea_length=0.3, seepage_time=0.02, overflow_time=0.04)
    return cfg


def _scour_single_rate():
    """The same stepped at one rate (scour.soil_substeps = 1; the shipped 4 substeps carry their
    reference force in the checkpoint)."""
    cfg = _scour()
    cfg["scour"]["soil_substeps"] = 1
    return cfg


@pytest.mark.parametrize("make, every, stop", [(_jet, 200, 700), (_footing, 30, 100), (_seepage, 40, 130),
                                               (_seepage_averaged, 40, 130), (_scour, 50, 170),
                                               (_scour_single_rate, 150, 620)],
                         ids=["emitter_outflow", "rigid_body", "coupling", "coupling_probe_average",
                              "scour_overflow", "scour_single_rate"])
def test_resume_with_emitters_bodies_and_coupling_is_bitwise(tmp_path, make, every, stop):
    """Emitter travel and counts, outflow counts, body displacement (checkpoint scalars), the
    coupling's state and the /bodies and /probes series all continue as if never stopped."""
    import h5py
    ref = scoursph.Simulation(make())
    ref.run(out=tmp_path / "ref", checkpoint_every=every)
    name = ref.config["name"]
    first = scoursph.Simulation(make())
    with pytest.raises(Stop):
        first.run(out=tmp_path / "cut", checkpoint_every=every, progress=stop_after(stop))
    del first
    again = scoursph.Simulation(make())
    again.run(out=tmp_path / "cut", checkpoint_every=every, resume=True)
    assert again.resumed_from_step is not None
    assert_bitwise(state(ref), state(again))
    assert ref.flow_state() == again.flow_state()
    assert frames(tmp_path / "ref" / f"{name}.h5") == frames(tmp_path / "cut" / f"{name}.h5")
    with h5py.File(tmp_path / "ref" / f"{name}.h5") as a, h5py.File(tmp_path / "cut" / f"{name}.h5") as b:
        for grp in ("bodies", "probes"):
            if grp in a:
                def items(g):
                    out = {}
                    g.visititems(lambda k, v: out.__setitem__(k, v[...].tobytes()) if isinstance(v, h5py.Dataset) else None)
                    return out
                assert items(a[grp]) == items(b[grp])


SMALL = ["particles.spacing=0.04", "time.end=0.05", "output.interval=0.01"]


def _cut(out, every=20, stop=70):
    """A run stopped after `stop` steps with checkpoints every `every`: <name>.ckpt at the last
    multiple, <name>.ckpt.prev at the one before."""
    first = scoursph.Simulation(DAM_BREAK_YAML, SMALL, threads=1)
    with pytest.raises(Stop):
        first.run(out=out, checkpoint_every=every, progress=stop_after(stop))
    return out / "dam_break.ckpt", out / "dam_break.ckpt.prev"


def _resume_cli(out, *extra):
    args = [sys.executable, "-m", "scoursph", "run", DAM_BREAK_YAML, "--threads", "1", "--checkpoint-every", "20",
            "--out", out, *extra, "--set", *SMALL]
    return subprocess.run(args, capture_output=True, text=True, timeout=120, env=dict(os.environ, OMP_NUM_THREADS="1"))


def test_checkpoint_write_keeps_the_previous_and_verify_says_what_is_wrong(tmp_path):
    sim = scoursph.Simulation(DAM_BREAK_YAML, ["particles.spacing=0.06"])
    p = tmp_path / "c.ckpt"
    sim.step(3)
    sim.write_checkpoint(p)
    sim.step(2)
    sim.write_checkpoint(p)
    prev = tmp_path / "c.ckpt.prev"
    assert sim.checkpoint_meta(p)["step"] == 5 and sim.checkpoint_meta(prev)["step"] == 3
    assert sim.checkpoint_problem(p) is None and sim.checkpoint_problem(prev) is None
    blob = p.read_bytes()
    cases = {"truncated": (blob[: len(blob) // 2], "is truncated"),
             "flipped": (blob[:-200] + bytes([blob[-200] ^ 1]) + blob[-199:], "checksum does not match"),
             "empty": (b"", "is truncated"), "other": (b"x" * 100, "is not a checkpoint"),
             "longer": (blob + b"\0", "bytes after its end")}
    for name, (data, why) in cases.items():
        p.write_bytes(data)
        assert why in sim.checkpoint_problem(p), name
    other = scoursph.Simulation(DAM_BREAK_YAML, ["particles.spacing=0.06", "time.end=0.3"])
    assert other.checkpoint_problem(prev) == "was written by another config"
    assert "cannot be opened" in sim.checkpoint_problem(tmp_path / "none")


@pytest.mark.parametrize("damage", ["truncate", "flip", "remove"])
def test_corrupt_newest_checkpoint_falls_back_to_the_previous(tmp_path, damage, restore_threads):
    """--resume with a damaged <name>.ckpt (or none: a kill between the two renames of a
    checkpoint write) warns, continues from <name>.ckpt.prev and still ends bitwise as an
    uninterrupted run."""
    ref = scoursph.Simulation(DAM_BREAK_YAML, SMALL, threads=1)
    ref.run(out=tmp_path / "ref")
    ckpt, prev = _cut(tmp_path / "cut")
    assert scoursph.Simulation.checkpoint_meta(ckpt)["step"] == 60 and scoursph.Simulation.checkpoint_meta(prev)["step"] == 40
    blob = ckpt.read_bytes()
    if damage == "truncate":
        ckpt.write_bytes(blob[: len(blob) // 3])
    elif damage == "flip":
        ckpt.write_bytes(blob[:-200] + bytes([blob[-200] ^ 0xFF]) + blob[-199:])
    else:
        ckpt.unlink()
    r = _resume_cli(tmp_path / "cut", "--resume")
    assert r.returncode == 0, r.stderr
    if damage != "remove":
        why = "is truncated" if damage == "truncate" else "is corrupt"
        assert f"warning: the checkpoint {ckpt} {why}" in r.stderr
    assert f"resuming from the checkpoint {prev} (the previous one), step 40" in r.stderr
    assert "(resumed from step 40)" in r.stderr
    assert frames(tmp_path / "ref" / "dam_break.h5") == frames(tmp_path / "cut" / "dam_break.h5")
    assert not ckpt.exists() and not prev.exists()


def test_both_checkpoints_bad_exits_naming_them_and_the_way_out(tmp_path, restore_threads):
    """Neither checkpoint readable: exit 1 (no traceback, no 'config error') naming both files
    and how to start afresh, leaving every file as it was; running without --resume then
    starts from t = 0 and completes."""
    ckpt, prev = _cut(tmp_path)
    ckpt.write_bytes(ckpt.read_bytes()[:1000])
    prev.write_bytes(b"")
    def files():
        return {p.relative_to(tmp_path): p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    before = files()
    r = _resume_cli(tmp_path, "--resume")
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr and "config error" not in r.stderr
    assert f"the checkpoint {ckpt} is truncated" in r.stderr and f"the checkpoint {prev} is truncated" in r.stderr
    assert "run without --resume" in r.stderr
    assert files() == before
    r = _resume_cli(tmp_path)
    assert r.returncode == 0, r.stderr
    assert scoursph.open_run(tmp_path / "dam_break.h5").complete
    assert not ckpt.exists() and not prev.exists()


def test_output_that_cannot_be_continued_names_the_way_out(tmp_path, restore_threads):
    """A frame file before the checkpoint that is there but cannot be read stops --resume with
    exit 1 and says how to start afresh, instead of a bare engine message."""
    _cut(tmp_path)
    (tmp_path / "dam_break.frames" / "000001.h5").write_bytes(b"\x89HDF\r\n\x1a\n" + bytes(100))
    r = _resume_cli(tmp_path, "--resume")
    assert r.returncode == 1, r.stderr
    assert "not the frames folder of an scoursph output that can be continued" in r.stderr
    assert "run without --resume" in r.stderr and "Traceback" not in r.stderr
