"""solver/run/diagnostics.py: the bed profiles are exact volumes and exact masks."""
import math

import numpy as np
import pytest

from solver.backends import get_backend
from solver.run.diagnostics import BedDiagnostics, solids_profiles


def test_solids_fraction_integrates_to_the_sphere_volume():
    """phi(z) is the exact volume of each sphere between the planes z = k and k + 1 (pi int
    (a^2 - (z - z_i)^2) dz) over the layer volume: summed over the layers it is the spheres'
    volume, whatever their heights; the flux carries each sphere's u_x with its volume."""
    nz, area, a = 30, 20.0 * 12.0, 2.7
    x = np.array([[3.0, 4.0, 5.31], [10.0, 6.0, 12.0], [15.0, 2.0, a]])  # the last touches the wall
    v = np.array([[1e-3, 0, 0], [2e-3, 0, 0], [0.0, 0, 0]])
    w = np.array([[0, 1e-4, 0], [0, 0, 0], [0, 0, 0]])
    phi, flux, wy = np.empty(nz), np.empty(nz), np.empty(nz)
    solids_profiles(x, v, w, a, nz, area, phi, flux, wy)
    V = 4 / 3 * math.pi * a**3
    assert phi.sum() * area == pytest.approx(3 * V, rel=1e-12)
    assert flux.sum() * area == pytest.approx((1e-3 + 2e-3) * V, rel=1e-12)
    assert wy.sum() * area == pytest.approx(1e-4 * V, rel=1e-12)
    assert phi[0] > 0 and phi[int(5.31 + a) + 1:int(12 - a)].sum() == 0  # no sphere between them


def test_interstitial_mean_leaves_out_the_cells_inside_spheres():
    """u_x is 1 in the liquid and 100 inside the sphere: the interstitial mean is 1 in every
    layer with liquid, and the layers are counted from the cell centres (z_k = k + 1/2)."""
    nx, ny, nz, a = 16, 12, 10, 3.0
    diag = BedDiagnostics((nx, ny, nz), a, n_top=1)
    x = np.array([[8.0, 6.0, 5.0]])
    zc, yc, xc = np.meshgrid(np.arange(nz) + 0.5, np.arange(ny) + 0.5, np.arange(nx) + 0.5, indexing="ij")
    inside = (xc - 8.0) ** 2 + (yc - 6.0) ** 2 + (zc - 5.0) ** 2 < a * a
    u = np.zeros((3, nz, ny, nx))
    u[0] = np.where(inside, 100.0, 1.0)
    solid = diag.solid(x)
    np.testing.assert_array_equal(solid == 1, inside)  # the mask is exactly the cells whose centre is inside
    rho = np.ones((nz, ny, nx))
    prof = get_backend("cpu").sample(np.zeros((19, nz, ny, nx)), rho, u, solid)
    assert np.allclose(prof["ux_interstitial"], 1.0)
    assert diag.bed_height(x) == 5.0
