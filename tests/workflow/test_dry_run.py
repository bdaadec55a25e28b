"""Dry runs: the default study and the SLURM profile plan every case with the resources asked."""
import re
import subprocess
from types import SimpleNamespace

import pytest
import yaml

from scoursph.study.design import Study

from .conftest import REPO, SNAKEMAKE, snakemake, study_config


def job_counts(out: str) -> dict:
    table = out[out.index("Job stats:"):]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)}


DEFAULT = REPO / "config" / "config.yaml"
LOCAL_RULES = {"all", "scene", "report"}  # localrules of workflow/rules/common.smk: no sbatch job


def test_dry_run_of_the_default_config(need_snakemake):
    """`snakemake -n` at the project root, as a user runs it (the Snakefile loads
    config/config.yaml); --forceall so results of earlier runs do not hide jobs."""
    r = subprocess.run([str(SNAKEMAKE), "-n", "--forceall", "--cores", "2"], cwd=REPO, capture_output=True,
                       text=True, timeout=300, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stdout + r.stderr
    n = len(Study(yaml.safe_load(DEFAULT.read_text()), REPO).cases)
    counts = job_counts(r.stdout)
    # the five scour cases A, B1, B2, C, D, each simulated, measured and drawn
    assert n == 5 and counts["simulate"] == n and counts["measure"] == n and counts["snapshots"] == n, counts
    assert counts["reduce"] == counts["plot"] == counts["report"] == 1


def test_dry_run_of_the_full_study(need_snakemake, tmp_path):
    """config/study_full.yaml plans the five cases at 0.005 m and B1 at 0.01 and 0.0025 m, four
    members each, with the convergence figure and one snapshot per case."""
    cfg = study_config(REPO / "config" / "study_full.yaml")
    r = snakemake(tmp_path, cfg, "-n")
    assert r.returncode == 0, r.stdout + r.stderr
    counts = job_counts(r.stdout)
    assert counts["simulate"] == 7 * 4 and counts["snapshots"] == 7 and counts["plot"] == 1, counts
    assert "results/figures/convergence.png" in r.stdout


def _jobs(out: str) -> dict:
    """rule -> resources of its first job in a dry run's output."""
    jobs = {}
    for block in out.split("\nrule ")[1:]:
        name = block.split(":", 1)[0].strip()
        res = re.search(r"resources: (.*)", block)
        thr = re.search(r"threads: (\d+)", block)
        kv = dict(x.split("=", 1) for x in res.group(1).split(", ")) if res else {}
        jobs.setdefault(name, dict(kv, threads=int(thr.group(1)) if thr else 1))
    return jobs


def test_slurm_profile_dry_run_and_requested_resources(need_snakemake, tmp_path):
    """`snakemake -n --profile workflow/profiles/slurm` plans the study, and the sbatch call the
    plugin would make for a simulate job asks for its threads, runtime and memory."""
    pytest.importorskip("snakemake_executor_plugin_slurm")
    from snakemake_executor_plugin_slurm.submit_string import get_submit_command

    r = snakemake(tmp_path, study_config(DEFAULT), "-n", "--profile", str(REPO / "workflow/profiles/slurm"))
    assert r.returncode == 0, r.stdout + r.stderr
    jobs = _jobs(r.stdout)
    sim = jobs["simulate"]
    assert sim["threads"] == 2 and sim["runtime"] == "120" and sim["mem_mb"] == "4000", sim
    assert jobs["measure"]["mem_mb"] == "2000" and jobs["reduce"]["runtime"] == "10"
    resources = SimpleNamespace(runtime=int(sim["runtime"]), mem_mb=int(sim["mem_mb"]))
    resources.get = lambda k, d=None: getattr(resources, k, d)
    job = SimpleNamespace(resources=resources, threads=sim["threads"])
    call = get_submit_command(job, dict(run_uuid="u", slurm_logfile="l", comment_str="rule_simulate", account="",
                                        partition="", workdir=str(REPO)))
    assert "--cpus-per-task=2" in call and "-t 120" in call and "--mem 4000" in call, call


def test_slurm_profile_with_account_and_partition_keeps_each_rules_resources(need_snakemake, tmp_path):
    """The README's command gives the account and partition with --default-resources, which
    replaces the profile's default-resources: every rule that runs as a job still asks for the
    runtime and memory it asks for without them."""
    profile = ("--profile", str(REPO / "workflow/profiles/slurm"))
    plain = snakemake(tmp_path / "plain", study_config(DEFAULT), "-n", *profile)
    site = snakemake(tmp_path / "site", study_config(DEFAULT), "-n", *profile,
                     "--default-resources", "slurm_account=ACCOUNT", "slurm_partition=PARTITION")
    assert plain.returncode == 0 and site.returncode == 0, plain.stderr + site.stderr
    plain, site = _jobs(plain.stdout), _jobs(site.stdout)
    assert set(site) == set(plain) >= {"simulate", "measure", "snapshots", "reduce", "plot"}, site
    for rule, res in site.items():
        if rule in LOCAL_RULES:
            continue
        assert res["slurm_account"] == "ACCOUNT" and res["slurm_partition"] == "PARTITION", (rule, res)
        assert res.get("runtime") == plain[rule]["runtime"] and res["mem_mb"] == plain[rule]["mem_mb"], (rule, res)
