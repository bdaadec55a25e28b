# The scour study at the study's own resolution (particle spacing 0.005 m): the five cases A, B1,
# B2, C, D, and case B1 at 0.01, 0.005 and 0.0025 m for the convergence of SD_max and SW_max
# with spacing (0.0025 m: ~50,000 particles); on a cluster:
#   snakemake --profile workflow/profiles/slurm --configfile config/study_full.yaml
study:
  name: scour_full
  scene: config/scour/B1.yaml
  design: cases
  cases:
    A:  {head_difference: 0.0,   countermeasure: none,                  spacing: 0.005}
    B1: {head_difference: 0.05,  countermeasure: none,                  spacing: 0.005}
    B2: {head_difference: 0.075, countermeasure: none,                  spacing: 0.005}
    C:  {head_difference: 0.05,  countermeasure: widen_raise,           spacing: 0.005}
    D:  {head_difference: 0.05,  countermeasure: widen_raise_sheetpile, spacing: 0.005}
    B1_dx0.01:   {head_difference: 0.05, countermeasure: none, spacing: 0.01}
    B1_dx0.0025: {head_difference: 0.05, countermeasure: none, spacing: 0.0025}
  members: 4                  # realizations per case (start-up +- 0.02 s, lattice jitter 0.1 dx)
  compare: [[B1, A], [B2, B1], [C, B1], [D, B1], [D, C], [B1_dx0.01, B1], [B1, B1_dx0.0025]]
simulate:
  checkpoint_every: 20000     # [steps]
measure:
  quantity: scour
plot:
  snapshot_times: [0.5, 1.0, 2.0]   # [s] after the start of overtopping
