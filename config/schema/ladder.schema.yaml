# JSON Schema of config/ladder.yaml, the error measure of the fidelity ladder.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: ladder
type: object
additionalProperties: false
required: [array_box_over_a, re_p, relax_times]
properties:
  array_box_over_a:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 2, description: array period L / a (above 2 the spheres are apart)}
  re_p: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: particle Reynolds number U a / nu of the array flow}
  relax_times: {type: number, minimum: 4, description: run length in viscous box times L^2 / (4 pi^2 nu)}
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
