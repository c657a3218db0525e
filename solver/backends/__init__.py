"""Compute backends, one package each with the same file names (fluid.py, ibm.py, reduce.py,
memory.py), so a reader compares them side by side: `cpu` (numba on the host's cores, the
default) and `cuda` (numba-cuda on an NVIDIA GPU). A scene picks one with run.backend."""
from __future__ import annotations

from ..errors import SceneError
from .probe import BACKENDS, problem

_made: dict = {}


def get_backend(name: str = "cpu"):
    """The backend object of that name (one per process); refuses an unknown or unavailable one
    with SceneError (exit code 2 on the command line), before anything runs on it."""
    if name in _made:
        return _made[name]
    why = problem(name)
    if why:
        raise SceneError(why)
    if name == "cpu":
        from .cpu import CpuBackend as B
    else:
        from .cuda import CudaBackend as B
    _made[name] = B()
    return _made[name]


__all__ = ["BACKENDS", "get_backend", "problem"]
