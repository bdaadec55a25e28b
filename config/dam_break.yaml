# 2D dam break: a 0.6 m square water column collapsing in a tank (Martin & Moyce 1952, n^2 = 1).
name: dam_break
domain: {lo: [0.0, 0.0], hi: [3.0, 1.2]}
particles: {spacing: 0.01, h_factor: 1.2}
density: continuity
gravity: [0.0, -9.81]
materials:
  water:
    density: 1000.0
    sound_speed_factor: 10          # c0 = 10 sqrt(2 g H)
    viscosity: 0.0
    artificial_viscosity: {alpha: 0.1, beta: 0.0}
    xsph: 0.0
blocks:
  - {name: column, material: water, shape: rectangle, lo: [0.0, 0.0], hi: [0.6, 0.6]}
walls:
  left: {type: no_slip}
  right: {type: no_slip}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 0.8, cfl: 1.0}
output: {interval: 0.02}
