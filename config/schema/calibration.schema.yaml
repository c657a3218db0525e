# JSON Schema of config/calibration.yaml: the hydrodynamic-radius calibration table
# (solver/calibration/table.py), one entry per (kernel, dtype, nu, forcing, a_g) measured.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: calibration
type: object
additionalProperties: false
required: [entries]
properties:
  entries:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [kernel, dtype, nu, a_g, a, L, iterations, spacing, steps, residual_over_U, command]
      properties:
        kernel: {enum: [roma3, peskin4]}
        dtype: {enum: [float32, float64]}
        nu: {type: number, exclusiveMinimum: 0}
        a_g: {type: number, exclusiveMinimum: 0, description: the input radius of the surface points}
        a: {type: number, exclusiveMinimum: 0, description: the hydrodynamic radius it gives (measured)}
        L: {type: integer, minimum: 1, description: the periodic box side of the measurement (lattice spacings)}
        iterations: {type: integer, minimum: 1}
        spacing: {type: number, exclusiveMinimum: 0}
        scaling: {enum: [none, row_sum]}
        fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
        steps: {type: integer, minimum: 1}
        residual_over_U: {type: number, minimum: 0}
        command: {type: string, description: the command that measured it}
