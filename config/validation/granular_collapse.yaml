# Planar granular column collapse (soil issue; the aluminium-bar experiment of Bui, Fukagawa,
# Sako & Ohno 2008, Int. J. Numer. Anal. Meth. Geomech. 32:1537): a column L0 = 0.2 m long and
# H0 = 0.1 m high (a = H0/L0 = 0.5), rho = 2650 kg/m3, phi = 19.8 deg, c = 0, psi = 0,
# K = 0.7 MPa and nu = 0.3, so E = 3 K (1 - 2 nu) = 0.84 MPa; dx = 2.5 mm, h = 1.2 dx = 3 mm.
# No-slip base, free-slip (symmetric) wall at the back x = 0, open right side far away
# (domain 0.6 m long), geostatic initial stress.  Checked by tests/validation/test_granular_collapse.py.
name: granular_collapse
domain: {lo: [0.0, 0.0], hi: [0.6, 0.15]}
particles: {spacing: 0.0025, h_factor: 1.2}
gravity: [0.0, -9.81]
materials:
  soil:
    density: 2650.0
    young_modulus: 0.84e+6
    poisson_ratio: 0.3
    friction_angle: 19.8
    cohesion: 0.0
    dilatancy_angle: 0.0
    # length 3 mm = h at dx = 2.5 mm, held fixed when dx is refined (a viscosity alpha c_p l,
    # not alpha c_p h): at 2.5 mm it is alpha c_p h, and refining dx does not also change the
    # dissipation, so runs at 5 and 1.25 mm compare with the 2.5 mm one (test_granular_collapse.py)
    artificial_viscosity: {alpha: 0.1, beta: 0.1, length: 0.003}
    artificial_stress: {epsilon: 0.3, n: 2.55}
blocks:
  - {name: column, material: soil, shape: rectangle, lo: [0.0, 0.0], hi: [0.2, 0.1], geostatic: true}
walls:
  left: {type: free_slip}
  right: {type: open}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 1.0}
output: {interval: 0.05}
