"""CUDA reductions: the stability check on the GPU (one counter, atomics); the total mass and
the no-slip residual, which a run asks for only when it samples, from one transfer of their
arrays to the host and the CPU's own expressions (so both backends report the same numbers)."""
from __future__ import annotations

from numba import cuda

from ..cpu import reduce as cpu_reduce
from .fluid import cell


@cuda.jit
def stability(rho, u, u2max, bad):
    """bad[0] += 1 for every cell whose density or velocity is non-finite or whose speed exceeds
    sqrt(u2max); written with `not (x <= limit)` so that NaN counts (no fastmath)."""
    nz, ny, nx = rho.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    s = u[0, z, y, x] ** 2 + u[1, z, y, x] ** 2 + u[2, z, y, x] ** 2
    r = rho[z, y, x]
    if not (s <= u2max) or not (r > 0.0) or not (r < 1e300):
        cuda.atomic.add(bad, 0, 1)


def total(h) -> float:
    return cpu_reduce.total(h.copy_to_host())


def residual(Us, Ustar, Uf, half_inv_rho) -> float:
    return cpu_reduce.residual(Us.copy_to_host(), Ustar.copy_to_host(), Uf.copy_to_host(), half_inv_rho)
