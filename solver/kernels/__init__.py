"""Compute backends. The orchestration (solver/fluid.py) talks to a backend object only, so a
numba.cuda backend can be added as a sibling of `CpuBackend` with the same methods."""
from __future__ import annotations

import numpy as np

from . import cpu
from .codegen import stream_collide_kernel


class CpuBackend:
    """numba kernels on host arrays (solver/kernels/cpu.py and the generated stream-collide)."""

    name = "cpu"

    def empty(self, shape, dtype):
        return np.empty(shape, dtype=dtype)

    def stream_collide(self, shape, force, dtype, omega_p, omega_m):
        return stream_collide_kernel(shape, force, dtype, omega_p, omega_m)

    def moments(self, *args):
        return cpu.moments(*args)

    def equilibrium(self, *args):
        return cpu.equilibrium(*args)

    def stability(self, *args):
        return cpu.stability(*args)


BACKENDS = {"cpu": CpuBackend}


def get_backend(name: str = "cpu"):
    try:
        return BACKENDS[name]()
    except KeyError:
        raise ValueError(f"unknown backend {name!r}; available: {', '.join(BACKENDS)}") from None
