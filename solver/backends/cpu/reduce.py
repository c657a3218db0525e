"""CPU reductions over the lattice: the stability check; the total mass and the no-slip residual
are the shared host expressions (solver/backends/kernels/reduce.py)."""
from __future__ import annotations

from numba import njit, prange

from ..kernels.reduce import residual, total, unstable  # noqa: F401  (the host reductions, shared)


@njit(parallel=True, boundscheck=False)
def stability(rho, u, umax):
    """Count cells whose density or velocity is non-finite or whose speed exceeds umax
    (kernels/reduce.py::unstable; no fastmath here, so that NaN is caught)."""
    nz, ny, nx = rho.shape
    bad = 0
    u2max = umax * umax
    for z in prange(nz):
        for y in range(ny):
            for x in range(nx):
                if unstable(u[0, z, y, x], u[1, z, y, x], u[2, z, y, x], rho[z, y, x], u2max):
                    bad += 1
    return bad
