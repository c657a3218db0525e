"""CUDA memory kernels: the copy the bench measures the GPU's bandwidth with, and a fill."""
from __future__ import annotations

from numba import cuda


@cuda.jit
def copy(a, b):
    """b = a over flat arrays, one element per thread (STREAM 'copy': 16 bytes per element)."""
    i = cuda.grid(1)
    if i < a.size:
        b[i] = a[i]


@cuda.jit
def fill(a, value):
    """a = value over a flat array."""
    i = cuda.grid(1)
    if i < a.size:
        a[i] = value
