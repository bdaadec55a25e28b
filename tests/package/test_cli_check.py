"""``scoursph check``: a config validated and its scene built without running it, the report's
numbers those of the prepared Simulation (particles per kind, the time step and the condition
that binds), the estimates consistent with them, and a bad config a config error (exit 2)."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from scoursph import cli
from scoursph._core import ffi, lib
from scoursph.constants import FLUID, SOIL, WALL
from scoursph.engine.preflight import frame_count
from scoursph.engine.simulation import DT_CONDITIONS, Simulation

from scenes import DAM_BREAK_YAML, REPO

DAM_BREAK = ["particles.spacing=0.04"]   # 648 particles: the report in well under a second
B1_YAML = REPO / "config" / "scour" / "B1.yaml"
OPEN_TANK_YAML = REPO / "config" / "validation" / "open_boundary_tank.yaml"


def check_json(capsys, config, overrides=(), *extra):
    """The report of ``scoursph check --json`` (in this process, one thread)."""
    rc = cli.main(["check", str(config), "--threads", "1", "--json", *extra]
                  + (["--set", *overrides] if overrides else []))
    out = capsys.readouterr()
    assert rc == 0, out.err
    return json.loads(out.out)


def limits_as_json(sim):
    return {k: (v if math.isfinite(v) else None) for k, v in sim.dt_limits.items()}


def test_dam_break_report_is_the_simulations(capsys, restore_threads):
    rep = check_json(capsys, DAM_BREAK_YAML, DAM_BREAK)
    sim = Simulation(DAM_BREAK_YAML, DAM_BREAK, threads=1)
    assert rep["particles"]["total"] == sim.n
    kinds = {"water": int(np.sum(sim.type == FLUID)), "wall": int(np.sum(sim.type == WALL))}
    assert rep["particles"]["by_kind"] == kinds
    ts = rep["time_step"]
    assert ts["dt"] == sim.dt_limit and not ts["fixed"]
    assert ts["limits"] == limits_as_json(sim)
    assert ts["limited_by"] == min(DT_CONDITIONS, key=sim.dt_limits.get) == "sound"
    assert rep["steps"] == math.ceil(0.8 / sim.dt_limit)
    assert rep["wall"]["burst"]["steps"] == 20 and rep["wall"]["estimate_s"] > 0
    out = rep["output"]
    assert out["frames"] == 41   # t = 0 and every 0.02 s to 0.8 s
    assert out["bytes"] == 41 * sim.n * (6 * 8 + 2 * 4)   # x y vx vy rho p (float64), type id (int32)
    assert rep["memory"]["estimate_bytes"] == sim.n * rep["memory"]["bytes_per_particle"]


def test_scour_case_and_open_boundary_kinds(capsys, restore_threads):
    """B1 (water, soil, walls; multi-rate, so the elastic limit counts the substeps) and a tank
    whose open boundary holds buffer particles: every particle counted once."""
    rep = check_json(capsys, B1_YAML)
    sim = Simulation(B1_YAML, threads=1)
    kinds = rep["particles"]["by_kind"]
    assert set(kinds) == {"water", "soil", "wall"} and sum(kinds.values()) == sim.n
    assert kinds["soil"] == int(np.sum(sim.type == SOIL))
    assert rep["time_step"]["dt"] == sim.dt_limit and rep["time_step"]["soil_substeps"] > 1
    assert rep["time_step"]["limits"] == limits_as_json(sim) and rep["time_step"]["limits"]["elastic"] is not None
    rep = check_json(capsys, OPEN_TANK_YAML)
    sim = Simulation(OPEN_TANK_YAML, threads=1)
    kinds = rep["particles"]["by_kind"]
    assert kinds["open_boundary_buffer"] == int(np.sum(sim.open_boundary > 0)) > 0
    assert sum(kinds.values()) == sim.n


def test_fixed_step_and_the_text_report(capsys, restore_threads):
    rep = check_json(capsys, DAM_BREAK_YAML, DAM_BREAK + ["time.dt=1e-5"])
    assert rep["time_step"]["fixed"] and rep["time_step"]["dt"] == 1e-5
    assert rep["steps"] == math.ceil(0.8 / 1e-5)
    assert cli.main(["check", str(DAM_BREAK_YAML), "--threads", "1", "--set", *DAM_BREAK]) == 0
    text = capsys.readouterr().out
    for words in ("config valid, scene built (not run)", "particles  648: water 225, wall 423",
                  "limited by sound (cfl 1 x 0.25 h/c0)", "to time.end = 0.8 s", "estimate from a timed burst",
                  "41 frames"):
        assert words in text


def test_bad_config_exits_2_naming_the_key(capsys):
    assert cli.main(["check", str(DAM_BREAK_YAML), "--set", "particles.spacing=-1"]) == 2
    out = capsys.readouterr()
    assert out.err.startswith("config error: particles.spacing:") and out.out == ""


def test_command_line_scour_case_json():
    """The installed entry point, a scour case config refused at a spacing too coarse for its weirs."""
    r = subprocess.run([sys.executable, "-m", "scoursph", "check", str(B1_YAML), "--set", "scour.spacing=0.02"],
                       capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert r.returncode == 2 and r.stderr.startswith("config error: scour.spacing:") and "Traceback" not in r.stderr


def test_dt_limits_api():
    """sph_dt_limits refuses an unprepared simulation; once prepared (and stepped, the force
    limit moving) its minimum is sph_dt_limit bit for bit."""
    raw = ffi.gc(lib.sph_create(), lib.sph_destroy)
    out = ffi.new("double[4]")
    assert lib.sph_dt_limits(raw, out) == lib.SPH_ESTATE
    sim = Simulation(DAM_BREAK_YAML, DAM_BREAK + ["time.cfl=0.7"])
    sim.step(30)
    assert min(sim.dt_limits.values()) == sim.dt_limit == sim.dt


@pytest.mark.parametrize("end, interval, frames", [(0.8, 0.02, 41), (1.0, 0.3, 5), (0.1, 0.1, 2), (2.5, 0.05, 51)])
def test_frame_count(end, interval, frames):
    assert frame_count(end, interval) == frames
