# JSON Schema of config/profiles.yaml, the fidelity ladder.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: profiles
type: object
additionalProperties: false
required: [profiles]
properties:
  profiles:
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [a, nu, L_over_a, W_over_a, H_over_a, run, average_from, samples]
      properties:
        description: {type: string}
        a: {type: number, minimum: 2, maximum: 16, description: sphere radius in lattice spacings}
        nu: {type: number, exclusiveMinimum: 0, description: kinematic viscosity, lattice units}
        L_over_a: {type: number, exclusiveMinimum: 0}
        W_over_a: {type: number, exclusiveMinimum: 0}
        H_over_a: {type: number, exclusiveMinimum: 0}
        run: {type: number, exclusiveMinimum: 0, description: run length in units of 1/gamma_nominal}
        average_from: {type: number, minimum: 0, description: start of the averages, units of 1/gamma_nominal}
        average_from_viscous:
          type: number
          minimum: 0
          default: 0
          description: >
            the averages start no earlier than this, in viscous times a^2/nu (the time the liquid's
            momentum needs to reach the bed does not scale with 1/gamma)
        window_viscous:
          type: number
          minimum: 0
          default: 0
          description: the averaging window lasts at least this, in viscous times a^2/nu
        samples: {type: integer, minimum: 2, description: time-series samples over the run}
        snapshots: {type: integer, minimum: 0, default: 0, description: fluid snapshots over the run}
        checkpoints: {type: integer, minimum: 0, default: 0, description: checkpoints over the run}
        keep_final_checkpoint:
          type: boolean
          default: false
          description: >
            keep each run's state at its end (its checkpoint file beside the dataset), so that a
            longer run of the same case extends it (the scene's checkpoint.keep_final)
        dtype: {$ref: "scene.schema.yaml#/properties/fluid/properties/dtype"}
        ibm: {$ref: "scene.schema.yaml#/properties/particles/properties/ibm"}
        mach_max: {$ref: "scene.schema.yaml#/properties/limits/properties/mach_max"}
        judged_as:
          type: string
          minLength: 1
          description: >
            the profile whose tolerances (config/tolerances.yaml) judge this one's numbers, where
            they are measured quantities that do not depend on the rung (the paper's spread
            between realizations plus our own standard errors); the known disagreements stay this
            profile's own
        lubrication_delta_min:
          type: number
          exclusiveMinimum: 0
          maximum: 16
          description: >
            the lubrication cutoff delta is at least this many lattice spacings (the case's delta,
            in radii, where that is larger): the paper's 0.2a is 1.2 spacings at a = 6, and on a
            coarser grid 0.2a falls below the gap the lattice resolves
            (the stability map's resolved_gap), leaving gaps in between with neither
