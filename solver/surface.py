"""Surface points of a sphere for the immersed boundary (solver/ibm.py): N points of near-uniform
spacing on a golden-angle (Fibonacci) spiral, each carrying the volume dV = (4 pi a^2 / N) * 1
(Uhlmann 2005: surface element times one lattice spacing). Plain numpy: `check` counts the
points without loading the kernels."""
from __future__ import annotations

import math

import numpy as np


def point_count(a: float, spacing: float) -> int:
    """N for a sphere of radius a at the given point spacing (at least 12)."""
    return max(12, int(round(4 * math.pi * a * a / spacing**2)))


def surface_points(a: float, spacing: float):
    """Unit normals (N, 3) of N near-uniform points on a sphere of radius a, and dV per point."""
    n = point_count(a, spacing)
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    r = np.sqrt(1 - z * z)
    phi = math.pi * (3 - math.sqrt(5)) * k
    nrm = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
    # consecutive spiral points lie 137.5 degrees apart; ordering them along bands of one
    # spacing in z, and by azimuth within a band (alternating direction), makes neighbours in
    # memory neighbours on the surface, which the interpolation and spreading caches like
    band = np.floor((1 - z) * a / spacing).astype(np.int64)
    az = np.arctan2(nrm[:, 1], nrm[:, 0])
    order = np.lexsort((np.where(band % 2 == 0, az, -az), band))
    return nrm[order].copy(), 4 * math.pi * a * a / n
