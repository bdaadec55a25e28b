# Water at rest in a tank: after settling, p(depth) = rho0 g (H - y).
name: hydrostatic
domain: {lo: [0.0, 0.0], hi: [0.4, 0.5]}
particles: {spacing: 0.01, h_factor: 1.2}
density: continuity
gravity: [0.0, -9.81]
materials:
  water:
    density: 1000.0
    sound_speed_factor: 10
    artificial_viscosity: {alpha: 0.1, beta: 0.0}
blocks:
  - {name: water, material: water, shape: rectangle, lo: [0.0, 0.0], hi: [0.4, 0.3]}
walls:
  left: {type: no_slip}
  right: {type: no_slip}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 1.0}
output: {interval: 0.1}
