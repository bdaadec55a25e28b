# Bearing capacity of a rough rigid strip footing on weightless cohesive soil (soil issue;
# Prandtl 1920: q_u = (2 + pi) c for a Tresca material, phi = 0, so alpha_phi = 0 and the
# Drucker-Prager surface is the von Mises cylinder sqrt(J2) = c, which in plane strain at
# plastic flow is Tresca with the undrained strength c).  rho = 1800 kg/m3, E = 15 MPa,
# nu = 0.35, gravity 0, dx = 0.01 m, h = 1.2 dx.  Footing B = 0.07 m (7 dx), 3 dx thick, made
# of no-slip dummy particles (rough), pushed down at 0.02 m/s from resting on the surface; the
# layer is 0.31 m wide (1.7 B of soil beyond each footing edge; Prandtl's passive wedge
# reaches B) and 0.15 m deep (2.1 B; the mechanism 0.7 B), no-slip base, free-slip
# (symmetric) sides, open top.  The layer's elastic stiffness matters only while the pressure
# is still being mobilised at 0.1 B (at dx = 0.01 m), where a smaller layer is stiffer.
# Cohesion 30 kPa here; the test sets 10, 30 and 100 kPa.  Until 0.7 s: a settlement of 0.2 B.
# Checked by tests/validation/test_bearing_capacity.py.
name: bearing_capacity_cohesive
domain: {lo: [-0.155, 0.0], hi: [0.155, 0.25]}
particles: {spacing: 0.01, h_factor: 1.2}
gravity: [0.0, 0.0]
materials:
  soil:
    density: 1800.0
    young_modulus: 15.0e+6
    poisson_ratio: 0.35
    friction_angle: 0.0
    cohesion: 30.0e+3
    dilatancy_angle: 0.0
    artificial_viscosity: {alpha: 0.1, beta: 0.0}
blocks:
  - {name: layer, material: soil, shape: rectangle, lo: [-0.155, 0.0], hi: [0.155, 0.15]}
bodies:
  - {name: footing, shape: rectangle, lo: [-0.035, 0.15], hi: [0.035, 0.18], velocity: [0.0, -0.02]}
walls:
  left: {type: free_slip}
  right: {type: free_slip}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 0.7}
output: {interval: 0.01}
