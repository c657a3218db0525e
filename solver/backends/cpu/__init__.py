"""The CPU backend: numba kernels on host arrays, in parallel over the machine's cores
(fluid.py: stream-collide reference and moments; codegen.py: the generated stream-collide the
runs use; ibm_blocks.py: the immersed boundary on per-sphere blocks, the runs' forcing; ibm.py:
the point-by-point forcing, its reference; reduce.py: stability, mass, residual; memory.py: the
bench's STREAM copies). solver/backends/cuda/ holds the same files for a GPU."""
from __future__ import annotations

import numba
import numpy as np

from . import fluid as F
from . import ibm as K
from . import ibm_blocks as KB
from . import memory, reduce
from .codegen import stream_collide_kernel


class CpuBackend:
    """Every per-step compute of a run: the fluid (solver/fluid.py) and the immersed boundary
    (solver/ibm.py) call these and nothing else, so a backend is swapped by the scene's
    run.backend alone. Arrays are numpy arrays; host and device are the same memory."""

    name = "cpu"
    memory = memory
    # the immersed boundary runs on per-sphere blocks (ibm_blocks.py; solver/ibm.py, 'Blocks')
    sphere_blocks = True

    # ---------------------------------------------------------------- arrays
    def empty(self, shape, dtype=np.float64):
        return np.empty(shape, dtype=dtype)

    def zeros(self, shape, dtype=np.float64):
        return np.zeros(shape, dtype=dtype)

    def to_device(self, a, dtype=np.float64):
        return np.ascontiguousarray(a, dtype=dtype)

    def to_host(self, a):
        return a

    def copy_into(self, dst, src):
        dst[...] = src

    def synchronize(self):
        pass

    def describe(self) -> str:
        return f"cpu ({numba.get_num_threads()} threads)"

    # ---------------------------------------------------------------- fluid
    def stream_collide(self, shape, force, dtype, omega_p, omega_m):
        return stream_collide_kernel(shape, force, dtype, omega_p, omega_m)

    def moments(self, *args):
        return F.moments(*args)

    def equilibrium(self, *args):
        return F.equilibrium(*args)

    def stability(self, rho, u, umax) -> int:
        return reduce.stability(rho, u, umax)

    def total(self, h) -> float:
        return reduce.total(h)

    # ---------------------------------------------------------------- immersed boundary
    def surface_state(self, *args):
        K.surface_state(*args)

    def support_weights(self, *args):
        K.support_weights(*args)

    def bucket_by_plane(self, *args):
        K.bucket_by_plane(*args)

    def clear_marked(self, mask, field, aux):
        K.clear_marked(mask, field, aux, numba.get_num_threads())

    def mark_supports(self, *args):
        K.mark_supports(*args)

    def velocity_at_marked(self, h, mask, z_periodic, uwall, g, u_out):
        K.velocity_at_marked(h, mask, z_periodic, uwall, g, u_out, numba.get_num_threads())

    def spread(self, F_, dV, i0, wts, z_periodic, order, starts, field):
        K.spread(F_, dV, i0, wts, z_periodic, order, starts, field, numba.get_num_threads())

    def interpolate(self, *args):
        K.interpolate(*args)

    def correction(self, *args):
        K.correction(*args)

    def sphere_totals(self, *args):
        K.sphere_totals(*args)

    def row_scale(self, fraction, rows, scale):
        """s_L = fraction / (M 1)_L (solver/ibm.py, 'Row-sum scaling')."""
        np.divide(fraction, rows[:, 0], out=scale)

    def residual(self, Us, Ustar, Uf, half_inv_rho) -> float:
        return reduce.residual(Us, Ustar, Uf, half_inv_rho)

    # ---------------------------------------------------------------- immersed boundary on blocks
    block_size = staticmethod(KB.block_size)

    def ibm_points(self, *args) -> int:
        return KB.points_and_boxes(*args, numba.get_num_threads())


    def ibm_cover_rows(self, *args):
        KB.cover_rows(*args)

    def ibm_prepare(self, h, prev, cur, field, aux, dV, i0, wts, porder, pstart, origin, extent, order, starts, z_periodic,
                    bn, uwall, g, ustar):
        nt = numba.get_num_threads()
        KB.prepare_slabs(h, prev, cur, field, aux, dV, i0, wts, porder, pstart, origin, extent, order, starts,
                         z_periodic, bn, uwall, g, ustar, KB.slab_width(field.shape[1], bn, z_periodic, nt), nt)

    def ibm_correct(self, *args):
        KB.correct(*args, numba.get_num_threads())

    def ibm_spread(self, F_, dV, i0, wts, porder, pstart, origin, extent, order, starts, z_periodic, bn, field):
        nt = numba.get_num_threads()
        KB.spread_slabs(F_, dV, i0, wts, porder, pstart, origin, extent, order, starts, z_periodic, bn, field,
                        KB.slab_width(field.shape[1], bn, z_periodic, nt), nt)
