"""CPU reductions over the lattice: the stability check; the sums of one sample; the total mass
and the no-slip residual are the shared host expressions (solver/backends/kernels/reduce.py)."""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..kernels.reduce import residual, total, unstable  # noqa: F401  (the host reductions, shared)


@njit(parallel=True, boundscheck=False, cache=True)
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


@njit(cache=True)
def interstitial_mean(u, mask, out):
    """out[k] = the mean of u over the cells of plane k where mask == 0 (NaN where there are none)."""
    nz, ny, nx = mask.shape
    for k in range(nz):
        s = 0.0
        c = 0
        for j in range(ny):
            for i in range(nx):
                if mask[k, j, i] == 0:
                    s += u[k, j, i]
                    c += 1
        out[k] = s / c if c > 0 else np.nan


def sample(h, rho, u, solid) -> dict:
    """backends/protocol.py: Backend.sample, on host arrays (numpy's sums)."""
    u2 = (u * u).sum(axis=0)
    out = {"h_total": total(h), "energy": float(0.5 * np.sum(rho * u2)), "umax": float(np.sqrt(u2).max()),
           "ux": u[0].mean(axis=(1, 2)), "uy": u[1].mean(axis=(1, 2)), "rho_z": rho.mean(axis=(1, 2)),
           "mom": (rho[None] * u).sum(axis=(1, 2, 3))}
    if solid is not None:
        ux = np.empty(rho.shape[0])
        interstitial_mean(u[0], solid, ux)
        out["ux_interstitial"] = ux
    return out


def y_plane(rho, u, j):
    """rho[:, j, :] and u[:, :, j, :], copies."""
    return rho[:, j, :].copy(), u[:, :, j, :].copy()
