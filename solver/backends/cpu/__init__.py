"""The CPU backend: numba kernels on host arrays, in parallel over the machine's cores
(codegen.py: the stream-collide, emitted from the cell of ../kernels/trt.py; fluid.py: its row
gather, moments, equilibrium; forcing.py and ibm_blocks.py: the immersed boundary's step on
per-sphere blocks, the runs' forcing; ibm.py and points.py: the point-by-point
forcing's kernels and the operations its reference calls;
reduce.py: stability, a sample's sums, mass, residual; memory.py: the bench's STREAM copies).
solver/backends/cuda/ holds the same files for a GPU."""
from __future__ import annotations

import numba
import numpy as np

from . import fluid as F
from . import memory, reduce
from .codegen import stream_collide_kernel
from .lattice import flat, lattice
from .forcing import BlockForcing
from .points import CpuPoints


class CpuBackend:
    """Every per-step compute of a run: the fluid (solver/fluid.py) and the immersed boundary
    (solver/ibm.py) call these and nothing else, so a backend is swapped by the scene's
    run.backend alone. Arrays are numpy arrays; host and device are the same memory."""

    name = "cpu"
    memory = memory

    # ---------------------------------------------------------------- arrays
    def empty(self, shape, dtype=np.float64):
        return np.empty(shape, dtype=dtype)

    def zeros(self, shape, dtype=np.float64):
        return np.zeros(shape, dtype=dtype)

    def lattice(self, shape, dtype=np.float64):
        """An uninitialised population array (nq, nz, ny, nx), its planes a page-multiple apart (lattice.py)."""
        return lattice(shape, dtype)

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
        kernel = stream_collide_kernel(shape, force, dtype, omega_p, omega_m)
        views = {}  # id -> (lattice, its flat view): a fluid steps between the same two lattices

        def step(h_in, h_out, z_periodic, uwall, g, field):
            v = views.get(id(h_out))
            if v is None or v[0] is not h_out:
                if len(views) >= 2:
                    views.clear()
                v = views[id(h_out)] = (h_out, flat(h_out))
            kernel(h_in, v[1], z_periodic, uwall, g, field)
        return step

    def moments(self, h, z_periodic, uwall, g, use_field, field, rho, u):
        F.moments(h, z_periodic, uwall, g, use_field, field, rho, u)

    def equilibrium(self, rho, u, h):
        F.equilibrium(rho, u, h)

    def stability(self, rho, u, umax) -> int:
        return reduce.stability(rho, u, umax)

    def total(self, h) -> float:
        return reduce.total(h)

    def sample(self, h, rho, u, solid) -> dict:
        return reduce.sample(h, rho, u, solid)

    def y_plane(self, rho, u, j):
        return reduce.y_plane(rho, u, j)

    # ---------------------------------------------------------------- the forcing step, on blocks
    # the reference forcing's operations, one over all points at a time (points.py)
    points = CpuPoints()

    def sphere_forcing(self, boundary, n_spheres, fluid):
        """The forcing of `boundary` (solver.ibm.SphereBoundary) for n_spheres on fluid's grid,
        with its own work arrays, on per-sphere blocks (forcing.py); its .force() is the boundary's."""
        return BlockForcing(boundary, n_spheres, fluid)
