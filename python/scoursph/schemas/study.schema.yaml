$schema: "https://json-schema.org/draft/2020-12/schema"
title: scoursph study
description: >
  A parameter study of the Snakemake workflow (Snakefile): the base scene, the axes it varies
  and how cases are drawn from them, what is measured per case, and the benchmark grids.
  Threads are not part of a study (each rule declares them). SI units throughout.
type: object
additionalProperties: false
required: [study, measure]
$defs:
  spacings:
    description: particle spacing Δd [m], > 0
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, maximum: 1}
  positive_list:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
  axis_values:
    description: one value of each axis (a case)
    type: object
    additionalProperties: false
    minProperties: 1
    properties:
      spacing: {type: number, exclusiveMinimum: 0, maximum: 1, description: "particle spacing Δd [m]"}
      av_alpha: {type: number, minimum: 0, maximum: 10, description: "artificial viscosity α of the water [1]"}
      sound_speed_factor: {type: number, minimum: 1, maximum: 1000, description: "c0 / v_max [1]"}
      cfl: {type: number, exclusiveMinimum: 0, maximum: 4, description: "CFL factor [1]"}
      xsph: {type: number, minimum: 0, maximum: 1, description: "XSPH ε [1]"}
      head_difference: {type: number, minimum: 0, maximum: 1, description: "head difference h, seaside - landside level [m]"}
      countermeasure: {enum: [none, widen_raise, widen_raise_sheetpile], description: "landside countermeasure [-]"}
      permeability: {type: number, exclusiveMinimum: 0, maximum: 1, description: "soil permeability k [m s-1]"}
  measure_dam_break_front:
    description: measure keys of quantity dam_break_front
    type: object
    additionalProperties: false
    properties:
      quantity: {const: dam_break_front}
      reference:
        type: string
        minLength: 1
        default: martin_moyce_1952_front.csv
        description: >
          reference data, CSV with columns T, Z: the name of a file the package carries
          (scoursph.reference.names(), e.g. martin_moyce_1952_front.csv) or a path relative to
          the project root
      error_window:
        description: range [T_min, T_max] of the reference points compared [1]
        type: array
        items: {type: number, minimum: 0}
        minItems: 2
        maxItems: 2
        default: [0.4, 2.5]
      t_bar:
        type: number
        minimum: 0
        maximum: 0.5
        default: 0.05
        description: horizontal error bar of the digitised reference in T [1]
  measure_scour:
    description: measure keys of quantity scour
    type: object
    additionalProperties: false
    properties:
      quantity: {const: scour}
      bed_neighbours:
        type: integer
        minimum: 0
        maximum: 8
        default: 3
        description: >
          a soil particle counts as bed (soil surface) when at least this many other soil
          particles lie within 1.5 dx of it [1] (surface particle_top)
      surface:
        enum: [volume_fraction, particle_top]
        default: volume_fraction
        description: >
          the soil surface SD and SW are read from: volume_fraction, the 0.5 level of the kernel
          soil volume fraction (continuous, below one particle), or particle_top, the top of the
          highest bed particle per column (steps of dx); the other surface's SD, SW, SD_max,
          SW_max are given too (SD_<other>, ...)
