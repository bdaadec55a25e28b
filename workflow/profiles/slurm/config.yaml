# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, installed by
# scripts/bootstrap.sh with the 'workflow' extra).  Run from the project root on a login node:
#   snakemake --profile workflow/profiles/slurm                  # the study of config/config.yaml
#   snakemake --profile workflow/profiles/slurm --configfile config/smoke.yaml
# Each rule instance is one sbatch job; --cpus-per-task is the rule's `threads` (OpenMP), -t
# is `runtime` [min] and --mem is `mem_mb` [MB] below.  Site settings (account, partition)
# go on the command line: --default-resources slurm_account=NAME slurm_partition=NAME.  That
# replaces default-resources below, so every rule that runs as a job (all but the localrules
# scene and report) has its runtime and mem_mb in set-resources.
executor: slurm
jobs: 50                      # sbatch jobs in flight at once
cores: 16                     # caps a job's threads (without it Snakemake plans 1 thread per job)
latency-wait: 60              # [s] for outputs to appear on a shared file system
rerun-incomplete: true        # a killed simulate job resumes from its checkpoint
keep-going: true              # one failing case does not stop the others
retries: 1
printshellcmds: true
default-resources:            # a rule without set-resources below
  runtime: 10                 # [min]
  mem_mb: 1000                # [MB]
set-threads:
  simulate: 2
  bench_speed: 2
  bench_accuracy: 2
  bench_stability: 2
set-resources:
  simulate:
    runtime: 120              # [min], per case: the time limit asked of the scheduler
    mem_mb: 4000              # [MB]
  measure:
    runtime: 10
    mem_mb: 2000
  reduce:
    runtime: 10
    mem_mb: 4000
  plot:
    runtime: 10
    mem_mb: 1000
  snapshots:                  # scour studies: a case's fields at the snapshot times
    runtime: 10
    mem_mb: 2000
  bench_speed:
    runtime: 30
    mem_mb: 2000
  bench_accuracy:
    runtime: 60
    mem_mb: 2000
  bench_stability:
    runtime: 60
    mem_mb: 2000
