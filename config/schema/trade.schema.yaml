# JSON Schema of config/trade.yaml.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: trade
type: object
additionalProperties: false
required: [case, variants]
properties:
  case: {type: string, description: a case of config/cases.yaml}
  also:
    type: object
    description: more cases, each at some of the variants (a profile's own case run only)
    additionalProperties: {type: array, minItems: 1, items: {type: string}}
  variants:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [profile]
      properties:
        profile: {type: string}
        set: {type: array, items: {type: string, pattern: "^[A-Za-z_][A-Za-z0-9_.]*=.+$"}}
        window_factor: {type: number, minimum: 1}
        lengths_of: {type: string, description: "run for this profile's run lengths and sampling, with the variant profile's numerics"}
