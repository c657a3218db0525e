"""What a GPU machine is asked in its short sitting (config/gpu/check.py runs these as steps):

- `smoke`: numba-cuda on this device without the solver: versions, one kernel compiled and run,
  float64 atomics summed exactly, the cost of a kernel launch (with no and with eight array
  arguments) and of host-device copies of the spheres' state (286 x 3 float64) and of one lattice
  plane; `python -m solver.devicecheck smoke OUT`.
- `profile`: a coupled scene on the cuda backend (case B at the paper's settings by default) for
  a few hundred steps: the seconds of each operator per step (Stepper.timed), the kernels
  launched and the host-device transfers per step (counted on numba-cuda's API), and what a
  sample of the time series and a checkpoint cost; `python -m solver.devicecheck profile OUT`.

Each writes a JSON file into OUT as it goes (a killed step leaves what it found). Under
NUMBA_ENABLE_CUDASIM=1 both run on numba-cuda's simulator at tiny sizes, which is how the tests
check them without a GPU.
"""
from __future__ import annotations

import contextlib
import json
import os
import sys
import time
import traceback
from collections.abc import Mapping
from pathlib import Path

import numpy as np
from numba import cuda

SIM = os.environ.get("NUMBA_ENABLE_CUDASIM") == "1"


# the smoke test's kernels, at module level (the simulator runs a kernel with its module's
# `cuda`, not a closure's)
@cuda.jit
def add_one(a):
    i = cuda.grid(1)
    if i < a.size:
        a[i] += 1.0


@cuda.jit
def atomic_sum(vals, out):
    i = cuda.grid(1)
    if i < vals.size:
        cuda.atomic.add(out, 0, vals[i])


@cuda.jit
def empty():
    pass


@cuda.jit
def eight(a, b, c, d, e, f, g, h):
    pass


class Report:
    """A JSON file that is rewritten after every entry (a step killed half-way keeps the rest)."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self.data: dict = {}

    def attempt(self, name: str, fn):
        t = time.perf_counter()
        try:
            self.data[name] = fn()
        except Exception:
            self.data[name] = "ERROR " + traceback.format_exc()[-1500:]
        self.data.setdefault("_seconds", {})[name] = time.perf_counter() - t
        self.path.write_text(json.dumps(self.data, indent=1, default=str))
        return self.data[name]


def _best(fn, repeats: int) -> float:
    fn()
    cuda.synchronize()
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        cuda.synchronize()
        best = min(best, time.perf_counter() - t)
    return best


def smoke(out: Path) -> dict:
    """numba-cuda on this device (module docstring); returns the report."""
    import numba

    rep = Report(Path(out) / "smoke.json")
    rep.data.update(python=sys.version.split()[0], numba=numba.__version__, simulator=SIM)

    def device():
        d = cuda.get_current_device()
        info = {"name": str(getattr(d, "name", "")), "compute_capability": getattr(d, "compute_capability", None)}
        if not SIM:
            from numba.cuda.cudadrv import driver
            info["driver_cuda_version"] = driver.get_version()
            for a in ("MULTIPROCESSOR_COUNT", "MEMORY_CLOCK_RATE", "GLOBAL_MEMORY_BUS_WIDTH"):
                info[a] = getattr(d, a, None)
        return info

    def kernel_runs():
        a = cuda.to_device(np.zeros(1000))
        add_one[8, 128](a)
        return bool(np.all(a.copy_to_host() == 1.0))

    def atomics():
        n = 256 if SIM else 1 << 20
        vals = np.full(n, 0.125)  # exact in binary: any order of the adds sums exactly
        out = cuda.to_device(np.zeros(1))
        atomic_sum[(n + 127) // 128, 128](cuda.to_device(vals), out)
        return {"n": n, "exact": bool(out.copy_to_host()[0] == 0.125 * n)}

    def launches():
        arrs = [cuda.to_device(np.zeros(8)) for _ in range(8)]
        reps = 3 if SIM else 200
        return {"empty_s": _best(lambda: [empty[1, 1]() for _ in range(reps)], 2) / reps,
                "eight_arrays_s": _best(lambda: [eight[1, 1](*arrs) for _ in range(reps)], 2) / reps}

    def transfers():
        spheres = np.zeros((286, 3))
        plane = np.zeros((19, 60, 120)) if not SIM else np.zeros((19, 4, 4))
        d_sp, d_pl = cuda.to_device(spheres), cuda.to_device(plane)
        return {"spheres_to_device_s": _best(lambda: d_sp.copy_to_device(spheres), 5),
                "spheres_to_host_s": _best(lambda: d_sp.copy_to_host(), 5),
                "plane_to_host_s": _best(lambda: d_pl.copy_to_host(), 5), "plane_bytes": plane.nbytes}

    for name, fn in (("device", device), ("kernel_runs", kernel_runs), ("float64_atomics", atomics),
                     ("launch", launches), ("transfer", transfers)):
        rep.attempt(name, fn)
    return rep.data


@contextlib.contextmanager
def counting(backend_modules):
    """Counts kernel launches (by kernel name) and host-device transfers while active: patches
    the launch (`kernel[grid, block]`) of every kernel in the modules, cuda.to_device and the
    device arrays' copy_to_device and copy_to_host. Yields the counter dict."""
    counts: dict = {"launches": {}, "to_device": 0, "to_host": 0}
    undo = []

    def patch(obj, name, wrapper):
        old = getattr(obj, name)
        setattr(obj, name, wrapper(old))
        undo.append((obj, name, old))

    # a launch is a call of a launch configuration (`kernel[grid, block]`, which the backend may
    # build once and keep): its class's __call__ is patched, on the device and in the simulator
    kinds = {}
    for mod in backend_modules:
        for name in dir(mod):
            k = getattr(mod, name)
            if hasattr(k, "py_func") and hasattr(type(k), "__getitem__"):
                kinds.setdefault(type(k[1, 1]), True)
    for cls in kinds:
        def call(old):
            def f(self, *a, **k):
                owner = getattr(self, "dispatcher", self)
                if getattr(owner, "_device", False):  # the simulator calls device functions this way too
                    return old(self, *a, **k)
                fn = getattr(owner, "py_func", None) or getattr(owner, "fn", None)
                name = getattr(fn, "__name__", "?")
                counts["launches"][name] = counts["launches"].get(name, 0) + 1
                return old(self, *a, **k)
            return f
        patch(cls, "__call__", call)

    def counted(key):
        def wrapper(old):
            def f(*a, **k):
                counts[key] += 1
                return old(*a, **k)
            return f
        return wrapper

    arr_cls = type(cuda.to_device(np.zeros(1)))
    patch(cuda, "to_device", counted("to_device"))
    patch(arr_cls, "copy_to_device", counted("to_device"))  # into an array kept on the device
    patch(arr_cls, "copy_to_host", counted("to_host"))
    try:
        yield counts
    finally:
        for obj, name, old in reversed(undo):
            setattr(obj, name, old)


