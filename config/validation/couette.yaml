# Couette start-up flow (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214, Sec. 4.1):
# plate at y = L moves at V0 = 2.5e-5 m/s, gap L = 1 mm, nu = 1e-6 m2/s, periodic in x.
name: couette
domain: {lo: [0.0, 0.0], hi: [0.0005, 0.001]}
particles: {spacing: 0.00005, h_factor: 1.2}
density: continuity
gravity: [0.0, 0.0]
materials:
  water:
    density: 1000.0
    expected_max_speed: 2.5e-5
    sound_speed_factor: 10
    viscosity: 1.0e-6
    artificial_viscosity: {alpha: 0.0, beta: 0.0}
blocks:
  - {name: gap, material: water, shape: rectangle, lo: [0.0, 0.0], hi: [0.0005, 0.001]}
walls:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: no_slip}
  top: {type: no_slip, velocity: [2.5e-5, 0.0]}
no_slip_walls: {beta_max: 100.0}   # linear extrapolation to every wall layer (see the schema)
time: {end: 0.6}
output: {interval: 0.1}
