# Smoke study: the whole workflow on a CI-sized dam break (tests/workflow/test_smoke.py).
# snakemake --cores 2 --configfile config/smoke.yaml
study:
  name: smoke
  scene: config/dam_break.yaml
  set:
    time.end: 0.3             # [s]
    output.interval: 0.02     # [s]
  design: one_at_a_time
  base: {spacing: 0.04, av_alpha: 0.1}
  axes:
    spacing: [0.06, 0.04]               # [m]
    av_alpha: [0.1, 0.3]                # [1]
simulate:
  checkpoint_every: 200
measure:
  quantity: dam_break_front
  error_window: [0.4, 1.2]
bench:
  speed: {steps: 50, threads: [1, 2], water_spacings: [0.06, 0.04, 0.03], soil_spacings: [0.01, 0.0075, 0.005],
         coupled_spacings: [0.02]}
  accuracy: {dam_break: [0.06, 0.04, 0.03], couette: [0.0001, 0.00005, 0.000025], cavity: [0.1, 0.0667, 0.05],
             bearing: [0.01, 0.005, 0.0025], darcy: [0.02, 0.01]}
  stability:
    cfl: [1.0, 4.0]
    sound_speed_factor: [10.0]
    av_alpha: [0.1]
    soil_as_eps: [0.3]
    water_spacing: 0.06
    water_end: 0.2
    soil_spacing: 0.01
    soil_end: 0.05
