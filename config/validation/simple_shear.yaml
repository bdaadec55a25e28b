# Elastic simple shear of a soil layer (soil issue, after Bui et al. 2008, Int. J. Numer.
# Anal. Meth. Geomech. 32:1537): 30 cm x 30 cm, dx = 0.01 m, h = 0.012 m, rho = 1800 kg/m3,
# E = 15 MPa, nu = 0.35, periodic in x, no gravity, v_x = 0.01 y m/s imposed by the
# kinematic driver; cohesion large enough to stay elastic.  tau_xy / gamma_xy in the centre
# gives G = E / (2 (1 + nu)) = 5.556 MPa (tests/validation/test_simple_shear.py).
name: simple_shear
domain: {lo: [0.0, 0.0], hi: [0.3, 0.3]}
particles: {spacing: 0.01, h_factor: 1.2}
gravity: [0.0, 0.0]
materials:
  soil:
    density: 1800.0
    young_modulus: 15.0e+6
    poisson_ratio: 0.35
    friction_angle: 30.0
    cohesion: 1.0e+9
blocks:
  - {name: layer, material: soil, shape: rectangle, lo: [0.0, 0.0], hi: [0.3, 0.3]}
walls:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: open}
  top: {type: open}
kinematics: {simple_shear_rate: 0.01}
time: {end: 0.01}
output: {interval: 0.002}
