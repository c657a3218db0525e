"""CUDA reductions, done where the lattice lives so that a sample brings kilobytes to the host
instead of the lattice (131 MB at the paper's grid) and its moments (28 MB): the stability
check (one counter, atomics); the sums of one sample (`sample`: a block per z-plane, a tree
reduction in shared memory, an (nz, 11) table back, finished on the host as the CPU's
expressions finish theirs); the total mass (`total`: the same per plane); the mid-plane
snapshot (`y_plane`: one plane gathered, 4 nz nx values back); the no-slip residual, which a
run asks for only when it samples, from one transfer of its point arrays (kilobytes) to the
host and the shared host expression. The sums are taken in another order than numpy's: a
sample differs from the CPU's by round-off (tests/cuda_sim states the bound)."""
from __future__ import annotations

import math

import numpy as np
from numba import cuda, float64

from ..kernels import reduce as R
from .device import body
from .fluid import cell
from .launch import TPB, blocks
from .memory import fill

unstable = body(R.unstable)

PLANE_TPB = 128  # threads per plane in the plane reductions (a power of two: the tree)
# the columns of plane_sums' table, per plane z
RHO, UX, UY, MX, MY, MZ, RU2, U2MAX, UX_FLUID, N_FLUID, H = range(11)
COLUMNS = 11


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


@cuda.jit(device=True)
def _greater(b, a):
    """Whether b replaces a as the maximum: larger, or NaN (so that a NaN survives the tree and
    reaches the host, as numpy's max lets it)."""
    return b > a or b != b


@cuda.jit(device=True)
def tree(part, t, width, columns, max_column):
    """The block's tree reduction in shared memory: part[c, 0] becomes the sum over the width
    (a power of two) threads' part[c, t] of every column c, the largest (NaN kept: _greater) for
    column max_column (-1: none). Every thread of the block calls it (it synchronises)."""
    w = width // 2
    while w > 0:
        if t < w:
            for c in range(columns):
                if c == max_column:
                    if _greater(part[c, t + w], part[c, t]):
                        part[c, t] = part[c, t + w]
                else:
                    part[c, t] += part[c, t + w]
        cuda.syncthreads()
        w //= 2


@cuda.jit
def plane_sums(h, rho, u, solid, use_solid, out):
    """out[z, :] over the cells of plane z (one block per plane): sums of rho, u_x, u_y,
    rho u (3), rho |u|^2; the largest |u|^2; with use_solid, the sum of u_x and the count over the
    cells where solid == 0; the sum of the stored populations h (for the mass)."""
    z = cuda.blockIdx.x
    t = cuda.threadIdx.x
    nq, nz, ny, nx = h.shape
    s = cuda.local.array(11, float64)
    for c in range(COLUMNS):
        s[c] = 0.0
    for c in range(t, nx * ny, PLANE_TPB):
        y = c // nx
        x = c - y * nx
        r = rho[z, y, x]
        u0 = u[0, z, y, x]
        u1 = u[1, z, y, x]
        u2 = u[2, z, y, x]
        q2 = u0 * u0 + u1 * u1 + u2 * u2
        s[RHO] += r
        s[UX] += u0
        s[UY] += u1
        s[MX] += r * u0
        s[MY] += r * u1
        s[MZ] += r * u2
        s[RU2] += r * q2
        if _greater(q2, s[U2MAX]):
            s[U2MAX] = q2
        if use_solid and solid[z, y, x] == 0:
            s[UX_FLUID] += u0
            s[N_FLUID] += 1.0
        d = 0.0
        for q in range(nq):
            d += h[q, z, y, x]
        s[H] += d
    part = cuda.shared.array((11, PLANE_TPB), float64)
    for c in range(COLUMNS):
        part[c, t] = s[c]
    cuda.syncthreads()
    tree(part, t, PLANE_TPB, COLUMNS, U2MAX)
    if t == 0:
        for c in range(COLUMNS):
            out[z, c] = part[c, 0]


