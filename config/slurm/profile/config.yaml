# Snakemake profile for a Slurm cluster (snakemake-executor-plugin-slurm, pinned in
# environment.txt):   snakemake --profile config/slurm/profile figures --config profile=paper
# Each case run is one job; its resources come from the project's cost model (Snakefile:
# case_runtime, case_mem_mb; config/costs.yaml), cpus_per_task from config/workflow.yaml's
# threads, a GPU when the workflow's backend is cuda. The cheap rules (analyse, figure, numbers,
# book) run where Snakemake runs (localrules). As written it targets the one-node test cluster
# of config/slurm/local_cluster.sh; for a site, set the partition and the account below.
executor: slurm
jobs: 50
local-cores: 2
latency-wait: 30
# a case that outlives its job (config job_minutes: it then stops at 70% of the job, at a
# checkpoint, with exit code 3) is resubmitted and resumes from its checkpoint; each retry is one
# more job of job_minutes, so retries x job_minutes bounds the longest case
retries: 20
default-resources:
  slurm_partition: debug        # a site: its partition
  slurm_account: local          # a site: its account (without one the plugin guesses it through sacct)
  runtime: 10                   # minutes, for rules that do not state theirs
  mem_mb: 1024
# job states from squeue: clusters without accounting storage have no working sacct (and
# finished jobs stay in squeue for MinJobAge seconds, which must exceed the polling start)
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 15
