"""The CUDA backend: numba-cuda kernels on an NVIDIA GPU (fluid.py, codegen.py, forcing.py, ibm.py,
points.py, reduce.py, memory.py: the same files as solver/backends/cpu/; launch.py: how launches
are sized). The lattice, the force field, the moments and the surface points live on the GPU;
the spheres stay on the host (their update is a fraction of a millisecond for the paper's 286), so
each step sends their centres and velocities over and brings the force and torque on them back,
in one place (solver/ibm.py). Kernel launches return at once:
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
from . import memory, reduce
from .codegen import stream_collide_kernel
from .forcing import DeviceForcing
from .launch import TPB, blocks, walls_and_force
from .points import CudaPoints


class CudaBackend:
    """solver/backends/protocol.py: Backend, on device arrays."""

    name = "cuda"
    memory = memory

    def __init__(self):
        self._red = reduce.Reductions()  # its device arrays are made on first use, per grid

    # ---------------------------------------------------------------- arrays
    def empty(self, shape, dtype=np.float64):
        return cuda.device_array(shape, dtype=dtype)

    def zeros(self, shape, dtype=np.float64):
        return cuda.to_device(np.zeros(shape, dtype=dtype))

    def lattice(self, shape, dtype=np.float64):
        """An uninitialised population array (nq, nz, ny, nx): a plain device array (the CPU's page
        padding is against a CPU core's store-to-load address check)."""
        return cuda.device_array(shape, dtype=dtype)

    def to_device(self, a, dtype=np.float64):
        return cuda.to_device(np.ascontiguousarray(a, dtype=dtype))

    def to_host(self, a):
        return a.copy_to_host() if hasattr(a, "copy_to_host") else a

    def copy_into(self, dst, src):
        if np.isscalar(src):
            flat = dst.reshape(dst.size)
            memory.fill[blocks(dst.size), TPB](flat, src)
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
        kern = stream_collide_kernel(shape, force, dtype, omega_p, omega_m)[blocks(nx * ny * nz), TPB]

        def step(h_in, h_out, z_periodic, uwall, g, field):
            kern(h_in, h_out, bool(z_periodic), *walls_and_force(uwall, g), field)

        return step

    def moments(self, h, z_periodic, uwall, g, use_field, field, rho, u):
        F.moments[blocks(rho.size), TPB](h, bool(z_periodic), *walls_and_force(uwall, g), bool(use_field),
                                          field, rho, u)

    def equilibrium(self, rho, u, h):
        F.equilibrium[blocks(rho.size), TPB](rho, u, h)

    # ---------------------------------------------------------------- reductions, on the device (reduce.py)
    def stability(self, rho, u, umax) -> int:
        return self._red.stability(rho, u, umax)

    def total(self, h) -> float:
        return self._red.total(h)

    def sample(self, h, rho, u, solid) -> dict:
        return self._red.sample(h, rho, u, solid)

    def y_plane(self, rho, u, j):
        return self._red.y_plane(rho, u, j)

    # ---------------------------------------------------------------- the forcing step, shaped for the device
    # the reference forcing's operations, one over all points at a time (points.py)
    points = CudaPoints()

    def sphere_forcing(self, boundary, n_spheres, fluid):
        """The forcing of `boundary` (solver.ibm.SphereBoundary) for n_spheres on fluid's grid,
        with its own work arrays and launches (forcing.py); its .force() is the boundary's."""
        return DeviceForcing(boundary, n_spheres, fluid)
