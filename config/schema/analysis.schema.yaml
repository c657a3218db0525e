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
  protocol:
    type: object
    additionalProperties: false
    required: [full_length, margin, short]
    description: >
      the paper's run lengths as the stored stationary runs are judged on them
      (tests/regeneration/test_numbers.py): the cases that run to run_length_gamma_t, and the
      runs known to fall short
    properties:
      full_length:
        type: object
        description: per profile, the cases that run to the paper's run_length_gamma_t (the others to the end of its averaging window)
        additionalProperties:
          type: array
          items: {type: string, minLength: 1}
      margin: {type: number, minimum: 0, maximum: 0.2, description: fraction to spare when a run is planned from an earlier one's measured gamma0}
      short:
        type: object
        description: per profile and case, a stored run measured short of the protocol (a strict expected failure, its reason the values)
        additionalProperties:
          type: object
          additionalProperties: {type: string, minLength: 1}
