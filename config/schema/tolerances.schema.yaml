# JSON Schema of config/tolerances.yaml: how the regeneration checks (tests/regeneration/judge.py)
# judge each published number at each profile.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: tolerances
type: object
minProperties: 1
additionalProperties:
  type: object
  description: a quantity of the numbers table (analysis/numbers.py)
  required: [reason]
  properties:
    reason: {type: string, description: why the tolerance is what it is (a measured spread, the paper's own)}
    unsupported: {type: string, description: why a profile with a null tolerance cannot be judged on this number}
    disagrees:
      type: object
      description: per profile and case, a measured disagreement (a strict expected failure, its reason the values)
      additionalProperties:
        type: object
        additionalProperties: {type: string, minLength: 1}
  additionalProperties:
    description: >
      per profile: a relative (or absolute, for bounds) tolerance; null where the profile cannot
      judge the number; or the paper's realization spread plus a number of our standard errors
    oneOf:
      - type: "null"
      - {type: number, minimum: 0}
      - type: object
        additionalProperties: false
        required: [spread, sigmas]
        properties:
          spread: {type: number, minimum: 0}
          sigmas: {type: number, minimum: 0}
