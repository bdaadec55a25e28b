# Still water between two open boundaries that hold its level (open_boundary.c): a tank 0.6 m
# long, water 0.2 m deep on a no-slip floor, open sides; a hydrostatic buffer band three columns
# (one kernel support at h = 1.2 dx) thick at each end holds the level z_s = 0.2 m.
# Reference: hydrostatics, level z_s and p = rho0 g (z_s - y) (tests/validation/test_open_boundary.py).
name: open_boundary_tank
domain: {lo: [0.0, 0.0], hi: [0.6, 0.3]}
particles: {spacing: 0.02, h_factor: 1.2}
density: continuity
gravity: [0.0, -9.81]
materials:
  water:
    density: 1000.0
    sound_speed_factor: 10
    artificial_viscosity: {alpha: 0.1, beta: 0.0}
blocks:
  - {name: water, material: water, shape: rectangle, lo: [0.0, 0.0], hi: [0.6, 0.2]}
open_boundaries:
  - {name: left, position: 0.06, normal: [1, 0], bottom: 0.0, level: 0.2, velocity: zero}
  - {name: right, position: 0.54, normal: [-1, 0], bottom: 0.0, level: 0.2, velocity: zero}
probes:
  - {name: near_left_deep, at: [0.1, 0.05]}
  - {name: near_left_mid, at: [0.1, 0.1]}
  - {name: near_left_high, at: [0.1, 0.15]}
  - {name: middle_deep, at: [0.3, 0.05]}
  - {name: middle_mid, at: [0.3, 0.1]}
  - {name: middle_high, at: [0.3, 0.15]}
  - {name: near_right_deep, at: [0.5, 0.05]}
  - {name: near_right_mid, at: [0.5, 0.1]}
  - {name: near_right_high, at: [0.5, 0.15]}
gauges:
  - {name: near_left, x: 0.12, y: [0.06, 0.28]}
  - {name: middle, x: 0.3, y: [0.06, 0.28]}
  - {name: near_right, x: 0.48, y: [0.06, 0.28]}
walls:
  left: {type: open}
  right: {type: open}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 10.0}
output: {interval: 0.5}
