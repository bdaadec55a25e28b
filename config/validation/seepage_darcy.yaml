# Falling-head permeameter (water-soil coupling issue, its table: L = 50 cm, n = 0.4,
# rho_sat = 2008 kg/m3, dx = 0.01 m, h = 0.012 m, initial head difference 50 cm): a U-tube of
# two arms of equal width w = 0.05 m joined under a divider wall.  The right arm holds a
# saturated soil column of length L = 0.5 m on a screen (a mesh that holds the soil and lets
# the water through); water stands above it to 1.20 m, the left arm (the standpipe) is filled to
# 0.70 m, so the head difference starts at 0.5 m and the water seeps down through the soil and
# up the standpipe.  Symmetric (free-slip) outer walls, no-slip base; the divider is a no-slip
# wall block.  The run starts at the steady seepage state (pore pressure linear in the soil).
# Falling-head solution for this geometry (sample area A = w, standpipe areas a1 = a2 = w: the
# water above the sample falls as the standpipe rises):
#   d(dh)/dt = -q A (1/a1 + 1/a2),  q = k dh / L   =>   dh(t) = dh0 exp(-2 k t / L).
# Gauges `up` and `down` record the two levels every frame (their difference is dh); probes
# `upper` and `lower`, 0.1 m above and below the middle section, give the gradient there.
# Checked by tests/validation/test_seepage.py (permeability at the middle section, decay),
# seepage.permeameter reads it.
name: seepage_darcy
domain: {lo: [0.0, 0.0], hi: [0.16, 1.30]}
particles: {spacing: 0.01, h_factor: 1.2}
gravity: [0.0, -9.81]
materials:
  water:
    density: 1000.0
    sound_speed: 20.0
    artificial_viscosity: {alpha: 0.1, beta: 0.0}
  soil:
    density: 2008.0
    young_modulus: 5.0e+5
    poisson_ratio: 0.3
    friction_angle: 30.0
    cohesion: 0.0
    porosity: 0.4
    permeability: {value: 1.0, unit: cm/s}
    artificial_viscosity: {alpha: 0.1, beta: 0.0}
blocks:
  - {name: connector, material: water, shape: rectangle, lo: [0.0, 0.0], hi: [0.16, 0.06], water_level: 0.70}
  - {name: divider, material: wall, shape: rectangle, lo: [0.05, 0.06], hi: [0.11, 1.30]}
  - {name: screen, material: screen, shape: rectangle, lo: [0.11, 0.06], hi: [0.16, 0.12], saturated: true,
     water_level: 0.70}
  - {name: soil, material: soil, shape: rectangle, lo: [0.11, 0.12], hi: [0.16, 0.62], saturated: true, geostatic: true,
     water_level: [1.20, 0.70]}
  - {name: upper_water, material: water, shape: rectangle, lo: [0.11, 0.62], hi: [0.16, 1.20]}
  - {name: standpipe, material: water, shape: rectangle, lo: [0.0, 0.06], hi: [0.05, 0.70]}
probes:
  - {name: upper, at: [0.135, 0.47]}
  - {name: lower, at: [0.135, 0.27]}
gauges:
  - {name: up, x: 0.135, y: [0.90, 1.28]}
  - {name: down, x: 0.025, y: [0.40, 0.98]}
walls:
  left: {type: free_slip}
  right: {type: free_slip}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 4.0}
output: {interval: 0.1}
