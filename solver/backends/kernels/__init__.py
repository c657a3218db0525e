"""Kernel bodies written once for both targets: per-point and per-cell functions of scalars and
arrays, decorated `@njit`, that the CPU kernels (solver/backends/cpu) inline into their loops
and the CUDA kernels (solver/backends/cuda) compile as device functions from the same Python
source (solver/backends/cuda/device.py, `body`: numba-cuda's `cuda.jit(device=True)` of the
function's py_func).

What a body may do, so that both targets and numba-cuda's simulator can run it:
- no allocation (no np.empty: a CUDA device function cannot allocate; the loops pass scratch
  arrays in, per block of points on the CPU and `cuda.local.array` on the GPU);
- call other bodies freely: on a GPU numba-cuda compiles a called `@njit` function as a device
  function (`CUDATypingContext.resolve_value_type`, checked offline for sm_90 by
  solver/ptxcheck.py); under the simulator, where a kernel runs as Python, `body` swaps each
  called body for its Python function, since a compiled CPU function cannot take the simulator's
  device arrays;
- read the lattice's tables (tables.py) as globals, which both targets freeze as constants.

The lattice-Boltzmann cell update is written once too, as a code generator (trt.py) whose output
each backend's emitter (cpu/codegen.py, cuda/codegen.py) wraps in its loop; generated.py writes
and imports the generated modules.

The loops that call them, and how work is split (threads and chunks on the CPU, one thread per
point, node or sphere and atomics on the GPU), stay in each backend.
"""
