# The default study of the Snakemake workflow (Snakefile): the five breakwater scour cases of the
# scour issue (A, B1, B2, C, D: head difference h and countermeasure; scoursph.scene.breakwater) at a
# coarse particle spacing of 0.01 m, 0.5 s of seepage start-up then 2.0 s of overtopping.
# Run: snakemake --cores 2
# The study's own resolution (0.005 m) and a spacing convergence sweep: config/study_full.yaml.
# Schema with every key's type, unit and bounds: config/schemas/config.schema.yaml.
study:
  name: scour_cases
  scene: config/scour/B1.yaml
  design: cases
  cases:
    A:  {head_difference: 0.0,   countermeasure: none}
    B1: {head_difference: 0.05,  countermeasure: none}
    B2: {head_difference: 0.075, countermeasure: none}
    C:  {head_difference: 0.05,  countermeasure: widen_raise}
    D:  {head_difference: 0.05,  countermeasure: widen_raise_sheetpile}
  # the trends the report judges (b - a, each with its interval over the members; with one
  # member per case no spread is known and every trend reads "not resolved")
  compare: [[B1, A], [B2, B1], [C, B1], [D, B1], [D, C]]
simulate:
  checkpoint_every: 20000     # [steps]
measure:
  quantity: scour
plot:
  snapshot_times: [0.5, 1.0, 2.0]   # [s] after the start of overtopping