@cuda.jit
def plane_totals(h, out):
    """out[z] = the sum of the stored populations over plane z (one block per plane)."""
    z = cuda.blockIdx.x
    t = cuda.threadIdx.x
    nq, nz, ny, nx = h.shape
    d = 0.0
    for c in range(t, nx * ny, PLANE_TPB):
        y = c // nx
        x = c - y * nx
        for q in range(nq):
            d += h[q, z, y, x]
    part = cuda.shared.array((1, PLANE_TPB), float64)
    part[0, t] = d
    cuda.syncthreads()
    tree(part, t, PLANE_TPB, 1, -1)
    if t == 0:
        out[z] = part[0, 0]


@cuda.jit
def gather_y_plane(rho, u, j, out):
    """out[0] = rho[:, j, :], out[1:4] = u[:, :, j, :] (one thread per cell of the plane)."""
    nz, ny, nx = rho.shape
    i = cuda.grid(1)
    if i >= nx * nz:
        return
    z = i // nx
    x = i - z * nx
    out[0, z, x] = rho[z, j, x]
    out[1, z, x] = u[0, z, j, x]
    out[2, z, x] = u[1, z, j, x]
    out[3, z, x] = u[2, z, j, x]


class Reductions:
    """The work arrays of the reductions for one backend, made once per grid: a device table and
    its pinned host copy per shape, the solid mask's device copy, the stability counter."""

    def __init__(self):
        self._work: dict = {}

    def _get(self, key, make):
        if key not in self._work:
            self._work[key] = make()
        return self._work[key]

    def stability(self, rho, u, umax) -> int:
        bad = self._get("bad", lambda: cuda.device_array(1, dtype=np.int64))
        fill[1, 1](bad, 0)
        stability[blocks(rho.size), TPB](rho, u, float(umax) ** 2, bad)
        return int(bad.copy_to_host()[0])

    def total(self, h) -> float:
        nz = h.shape[1]
        d, p = self._get(("totals", nz), lambda: (cuda.device_array(nz), cuda.pinned_array(nz)))
        plane_totals[nz, PLANE_TPB](h, d)
        d.copy_to_host(p)
        return float(p.sum())

    def sample(self, h, rho, u, solid) -> dict:
        """backends/protocol.py: Backend.sample, from one (nz, 11) table of plane sums."""
        nz, ny, nx = rho.shape
        d, p = self._get(("sums", nz), lambda: (cuda.device_array((nz, COLUMNS)), cuda.pinned_array((nz, COLUMNS))))
        use_solid = solid is not None
        if use_solid:
            mask = self._get(("solid", rho.shape), lambda: cuda.device_array(rho.shape, dtype=np.uint8))
            mask.copy_to_device(np.ascontiguousarray(solid, dtype=np.uint8))
        else:
            mask = self._get("no solid", lambda: cuda.device_array((1, 1, 1), dtype=np.uint8))
        plane_sums[nz, PLANE_TPB](h, rho, u, mask, use_solid, d)
        d.copy_to_host(p)
        n = float(nx * ny)
        m = float(p[:, U2MAX].max())  # NaN if any plane's is (numpy's max propagates it)
        out = {"h_total": float(p[:, H].sum()), "energy": float(0.5 * p[:, RU2].sum()),
               "umax": math.sqrt(m) if m == m else math.nan,
               "ux": p[:, UX] / n, "uy": p[:, UY] / n, "rho_z": p[:, RHO] / n, "mom": p[:, MX:MZ + 1].sum(axis=0)}
        if use_solid:
            count = p[:, N_FLUID]
            with np.errstate(invalid="ignore", divide="ignore"):
                out["ux_interstitial"] = np.where(count > 0, p[:, UX_FLUID] / np.maximum(count, 1.0), np.nan)
        return out

    def y_plane(self, rho, u, j):
        nz, ny, nx = rho.shape
        d, p = self._get(("plane", nz, nx), lambda: (cuda.device_array((4, nz, nx)), cuda.pinned_array((4, nz, nx))))
        gather_y_plane[blocks(nz * nx), TPB](rho, u, int(j), d)
        d.copy_to_host(p)
        return p[0].copy(), p[1:4].copy()


def residual(Us, Ustar, Uf, half_inv_rho) -> float:
    return R.residual(Us.copy_to_host(), Ustar.copy_to_host(), Uf.copy_to_host(), half_inv_rho)
