"""CUDA reductions: the stability check on the GPU (one counter, atomics); the total mass and
the no-slip residual, which a run asks for only when it samples, from one transfer of their
arrays to the host and the shared host expressions (so both backends report the same numbers)."""
from __future__ import annotations

from numba import cuda

from ..kernels import reduce as R
from .device import body
from .fluid import cell

unstable = body(R.unstable)


@cuda.jit
def stability(rho, u, u2max, bad):
    """bad[0] += 1 for every cell that fails kernels/reduce.py::unstable (no fastmath)."""
    nz, ny, nx = rho.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    if unstable(u[0, z, y, x], u[1, z, y, x], u[2, z, y, x], rho[z, y, x], u2max):
        cuda.atomic.add(bad, 0, 1)


def total(h) -> float:
    return R.total(h.copy_to_host())


def residual(Us, Ustar, Uf, half_inv_rho) -> float:
    return R.residual(Us.copy_to_host(), Ustar.copy_to_host(), Uf.copy_to_host(), half_inv_rho)
