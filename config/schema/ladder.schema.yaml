# JSON Schema of config/ladder.yaml, the error measure of the fidelity ladder.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: ladder
type: object
additionalProperties: false
required: [array_box_over_a, re_p, relax_times, wall]
properties:
  array_box_over_a:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 2, description: array period L / a (above 2 the spheres are apart)}
  re_p: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: particle Reynolds number U a / nu of the array flow}
  relax_times: {type: number, minimum: 4, description: run length in viscous box times L^2 / (4 pi^2 nu)}
  wall:
    type: object
    additionalProperties: false
    required: [box_over_a, wall_speed_over_a, viscous_times]
    description: >
      the second measure: a fixed sphere resting on the bottom wall in linear shear, drag and
      torque against O'Neill (1968) and Goldman, Cox & Brenner (1967) for unbounded shear
    properties:
      box_over_a: {type: number, minimum: 6, description: "cubic box side / a (periodic in x, y; top wall at z = box)"}
      wall_speed_over_a: {type: number, exclusiveMinimum: 0, maximum: 0.01,
                          description: "top-wall speed per radius in lattice units (gamma = this / box_over_a)"}
      viscous_times: {type: number, minimum: 1,
                      description: "run length in viscous times a^2 / nu from the linear profile (the disturbance grows on the sphere's scale)"}
  variants:
    type: array
    default: []
    items:
      type: object
      additionalProperties: false
      required: [a, ibm]
      properties:
        a: {type: number, minimum: 2, maximum: 16}
        ibm: {$ref: "scene.schema.yaml#/properties/particles/properties/ibm"}
