"""The CUDA emitter of the D3Q19 stream-collide (solver/backends/kernels/trt.py: the cell update,
written once for both targets): one thread per cell, specialised like the CPU's kernel to the grid
shape (the cell's coordinates from its flat index by divisions by literals, which the compiler
turns into multiplications), the forcing mode (a scene without forces computes no forcing terms),
the dtype (a float32 lattice computes in float32, as on the CPU) and the relaxation rates.

Storage as on the CPU: h[q, z, y, x], x contiguous, so the 32 threads of a warp read and write 32
neighbouring cells of one population (coalesced). Each population is pulled from its neighbour
(solver/backends/cuda/fluid.py::pull: periodic in x and y, periodic or halfway bounce-back with
Ladd's moving-wall term in z) and the force field read in the same pass: one read and one write of
each population per cell update.
"""
from __future__ import annotations

from ..kernels import generated
from ..kernels.trt import module

GENERATOR_VERSION = "1"
KERNELS = ("stream_collide",)  # what each generated module defines (solver/ptxcheck.py checks them all)


def _load(q):
    return f"DT(pull(h_in, {q}, x, y, z, NX, NY, NZ, z_periodic, ubx, uby, utx, uty))"


def _field(a):
    return f"DT(field[{a}, z, y, x])"


def _store(q):
    return f"h_out[{q}, z, y, x]"


def generate(shape: tuple[int, int, int], force: str, dtype: str, omega_p: float, omega_m: float) -> str:
    """Source of a module with the kernel `stream_collide` specialised to shape = (nx, ny, nz), the
    forcing mode, the dtype and the two relaxation rates."""
    imports = ["import numpy as np", "from numba import cuda", "from solver.backends.cuda.fluid import pull"]
    kernel = [
        "    i = cuda.grid(1)",
        "    if i >= PLANE:",
        "        return",
        "    x = i % NX",
        "    y = (i // NX) % NY",
        "    z = i // (NX * NY)",
        "    gx = DT(g0)",
        "    gy = DT(g1)",
        "    gz = DT(g2)",
    ]
    return module("solver/backends/cuda/codegen.py", GENERATOR_VERSION, shape, force, dtype, omega_p, omega_m, imports,
                  "@cuda.jit", "h_in, h_out, z_periodic, ubx, uby, utx, uty, g0, g1, g2, field", kernel, 4, _load,
                  _field, _store)


# the kernel of a specialisation (compiled by numba-cuda at its first launch):
# stream_collide_kernel(shape, force, dtype, omega_p, omega_m)
stream_collide_kernel = generated.specialised(generate, "cuda_d3q19")
