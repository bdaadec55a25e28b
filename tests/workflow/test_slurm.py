"""The smoke study (config/smoke.yaml) through the SLURM profile (workflow/profiles/slurm) on a
single-node SLURM cluster started on this machine (slurm_cluster.py): every case's simulate and
measure, and reduce and plot, run as SLURM jobs with the resources the profile asks, and
results/study.nc equals the local run's (conftest.smoke_run) apart from the wall time.

    pytest -m slurm tests/workflow/test_slurm.py

The cluster has no accounting database, so the executor queries job states with ``squeue``
(``--slurm-status-command squeue``; with its default, ``sacct``, which fails there, the run
never sees a job end).  Without the
daemons (scripts/bootstrap.sh installs slurm-wlm and munge as root) or without root the test is
skipped, except under CI=true (.ci/run), where it fails.
"""
import os
import re

import pytest
import xarray as xr
import yaml

from scoursph.study.design import Study

from .conftest import REPO, snakemake
from .slurm_cluster import ClusterUnavailable, SlurmCluster

WALL_TIME = "run_time"   # study.nc's wall-clock variable (scoursph.study.reduce.measure_case) and its statistics
PER_CASE, ONCE = ("simulate", "measure"), ("reduce", "plot")  # the jobs; `scene` and `report` are local


def in_ci() -> bool:
    return os.environ.get("CI", "").lower() in ("1", "true", "yes")


@pytest.fixture(scope="module")
def slurm_cluster(tmp_path_factory):
    """The running cluster; its daemons are stopped when the module's tests are done, also
    after a failure."""
    cluster = SlurmCluster(tmp_path_factory.mktemp("slurm"))
    try:
        try:
            cluster.start()
        except ClusterUnavailable as e:
            if in_ci():
                pytest.fail(f"CI=true and the SLURM test cluster cannot start: {e}")
            pytest.skip(f"no single-node SLURM cluster here: {e}")
        yield cluster
    finally:
        cluster.stop()


def memory_within(profile: dict, mem_mb: int) -> list[str]:
    """``--set-resources`` with the profile's per-rule resources, every ``mem_mb`` capped at the
    node's ``mem_mb``; none when all of them fit (the node has half this machine's memory)."""
    per_rule = profile["set-resources"]
    if max(r.get("mem_mb", 0) for r in per_rule.values()) <= mem_mb:
        return []
    return ["--set-resources", *(f"{rule}:{k}={min(v, mem_mb) if k == 'mem_mb' else v}"
                                 for rule, res in per_rule.items() for k, v in res.items())]


def test_memory_within_caps_memory_only():
    profile = {"set-resources": {"simulate": {"runtime": 120, "mem_mb": 4000}, "plot": {"runtime": 10}}}
    assert memory_within(profile, 4000) == []
    assert memory_within(profile, 3000) == ["--set-resources", "simulate:runtime=120", "simulate:mem_mb=3000",
                                            "plot:runtime=10"]


@pytest.mark.slurm
@pytest.mark.slow
def test_smoke_study_through_the_slurm_profile(slurm_cluster, isolated_repo, tmp_path, request):
    local = request.getfixturevalue("smoke_run")  # after the cluster: a skip costs no local run
    assert local.result.returncode == 0, local.result.stdout[-3000:] + local.result.stderr[-3000:]
    profile_dir = isolated_repo / "workflow" / "profiles" / "slurm"
    profile = yaml.safe_load((profile_dir / "config.yaml").read_text())
    work = tmp_path / "slurm"
    # as the README runs it, the partition given on the command line
    r = snakemake(work, local.cfg, "--profile", str(profile_dir),
                  "--default-resources", f"slurm_partition={slurm_cluster.partition}",
                  "--slurm-status-command", "squeue",  # no accounting database: sacct answers nothing
                  "--slurm-init-seconds-before-status-checks", "2",
                  "--slurm-keep-successful-logs",
                  *memory_within(profile, slurm_cluster.real_memory_mb),
                  repo=isolated_repo, cores=None, env=slurm_cluster.env, timeout=480)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-4000:] + "\n" + slurm_cluster.log_tails()
    assert "Falling back to 'sacct'" not in out

    # every case's simulate and measure, and reduce and plot, ran as a job of this run, in the
    # partition given, with the threads, time limit and memory of the profile's rule
    run_id = re.search(r"SLURM run ID: (\S+)", out).group(1)
    jobs = {j["comment"]: j for j in slurm_cluster.jobs() if j["name"] == run_id}
    cases = list(Study(local.cfg, REPO).cases)
    rule_of = {f"rule_{rule}_wildcards_{c}": rule for rule in PER_CASE for c in cases}
    rule_of.update({f"rule_{rule}": rule for rule in ONCE})
    assert sorted(jobs) == sorted(rule_of), jobs
    for comment, job in jobs.items():
        rule = rule_of[comment]
        asked = dict(profile["default-resources"], **profile["set-resources"].get(rule, {}))
        assert job["state"] == "COMPLETED" and job["partition"] == slurm_cluster.partition, job
        assert job["time_limit"] == asked["runtime"], (rule, job)
        assert job["cpus"] == str(profile["set-threads"].get(rule, 1)), (rule, job)
        assert int(job["memory"].rstrip("M")) == min(asked["mem_mb"], slurm_cluster.real_memory_mb), (rule, job)
    for c in cases:
        sim = jobs[f"rule_simulate_wildcards_{c}"]
        assert (work / ".snakemake" / "slurm_logs" / "rule_simulate" / c / f"{sim['id']}.log").exists(), sim

    # the same dataset as the local run, apart from the wall time and the history stamp
    with xr.open_dataset(local.workdir / "results" / "study.nc", engine="h5netcdf") as a, \
            xr.open_dataset(work / "results" / "study.nc", engine="h5netcdf") as b:
        assert (b["run_time"].values > 0).all()
        a, b = (d.drop_vars([v for v in d.variables if v.startswith(WALL_TIME)]).load() for d in (a, b))
    for d in (a, b):
        d.attrs.pop("history")
    xr.testing.assert_identical(a, b)
