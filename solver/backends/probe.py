"""Which backends this machine can run, asked without loading the compute stack for the CPU: a
scene check (solver/scene.py) calls `problem` for the backend a scene names, and only a scene
that names cuda makes it ask numba-cuda whether a GPU is there."""
from __future__ import annotations

import importlib
import os

from ..config.enums import Backend, values

BACKENDS = tuple(values(Backend))  # the scene schema's run.backend values (config/enums.py)


def cuda_status() -> tuple[bool, str]:
    """(usable, what was found): a GPU that numba-cuda sees, or its simulator when
    NUMBA_ENABLE_CUDASIM=1 (kernels run on the CPU, for tests)."""
    try:
        # loaded by name: only a scene that asks for cuda pays for importing numba-cuda
        cuda = importlib.import_module("numba.cuda")
    except ImportError as exc:
        return False, f"numba-cuda is not installed ({exc}); pip install numba-cuda (see environment.txt)"
    if os.environ.get("NUMBA_ENABLE_CUDASIM") == "1":
        return True, "the numba-cuda simulator (NUMBA_ENABLE_CUDASIM=1: kernels run on the CPU)"
    if cuda.is_available():
        return True, f"GPU {cuda.get_current_device().name}"
    return False, "numba-cuda finds no CUDA GPU on this machine (numba.cuda.is_available() is False)"


def problem(name: str) -> str | None:
    """Why the backend cannot run here, or None."""
    if name not in BACKENDS:
        return f"'run.backend' = {name!r} is not a backend; allowed: {', '.join(BACKENDS)}"
    if name == "cuda":
        ok, found = cuda_status()
        if not ok:
            return f"'run.backend' = cuda: {found}; allowed here: cpu"
    return None
