# JSON Schema of config/cases.yaml (solver/cases.py validates it before building any scene).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: cases
type: object
additionalProperties: false
required: [defaults, cases]
$defs:
  settings:
    type: object
    additionalProperties: false
    properties:
      theta: {type: number, exclusiveMinimum: 0, maximum: 5, description: target Shields number}
      Re: {type: number, exclusiveMinimum: 0, maximum: 5, description: target particle Reynolds number}
      density_ratio: {type: number, exclusiveMinimum: 1}
      restitution: {type: number, minimum: 0, maximum: 1}
      friction: {type: number, minimum: 0, x-infinite: true, description: "friction coefficient mu (.inf: always sticking)"}
      lubrication: {type: boolean}
      eps: {type: number, exclusiveMinimum: 0, description: lubrication saturation gap, radii}
      delta: {type: number, exclusiveMinimum: 0, description: lubrication cutoff gap, radii}
      bed_seed: {type: integer, minimum: 0, description: seed of the bed (independent seeds, independent beds)}
      extra_layers: {type: integer, minimum: -3, maximum: 3, description: sphere layers more or less (B+, B-)}
      same_as: {type: string, description: this entry is that case's run, named again for a figure}
      note: {type: string}
properties:
  defaults: {$ref: "#/$defs/settings"}
  cases:
    type: object
    additionalProperties: {$ref: "#/$defs/settings"}
  sweeps:
    type: object
    description: every sweep, declared once (solver/config/catalogue.py checks its members)
    additionalProperties:
      type: object
      additionalProperties: false
      required: [figure, varies, cases]
      properties:
        figure: {type: integer, minimum: 1, maximum: 18, description: the paper's figure that draws it}
        varies: {enum: [theta, Re], description: the one setting its members differ in}
        cases: {type: array, items: {type: string}, minItems: 3, uniqueItems: true,
                description: "its members, in the order of the setting it varies"}
        note: {type: string}
