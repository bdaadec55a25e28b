$schema: "https://json-schema.org/draft/2020-12/schema"
title: scoursph scene
description: >
  A 2D SPH scene: domain, particle spacing, materials, geometry blocks filled with a material,
  the boundary of each domain side, gravity, time stepping and output. SI units throughout.
type: object
additionalProperties: false
required: [name, domain, particles, materials, blocks, walls, time]
$defs:
  vec2:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
  wall:
    type: object
    additionalProperties: false
    required: [type]
    properties:
      type:
        description: >
          no_slip: dummy particles (Morris 1997, Bui et al. 2008); free_slip: symmetric mirror ghosts;
          repulsive: Monaghan (1994) repulsive particles; periodic: periodic images (both sides of
          the axis); open: nothing (fluid crossing the side stops the run).
        enum: [no_slip, free_slip, repulsive, periodic, open]
      velocity:
        description: wall velocity (moving lid, Couette plate) [m s-1]; particles stay in place
        $ref: "#/$defs/vec2"
properties:
  name:
    description: run name, used for output file names (not "." or "..", which name directories)
    type: string
    pattern: "^(?!\\.\\.?$)[A-Za-z0-9_.-]+$"
  metadata:
    description: >-
      free-form information about the scene (e.g. the breakwater geometry a scour case was built
      from), carried into the output's config attribute for the analysis; the engine does not read it
    type: object
  dimension:
    description: spatial dimension (only 2 is implemented)
    const: 2
  domain:
    description: box the fluid must stay inside [m]; walls are built outside it
    type: object
    additionalProperties: false
    required: [lo, hi]
    properties:
      lo: {$ref: "#/$defs/vec2", description: "lower corner [m]"}
      hi: {$ref: "#/$defs/vec2", description: "upper corner [m]"}
  particles:
    type: object
    additionalProperties: false
    required: [spacing]
    properties:
      spacing: {type: number, exclusiveMinimum: 0, description: "initial particle spacing dx [m]"}
      h_factor: {type: number, minimum: 1.0, maximum: 2.0, default: 1.2, description: "smoothing length h / dx [1]"}
      reorder_every: {type: integer, minimum: 1, default: 10, description: "sort particles by cell every N steps"}
      jitter:
        description: >
          a random offset of every water and soil particle from its lattice site (walls stay), each
          coordinate uniform in [-amplitude dx, amplitude dx], drawn from seed: one realization of
          an ensemble (study.member_perturbation)
        type: object
        additionalProperties: false
        required: [amplitude, seed]
        properties:
          amplitude: {type: number, minimum: 0, maximum: 0.25, description: "largest offset / dx [1]"}
          seed: {type: integer, minimum: 0, description: "seed of the offsets' generator (numpy PCG64) [1]"}
  density:
    description: continuity (free-surface flows) or Shepard-normalised summation (confined flows)
    enum: [continuity, summation]
    default: continuity
  gravity:
    $ref: "#/$defs/vec2"
    description: body acceleration [m s-2]
    default: [0.0, -9.81]
  body_force:
    $ref: "#/$defs/vec2"
    description: extra body acceleration added to gravity, e.g. a pressure-gradient drive [m s-2]
  materials:
    description: material of each phase; water is needed by water blocks, soil by soil blocks
    type: object
    additionalProperties: false
    properties:
      water:
        type: object
        additionalProperties: false
        required: [density]
        properties:
          density: {type: number, exclusiveMinimum: 0, description: "reference density rho0 [kg m-3]"}
          sound_speed: {type: number, exclusiveMinimum: 0, description: "numerical sound speed c0 [m s-1]"}
          sound_speed_factor:
            type: number
            minimum: 1
            default: 10
            description: c0 / expected maximum speed when sound_speed is not given [1]
          expected_max_speed:
            type: number
            exclusiveMinimum: 0
            description: expected maximum flow speed [m s-1]; default sqrt(2 g H) of the tallest water block
          gamma: {type: number, minimum: 1, default: 7, description: "Tait exponent [1]"}
          background_pressure: {type: number, minimum: 0, default: 0, description: "background pressure [Pa]"}
          viscosity: {type: number, minimum: 0, default: 0, description: "kinematic viscosity nu [m2 s-1]"}
          artificial_viscosity:
            type: object
            additionalProperties: false
            properties:
              alpha: {type: number, minimum: 0, default: 0.1, description: "Monaghan alpha [1]"}
              beta: {type: number, minimum: 0, default: 0.0, description: "Monaghan beta [1]"}
          xsph: {type: number, minimum: 0, maximum: 1, default: 0, description: "XSPH epsilon [1]"}
          body_force:
            $ref: "#/$defs/vec2"
            description: >
              extra acceleration of the water only [m s-2], in scenes with soil and water (a
              pressure-gradient-like drive of seepage, e.g. through a periodic box)
      soil:
        description: >
          elastic-perfectly plastic Drucker-Prager soil (Bui et al. 2008), plane strain.  With water
          in the scene the two interact by seepage drag and pore pressure (core/coupling_seepage.c),
          which needs porosity and permeability; density is then the saturated density rho_sat
        type: object
        additionalProperties: false
        required: [density, young_modulus, poisson_ratio, friction_angle, cohesion]
        properties:
          density: {type: number, exclusiveMinimum: 0, description: "soil density rho_s [kg m-3]; with water in the scene the saturated density rho_sat (the skeleton particles carry rho_sat - n rho_w, the pore water n rho_w)"}
          porosity: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "porosity n [1], in (0, 1); needed with water in the scene"}
          permeability:
            description: >
              hydraulic conductivity k of Darcy's law q = k i (needed with water in the scene); the
              engine works in m/s (its parameter seepage_k in the output attributes)
            type: object
            additionalProperties: false
            required: [value, unit]
            properties:
              value: {type: number, exclusiveMinimum: 0, description: "k in the given unit"}
              unit: {enum: ["m/s", "cm/s"], description: "unit of value"}
              startup:
                description: >
                  a faster seepage start-up: k x factor until the time end [s], then k.  A uniform
                  k's steady head field does not depend on k and the pore pressure settles in a
                  time that goes as 1/k, so the start-up to a steady seepage is factor times
                  shorter; what happens before end is not Darcy flow at k (engine parameters
                  seepage_k_startup_factor, seepage_k_startup_end)
                type: object
                additionalProperties: false
                required: [factor, end]
                properties:
                  factor: {type: number, minimum: 1, description: "multiplier of k before end [1], >= 1"}
                  end: {type: number, minimum: 0, description: "time at which k returns to value [s]"}
          young_modulus: {type: number, exclusiveMinimum: 0, description: "Young's modulus E [Pa]"}
          poisson_ratio: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5, description: "Poisson's ratio nu [1], in (0, 0.5)"}
          friction_angle: {type: number, minimum: 0, exclusiveMaximum: 90, description: "friction angle phi [deg], in [0, 90)"}
          cohesion: {type: number, minimum: 0, description: "cohesion c [Pa]"}
          dilatancy_angle: {type: number, minimum: 0, exclusiveMaximum: 90, default: 0, description: "dilatancy angle psi [deg], 0 <= psi <= phi"}
          k0:
            type: number
            exclusiveMinimum: 0
            description: "earth pressure coefficient at rest K0 [1] of the geostatic initial stress; default 1 - sin(phi)"
          artificial_viscosity:
            description: Monaghan (1992) artificial viscosity with the P-wave speed sqrt((K + 4G/3)/rho_s)
            type: object
            additionalProperties: false
            default: {alpha: 0.1, beta: 0.0}
            properties:
              alpha: {type: number, minimum: 0, default: 0.1, description: "Monaghan alpha [1]"}
              beta: {type: number, minimum: 0, default: 0.0, description: "Monaghan beta [1]"}
              length:
                type: number
                exclusiveMinimum: 0
                description: >
                  length l [m] in place of the smoothing length h in the viscosity's phi = l v.x / (r^2 + eta^2):
                  a viscosity ~ alpha c_p l that does not shrink when the spacing is refined (a
                  regularisation with a length of the material's own); absent: h
          artificial_stress:
            description: Monaghan (2000), Gray et al. (2001) artificial stress against the tensile instability
            type: object
            additionalProperties: false
            default: {epsilon: 0.0, n: 2.55}
            properties:
              epsilon: {type: number, minimum: 0, maximum: 1, default: 0.0, description: "epsilon [1]; 0 disables the term"}
              n: {type: number, exclusiveMinimum: 0, default: 2.55, description: "exponent n of f_ij = W(r)/W(dx) [1]"}
  blocks:
    description: geometry filled with particles on the lattice of spacing dx; blocks must not overlap
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, material, shape]
      properties:
        name: {type: string, description: "block name (used in error messages)"}
        material:
          enum: [water, wall, soil, screen]
          description: >
            phase filling the block (wall = no-slip dummy particles; screen = a permeable mesh: a no-slip
            wall for soil that water flows through, in scenes with soil and water)
        shape: {enum: [rectangle, polygon]}
        lo: {$ref: "#/$defs/vec2", description: "rectangle lower corner [m]"}
        hi: {$ref: "#/$defs/vec2", description: "rectangle upper corner [m]"}
        vertices:
          description: polygon vertices in order [m]
          type: array
          minItems: 3
          items: {$ref: "#/$defs/vec2"}
        velocity: {$ref: "#/$defs/vec2", description: "initial velocity [m s-1]"}
        hydrostatic:
          type: boolean
          default: true
          description: start water at hydrostatic density below the block's top, or water_level (with gravity)
        saturated:
          type: boolean
          default: false
          description: >
            soil and screen blocks: fill the block also with water particles at the same lattice
            points (the pore water), hydrostatic below water_level
        water_level:
          description: >
            water and saturated blocks: elevation of the free surface the hydrostatic start
            pressure refers to [m], or [at the block's top, at its bottom] for a head varying
            linearly with height (steady seepage through the block); default: the block's top
            (water), or the highest top of the water blocks above the same x range, else the
            block's top (saturated)
          oneOf:
            - {type: number}
            - {$ref: "#/$defs/vec2"}
        geostatic:
          type: boolean
          default: false
          description: >
            soil only: start at the geostatic stress s_yy = -rho_s g (H - y), s_xx = s_zz = K0 s_yy
            below the block's top H (needs gravity)
        initial_stress:
          description: "soil only: uniform initial stress [s_xx, s_yy, s_zz, s_xy] [Pa], tension positive (not with geostatic)"
          type: array
          items: {type: number}
          minItems: 4
          maxItems: 4
  bodies:
    description: >
      rigid bodies moved at a prescribed velocity (e.g. a strip footing pushed into soil), filled
      with no-slip dummy wall particles on the lattice of spacing dx (the soil sees them like the
      soil walls: the stress of the soil particle they interact with, velocity extrapolated with
      beta).  The contact force of the soil on each body and its mean contact pressure
      force_y / width are recorded every output step (/bodies/<name> in the HDF5 output).
      Bodies act on soil only, must not overlap any block, and their edges must lie on the
      lattice lines domain.lo + k dx
    type: array
    items:
      type: object
      additionalProperties: false
      required: [name, shape, lo, hi]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]{0,62}$", description: "body name (its output group)"}
        shape: {enum: [rectangle], description: "body shape (rectangles only)"}
        lo: {$ref: "#/$defs/vec2", description: "rectangle lower corner [m]"}
        hi: {$ref: "#/$defs/vec2", description: "rectangle upper corner [m]"}
        velocity:
          $ref: "#/$defs/vec2"
          default: [0.0, 0.0]
          description: prescribed velocity [m s-1]; the body moves rigidly at it whatever the force
  probes:
    description: >
      named points (e.g. CH1...CH4) where every output frame records the SPH-interpolated water
      pressure, the soil stress and the porosity into /probes of the output (run.probes() reads
      them as a time x probe dataset)
    type: array
    items:
      type: object
      additionalProperties: false
      required: [name, at]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_.-]+$", description: "probe name"}
        at: {$ref: "#/$defs/vec2", description: "position [m]"}
  gauges:
    description: >
      named water-level gauges (e.g. the reservoir and the outflow basin): vertical lines on
      which every output frame records the free-surface elevation of the water, from its SPH
      colour function, into /gauges/level of the output (run.gauges() reads them as a time x
      gauge dataset; two gauges give the head difference).  The line must start in the water,
      at least 2h above a floor and 2h from side walls, and end above the surface
    type: array
    items:
      type: object
      additionalProperties: false
      required: [name, x, y]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_.-]+$", description: "gauge name"}
        x: {type: number, description: "x position of the line [m]"}
        y:
          $ref: "#/$defs/vec2"
          description: "bottom and top of the line [m], bottom below the water surface, top above it"
  emitters:
    description: >
      water inflows: particles created at a fixed rate and velocity.  Each emitter is an inlet
      segment centred at `position`, normal to `velocity`, holding n = round(flux / (|v| dx))
      lattice sites (at least 1); a layer of n fluid particles enters every time the water has
      travelled dx, so the delivered volume flux per unit depth is q = n dx |v| (the run reports
      it; it differs from `flux` by the rounding of n).  Water scenes only
    type: array
    items:
      type: object
      additionalProperties: false
      required: [name, position, velocity, flux]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]{0,62}$", description: "emitter name"}
        position: {$ref: "#/$defs/vec2", description: "centre of the inlet segment [m]"}
        velocity: {$ref: "#/$defs/vec2", description: "inflow velocity [m s-1], non-zero"}
        flux: {type: number, exclusiveMinimum: 0, description: "volume flux per unit depth q [m2 s-1]"}
        start: {type: number, minimum: 0, default: 0.0, description: "time the inflow starts [s]"}
  outflows:
    description: >
      boxes that remove the water particles entering them (a free outflow, emitter.c); a free
      surface that rises into one stays near its bottom (a constant-level overflow weir).  Place
      them inside the domain, at least a few dx deep, so particles are caught before they leave it
    type: array
    items:
      type: object
      additionalProperties: false
      required: [name, lo, hi]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]{0,62}$", description: "outflow name"}
        lo: {$ref: "#/$defs/vec2", description: "box lower corner [m]"}
        hi: {$ref: "#/$defs/vec2", description: "box upper corner [m]"}
        start: {type: number, minimum: 0, default: 0.0, description: "time from which the box removes particles [s]"}
  open_boundaries:
    description: >
      open boundaries that hold a water level (open_boundary.c): a hydrostatic buffer band behind
      the vertical interface x = position, on the side away from `normal`, whose particles take
      the density of the water's Tait equation of state at the level and the band's velocity.
      Water that enters the band becomes buffer, buffer that leaves it into the domain becomes
      water, the band refills below the level and empties above it and beyond its outer edge; the
      mass in and out is counted.  The band is filled to the level where the blocks leave it
      empty.  At most one band facing +x and one facing -x, the domain between them
    type: array
    maxItems: 2
    items:
      type: object
      additionalProperties: false
      required: [name, position, normal, bottom, level]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]{0,62}$", description: "open boundary name"}
        position: {type: number, description: "x of the interface between the band and the domain [m], on a lattice line domain.lo[0] + i dx"}
        normal:
          description: "unit normal of the interface into the domain [1]: [1, 0] (band at the left) or [-1, 0]"
          enum: [[1, 0], [-1, 0], [1.0, 0.0], [-1.0, 0.0]]
        thickness: {type: number, minimum: 1, maximum: 10, default: 1, description: "band thickness in kernel supports 2h [1], rounded up to whole spacings"}
        bottom: {type: number, description: "y of the floor under the band [m], on a lattice line domain.lo[1] + j dx"}
        level:
          description: "level z_s [m]: a number, or a table {t: [s], z: [m]} linear in t and constant beyond its ends"
          anyOf:
            - {type: number}
            - type: object
              additionalProperties: false
              required: [t, z]
              properties:
                t: {type: array, minItems: 1, maxItems: 256, items: {type: number, minimum: 0}, description: "times [s], increasing"}
                z: {type: array, minItems: 1, maxItems: 256, items: {type: number}, description: "levels [m]"}
        velocity:
          enum: [zero, extrapolated, outflow]
          default: extrapolated
          description: >
            velocity of the buffer: zero (a pressure boundary that holds a level no water passes)
            or extrapolated (the mean normal velocity of the water within one smoothing length h in
            front of the interface, per row of height dx, so water passes both ways) or outflow
            (that velocity averaged over the depth where it points out of the domain, zero where
            it points in: a tail-water outlet) [-]
  walls:
    type: object
    additionalProperties: false
    required: [left, right, bottom, top]
    properties:
      left: {$ref: "#/$defs/wall"}
      right: {$ref: "#/$defs/wall"}
      bottom: {$ref: "#/$defs/wall"}
      top: {$ref: "#/$defs/wall"}
  no_slip_walls:
    description: settings of the no-slip dummy-particle walls (Morris et al. 1997; Bui et al. 2008)
    type: object
    additionalProperties: false
    properties:
      beta_max:
        type: number
        minimum: 1
        default: 1.5
        description: >
          cap of the velocity extrapolation factor beta = 1 + d_B/d_A [1]. 1.5 as in Morris 1997 and
          Bui 2008 guards against fluid very near the wall but lets the flow slip by about 0.3 dx;
          a large cap (e.g. 100) gives the consistent linear extrapolation
  repulsive:
    description: Monaghan (1994) repulsive wall force D [(r0/r)^n1 - (r0/r)^n2] / r
    type: object
    additionalProperties: false
    properties:
      strength: {type: number, exclusiveMinimum: 0, description: "D [m2 s-2]; default 0.025 c0^2"}
      r0: {type: number, exclusiveMinimum: 0, description: "cut-off [m]; default dx"}
      exponents:
        type: array
        items: {type: integer, minimum: 1}
        minItems: 2
        maxItems: 2
        default: [12, 6]
  kinematics:
    description: >
      kinematic driver of the soil: every soil particle gets the velocity (simple_shear_rate y, 0)
      at every step (its momentum is not integrated), so the soil is sheared at a prescribed rate
      and only its stress evolves (elastic and plastic simple-shear tests)
    type: object
    additionalProperties: false
    required: [simple_shear_rate]
    properties:
      simple_shear_rate: {type: number, description: "shear rate gamma_dot = dvx/dy [s-1]"}
  time:
    type: object
    additionalProperties: false
    required: [end]
    properties:
      end: {type: number, exclusiveMinimum: 0, description: "end time [s]"}
      cfl: {type: number, exclusiveMinimum: 0, maximum: 4, default: 1.0, description: "multiplier on the CFL limits [1]"}
      dt: {type: number, exclusiveMinimum: 0, description: "fixed time step [s]; checked against the stability limit"}
      soil_substeps:
        type: integer
        minimum: 1
        maximum: 16
        default: 1
        description: >-
          multi-rate stepping of a scene with water and soil (seepage): the water and the coupling
          step at the water's limits, the soil's own forces and stress at this many substeps inside
          each step, so the soil's elastic-wave limit binds the substep only (r-RESPA); 1 steps
          everything together
  output:
    type: object
    additionalProperties: false
    properties:
      interval: {type: number, exclusiveMinimum: 0, description: "time between frames [s]"}
      fields:
        description: particle fields written per frame (x, y, type, id always)
        type: array
        items: {enum: [x, y, vx, vy, rho, p, type, id, sxx, syy, szz, sxy, gamma_max, porosity]}
      probe_average:
        type: boolean
        default: false
        description: >-
          the probes record, per frame, the time mean over the steps since the previous frame
          (every step adds its values weighted by dt; a boxcar filter of the interval's width)
          instead of the values at the frame time; needs probes
  stop:
    type: object
    additionalProperties: false
    properties:
      max_density_error: {type: number, exclusiveMinimum: 0, default: 0.1, description: "stop when max |rho/rho0 - 1| exceeds this [1]"}
      max_energy_gain:
        type: number
        minimum: 0
        default: 0.05
        description: >-
          closed scenes (no emitters, outflows, bodies, moving walls, body force or kinematics, whose
          mechanical energy can only fall): stop when E_k + E_p grows above its start by this fraction
          of the start's E_k + E_p above the domain floor (0: off; not applied to open scenes) [1]
  limits:
    description: >-
      bounds on the size of a run, checked from the config before any particle is made (the
      particle count estimated from the blocks, bodies and walls at the spacing)
    type: object
    additionalProperties: false
    properties:
      max_particles:
        type: integer
        minimum: 1
        default: 4000000
        description: largest estimated particle count accepted [1]
