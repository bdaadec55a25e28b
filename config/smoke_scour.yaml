# Smoke study of the scour pipeline (tests/workflow/test_smoke.py): cases A and B1 at a spacing
# of 0.02 m with 0.1 s of seepage and 0.2 s of overtopping, two members each (start-up 0.08 and
# 0.12 s, lattice jitter seeds 0 and 1), a CI-sized run of the scour pipeline with its ensembles.
# snakemake --cores 2 --configfile config/smoke_scour.yaml
study:
  name: smoke_scour
  scene: config/scour/B1.yaml
  set:
    scour.sea_length: 0.3       # [m] room for the seaside feed and weir at this spacing
    scour.seepage_time: 0.1     # [s]
    scour.overflow_time: 0.2    # [s]
  design: cases
  cases:
    A:  {head_difference: 0.0,  countermeasure: none, spacing: 0.02}
    B1: {head_difference: 0.05, countermeasure: none, spacing: 0.02}
  members: 2
simulate:
  checkpoint_every: 2000
measure:
  quantity: scour
plot:
  snapshot_times: [0.1, 0.2]
