"""Helpers of the workflow tests: run Snakemake on the project's Snakefile in a temporary
working directory, with a study config whose paths are made absolute, either on this checkout
or on a copy of its tracked files placed where nothing but the copy lies around it (the
``isolated_repo`` fixture: a study that read anything outside the repository fails there).
``smoke_run`` is the smoke study run once there with ``--cores 2``, shared by the tests that
check its outputs (test_smoke.py) and compare another run with it (test_slurm.py)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace
from typing import Mapping

import pytest
import yaml

from scoursph import reference

REPO = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")


def study_config(path=REPO / "config" / "smoke.yaml", root: Path = REPO, **replace) -> dict:
    """A study config with its scene path, and a reference given as a path, made absolute
    against the project root ``root`` (so it runs from any directory)."""
    cfg = yaml.safe_load(Path(path).read_text())
    cfg["study"]["scene"] = str(root / cfg["study"]["scene"])
    ref = cfg["measure"].get("reference")
    if ref is not None and ref not in reference.names():
        cfg["measure"]["reference"] = str((root / ref).resolve())
    for k, v in replace.items():
        cfg[k] = v
    return cfg


def copy_tracked_files(src: Path, dst: Path) -> Path:
    """The files git tracks in ``src`` (as they are in the working tree; symlinks kept as links),
    copied to ``dst``, plus the compiled extension, which is built and not tracked."""
    listed = subprocess.run(["git", "-C", str(src), "ls-files", "-z"], capture_output=True, check=True,
                            stdin=subprocess.DEVNULL).stdout.decode().split("\0")
    for rel in filter(None, listed):
        s, d = src / rel, dst / rel
        if not s.exists() and not s.is_symlink():  # deleted in the working tree
            continue
        d.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(s, d, follow_symlinks=False)
    for so in (src / "python" / "scoursph").glob("_core*.so"):
        shutil.copy2(so, dst / "python" / "scoursph" / so.name)
    return dst


@pytest.fixture(scope="session")
def isolated_repo(tmp_path_factory) -> Path:
    """A copy of the project alone in an empty folder: no sibling folder of the checkout (such
    as a developers' folder) exists beside it.  Snakemake runs with the copy's package
    first on PYTHONPATH, so the copy's own package data and schemas are the ones read."""
    root = tmp_path_factory.mktemp("fresh") / "scoursph"
    copy_tracked_files(REPO, root)
    assert sorted(p.name for p in root.parent.iterdir()) == ["scoursph"]
    return root


def snakemake(workdir: Path, cfg: dict | None, *args, timeout=600, repo: Path = REPO, cores: int | None = 2,
              env: Mapping[str, str] | None = None) -> subprocess.CompletedProcess:
    """Snakemake on ``repo``'s Snakefile in ``workdir`` with ``--cores cores`` (none when None),
    in the environment ``env`` (default this process's); a repo other than this checkout has its
    own package put first on PYTHONPATH."""
    cmd = [str(SNAKEMAKE), "-s", str(repo / "Snakefile"), "-d", str(workdir), *args]
    if cores is not None:
        cmd += ["--cores", str(cores)]
    if cfg is not None:  # last: --configfile takes every word after it
        p = workdir / "study.yaml"
        workdir.mkdir(parents=True, exist_ok=True)
        p.write_text(yaml.safe_dump(cfg, sort_keys=False))
        cmd += ["--configfile", str(p)]
    env = dict(os.environ if env is None else env, OMP_NUM_THREADS="1",
               OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "PASSIVE"))
    if repo != REPO:
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(repo / "python"), env.get("PYTHONPATH")]))
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=workdir, env=env,
                          stdin=subprocess.DEVNULL)


@pytest.fixture(scope="session")
def smoke_run(need_snakemake, isolated_repo, tmp_path_factory) -> SimpleNamespace:
    """The smoke study (config/smoke.yaml) run once in ``isolated_repo`` with ``--cores 2``:
    ``workdir`` (holding its results/), ``cfg`` (the study config) and ``result`` (Snakemake's
    CompletedProcess, for the tests to check)."""
    cfg = study_config(isolated_repo / "config" / "smoke.yaml", isolated_repo)
    workdir = tmp_path_factory.mktemp("smoke")
    return SimpleNamespace(workdir=workdir, cfg=cfg, result=snakemake(workdir, cfg, repo=isolated_repo))


@pytest.fixture(scope="session")
def need_snakemake():
    if not SNAKEMAKE.exists():
        pytest.fail(f"{SNAKEMAKE} missing: run scripts/bootstrap.sh (installs the 'workflow' extra)")
