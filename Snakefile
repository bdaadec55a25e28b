# scoursph study workflow: a study config (config/config.yaml, schema
# config/schemas/config.schema.yaml) -> per-case scene configs, runs, measurements, one
# dataset (results/study.nc), a summary (results/summary.csv), figures and a report.
#   snakemake --cores 2                                   the default study
#   snakemake --cores 2 --configfile config/smoke.yaml    the smoke study (CI-sized)
#   snakemake --cores 2 bench_speed bench_accuracy bench_stability
#   snakemake --profile workflow/profiles/slurm           on a SLURM cluster
if "study" not in config:

    configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/reduce.smk"
include: "workflow/rules/plot.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/bench.smk"


rule all:
    input:
        "results/study.nc",
        "results/summary.csv",
        "results/report.md",
        FIGURES,
