"""CPU reductions over the lattice: the stability check, the total mass, the no-slip residual."""
from __future__ import annotations

import numpy as np
from numba import njit, prange


@njit(parallel=True, boundscheck=False)
def stability(rho, u, umax):
    """Count cells whose density or velocity is non-finite or whose speed exceeds umax.

    Written with `not (x <= limit)` so that NaN is caught; no fastmath here, since
    fastmath's no-NaN assumption would let the compiler drop exactly this check."""
    nz, ny, nx = rho.shape
    bad = 0
    u2max = umax * umax
    for z in prange(nz):
        for y in range(ny):
            for x in range(nx):
                s = u[0, z, y, x] ** 2 + u[1, z, y, x] ** 2 + u[2, z, y, x] ** 2
                r = rho[z, y, x]
                if not (s <= u2max) or not (r > 0.0) or not (r < 1e300):
                    bad += 1
    return bad


def total(h) -> float:
    """sum of h in float64 (the populations' deviation from the rest state: mass - cells)."""
    return float(np.sum(h, dtype=np.float64))


def residual(Us, Ustar, Uf, half_inv_rho) -> float:
    """Largest |U_s - (u* + f / (2 rho))| over the surface points' components."""
    return float(np.abs(Us - (Ustar + Uf * half_inv_rho)).max())
