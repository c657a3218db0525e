"""The CUDA backend compiled for a GPU on a machine without one: every kernel that a short coupled
scene launches, compiled to PTX for a compute capability (default 9.0, the H100) with the CUDA
toolkit's NVVM (the wheels of config/gpu/requirements.txt), no GPU or driver needed.

Two steps in two processes, since numba-cuda's simulator is chosen when numba is imported:
- `record` (under NUMBA_ENABLE_CUDASIM=1): the scene runs a few steps on the cuda backend, with
  sampling and the stability check, a float32 fluid step and the memory kernels (the bench's
  copy, the fill) beside it; each kernel launch is noted with the numba types of its arguments;
- `compile` (simulator off): each kernel's Python function is compiled for each signature noted,
  with cuda.compile_ptx, so the shared bodies (solver/backends/kernels) become device functions
  exactly as on a GPU.
It shows that the kernels compile for the device; not that they run, nor how fast (the device
check does that on a GPU: config/gpu/check.py).

    python -m solver.ptxcheck OUT [--cc 9.0]     # OUT/launches.json, OUT/ptx.json; exit 0: all
                                                 # compiled, 1: some did not, 3: no toolkit here
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from .backends.kernels.generated import load_path

# the modules of emitted kernels (solver/backends/kernels/generated.py names them so), and the
# emitter whose kernels they hold
GENERATED = "solver_generated_"
EMITTER = "solver.backends.cuda.codegen"

# a free sphere settling onto a fixed one and a third beside them, between moving walls: the
# forcing step's kernels (row-sum scaling, one iteration), collisions and lubrication within two
# steps (the point-by-point reference forcing is launched beside it: record)
SCENE = "sphere_shear"
SCENE_SET = [
    "domain.nx=12", "domain.ny=12", "domain.nz=16", "particles.radius=3.0", "particles.gravity=[0, 0, -2e-5]",
    "walls.top.velocity=[0.01, 0.0]", "initial.kind=shear", "particles.collisions.enabled=true",
    "particles.lubrication.enabled=true", "particles.ibm.iterations=1", "particles.ibm.scaling=row_sum",
    "particles.spheres=[{kind: fixed, position: [6, 6, 3]}, {kind: free, position: [6, 6, 9.1]},"
    " {kind: free, position: [11, 9.4, 9.1]}]",
    "run.steps=2", "output.interval=1", "limits.check_interval=1", "run.backend=cuda",
]


def _describe(a) -> list:
    """The numba type of a kernel argument as JSON: ["array", dtype, ndim, layout] or [scalar]."""
    import numpy as np

    arr = getattr(a, "_ary", a)  # the simulator's device array wraps a numpy array
    if isinstance(arr, np.ndarray):
        return ["array", arr.dtype.name, arr.ndim, "C" if arr.flags.c_contiguous else "A"]
    if isinstance(a, (bool, np.bool_)):
        return ["boolean"]
    if isinstance(a, int):
        return ["int64"]
    if isinstance(a, float):
        return ["float64"]
    if isinstance(a, np.generic):
        return [a.dtype.name]
    return ["unknown", type(a).__name__]


def record(out: Path) -> dict:
    """Under the simulator: run the scene and the extras, noting every launch (module docstring)."""
    from numba.cuda.simulator.kernel import FakeCUDAKernel

    seen: dict = {}
    old = FakeCUDAKernel.__call__

    def call(self, *args):
        from numba.cuda.simulator import kernel as sim

        if not (self._device or sim._kernel_context):
            key = f"{self.fn.__module__}:{self.fn.__name__}"
            sig = [_describe(a) for a in args]
            if self.fn.__module__.startswith(GENERATED):
                # an emitted kernel (solver/backends/cuda/codegen.py): one module per specialisation,
                # named by the file the compile step imports again
                key = f"{EMITTER}:{self.fn.__name__}"
                sig = [["module", self.fn.__code__.co_filename]] + sig
            if sig not in seen.setdefault(key, []):
                seen[key].append(sig)
        return old(self, *args)

    FakeCUDAKernel.__call__ = call
    try:
        import numpy as np

        from .backends import get_backend
        from .config.settings import Forcing
        from .fluid import Fluid
        from .ibm import SphereBoundary
        from .run.loop import run_scene
        from .scene import load_scene

        run_scene(load_scene(SCENE, SCENE_SET), progress=False)
        f32 = Fluid((6, 5, 7), 0.1, dtype="float32", z_periodic=True, body_force=(1e-5, 0.0, 0.0), backend="cuda")
        f32.step(1)
        f32.sample(np.zeros((7, 5, 6), dtype=np.uint8))  # a sample of float32 populations, with a solid mask
        # the point-by-point forcing, the device step's reference, with and without row-sum scaling
        fl = Fluid((12, 10, 12), 0.1, force_field=True, backend="cuda")
        fl.mass()  # the mass alone, as the stability probes ask for it, and the mid-plane snapshot
        fl.y_plane(5)
        for section in ({"iterations": 2}, {"iterations": 1, "scaling": "row_sum"}):
            ib = SphereBoundary(2.6, Forcing.from_section(section), blocks=False)
            ib.force(fl, np.array([[5.3, 4.9, 3.2]]), np.array([[0.004, 0.0, 0.0]]), np.array([[0.0, 0.001, 0.0]]))
        B = get_backend("cuda")
        a, b = B.to_device(np.ones(256)), B.zeros(256)
        B.memory.copy[2, 128](a, b)  # the bench's bandwidth copy
        B.memory.fill[2, 128](b, 0.0)
    finally:
        FakeCUDAKernel.__call__ = old
    Path(out).mkdir(parents=True, exist_ok=True)
    (Path(out) / "launches.json").write_text(json.dumps(seen, indent=1, sort_keys=True))
    return seen


def defined_kernels() -> list[str]:
    """Every kernel (not device function) of the cuda backend's modules, and those its emitter
    generates (EMITTER:name), as module:name."""
    import importlib

    names = [f"{EMITTER}:{k}" for k in importlib.import_module(EMITTER).KERNELS]
    for m in ("fluid", "forcing", "ibm", "reduce", "memory"):
        mod = importlib.import_module(f"solver.backends.cuda.{m}")
        for name, k in vars(mod).items():
            fn = getattr(k, "py_func", None)
            device = getattr(k, "_device", None)
            if device is None:
                device = getattr(k, "targetoptions", {}).get("device", False)
            if fn is not None and fn.__module__ == mod.__name__ and not device:
                names.append(f"{mod.__name__}:{name}")
    return sorted(names)


def _numba_type(d: list):
    from numba import types

    if d[0] == "array":
        return types.Array(getattr(types, d[1]), int(d[2]), d[3])
    if d[0] == "unknown":
        raise TypeError(f"an argument of type {d[1]} has no numba type here")
    return getattr(types, d[0])


def compile_all(launches: dict, cc: tuple[int, int]) -> dict:
    """cuda.compile_ptx of every recorded kernel and signature for compute capability cc."""
    import importlib

    import numba.cuda.dispatcher as disp
    from numba import cuda

    class _Device:  # compiling a device function asks the current device for its capability
        compute_capability = cc

    report, old = {}, disp.get_current_device
    disp.get_current_device = lambda: _Device()
    try:
        for key, sigs in sorted(launches.items()):
            mod, name = key.split(":")
            r = {"signatures": len(sigs), "ok": True, "ptx_bytes": 0}
            for sig in sigs:
                try:
                    if sig[0][0] == "module":  # an emitted kernel: the module the run launched it from
                        k = getattr(load_path(sig[0][1]), name)
                        sig = sig[1:]
                    else:
                        k = getattr(importlib.import_module(mod), name)
                    ptx, _ = cuda.compile_ptx(k.py_func, tuple(_numba_type(d) for d in sig), cc=cc,
                                              fastmath=bool(k.targetoptions.get("fastmath", False)))
                    r["ptx_bytes"] += len(ptx)
                    r["ptx_version"] = next((ln.split()[1] for ln in ptx.splitlines() if ln.startswith(".version")), "?")
                except Exception as e:  # noqa: BLE001  (the report names every failure)
                    r["ok"] = False
                    r.setdefault("errors", []).append(f"{type(e).__name__}: {str(e).splitlines()[0][:300]}")
            report[key] = r
    finally:
        disp.get_current_device = old
    return report


def _probe(x):
    x[0] = 1.0


def toolkit_problem() -> str:
    """'' when a kernel compiles to PTX here (NVVM and NVRTC found), else why not and the remedy."""
    try:
        from numba import cuda, float64

        cuda.compile_ptx(_probe, (float64[::1],), cc=(9, 0))
        return ""
    except Exception as e:  # noqa: BLE001
        return (f"the CUDA toolkit's compilers are not found here ({type(e).__name__}: {str(e).splitlines()[0][:200]}); "
                "install the GPU wheels (python -m pip install -r config/gpu/requirements.txt), or put them on "
                "PYTHONPATH and their nvidia/cu13/lib on LD_LIBRARY_PATH")


def main(argv=None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m solver.ptxcheck", description=__doc__.split("\n\n")[0])
    p.add_argument("out", type=Path)
    p.add_argument("--cc", default="9.0", help="compute capability, major.minor (default 9.0: H100)")
    p.add_argument("--record-only", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.record_only:
        record(args.out)
        return 0
    if os.environ.get("NUMBA_ENABLE_CUDASIM") == "1":
        print("ptxcheck: run it without NUMBA_ENABLE_CUDASIM (it starts the simulator itself)", file=sys.stderr)
        return 2
    why = toolkit_problem()
    if why:
        print(f"ptxcheck: {why}", file=sys.stderr)
        return 3
    env = dict(os.environ, NUMBA_ENABLE_CUDASIM="1")
    r = subprocess.run([sys.executable, "-m", "solver.ptxcheck", str(args.out), "--record-only"], env=env)
    if r.returncode:
        return r.returncode
    launches = json.loads((args.out / "launches.json").read_text())
    cc = tuple(int(v) for v in args.cc.split("."))
    kernels = compile_all(launches, cc)
    never = sorted(set(defined_kernels()) - set(launches))
    summary = {"cc": args.cc, "all_ok": all(k["ok"] for k in kernels.values()), "kernels": kernels,
               "never_launched": never}
    (args.out / "ptx.json").write_text(json.dumps(summary, indent=1, sort_keys=True))
    bad = [k for k, v in kernels.items() if not v["ok"]]
    print(f"ptxcheck: {len(kernels) - len(bad)} of {len(kernels)} kernels compile for sm_{args.cc.replace('.', '')}"
          + (f"; failed: {', '.join(bad)}" if bad else "") + (f"; never launched: {', '.join(never)}" if never else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
