# Seepage under a sheet pile and heave on its downstream side (water-soil coupling issue).
# A saturated soil layer of depth T = 0.12 m (rho_sat = 2008 kg/m3, n = 0.5, k = 0.1 cm/s,
# c = 0, phi = 30 deg) on an impervious (no-slip) base, 0.42 m long between two symmetric
# (free-slip) side walls, is cut by a rigid impermeable sheet pile 2 cm thick (x = 0.20-0.22 m,
# a wall block) embedded d = 3 cm (its tip at y = 0.09 m) and reaching above the water (0.48 m).
# Upstream (left) the water stands 0.30 m above the soil (level 0.42 m): a feed emitter at the
# far left delivers 1.5e-3 m2/s (~10 times the seepage, so the sinking soil of the heave does not
# draw the level down) and a weir outflow whose crest is dx/2 above the level spills the excess.
# Downstream (right) 0.05 m of water (level 0.17 m) is held by a weir outflow over the far
# 0.12 m with its crest at the level (the seepage and the heave's displaced water spill there).
# Head difference dh = 0.25 m, dx = 0.01 m.  The soil starts at its geostatic effective stress
# with the pore water hydrostatic under its own side's level (the two soil blocks meet under the
# pile at x = 0.21 m).
# Checked by tests/validation/test_seepage_sheetpile.py: downward seepage upstream and upward
# downstream of the pile; the mean exit gradient of the soil prism next to the pile against a
# finite-volume solution of Laplace's equation in this geometry (with rho_sat = 5000 kg/m3 so
# that the skeleton stays put); heave downstream of the pile (the reference's prism gradient
# is about twice i_c = 1.008).
name: seepage_sheetpile
domain: {lo: [0.0, 0.0], hi: [0.42, 0.5]}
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
    porosity: 0.5
    permeability: {value: 0.1, unit: cm/s}
    artificial_viscosity: {alpha: 0.1, beta: 0.0}
blocks:
  - {name: soil_up, material: soil, shape: polygon, saturated: true, geostatic: true, water_level: 0.42,
     vertices: [[0.0, 0.0], [0.21, 0.0], [0.21, 0.09], [0.20, 0.09], [0.20, 0.12], [0.0, 0.12]]}
  - {name: soil_down, material: soil, shape: polygon, saturated: true, geostatic: true, water_level: 0.17,
     vertices: [[0.21, 0.0], [0.42, 0.0], [0.42, 0.12], [0.22, 0.12], [0.22, 0.09], [0.21, 0.09]]}
  - {name: sheet_pile, material: wall, shape: rectangle, lo: [0.20, 0.09], hi: [0.22, 0.48]}
  - {name: water_up, material: water, shape: rectangle, lo: [0.0, 0.12], hi: [0.20, 0.42]}
  - {name: water_down, material: water, shape: rectangle, lo: [0.22, 0.12], hi: [0.42, 0.17]}
emitters:
  - {name: feed, position: [0.025, 0.44], velocity: [0.0, -0.15], flux: 1.5e-3}
outflows:
  - {name: weir_up, lo: [0.06, 0.425], hi: [0.18, 0.5]}
  - {name: weir_down, lo: [0.30, 0.17], hi: [0.42, 0.5]}
walls:
  left: {type: free_slip}
  right: {type: free_slip}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 1.5}
output: {interval: 0.05}