properties:
  study:
    type: object
    additionalProperties: false
    required: [name, scene, design]
    properties:
      name: {type: string, pattern: "^(?!\\.\\.?$)[A-Za-z0-9_.-]+$", description: "study name (report title, study.nc attribute)"}
      scene:
        type: string
        description: base scene config (YAML, python/scoursph/schemas/scene.schema.yaml), relative to the project root
      set:
        type: object
        default: {}
        description: scene keys set in every case, dotted path -> value (e.g. time.end, output.interval [s])
      design:
        enum: [full_factorial, one_at_a_time, cases]
        description: >
          full_factorial: every combination of the axis values; one_at_a_time: base, then each axis
          varied alone around it; cases: the named cases of `cases`
      axes:
        type: object
        additionalProperties: false
        default: {}
        description: the values each axis takes (for full_factorial and one_at_a_time)
        properties:
          spacing: {$ref: "#/$defs/spacings"}
          av_alpha:
            description: Monaghan artificial viscosity α of the water [1], in [0, 10]
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 10}
          sound_speed_factor:
            description: numerical sound speed c0 / expected maximum speed [1], in [1, 1000]
            type: array
            minItems: 1
            items: {type: number, minimum: 1, maximum: 1000}
          cfl:
            description: multiplier of the CFL time-step limits [1], in (0, 4]
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 4}
          xsph:
            description: XSPH ε [1], in [0, 1]
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 1}
          head_difference:
            description: head difference h between seaside and landside water levels [m], in [0, 1] (scour scene)
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 1}
          countermeasure:
            description: landside countermeasure [-] (scour scene)
            type: array
            minItems: 1
            items: {enum: [none, widen_raise, widen_raise_sheetpile]}
          permeability:
            description: soil permeability k [m s-1], in (0, 1] (scour scene)
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 1}
      base:
        $ref: "#/$defs/axis_values"
        description: the base case of a one_at_a_time design
      cases:
        type: object
        description: named cases (design cases), name -> axis values
        propertyNames: {type: string, pattern: "^(?!\\.\\.?$)[A-Za-z0-9_.+-]+$", description: "a case name: letters, digits and _ . + - (its directory results/cases/<name>), not . or .."}
        additionalProperties: {$ref: "#/$defs/axis_values"}
      compare:
        type: array
        default: []
        description: >
          pairs [b, a] of case names: the report gives b - a of each scalar measure with its 95 %
          interval (Welch, over the members) and the verdict higher, lower or not resolved
        items:
          type: array
          minItems: 2
          maxItems: 2
          items: {type: string}
      members:
        type: integer
        minimum: 1
        maximum: 100
        default: 1
        description: >
          realizations of every case (an ensemble), each an ordinary run <case>_m<k>, k = 0..N-1,
          differing as member_perturbation says; 1: the case's nominal run alone, unperturbed
      member_perturbation:
        type: object
        additionalProperties: false
        default: {}
        description: what differs between the members of a case (members > 1)
        properties:
          startup_jitter:
            type: number
            minimum: 0
            maximum: 0.5
            default: 0.02
            description: >
              the seepage start-up (scour.seepage_time) of the members evenly spread over its
              nominal value +- this [s]; scour scenes only (0 for other scenes)
          lattice_jitter:
            type: number
            minimum: 0
            maximum: 0.25
            default: 0.1
            description: water and soil particles moved from their lattice sites by up to this x dx [1] (particles.jitter)
          seed:
            type: integer
            minimum: 0
            default: 0
            description: member k's particles.jitter seed is seed + k [1]
  simulate:
    type: object
    additionalProperties: false
    default: {}
    properties:
      checkpoint_every:
        type: integer
        minimum: 1
        default: 2000
        description: write a restart checkpoint every N time steps [1]; a rerun resumes from it
  measure:
    description: >
      what each case is reduced to, and the keys that quantity takes (one branch per quantity
      below: a key of another quantity is an error). The branches are if/then on `quantity`
      rather than a oneOf, so that the workflow's default-filling validator fills in the
      defaults of the chosen quantity only.
    type: object
    required: [quantity]
    properties:
      quantity:
        enum: [dam_break_front, scour]
        description: >
          dam_break_front: surge front Z = z/a against T = t sqrt(g/a) and its relative error
          against a reference (by default Martin & Moyce 1952). scour: a breakwater scour case's
          scour depth SD and width SW, soil surface profile, probe pressures and hydraulic
          gradients i_x, i_y over time, and their maxima over the overtopping
          (scoursph.measure.scour.scour_dataset)
    allOf:
      - if: {required: [quantity], properties: {quantity: {const: dam_break_front}}}
        then: {$ref: "#/$defs/measure_dam_break_front"}
      - if: {required: [quantity], properties: {quantity: {const: scour}}}
        then: {$ref: "#/$defs/measure_scour"}
  plot:
    type: object
    additionalProperties: false
    default: {}
    description: figures of the study
    properties:
      snapshot_times:
        type: array
        items: {type: number, minimum: 0}
        minItems: 1
        maxItems: 6
        default: [0.5, 1.0, 2.0]
        description: >
          scour: times after the start of overtopping [s] of each case's snapshots (maximum shear
          strain, water velocity and seepage-force vectors); the nearest frame is drawn
  bench:
    type: object
    additionalProperties: false
    default: {}
    description: grids of the benchmark targets bench_speed, bench_accuracy, bench_stability
    properties:
      speed:
        type: object
        additionalProperties: false
        default: {}
        properties:
          steps: {type: integer, minimum: 10, default: 300, description: "time steps timed per run [1]"}
          threads:
            type: array
            items: {type: integer, minimum: 1, maximum: 256}
            minItems: 1
            default: [1, 2]
            description: OpenMP thread counts [1]
          water_spacings:
            $ref: "#/$defs/spacings"
            default: [0.02, 0.01, 0.005]
            description: dam-break (config/dam_break.yaml) spacings [m], one size each
          soil_spacings:
            $ref: "#/$defs/spacings"
            default: [0.005, 0.0035, 0.0025]
            description: granular-collapse (config/validation/granular_collapse.yaml) spacings [m]
          coupled_spacings:
            $ref: "#/$defs/spacings"
            default: [0.02, 0.01, 0.005]
            description: coupled water-soil permeameter (config/validation/seepage_darcy.yaml) spacings [m]
      accuracy:
        type: object
        additionalProperties: false
        default: {}
        properties:
          dam_break: {$ref: "#/$defs/spacings", default: [0.04, 0.02, 0.01], description: "dam-break spacings [m]"}
          couette: {$ref: "#/$defs/spacings", default: [0.0001, 0.00005, 0.000025], description: "Couette spacings [m] (gap 1 mm)"}
          cavity: {$ref: "#/$defs/spacings", default: [0.05, 0.03333333333, 0.025], description: "cavity spacings [m] (unit square)"}
          darcy:
            $ref: "#/$defs/spacings"
            default: [0.02, 0.01, 0.005]
            description: >
              Darcy permeameter spacings [m] (config/validation/seepage_darcy.yaml, arms 0.05 m
              wide: 0.02 m leaves 2-3 particles across, the coarsest that runs)
          bearing:
            $ref: "#/$defs/spacings"
            default: [0.01, 0.005, 0.0025]
            items: {maximum: 0.01}
            description: >
              bearing-capacity spacings [m] (config/validation/bearing_capacity_cohesive.yaml,
              footing B = 0.07 m), each in (0, 0.01] and putting the footing's edges on lattice
              lines: the half domain where B/2 = 0.035 m is a whole number of spacings (0.005,
              0.0025), else the full one (0.01, 0.01/3); the scene check refuses any other
              spacing (e.g. 0.007: "bodies[0].lo ... is not on a lattice line") when the case runs
      stability:
        type: object
        additionalProperties: false
        default: {}
        properties:
          cfl:
            $ref: "#/$defs/positive_list"
            default: [0.5, 1.0, 1.5, 2.0, 3.0, 4.0]
            description: CFL factors [1], each <= 4
          sound_speed_factor:
            description: water c0 / v_max [1], each >= 1
            type: array
            items: {type: number, minimum: 1}
            minItems: 1
            default: [3.0, 5.0, 10.0, 20.0]
          av_alpha:
            description: artificial viscosity α [1] (water and soil), each >= 0
            type: array
            items: {type: number, minimum: 0}
            minItems: 1
            default: [0.0, 0.02, 0.1]
          soil_as_eps:
            description: soil artificial stress ε [1], in [0, 1]
            type: array
            items: {type: number, minimum: 0, maximum: 1}
            minItems: 1
            default: [0.0, 0.3]
          water_spacing: {type: number, exclusiveMinimum: 0, default: 0.03, description: "dam-break spacing [m]"}
          water_end: {type: number, exclusiveMinimum: 0, default: 0.5, description: "dam-break end time [s]"}
          soil_spacing: {type: number, exclusiveMinimum: 0, default: 0.005, description: "granular-collapse spacing [m]"}
          soil_end: {type: number, exclusiveMinimum: 0, default: 0.3, description: "granular-collapse end time [s]"}
