"""On-the-fly diagnostics of a sheared bed (paper Sec. IV): z-profiles, bed height, shear rate.

Profiles are on the lattice's cell layers (z_k = k + 1/2, i.e. a/6 at the paper's resolution):
- interstitial streamwise velocity <u_x>(z): the mean of u_x over the cells of layer k whose
  centre lies outside every sphere (the paper's "interstitial liquid velocity");
- solids volume fraction phi(z): the exact volume of every sphere between z = k and k + 1,
  pi * int (a^2 - (z - z_i)^2) dz, over the layer volume nx * ny;
- solids flux phi u_px(z) and phi-weighted angular velocity phi omega_y(z): the same volumes
  weighted with each sphere's u_x and omega_y.
The bed height is the mean centre height of the n_top highest spheres (Fig. 5 caption;
solver/contract/measures.py, which also fits the overall shear rate gamma0 to the recorded
profiles).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..contract.measures import top_heights


@njit(cache=True)
def _slice_volume(zi, a, z0, z1):
    """Volume of the sphere of radius a centred at height zi between the planes z0 < z1."""
    lo = max(z0, zi - a)
    hi = min(z1, zi + a)
    if hi <= lo:
        return 0.0
    # pi * int_lo^hi (a^2 - (z - zi)^2) dz
    u0 = lo - zi
    u1 = hi - zi
    return math.pi * (a * a * (u1 - u0) - (u1**3 - u0**3) / 3.0)


@njit(cache=True)
def solids_profiles(x, v, w, a, nz, area, phi, flux, phi_wy):
    """phi, phi u_px and phi omega_y on the nz cell layers (see the module docstring)."""
    phi[:] = 0.0
    flux[:] = 0.0
    phi_wy[:] = 0.0
    for i in range(x.shape[0]):
        zi = x[i, 2]
        k0 = max(0, int(math.floor(zi - a)))
        k1 = min(nz - 1, int(math.floor(zi + a)))
        for k in range(k0, k1 + 1):
            vol = _slice_volume(zi, a, float(k), float(k + 1)) / area
            phi[k] += vol
            flux[k] += vol * v[i, 0]
            phi_wy[k] += vol * w[i, 1]


@njit(cache=True)
def _mark_solid(x, a, nz, ny, nx, mask):
    mask[:] = 0
    a2 = a * a
    for i in range(x.shape[0]):
        for k in range(max(0, int(math.floor(x[i, 2] - a))), min(nz, int(math.ceil(x[i, 2] + a)) + 1)):
            dz = k + 0.5 - x[i, 2]
            for jj in range(int(math.floor(x[i, 1] - a)), int(math.ceil(x[i, 1] + a)) + 1):
                dy = jj + 0.5 - x[i, 1]
                j = jj % ny
                for ii in range(int(math.floor(x[i, 0] - a)), int(math.ceil(x[i, 0] + a)) + 1):
                    dx = ii + 0.5 - x[i, 0]
                    if dx * dx + dy * dy + dz * dz < a2:
                        mask[k, j, ii % nx] = 1


class BedDiagnostics:
    """Work arrays for the profiles of one grid: solid() marks the cells inside the spheres (the
    fluid's sample takes the interstitial velocity outside them), sample() returns the solids'
    profiles of one moment."""

    def __init__(self, shape, a, n_top):
        self.nx, self.ny, self.nz = shape
        self.a = float(a)
        self.n_top = int(n_top)
        self.mask = np.zeros((self.nz, self.ny, self.nx), dtype=np.uint8)

    def solid(self, x) -> np.ndarray:
        """The cells whose centre lies inside a sphere (1) at centres x: the mask outside which the
        fluid's sample takes the interstitial velocity (solver/fluid.py: Fluid.sample)."""
        _mark_solid(x, self.a, self.nz, self.ny, self.nx, self.mask)
        return self.mask

    def sample(self, x, v, w) -> dict:
        """The solids profiles phi, phi u_px and phi omega_y of one moment (module docstring)."""
        nz = self.nz
        phi, flux, wy = np.empty(nz), np.empty(nz), np.empty(nz)
        solids_profiles(x, v, w, self.a, nz, float(self.nx * self.ny), phi, flux, wy)
        return {"phi": phi, "solids_flux": flux, "phi_omega_y": wy}

    def bed_height(self, x) -> float:
        return float(top_heights(x[:, 2], self.n_top).mean())
