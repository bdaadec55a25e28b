# Darcy flow between two open boundaries (core/open_boundary.c) through a confined porous block:
# a channel 0.6 m long; a saturated soil block 0.2 m long and 0.1 m high on a no-slip floor,
# held at its faces by screens (meshes the water does not see) and covered by a wall, so the
# water can pass only through the soil.  The band at the left end holds the upstream level 0.25 m,
# the band at the right end the downstream level 0.15 m: a head difference of 0.1 m over the
# block.  Reference: Darcy's law q = k i; the tests measure q at the block's middle section and
# i between two probes in the soil (tests/validation/test_open_boundary.py).
name: open_boundary_darcy
domain: {lo: [0.0, 0.0], hi: [0.6, 0.35]}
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
  - {name: upstream, material: water, shape: rectangle, lo: [0.0, 0.0], hi: [0.17, 0.25]}
  - {name: screen_up, material: screen, shape: rectangle, lo: [0.17, 0.0], hi: [0.2, 0.1], saturated: true,
     water_level: 0.25}
  - {name: soil, material: soil, shape: rectangle, lo: [0.2, 0.0], hi: [0.4, 0.1], saturated: true, geostatic: true,
     water_level: 0.2}
  - {name: screen_down, material: screen, shape: rectangle, lo: [0.4, 0.0], hi: [0.43, 0.1], saturated: true,
     water_level: 0.15}
  - {name: lid, material: wall, shape: rectangle, lo: [0.17, 0.1], hi: [0.43, 0.35]}
  - {name: downstream, material: water, shape: rectangle, lo: [0.43, 0.0], hi: [0.6, 0.15]}
open_boundaries:
  - {name: upstream, position: 0.03, normal: [1, 0], bottom: 0.0, level: 0.25}
  - {name: downstream, position: 0.57, normal: [-1, 0], bottom: 0.0, level: 0.15}
probes:
  - {name: up, at: [0.25, 0.05]}
  - {name: down, at: [0.35, 0.05]}
gauges:
  - {name: upstream, x: 0.1, y: [0.05, 0.33]}
  - {name: downstream, x: 0.5, y: [0.05, 0.33]}
walls:
  left: {type: open}
  right: {type: open}
  bottom: {type: no_slip}
  top: {type: open}
time: {end: 2.0}
output: {interval: 0.1}
