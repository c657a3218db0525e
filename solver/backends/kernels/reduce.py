"""The reductions' expressions, written once: the stability test of a cell, and the host-side
total mass and no-slip residual (the CUDA backend copies their arrays to the host and reports
the same numbers as the CPU)."""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def unstable(u0, u1, u2, r, u2max):
    """Whether a cell's density r or velocity (u0, u1, u2) is non-finite, r <= 0, or its speed
    exceeds sqrt(u2max). Written with `not (x <= limit)` so that NaN counts; no fastmath
    wherever it is compiled, since fastmath's no-NaN assumption would let the compiler drop
    exactly this test."""
    s = u0 ** 2 + u1 ** 2 + u2 ** 2
    return not (s <= u2max) or not (r > 0.0) or not (r < 1e300)


def total(h) -> float:
    """sum of h in float64 (the populations' deviation from the rest state: mass - cells), summed
    as one contiguous array: numpy's pairwise sum follows the memory layout, so the CPU's padded
    lattice (solver/backends/cpu/lattice.py) gives the unpadded array's total, to the bit."""
    return float(np.sum(np.ascontiguousarray(h), dtype=np.float64))


def residual(Us, Ustar, Uf, half_inv_rho) -> float:
    """Largest |U_s - (u* + f / (2 rho))| over the surface points' components."""
    return float(np.abs(Us - (Ustar + Uf * half_inv_rho)).max())
