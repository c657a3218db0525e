#!/usr/bin/env bash
# Fetch the wheels the GPU image lacks (config/gpu/wheels.txt) into .whl/ (ignored by git), on a
# machine that reaches a package index, before the device check: they travel with the working
# tree (the device tool's `carry`: [".whl"]). With CU130=1 also the CUDA 13.0 toolkit wheels of
# config/gpu/requirements.txt into .whl/cu130/ (large: the fallback for driver 580 when the
# image's toolkit emits PTX the driver refuses).
set -euo pipefail
DEST=${DEST:-.whl}
PLAT="--platform manylinux_2_28_x86_64 --platform manylinux_2_27_x86_64 --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64"
mkdir -p "$DEST"
grep -v '^#' config/gpu/wheels.txt | grep . | while read -r req; do
    python3 -m pip download -q --no-deps --only-binary=:all: --python-version 3.12 --implementation cp $PLAT -d "$DEST" "$req"
done
if [ "${CU130:-0}" = 1 ]; then
    mkdir -p "$DEST/cu130"
    grep -E '^(cuda-toolkit|nvidia-)' config/gpu/requirements.txt | while read -r req; do
        python3 -m pip download -q --no-deps --only-binary=:all: --python-version 3.12 --implementation cp $PLAT -d "$DEST/cu130" "$req"
    done
fi
ls -la "$DEST"
