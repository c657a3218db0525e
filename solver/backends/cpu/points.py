"""The immersed boundary's point-by-point operations on host arrays (ibm.py's kernels): the
reference forcing of solver/ibm.py (SphereBoundary(blocks=False)) and the body of the virtual
mass (SphereBoundary.constraint_inertia) call them; a run's forcing is the block step
(forcing.py). The ordering of the points by support plane, which lets each thread spread into
planes of its own, is this target's affair: plane_order keeps its buffers, and spread takes what
it returned."""
from __future__ import annotations

import numba
import numpy as np

from . import ibm as K
from . import reduce


class CpuPoints:
    """solver/backends/protocol.py: PointKernels, on numpy arrays."""

    def __init__(self):
        self._planes = {}  # (points, planes) -> the order and plane starts, reused from step to step

    def surface_state(self, xc, vc, wc, normals, radius, X, Us):
        K.surface_state(xc, vc, wc, normals, radius, X, Us)

    def support_weights(self, X, kind, i0, wts):
        K.support_weights(X, kind, i0, wts)

    def plane_order(self, i0, m, nz, z_periodic):
        """The points bucketed by the z-plane of their supports' first node: (order, starts)."""
        nb = nz if z_periodic else nz + m - 1
        key = (i0.shape[0], nb)
        if key not in self._planes:
            self._planes[key] = (np.empty(i0.shape[0], dtype=np.int64), np.empty(nb + 1, dtype=np.int64))
        order, starts = self._planes[key]
        K.bucket_by_plane(i0, m, nz, z_periodic, order, starts)
        return order, starts

    def clear_marked(self, mask, field, aux):
        K.clear_marked(mask, field, aux, numba.get_num_threads())

    def mark_supports(self, i0, m, z_periodic, mask):
        K.mark_supports(i0, m, z_periodic, mask)

    def velocity_at_marked(self, h, mask, z_periodic, uwall, g, u_out):
        K.velocity_at_marked(h, mask, z_periodic, uwall, g, u_out, numba.get_num_threads())

    def spread(self, F, dV, i0, wts, z_periodic, planes, field):
        order, starts = planes
        K.spread(F, dV, i0, wts, z_periodic, order, starts, field, numba.get_num_threads())

    def interpolate(self, u, aux, i0, wts, z_periodic, out, out_aux):
        K.interpolate(u, aux, i0, wts, z_periodic, out, out_aux)

    def correction(self, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF):
        K.correction(Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF)

    def sphere_totals(self, FL, dV, normals, radius, F, T):
        K.sphere_totals(FL, dV, normals, radius, F, T)

    def row_scale(self, fraction, rows, scale):
        """s_L = fraction / (M 1)_L (solver/ibm.py, 'Row-sum scaling')."""
        np.divide(fraction, rows[:, 0], out=scale)

    def residual(self, Us, Ustar, Uf, half_inv_rho) -> float:
        return reduce.residual(Us, Ustar, Uf, half_inv_rho)
