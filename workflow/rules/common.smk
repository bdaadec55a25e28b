# Helpers of the workflow: config validation, the study's cases, paths.  No rules here.
import json
import re
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

import scoursph
from scoursph import reference
from scoursph.errors import ConfigError
from scoursph.study.design import Study, config_errors, numbers_from_strings

# the study schema is package data (config/schemas/config.schema.yaml links to it)
SCHEMA = str(Path(scoursph.__file__).parent / "schemas" / "study.schema.yaml")
# the interpreter running Snakemake (with scoursph installed) runs the shell commands too
PYTHON = sys.executable

# Snakemake's YAML loader (YAML 1.1) reads 1e-3 as a string: numbers where the schema wants them
numbers_from_strings(config, SCHEMA)
try:
    validate(config, SCHEMA)
except WorkflowError:
    raise WorkflowError(f"config error: {config_errors(config, SCHEMA)}") from None
try:
    STUDY = Study(config)
    # the files a quantity compares with: the dam-break front's reference, nothing for scour
    REFERENCE_INPUT = (
        dict(
            reference=str(
                reference.resolve(
                    config["measure"]["reference"],
                    workflow.basedir,
                    key="measure.reference",
                )
            )
        )
        if config["measure"]["quantity"] == "dam_break_front"
        else {}
    )
except ConfigError as e:
    raise WorkflowError(f"config error: {e}") from None

CASES = list(STUDY.cases)
# the runs: each case's members (<case>_m<k>; the case itself with study.members = 1)
RUNS = list(STUDY.runs)
STUDY_FIGURES = [f"results/figures/{name}.png" for name in STUDY.figure_names()]
# scour studies: per-case snapshots of the fields (rule snapshots), of each case's first member
SNAPSHOTS = (
    [f"results/figures/snapshots/{r}.png" for r, (c, k) in STUDY.runs.items() if k == 0]
    if config["measure"]["quantity"] == "scour"
    else []
)
FIGURES = STUDY_FIGURES + SNAPSHOTS


# light rules run where Snakemake runs (not as cluster jobs)
localrules:
    all,
    scene,
    report,


wildcard_constraints:
    case="|".join(map(re.escape, RUNS)),


def case_signature(wildcards):
    """What a run's scene depends on (a change reruns it): base scene, study-wide set, axes,
    member."""
    s = config["study"]
    return json.dumps(
        dict(
            scene=s["scene"],
            set=s.get("set", {}),
            values=STUDY.cases[STUDY.case_of(wildcards.case)],
            member=STUDY.member_info[wildcards.case],
        ),
        sort_keys=True,
    )


def reference_input(wildcards):
    return REFERENCE_INPUT


def case_values(wildcards):
    return STUDY.axis_values(wildcards.case)


def run_member(wildcards):
    """The run's case and member description (member, seed, startup_offset)."""
    return dict(case=STUDY.case_of(wildcards.case), **STUDY.member_info[wildcards.case])


def case_dir(wildcards):
    return f"results/cases/{wildcards.case}"
