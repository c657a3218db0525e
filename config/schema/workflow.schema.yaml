$schema: "https://json-schema.org/draft/2020-12/schema"
description: configuration of the Snakemake workflow (config/workflow.yaml)
type: object
additionalProperties: false
properties:
  profile:
    type: string
    enum: [smoke, quick, paper]
    default: quick
    description: fidelity profile of config/profiles.yaml
  threads:
    type: integer
    minimum: 1
    default: 2
  results:
    type: string
    default: results
    description: output root directory
  cases:
    type: array
    items: {type: string}
    description: restrict the run to these cases (default every case the figures need)
required: [profile]
