# JSON Schema of config/analysis.yaml (the analysis' own settings).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: analysis
type: object
additionalProperties: false
required: [onset, exceedance]
properties:
  onset:
    type: object
    additionalProperties: false
    required: [flux_threshold, sigmas]
    properties:
      flux_threshold: {type: number, exclusiveMinimum: 0, description: "phi'/(gamma0 a^2) above which a bed is mobile"}
      sigmas: {type: number, exclusiveMinimum: 0, description: standard errors that make a point surely (im)mobile}
  exceedance:
    type: object
    additionalProperties: false
    required: [practically_zero]
    properties:
      practically_zero: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