def profile(out: Path, scene: dict | None = None, steps: int = 300, warmup: int = 5) -> dict:
    """A coupled scene on the cuda backend (module docstring); scene: a validated scene (default
    case B at the paper's settings on a freshly poured bed). Returns the report."""
    from .backends.cuda import fluid as cf, forcing as cfo, ibm as ck, reduce as cr
    from .coupling.stepper import Stepper
    from .run import checkpoint as ckpt
    from .run.recorder import Recorder

    rep = Report(Path(out) / "profile.json")
    if scene is None:
        scene = rep.attempt("scene", lambda: _paper_case_b(Path(out)))
        if not isinstance(scene, Mapping):
            return rep.data
    rep.data["scene_name"] = scene["name"]
    st = Stepper(scene)
    rep.attempt("warmup_s", lambda: _seconds(lambda: st(warmup), st))
    ops = rep.attempt("operators_s_per_step", lambda: {k: v / steps for k, v in st.timed(steps).items()})
    if isinstance(ops, dict):
        rep.data["step_s"] = sum(ops.values())

    def per_step():
        n = max(1, steps // 10)
        with counting([cf, cfo, ck, cr]) as c:
            st(n)
        return {"launches": {k: v / n for k, v in sorted(c["launches"].items())},
                "launches_total": sum(c["launches"].values()) / n, "to_device": c["to_device"] / n,
                "to_host": c["to_host"] / n}
    rep.attempt("per_step", per_step)
    rec = Recorder(st, scene)
    rep.attempt("sample_s", lambda: _seconds(rec.sample, st))
    path = Path(out) / "profile.ckpt"
    rep.attempt("checkpoint_s", lambda: _seconds(lambda: ckpt.save(path, scene, st, rec, 0.0), st))
    path.unlink(missing_ok=True)
    return rep.data


def _seconds(fn, st) -> float:
    t = time.perf_counter()
    fn()
    st.fluid.backend.synchronize()
    return time.perf_counter() - t


def _paper_case_b(out: Path) -> dict:
    from .cases import bed_config_overrides, case_scene, load_cases, load_profiles
    from .contract.files import write_netcdf
    from .particles.bed import generate, load_bed_config
    from .scene import load_scene

    bed = out / "bed_seed1.nc"
    made = generate(load_bed_config(bed_config_overrides(load_cases()["B"], load_profiles()["paper"])), progress=False)
    write_netcdf(made, bed)
    return load_scene(case_scene("B", "paper", str(bed), float(made.attrs["bed_height"])), ["run.backend=cuda"])


def main(argv=None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m solver.devicecheck")
    p.add_argument("what", choices=["smoke", "profile"])
    p.add_argument("out")
    p.add_argument("--steps", type=int, default=300)
    p.add_argument("--warmup", type=int, default=5)
    p.add_argument("--scene", help="a scene (file or shipped name) instead of case B at the paper's settings")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="an override of --scene")
    args = p.parse_args(argv)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    if args.what == "smoke":
        res = smoke(Path(args.out))
        return 0 if res.get("kernel_runs") is True else 3  # 3: no kernel runs (toolkit or driver)
    scene = None
    if args.scene:
        from .scene import load_scene

        scene = load_scene(args.scene, args.set + ["run.backend=cuda"])
    res = profile(Path(args.out), scene, steps=args.steps, warmup=args.warmup)
    return 0 if "step_s" in res else 1


if __name__ == "__main__":
    sys.exit(main())
