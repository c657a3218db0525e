# Configuration of the Snakemake workflow (validated against config/schema/workflow.schema.yaml).
# Override on the command line: snakemake figures --config profile=paper
profile: quick        # a profile of config/profiles.yaml
threads: 2            # threads per simulation
results: results      # output root
