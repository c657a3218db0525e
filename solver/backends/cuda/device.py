"""The shared kernel bodies (solver/backends/kernels) as CUDA device functions."""
from __future__ import annotations

from numba import cuda


def body(fn):
    """The `@njit` body `fn` compiled as a CUDA device function from the same Python source
    (its py_func), inlined into the kernels that call it as the CPU loops inline it. The bodies
    it calls in turn are numba-cuda's to compile for the device; under the simulator `fn` runs
    as Python (solver/backends/kernels: what a body may do)."""
    return cuda.jit(device=True, inline="always")(fn.py_func)
