"""The workflow's planning, apart from its rules: what each job of the Snakefile runs, reads, costs
and asks a cluster for (plan.py). The Snakefile holds rules only and asks a `Plan`; nothing here
computes (no numba, no pyplot), so planning the whole DAG stays cheap."""
