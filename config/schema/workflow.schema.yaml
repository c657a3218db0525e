$schema: "https://json-schema.org/draft/2020-12/schema"
description: configuration of the Snakemake workflow (config/workflow.yaml)
type: object
additionalProperties: false
properties:
  profile:
    type: string
    description: fidelity profile, a name of config/profiles.yaml (the Snakefile refuses any other)
  threads:
    type: integer
    minimum: 1
    description: threads per simulation
  results:
    type: string
    description: output root directory
  job_minutes:
    type: integer
    minimum: 1
    description: >
      the longest job a cluster allows (minutes): a case that needs longer asks for this much and
      checkpoints at least four times per job; Snakemake's retries resubmit it and it resumes
  case_set:
    type: array
    items: {type: string}
    description: scene overrides (dotted.key=value) for every case run, e.g. [run.steps=6000]
  backend:
    enum: [cpu, cuda]
    description: >
      where the cases and validation scenes compute (the scenes' run.backend); left out, the
      scene schema's default (cpu). cuda needs a GPU: snakemake figures --config profile=paper backend=cuda
  cases:
    type: array
    items: {type: string}
    description: restrict the run to these cases (default every case the figures need)
  steady_keep:
    type: string
    description: >
      rule steady: a folder of compact results (book/measured/steady) whose runs stay as it has
      them where their datasets are not among this selection's (runs too long to make again here)
required: [profile, threads, results]
