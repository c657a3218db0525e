"""The CUDA backend: numba-cuda kernels on an NVIDIA GPU (fluid.py, codegen.py, ibm.py, reduce.py,
memory.py: the same files as solver/backends/cpu/). The lattice, the force field, the moments and the
surface points live on the GPU; the spheres stay on the host (their update is a fraction of a
millisecond for the paper's 286), so each step sends their centres and velocities over and brings
the force and torque on them back, in one place (solver/ibm.py). Kernel launches return at once:
the host's particle update of step n runs while the GPU streams and collides step n (the fluid
step needs only the force field that the forcing of step n left), and the next forcing's
transfer waits for the GPU.

Under NUMBA_ENABLE_CUDASIM=1 numba-cuda's simulator runs these kernels on the CPU: that is how
tests/cuda_sim checks them against the CPU backend on a machine without a GPU.
"""
from __future__ import annotations

import numpy as np
from numba import cuda

from . import fluid as F
from . import ibm as K
from . import memory, reduce
from .codegen import stream_collide_kernel
from .forcing import DeviceForcing

TPB = 128  # threads per block


def _blocks(n: int) -> int:
    return max(1, (int(n) + TPB - 1) // TPB)


def _walls_and_force(uwall, g):
    """The scalars the kernels take for the wall velocities (2, 3) and the body force (3,)."""
    return (float(uwall[0, 0]), float(uwall[0, 1]), float(uwall[1, 0]), float(uwall[1, 1]),
            float(g[0]), float(g[1]), float(g[2]))


class CudaBackend:
    """The methods of solver/backends/cpu.CpuBackend, on device arrays."""

    name = "cuda"
    memory = memory

    # ---------------------------------------------------------------- arrays
    def empty(self, shape, dtype=np.float64):
        return cuda.device_array(shape, dtype=dtype)

    def zeros(self, shape, dtype=np.float64):
        return cuda.to_device(np.zeros(shape, dtype=dtype))

    def to_device(self, a, dtype=np.float64):
        return cuda.to_device(np.ascontiguousarray(a, dtype=dtype))

    def to_host(self, a):
        return a.copy_to_host() if hasattr(a, "copy_to_host") else a

    def copy_into(self, dst, src):
        if np.isscalar(src):
            flat = dst.reshape(dst.size)
            memory.fill[_blocks(dst.size), TPB](flat, src)
        else:
            dst.copy_to_device(np.ascontiguousarray(src, dtype=dst.dtype))

    def synchronize(self):
        cuda.synchronize()

    def describe(self) -> str:
        try:
            name = cuda.get_current_device().name
        except Exception:  # the simulator's device has no real name
            return "cuda (simulator)"
        return f"cuda ({name.decode() if isinstance(name, bytes) else name})"

    # ---------------------------------------------------------------- fluid
    def stream_collide(self, shape, force, dtype, omega_p, omega_m):
        nx, ny, nz = (int(n) for n in shape)
        kern = stream_collide_kernel(shape, force, dtype, omega_p, omega_m)[_blocks(nx * ny * nz), TPB]

        def step(h_in, h_out, z_periodic, uwall, g, field):
            kern(h_in, h_out, bool(z_periodic), *_walls_and_force(uwall, g), field)

        return step

    def moments(self, h, z_periodic, uwall, g, use_field, field, rho, u):
        F.moments[_blocks(rho.size), TPB](h, bool(z_periodic), *_walls_and_force(uwall, g), bool(use_field),
                                          field, rho, u)

    def equilibrium(self, rho, u, h):
        F.equilibrium[_blocks(rho.size), TPB](rho, u, h)

    def stability(self, rho, u, umax) -> int:
        bad = cuda.to_device(np.zeros(1, dtype=np.int64))
        reduce.stability[_blocks(rho.size), TPB](rho, u, float(umax) ** 2, bad)
        return int(bad.copy_to_host()[0])

    def total(self, h) -> float:
        return reduce.total(h)

    # ---------------------------------------------------------------- immersed boundary
    def surface_state(self, xc, vc, wc, normals, radius, X, Us):
        K.surface_state[_blocks(X.shape[0]), TPB](xc, vc, wc, normals, float(radius), X, Us)

    def support_weights(self, X, kind, i0, wts):
        K.support_weights[_blocks(X.shape[0]), TPB](X, int(kind), i0, wts)

    def bucket_by_plane(self, i0, m, nz, z_periodic, order, starts):
        """Nothing to do: the atomics of `spread` need no ordering of the points."""

    def clear_marked(self, mask, field, aux):
        K.clear_marked[_blocks(mask.size), TPB](mask, field, aux)

    def mark_supports(self, i0, m, z_periodic, mask):
        K.mark_supports[_blocks(i0.shape[0]), TPB](i0, int(m), bool(z_periodic), mask)

    def velocity_at_marked(self, h, mask, z_periodic, uwall, g, u_out):
        K.velocity_at_marked[_blocks(mask.size), TPB](h, mask, bool(z_periodic), *_walls_and_force(uwall, g), u_out)

    def spread(self, F, dV, i0, wts, z_periodic, order, starts, field):
        K.spread[_blocks(i0.shape[0]), TPB](F, float(dV), i0, wts, bool(z_periodic), field)

    def interpolate(self, u, aux, i0, wts, z_periodic, out, out_aux):
        K.interpolate[_blocks(i0.shape[0]), TPB](u, aux, i0, wts, bool(z_periodic), out, out_aux)

    def correction(self, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF):
        K.correction[_blocks(Us.shape[0]), TPB](Us, Ustar, Uf, float(half_inv_rho), float(two_rho), scale, FL, dF)

    def sphere_totals(self, FL, dV, normals, radius, F, T):
        K.sphere_totals[_blocks(F.shape[0]), TPB](FL, float(dV), normals, float(radius), F, T)

    def row_scale(self, fraction, rows, scale):
        K.row_scale[_blocks(scale.shape[0]), TPB](float(fraction), rows, scale)

    def residual(self, Us, Ustar, Uf, half_inv_rho) -> float:
        return reduce.residual(Us, Ustar, Uf, half_inv_rho)

    # ---------------------------------------------------------------- the forcing step, shaped for the device
    def sphere_forcing(self, boundary, n_spheres, fluid):
        """The forcing of `boundary` (solver.ibm.SphereBoundary) for n_spheres on fluid's grid,
        with its own work arrays and launches (forcing.py); its .force() is the boundary's."""
        return DeviceForcing(boundary, n_spheres, fluid)
