"""The shared kernel bodies (solver/backends/kernels) as CUDA device functions."""
from __future__ import annotations

import types

from numba import config, cuda
from numba.core.registry import CPUDispatcher


def _python(fn):
    """The Python function of the `@njit` body fn, calling the Python functions of the bodies it
    calls (recursively): under the simulator a kernel runs as Python, and a body it calls must
    too, since a compiled CPU function cannot take the simulator's device arrays."""
    py = fn.py_func
    calls = {n: v for n, v in py.__globals__.items() if n in py.__code__.co_names and isinstance(v, CPUDispatcher)}
    if not calls:
        return py
    g = dict(py.__globals__)
    g.update({n: _python(v) for n, v in calls.items()})
    return types.FunctionType(py.__code__, g, py.__name__, py.__defaults__, py.__closure__)


@cuda.jit(device=True)
def atomic_add(field, c, k, j, i, v):
    """kernels/ibm.py::add on a GPU: points of overlapping supports add to a node concurrently."""
    cuda.atomic.add(field, (c, k, j, i), v)


def body(fn, **swaps):
    """The `@njit` body `fn` compiled as a CUDA device function from the same Python source
    (its py_func), inlined into the kernels that call it as the CPU loops inline it. On a GPU
    numba-cuda compiles the bodies it calls in turn as device functions too; under the simulator
    they are swapped for their Python functions (`_python`). swaps: names of the body's globals
    to replace by device functions of the GPU's own (e.g. add=atomic_add)."""
    py = _python(fn) if config.ENABLE_CUDASIM else fn.py_func
    if swaps:
        g = dict(py.__globals__)
        g.update(swaps)
        py = types.FunctionType(py.__code__, g, py.__name__, py.__defaults__, py.__closure__)
    return cuda.jit(device=True, inline="always")(py)
