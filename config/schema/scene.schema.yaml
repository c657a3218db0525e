# JSON Schema (draft 2020-12, written as YAML) of a scene: the complete description of one
# simulation. Every key is validated before anything runs; `default` values are filled in.
# All quantities are in lattice units (grid spacing, time step and reference density = 1).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: scene
type: object
additionalProperties: false
required: [name, domain, fluid, run]
properties:
  name:
    type: string
    description: short identifier of the scene
  description:
    type: string
    default: ""
  domain:
    type: object
    additionalProperties: false
    required: [nx, ny, nz]
    description: lattice size in cells; x streamwise, y lateral (both periodic), z vertical
    properties:
      nx: {type: integer, minimum: 1, maximum: 4096, description: cells in x}
      ny: {type: integer, minimum: 1, maximum: 4096, description: cells in y}
      nz: {type: integer, minimum: 2, maximum: 4096, description: cells in z}
  boundaries:
    type: object
    additionalProperties: false
    default: {}
    properties:
      z:
        enum: [walls, periodic]
        default: walls
        description: "walls: halfway bounce-back at z = 0 and z = nz; periodic: no walls"
  walls:
    type: object
    additionalProperties: false
    default: {}
    description: tangential wall velocities (x, y); walls never move normal to themselves
    properties:
      bottom:
        type: object
        additionalProperties: false
        default: {}
        properties:
          velocity: {type: array, items: {type: number}, minItems: 2, maxItems: 2, default: [0.0, 0.0]}
      top:
        type: object
        additionalProperties: false
        default: {}
        properties:
          velocity: {type: array, items: {type: number}, minItems: 2, maxItems: 2, default: [0.0, 0.0]}
  fluid:
    type: object
    additionalProperties: false
    required: [nu]
    properties:
      nu:
        type: number
        exclusiveMinimum: 0
        description: kinematic viscosity; tau = 3 nu + 1/2 must exceed limits.tau_min
      collision:
        enum: [trt, bgk]
        default: trt
      magic:
        type: number
        exclusiveMinimum: 0
        default: 0.1875
        description: TRT magic parameter Lambda (3/16 puts halfway bounce-back walls exactly half-way)
      dtype:
        enum: [float64, float32]
        default: float64
  body_force:
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
    default: [0.0, 0.0, 0.0]
    description: uniform body-force density (fx, fy, fz)
  initial:
    type: object
    additionalProperties: false
    default: {}
    properties:
      kind:
        enum: [rest, taylor_green, random]
        default: rest
        description: "rest: rho = 1, u = 0; taylor_green: the 2-D vortex in the x-z plane; random: density noise (for conservation tests)"
      amplitude:
        type: number
        minimum: 0
        default: 0.0
        description: velocity amplitude (taylor_green) or relative density noise (random)
      seed: {type: integer, minimum: 0, default: 0}
  run:
    type: object
    additionalProperties: false
    required: [steps]
    properties:
      steps: {type: integer, minimum: 0, maximum: 1000000000, description: time steps to run}
  output:
    type: object
    additionalProperties: false
    default: {}
    properties:
      interval:
        type: integer
        minimum: 1
        default: 100
        description: steps between samples of the time series (profiles, mass, energy)
      fields:
        type: boolean
        default: false
        description: also store the final density and velocity fields
  limits:
    type: object
    additionalProperties: false
    default: {}
    properties:
      mach_max:
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        default: 0.3
        description: largest Mach number a scene may be expected to reach (refused above)
      mach_abort:
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        default: 0.5
        description: a run stops as unstable once any cell exceeds this Mach number
      tau_min:
        type: number
        exclusiveMinimum: 0.5
        default: 0.505
        description: smallest relaxation time accepted (tau -> 1/2 is unstable)
      check_interval:
        type: integer
        minimum: 1
        default: 100
        description: steps between stability checks
