"""Configuration: where the config files are, how YAML is read, schema validation with every
default filled from the schema alone, --set overrides, the enumerations the schemas allow, and
frozen settings built from a validated scene. Nothing here imports the compute stack (numba,
kernels), so checking a scene stays cheap; tests/architecture enforces it."""
