"""CPU memory kernels: the STREAM copies the bench measures bandwidth with."""
from __future__ import annotations

from numba import njit, prange


@njit(parallel=True)
def stream_copy(a, b):
    """STREAM 'copy' b = a as LLVM emits it: a memcpy, which glibc performs with non-temporal
    stores for arrays larger than its threshold (no write-allocate traffic)."""
    for i in prange(a.shape[0]):
        b[i] = a[i]


@njit(parallel=True)
def stream_copy_cached(a, b):
    """STREAM 'copy' with ordinary (write-allocate) stores, the store path of the fluid kernels:
    adding 0.0 is not an identity for -0.0, so LLVM cannot turn the loop into a memcpy."""
    for i in prange(a.shape[0]):
        b[i] = a[i] + 0.0
