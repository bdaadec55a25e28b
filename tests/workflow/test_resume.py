"""A killed workflow rerun with --rerun-incomplete resumes its case from the checkpoint and ends
with the same output as a run that was never killed."""
import os
import signal
import subprocess
import sys
import time

import pytest

from scenes import h5_frames as frames
from .conftest import REPO, SNAKEMAKE, snakemake, study_config


def test_killed_simulate_resumes_from_its_checkpoint(need_snakemake, tmp_path):
    cfg = study_config()
    cfg["study"] = dict(cfg["study"], design="cases", axes={}, cases={"one": {"spacing": 0.04}},
                        set={"time.end": 0.8, "output.interval": 0.05})
    cfg["study"].pop("base")
    cfg["simulate"] = {"checkpoint_every": 150}
    work = tmp_path / "w"
    # start the workflow, kill it (all of it) once the case has written a checkpoint
    first = snakemake(work, cfg, "results/cases/one/config.yaml")  # scene only: writes study.yaml too
    assert first.returncode == 0, first.stdout[-2000:]
    cmd = [str(SNAKEMAKE), "-s", str(REPO / "Snakefile"), "-d", str(work), "--cores", "2",
           "results/cases/one/run.json", "--configfile", str(work / "study.yaml")]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, cwd=work,
                            start_new_session=True)
    ckpt = work / "results" / "cases" / "one" / "one.ckpt"
    deadline = time.time() + 120
    while not ckpt.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    if not (work / "results" / "cases" / "one" / "one.frames").exists():
        pytest.skip("the case finished before it could be killed")
    assert snakemake(work, cfg, "--unlock").returncode == 0
    r = snakemake(work, cfg, "--rerun-incomplete")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    log = (work / "results" / "logs" / "simulate" / "one.log").read_text()
    assert "resuming from the checkpoint" in log, log
    assert not ckpt.exists()
    # the same case run through by hand
    ref = subprocess.run([sys.executable, "-m", "scoursph", "run", str(work / "results/cases/one/config.yaml"),
                          "--out", str(tmp_path / "ref"), "--threads", "1"], capture_output=True, text=True, env=env)
    assert ref.returncode == 0, ref.stderr
    assert frames(tmp_path / "ref" / "one.h5") == frames(work / "results" / "cases" / "one" / "one.h5")
