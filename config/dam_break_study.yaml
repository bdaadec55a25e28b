# A dam-break study: a convergence and sensitivity sweep of the dam break (Martin & Moyce 1952),
# particle spacing x artificial viscosity, each case's surge front against the measurement.
# Run: snakemake --cores 2 --configfile config/dam_break_study.yaml
# Schema with every key's type, unit and bounds: config/schemas/config.schema.yaml.
study:
  name: dam_break_convergence
  scene: config/dam_break.yaml
  set:
    time.end: 0.65            # [s]: T = t sqrt(g/a) = 2.63 > 2.5, the end of the compared data
    output.interval: 0.01     # [s]
  design: full_factorial
  axes:
    spacing: [0.02, 0.01, 0.005]        # [m]
    av_alpha: [0.02, 0.1]               # [1]
simulate:
  checkpoint_every: 2000      # [steps]
measure:
  quantity: dam_break_front
  reference: martin_moyce_1952_front.csv   # packaged (scoursph.reference)
