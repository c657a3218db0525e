"""Generated kernel modules (solver/backends/kernels/trt.py and its emitters): each specialisation's
source is written once as a module under the kernel cache directory and imported from there, so
that the compilers' on-disk caches (numba's cache=True) spare later processes the compilation and
a tool in another process (solver/ptxcheck.py) can load the very module a run launched."""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

from ...contract.files import write_text


def cache_dir() -> Path:
    d = os.environ.get("DERKSEN_KERNEL_CACHE")
    return Path(d) if d else Path.home() / ".cache" / "derksen-lbm" / "kernels"


def load(src: str, stem: str):
    """The module of source `src`, written as cache_dir()/<stem>_<digest>.py (atomically, so that
    concurrent runs never import half a file) unless it is there, and imported once per process."""
    digest = hashlib.sha1(src.encode()).hexdigest()[:16]
    name = f"solver_generated_{stem}_{digest}"
    if name in sys.modules:
        return sys.modules[name]
    d = cache_dir()
    d.mkdir(parents=True, exist_ok=True)
    path = d / f"{stem}_{digest}.py"
    if not path.exists() or path.read_text() != src:
        write_text(src, path)
    return load_path(path, name)


def specialised(generate, stem: str, name: str = "stream_collide"):
    """The function (shape, force, dtype, omega_p, omega_m) -> the kernel `name` of the module that
    generate(shape, force, dtype, omega_p, omega_m) writes (solver/backends/*/codegen.py), each
    specialisation generated and imported once per process."""
    made: dict = {}

    def kernel(shape, force: str, dtype: str, omega_p: float, omega_m: float):
        key = (tuple(int(n) for n in shape), force, dtype, float(omega_p), float(omega_m))
        if key not in made:
            made[key] = getattr(load(generate(*key), stem), name)
        return made[key]
    return kernel


def load_path(path, name: str | None = None):
    """Import the generated module at `path` (as `name`, default its stem's module name)."""
    path = Path(path)
    name = name or f"solver_generated_{path.stem}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod
