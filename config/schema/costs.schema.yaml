# JSON Schema of config/costs.yaml: the measured cost of a step, the basis of the job resources
# the workflow asks a cluster for (workflow/plan.py).
$schema: "https://json-schema.org/draft/2020-12/schema"
title: costs
type: object
additionalProperties: false
required: [machine, margin, startup_minutes, ms_per_step]
properties:
  machine: {type: string, description: where the ms_per_step rows were measured}
  margin: {type: number, minimum: 1, description: runtime asked = margin x steps x ms_per_step + startup}
  startup_minutes: {type: number, minimum: 0, description: numba compilation, bed and scene loading}
  ms_per_step:
    type: object
    description: per backend (cpu, cuda), per profile of config/profiles.yaml, milliseconds per coupled step
    propertyNames: {enum: [cpu, cuda]}
    additionalProperties:
      type: object
      minProperties: 1
      additionalProperties: {type: number, exclusiveMinimum: 0}
