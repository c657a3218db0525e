"""The immersed boundary's point-by-point operations as launches on device arrays (ibm.py's
kernels): the reference of the device's forcing step (forcing.py). spread adds with atomics, so
the points need no ordering: plane_order has nothing to do and nothing to hold."""
from __future__ import annotations

from . import ibm as K
from . import reduce
from .launch import TPB, blocks, walls_and_force


class CudaPoints:
    """solver/backends/protocol.py: PointKernels, on device arrays."""

    def surface_state(self, xc, vc, wc, normals, radius, X, Us):
        K.surface_state[blocks(X.shape[0]), TPB](xc, vc, wc, normals, float(radius), X, Us)

    def support_weights(self, X, kind, i0, wts):
        K.support_weights[blocks(X.shape[0]), TPB](X, int(kind), i0, wts)

    def plane_order(self, i0, m, nz, z_periodic):
        return None

    def clear_marked(self, mask, field, aux):
        K.clear_marked[blocks(mask.size), TPB](mask, field, aux)

    def mark_supports(self, i0, m, z_periodic, mask):
        K.mark_supports[blocks(i0.shape[0]), TPB](i0, int(m), bool(z_periodic), mask)

    def velocity_at_marked(self, h, mask, z_periodic, uwall, g, u_out):
        K.velocity_at_marked[blocks(mask.size), TPB](h, mask, bool(z_periodic), *walls_and_force(uwall, g), u_out)

    def spread(self, F, dV, i0, wts, z_periodic, planes, field):
        K.spread[blocks(i0.shape[0]), TPB](F, float(dV), i0, wts, bool(z_periodic), field)

    def interpolate(self, u, aux, i0, wts, z_periodic, out, out_aux):
        K.interpolate[blocks(i0.shape[0]), TPB](u, aux, i0, wts, bool(z_periodic), out, out_aux)

    def correction(self, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF):
        K.correction[blocks(Us.shape[0]), TPB](Us, Ustar, Uf, float(half_inv_rho), float(two_rho), scale, FL, dF)

    def sphere_totals(self, FL, dV, normals, radius, F, T):
        K.sphere_totals[blocks(F.shape[0]), TPB](FL, float(dV), normals, float(radius), F, T)

    def row_scale(self, fraction, rows, scale):
        K.row_scale[blocks(scale.shape[0]), TPB](float(fraction), rows, scale)

    def residual(self, Us, Ustar, Uf, half_inv_rho) -> float:
        return reduce.residual(Us, Ustar, Uf, half_inv_rho)
