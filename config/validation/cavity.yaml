# Lid-driven cavity at Re = U L / nu = 100 (Ghia, Ghia & Shin 1982): unit square, lid speed 1 m/s.
name: cavity
domain: {lo: [0.0, 0.0], hi: [1.0, 1.0]}
particles: {spacing: 0.025, h_factor: 1.2}
density: summation
gravity: [0.0, 0.0]
materials:
  water:
    density: 1.0
    expected_max_speed: 1.0
    sound_speed_factor: 10
    viscosity: 0.01
    background_pressure: 0.0
    artificial_viscosity: {alpha: 0.0, beta: 0.0}
blocks:
  - {name: fluid, material: water, shape: rectangle, lo: [0.0, 0.0], hi: [1.0, 1.0]}
walls:
  left: {type: no_slip}
  right: {type: no_slip}
  bottom: {type: no_slip}
  top: {type: no_slip, velocity: [1.0, 0.0]}
no_slip_walls: {beta_max: 100.0}
time: {end: 20.0}
output: {interval: 1.0}
