#!/usr/bin/env bash
# The prepared device check (config/gpu/check.py: its steps, budget and knobs). From the
# repository root on the GPU machine, with the wheels of config/gpu/wheels.sh in .whl/:
#     OUT=$OUT bash config/gpu/check.sh
exec python3 "$(dirname "$0")/check.py" "$@"
