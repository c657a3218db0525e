"""The CPU emitter of the D3Q19 stream-collide (solver/backends/kernels/trt.py: the cell update,
written once for both targets).

Each (z, y) row is first gathered (solver/backends/cpu/fluid.py::_gather_row) into a row buffer,
which turns the periodic / bounce-back streaming into contiguous copies, then the generated cell
runs in a loop over x that LLVM vectorizes: one read and one write of each population per cell
update (304 bytes in float64). Two things make that vectorization happen in numba, which has no
`restrict`:
- the kernel is specialised to the grid shape (nx, ny, nz are literals), so the 19 output
  streams and the 19 row-buffer rows are at constant distances and LLVM's loop-access analysis
  needs one run-time overlap check instead of hundreds;
- the stores and the force field's loads use flat, unsigned indices: numba then skips its
  negative-index wraparound select, which would otherwise stop LLVM from vectorizing them.
The kernel reads h_in as the lattice's 4-D array and writes h_out through its memory as one
1-D array (lattice.py: flat; the backend's stream_collide passes it), the populations' planes
a page-multiple q stride apart (lattice.py says why).
The force field is read in the lattice's dtype, so that a float32 lattice does not compute its
forcing in float64.
"""
from __future__ import annotations

import numpy as np

from ..kernels import generated
from ..kernels.trt import module
from .lattice import q_stride

# Below this many cells a step takes microseconds and the cost of waking the thread pool (and,
# on a busy machine, of waiting for a descheduled thread at the barrier) dominates: such
# grids get a serial kernel.
PARALLEL_MIN_CELLS = 16384
GENERATOR_VERSION = "9"


def _load(q):
    return f"buf[{q}, x]"


def _field(a):
    return f"DT(fv[np.uint64(row + {a} * PLANE + x)])"


def _stores(stride: int):
    """The cell's store of population q: h_out is the lattice's memory as one array (lattice.py:
    flat), population q's plane q * stride elements from the first."""
    return lambda q: "ho[np.uint64(row + x)]" if q == 0 else f"ho[np.uint64(row + {q * stride} + x)]"


def generate(shape: tuple[int, int, int], force: str, dtype: str, omega_p: float, omega_m: float) -> str:
    """Source of a module with `stream_collide` specialised to shape = (nx, ny, nz), the
    forcing mode, the dtype and the two relaxation rates."""
    nx, ny, nz = (int(n) for n in shape)
    stride = q_stride(nx, ny, nz, np.dtype(dtype).itemsize)
    imports = ["import numpy as np", "from numba import njit, prange",
               "from solver.backends.cpu.fluid import _gather_row", "from solver.lattice import W"]
    parallel = nx * ny * nz >= PARALLEL_MIN_CELLS
    decorator = f"@njit(parallel={parallel}, boundscheck=False, fastmath={{'contract'}}, cache=True)"
    kernel = [
        "    gx = DT(g[0])",
        "    gy = DT(g[1])",
        "    gz = DT(g[2])",
        "    ho = h_out",
        "    fv = field.reshape(-1)",
        "    for zz in prange(NZ):",
        "        z = np.int64(zz)",
        "        buf = np.empty((19, NX), dtype=DT)",
        "        for yy in range(NY):",
        "            y = np.int64(yy)",
        "            _gather_row(h_in, z, y, buf, z_periodic, uwall)",
        "            row = (z * NY + y) * NX",
        "            for x in range(NX):",
    ]
    return module("solver/backends/cpu/codegen.py", GENERATOR_VERSION, shape, force, dtype, omega_p, omega_m, imports,
                  decorator, "h_in, h_out, z_periodic, uwall, g, field", kernel, 16, _load, _field, _stores(stride))


# the compiled kernel of a specialisation: stream_collide_kernel(shape, force, dtype, omega_p, omega_m)
stream_collide_kernel = generated.specialised(generate, "d3q19")
