"""The dataset contract: what the solver writes and analysis reads.

- `layout`: every variable's dimensions, units and long name, and the attributes a dataset
  carries, read from config/schema/dataset.contract.yaml; `variable` builds a variable from it and
  `check` tells whether a dataset keeps to it;
- `measures`: the derived physics both sides need (gamma0, Re, theta, k*, bed height), computed
  here once;
- `files`: the one atomic writer (netCDF, CSV, text, numeric arrays) and provenance.

analysis/ imports this package and nothing else of the solver (tests/architecture)."""
