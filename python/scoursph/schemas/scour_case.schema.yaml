$schema: "https://json-schema.org/draft/2020-12/schema"
title: scoursph scour case
description: >
  The `scour:` section of a breakwater scour case config (config/scour/*.yaml): the caisson
  breakwater on a saturated sand mound, overtopped while a head difference drives seepage
  through the mound.  Its scene (scene.schema.yaml) is built from these keys by
  scoursph.scene.breakwater.scour_scene.  Every key has a default, so none is required; `unit`
  gives the unit of a number (UDUNITS; 1: dimensionless).  Checks between keys (the levels
  against the mound and the caisson, the jet's fall height, the start-up end, the sheet pile's
  depth, probe CH3 inside the mound) are made when the scene is built.
type: object
additionalProperties: false
required: []
properties:
  name:
    description: case name, the scene's name (output file names; not "." or "..")
    type: string
    pattern: "^(?!\\.\\.?$)[A-Za-z0-9_.-]+$"
    default: scour
  limits:
    description: >-
      the scene's limits (scene.schema.yaml: max_particles, the largest estimated particle
      count accepted; absent: the scene's default)
    type: object
    additionalProperties: false
    default: {}
    properties:
      max_particles: {type: integer, minimum: 1, unit: "1", description: "largest estimated particle count accepted"}
  spacing:
    description: particle spacing dx; the levels and the weirs sit on its lattice lines
    type: number
    unit: m
    exclusiveMinimum: 0
    default: 0.01
  lattice_jitter:
    description: >
      the water and soil particles moved from their lattice sites by up to amplitude dx, drawn
      from seed (particles.jitter of the scene): one member of an ensemble; amplitude 0, the default, none
    type: object
    additionalProperties: false
    required: [amplitude, seed]
    properties:
      amplitude: {type: number, minimum: 0, maximum: 0.25, description: "largest offset / dx [1]"}
      seed: {type: integer, minimum: 0, description: "seed of the offsets [1]"}
    default: {amplitude: 0.0, seed: 0}
  h_factor:
    description: smoothing length h / dx (particles.h_factor of the scene)
    type: number
    unit: "1"
    minimum: 1.0
    maximum: 2.0
    default: 1.2
  land_level:
    description: landside still-water level above the floor; must lie above the mound
    type: number
    unit: m
    exclusiveMinimum: 0
    default: 0.175
  head:
    description: head difference h; the seaside level is land_level + head, below the caisson top
    type: number
    unit: m
    minimum: 0
    default: 0.05
  overflow_flux:
    description: flux q of the overtopping jet per unit depth; 0 runs the same phases without the jet
    type: number
    unit: m2 s-1
    minimum: 0
    default: 0.015
  fall_height:
    description: >
      height of the jet's exit above the shoulder level; the jet leaves the caisson top, so it
      must match the caisson's height above the shoulder within 2 dx plus half the jet's depth
    type: number
    unit: m
    exclusiveMinimum: 0
    default: 0.135
  seepage_time:
    description: >
      phase 1, the seepage start-up before the overtopping starts; long enough with the raised
      start-up permeability for the issue's steadiness criterion (i_x, i_y change < 5 % over
      the last 0.2 s; tests/validation/test_scour_trends.py)
    type: number
    unit: s
    minimum: 0
    default: 0.5
  overflow_time:
    description: phase 2, the duration of the overtopping (time.end = seepage_time + overflow_time)
    type: number
    unit: s
    minimum: 0
    default: 2.0
  startup_factor:
    description: >
      phase 1 runs with the permeability k x startup_factor until startup_end
      (materials.soil.permeability.startup): the pore pressure settles factor times faster to the
      same steady head field; 1: no raised start-up
    type: number
    unit: "1"
    minimum: 1
    default: 5.0
  startup_end:
    description: >
      end of the raised start-up permeability; must not lie beyond seepage_time when given (the
      default is cut to a shorter seepage_time)
    type: number
    unit: s
    minimum: 0
    default: 0.25
  sea_length:
    description: >
      seaside water length before the mound's seaside toe (the default of breakwater.x_toe):
      default 0.15 m with reservoirs = particles (room for the feed and the weir), 0.06 m with
      reservoirs = open (the open boundary's band and at least 2 h of clear water before the toe)
    type: number
    unit: m
    exclusiveMinimum: 0
    default_by_reservoirs: {particles: 0.15, open: 0.06}
  land_length:
    description: >
      landside water length beyond the mound's landside toe: default 0.2 m with reservoirs =
      particles, 0.08 m with reservoirs = open (the band and at least 2 h of clear water)
    type: number
    unit: m
    exclusiveMinimum: 0
    default_by_reservoirs: {particles: 0.2, open: 0.08}
  reservoirs:
    description: >
      how the two levels are held: particles (the seaside reservoir fed by an emitter and
      spilling over a weir, the landside basin spilling over a weir) or open (an open boundary at
      each end of the domain, a hydrostatic buffer band holding the seaside and the landside level;
      no feed, no weirs)
    type: string
    enum: [particles, open]
    default: particles
  reservoir_feed:
    description: inflow feeding the seaside reservoir near its far end; the excess spills over the seaside weir (reservoirs = particles)
    type: number
    unit: m2 s-1
    exclusiveMinimum: 0
    default: 0.002
  sound_speed:
    description: numerical sound speed c0 of the water (about 10 x the jet's impact speed)
    type: number
    unit: m s-1
    exclusiveMinimum: 0
    default: 25.0
  soil_substeps:
    description: >
      soil substeps per water step (time.soil_substeps, multi-rate stepping): the soil's P-wave
      limit 0.25 h / c_p (c_p = 94 m/s at E = 10 MPa) is 1 / 3.8 of the water's 0.25 h / c0, so
      with 4 the water's binds
    type: integer
    unit: "1"
    minimum: 1
    maximum: 16
    default: 4
  soil:
    description: >
      the mound's saturated sand, materials.soil of the scene (scene.schema.yaml, which checks
      its keys): the keys given replace the default's keys one by one (a given permeability
      replaces the whole default permeability), the others keep the default
    type: object
    default:
      density: 2008.0
      porosity: 0.5
      permeability: {value: 0.1, unit: cm/s}
      friction_angle: 38.0
      cohesion: 0.0
      dilatancy_angle: 0.0
      young_modulus: 10000000.0
      poisson_ratio: 0.3
      artificial_viscosity: {alpha: 0.1, beta: 0.1}
  breakwater:
    description: >
      the geometry (1/200 scale; scoursph.scene.breakwater.Breakwater): a trapezoidal sand mound
      whose crest holds, from the seaside (small x) to the landside, a berm, the caisson and a
      shoulder; the floor is y = 0
    type: object
    additionalProperties: false
    required: []
    default: {}
    properties:
      mound_height:
        description: height of the mound
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.13
      slope:
        description: "horizontal run per unit rise of both mound slopes (1 : slope)"
        type: number
        unit: "1"
        exclusiveMinimum: 0
        default: 1.5
      berm:
        description: seaside berm width on the crest
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.05
      caisson_width:
        description: caisson width (rigid, impermeable, resting on the crest)
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.10
      caisson_height:
        description: caisson height above the crest
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.125
      shoulder:
        description: landside shoulder width on the crest, from the caisson to the shoulder edge
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.06
      x_toe:
        description: >
          x of the mound's seaside toe; default: sea_length rounded to the lattice lines k dx
          (0.15 m at the default spacing)
        type: number
        unit: m
        minimum: 0
      countermeasure:
        description: >
          none; widen_raise: a soil layer layer_thickness thick on the landside surface (shoulder
          raised, face at 1 : slope down to the floor); widen_raise_sheetpile: that layer and a
          rigid impermeable sheet pile below the caisson's landside edge
        type: string
        enum: [none, widen_raise, widen_raise_sheetpile]
        default: none
      layer_thickness:
        description: widen_raise, widen_raise_sheetpile - thickness of the soil layer
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.01
      layer_widen:
        description: how far the raised shoulder's top reaches beyond the old shoulder edge (the scour depends on it)
        type: number
        unit: m
        minimum: 0
        default: 0.0
      pile_thickness:
        description: widen_raise_sheetpile - sheet pile thickness, its landside face flush with the caisson's
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.012
      pile_depth:
        description: widen_raise_sheetpile - depth of the pile below the crest, at most mound_height; default half the mound height
        type: number
        unit: m
        exclusiveMinimum: 0
      probe_dx:
        description: probe CH1 lies this far seaward of CH2 (CH2 under the middle of the shoulder at mid-depth)
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.05
      probe_dy:
        description: probe CH3 lies this far above CH2; less than half the mound height
        type: number
        unit: m
        exclusiveMinimum: 0
        default: 0.03
