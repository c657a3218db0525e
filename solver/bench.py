"""`python -m solver bench [--backend cpu|cuda]`: memory bandwidth and fluid MLUPS measured in one
run, on the backend that runs the fluid (solver/backends/), then the parts of the coupled step.

On the cuda backend the bandwidth is a device-to-device copy kernel (solver/backends/cuda/
memory.py, 16 bytes per element as STREAM counts), the roofline basis for the GPU's fluid kernel;
every timing ends with a device synchronisation. The CPU measures follow.

Bandwidth is a STREAM 'copy' (b = a, counted as STREAM counts it: 16 bytes read plus written
per element) over two arrays of 1 GiB each, far larger than any cache, best of several repeats,
measured two ways:
- `bandwidth_GBps`: with ordinary stores, as the classic STREAM binary and as our fluid kernels
  store. The hardware then also reads every destination line before writing it
  (write-allocate), which neither count includes, so this is the roofline that matches the
  kernel: bandwidth / (2 * 19 * bytes per value), 304 bytes per cell in float64, 152 in float32.
- `bandwidth_nt_GBps`: the memcpy LLVM makes of the plain loop, which glibc performs with
  non-temporal stores (no write-allocate): the machine's DRAM peak. The fractions against it
  (`roofline_fraction_nt_*`) are what a kernel without write-allocate traffic (in-place AA
  streaming or non-temporal stores) could approach.
"""
from __future__ import annotations

import json
import math
import platform
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
import xarray as xr

from .backends import get_backend
from .backends.protocol import PointKernels
from .cases import case_scene, get, load_profiles
from .config.schema import default_of
from .config.settings import Forcing
from .contract.files import write_netcdf
from .coupling.stepper import Stepper
from .fluid import Fluid
from .ibm import SphereBoundary
from .lattice import BYTES_PER_CELL
from .particles.advance import advance
from .particles.bed import generate, load_bed_config
from .particles.lubrication import apply as lubricate
from .particles.neighbours import build_neighbours
from .scene import load_scene

BENCH_PROFILE = "paper"  # the bench measures the paper's settings
RUNGS = ("quick", "paper")  # the rungs whose coupled step of case B the bench takes apart
# the reference forcing's point-by-point operations (a backend's `points`), timed one by one when
# a run forces by them (a backend's own step is timed by its KERNELS): the protocol names them
IBM_KERNELS = tuple(n for n, v in vars(PointKernels).items() if callable(v) and not n.startswith("_"))


def paper_settings() -> dict:
    """a, nu, grid (nx, ny, nz), forcing and bed overrides of the paper profile (config/profiles.yaml)."""
    p = get(BENCH_PROFILE, load_profiles(), "profile")
    a = float(p["a"])
    grid = tuple(int(round(p[k] * a)) for k in ("L_over_a", "W_over_a", "H_over_a"))
    return {"a": a, "nu": float(p["nu"]), "grid": grid, "forcing": Forcing.from_section(p.get("ibm")),
            "dtype": p.get("dtype") or default_of("fluid.dtype"), "bed": [f"L_over_a={p['L_over_a']}", f"W_over_a={p['W_over_a']}"]}


def stream_bandwidth(nbytes: int = 2**30, repeats: int = 6, nontemporal: bool = False) -> float:
    host = get_backend("cpu").memory  # the host's STREAM copies, whichever backend runs the case
    copy = host.stream_copy if nontemporal else host.stream_copy_cached
    n = nbytes // 8
    a = np.ones(n)
    b = np.ones(n)
    copy(a, b)
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        copy(a, b)
        best = min(best, time.perf_counter() - t)
    return 16 * n / best / 1e9


def device_bandwidth(B, nbytes: int = 2**30, repeats: int = 6) -> float:
    """Copy bandwidth of the cuda backend's device memory (GB/s, read + write)."""
    n = nbytes // 8
    a = B.to_device(np.ones(n))
    b = B.empty(n)
    kern = B.memory.copy[(n + 255) // 256, 256]
    kern(a, b)
    B.synchronize()
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        kern(a, b)
        B.synchronize()
        best = min(best, time.perf_counter() - t)
    return 16 * n / best / 1e9


def fluid_mlups(dtype: str, shape, backend: str, steps: int = 40, warmup: int = 4) -> float:
    """Fluid step (TRT, walls with a moving top wall, no forcing: the paper's fluid-only grid)."""
    fl = Fluid(shape, nu=0.1, dtype=dtype, wall_velocity_top=(0.05, 0.0), backend=backend)
    fl.step(warmup)  # compiles, and touches every page of both lattices
    fl.backend.synchronize()
    best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        fl.step(steps // 3 + 1)
        fl.backend.synchronize()
        best = min(best, (time.perf_counter() - t) / (steps // 3 + 1))
    return fl.nx * fl.ny * fl.nz / best / 1e6


def run(backend: str, particles: bool = True) -> dict:
    ps = paper_settings()
    shape = ps["grid"]
    B = get_backend(backend)
    if backend == "cpu":
        bw, bw_nt = stream_bandwidth(), stream_bandwidth(nontemporal=True)
    else:
        bw, bw_nt = device_bandwidth(B), None
    res = {"backend": backend, "device": B.describe(), "bandwidth_GBps": bw, "bandwidth_nt_GBps": bw_nt,
           "grid": list(shape), "threads": numba.get_num_threads(),
           "machine": platform.processor() or platform.machine()}
    for dt in ("float64", "float32"):
        m = fluid_mlups(dt, shape, backend=backend)
        roof = bw * 1e9 / BYTES_PER_CELL[dt] / 1e6
        res[f"mlups_{dt}"] = m
        res[f"roofline_mlups_{dt}"] = roof
        res[f"roofline_fraction_{dt}"] = m / roof
        if bw_nt:
            res[f"roofline_fraction_nt_{dt}"] = m / (bw_nt * 1e9 / BYTES_PER_CELL[dt] / 1e6)
    if particles:
        with tempfile.TemporaryDirectory() as tmp:
            bed_path = Path(tmp) / "bed.nc"
            write_netcdf(generate(load_bed_config(["seed=1", *ps["bed"]]), progress=False), bed_path)
            pu = particle_update(bed_path, ps)
            res.update(pu)
            fluid_step_s = shape[0] * shape[1] * shape[2] / (res["mlups_float64"] * 1e6)
            res["particle_over_fluid_step"] = pu["particle_step_s"] / fluid_step_s
            # the coupled step of case B at each rung, operator by operator and kernel by kernel:
            # every rung shares the bed (positions in radii), scaled to its own lattice radius
            res["rungs"] = {name: rung_step(bed_path, name, backend) for name in RUNGS}
    return res


def format_table(res: dict) -> str:
    lines = [f"backend {res['device']}; grid {res['grid'][0]} x {res['grid'][1]} x {res['grid'][2]}, "
             f"{res['threads']} host threads"]
    if res["bandwidth_nt_GBps"]:
        lines += [f"memory bandwidth, STREAM copy, ordinary stores:    {res['bandwidth_GBps']:6.1f} GB/s (roofline basis)",
                  f"memory bandwidth, STREAM copy, non-temporal stores: {res['bandwidth_nt_GBps']:6.1f} GB/s"]
    else:
        lines.append(f"device memory bandwidth, copy kernel: {res['bandwidth_GBps']:8.1f} GB/s (roofline basis)")
    for dt in ("float64", "float32"):
        nt = res.get(f"roofline_fraction_nt_{dt}")
        lines.append(f"fluid step {dt}: {res[f'mlups_{dt}']:7.1f} MLUPS   roofline "
                     f"{res[f'roofline_mlups_{dt}']:7.1f} MLUPS   fraction {res[f'roofline_fraction_{dt}']:.2f}"
                     + (f"   (of the non-temporal roofline: {nt:.2f})" if nt else ""))
    if "particle_step_s" in res:
        lines.append(f"dense bed at rest under random forcing, 286 spheres: {res['collisions_per_s']:.3g} collisions/s "
                     f"({res['collisions_per_step']:.0f} collisions/step, {res['particle_step_s'] * 1e3:.2f} ms/step = "
                     f"{res['particle_over_fluid_step']:.2f} of the fluid step)")
    for name, r in res.get("rungs", {}).items():
        lines.append(f"case B at {name} (a = {r['a']:g}, {r['grid'][0]} x {r['grid'][1]} x {r['grid'][2]}, {r['spheres']} spheres, "
                     f"{r['points']} points, {r['forcing']}): step {r['coupled_step_s'] * 1e3:.1f} ms = fluid "
                     f"{r['fluid_step_s'] * 1e3:.1f} + IBM {r['ibm_step_s'] * 1e3:.1f} + particles "
                     f"{r['particles_step_s'] * 1e3:.1f}; IBM/fluid {r['ibm_over_fluid']:.2f}, coupled/fluid "
                     f"{r['coupled_over_fluid']:.2f}")
        lines.append("  IBM kernels (ms/step): " + ", ".join(f"{k} {v * 1e3:.2f}" for k, v in r["ibm_kernels_s"].items()))
        if r.get("ibm_ns_per_term"):
            wk = r["ibm_work"]
            lines.append(f"  work: {wk['support_terms']} support terms, u* on {wk['ustar_nodes']} of {wk['fluid_nodes']} "
                         "nodes; ns per term: " + ", ".join(f"{k} {v:.2f}" for k, v in r["ibm_ns_per_term"].items()))
            sp = r["ibm_prepare_split"]
            lines.append(f"  ibm_prepare: u* {sp['ustar']:.0%}, the volumes' spreading {sp['volumes']:.0%}, "
                         f"clearing {sp['clear']:.0%}")
        if r.get("ibm_reference_step_s"):
            lines.append(f"  point-by-point reference forcing on the same state: {r['ibm_reference_step_s'] * 1e3:.1f} ms "
                         f"(IBM/fluid {r['ibm_reference_over_fluid']:.2f})")
    return "\n".join(lines)


def rungs_markdown(res: dict) -> str:
    """The coupled step of case B at each rung of a bench result, as a Markdown table (the book's
    immersed-boundary chapter shows the stored one, book/measured/bench.json)."""
    rows = ["| rung | fluid step | IBM step (per-sphere blocks) | IBM, point by point (same run) | particles | "
            "IBM / fluid | coupled / fluid | IBM kernels (ms) |", "|---|---|---|---|---|---|---|---|"]
    for name, r in res.get("rungs", {}).items():
        ref = r.get("ibm_reference_step_s")
        kern = ", ".join(f"{k.removeprefix('ibm_')} {v * 1e3:.1f}" for k, v in r["ibm_kernels_s"].items())
        rows.append(f"| {name} (a = {r['a']:g}, {r['points']} points) | {r['fluid_step_s'] * 1e3:.1f} ms | "
                    f"{r['ibm_step_s'] * 1e3:.1f} ms | {'' if ref is None else f'{ref * 1e3:.1f} ms'} | "
                    f"{r['particles_step_s'] * 1e3:.1f} ms | {r['ibm_over_fluid']:.2f} | {r['coupled_over_fluid']:.2f} | "
                    f"{kern} |")
    return "\n".join(rows)


def work_markdown(res: dict) -> str:
    """The block forcing's kernels of each rung against the work they must do (forcing_work), as a
    Markdown table: time, terms and nanoseconds per term, and the share of u* in ibm_prepare."""
    rows = ["| rung | kernel | ms per step | terms (what a term is) | ns per term |", "|---|---|---|---|---|"]
    what = {"ibm_points": "points", "ibm_correct": "support terms x components interpolated",
            "ibm_spread": "support terms x components spread", "ibm_prepare": "volumes' support terms + 19 x u* nodes"}
    for name, r in res.get("rungs", {}).items():
        if not r.get("ibm_ns_per_term"):
            continue
        for k, ns in r["ibm_ns_per_term"].items():
            extra = ""
            if k == "ibm_prepare":
                sp = r["ibm_prepare_split"]
                extra = f"; u* {sp['ustar']:.0%} of it ({r['ibm_work']['ustar_nodes']} nodes), volumes {sp['volumes']:.0%}"
            rows.append(f"| {name} | {k.removeprefix('ibm_')} | {r['ibm_kernels_s'][k] * 1e3:.2f} | "
                        f"{r['ibm_work']['terms'][k]} ({what[k]}{extra}) | {ns:.2f} |")
    return "\n".join(rows)


def main(backend: str, as_json: bool = False) -> int:
    res = run(backend)
    print(json.dumps(res) if as_json else format_table(res))
    return 0


def particle_update(bed_path, ps: dict, steps: int = 200) -> dict:
    """The particle update of the coupled step for the paper's spheres (the paper profile's a
    and nu, density ratio 4) on a poured bed at rest: net gravity, small random forces standing
    in for the hydrodynamic ones, implicit lubrication and event-driven collisions (e = 1,
    mu = 0.1). Returns seconds per step and collisions per second."""
    with xr.open_dataset(bed_path) as ds:
        x = np.column_stack([ds.x, ds.y, ds.z]) * ps["a"]
        fixed = ds.fixed.values.astype(bool)
    a, nu = ps["a"], ps["nu"]
    box = tuple(float(n) for n in ps["grid"])
    rng = np.random.default_rng(0)
    v = np.zeros_like(x)
    w = np.zeros_like(x)
    mass = 4.0 * 4 / 3 * math.pi * a**3
    g_net = 1.0e-5  # theta ~ 0.2 at Re ~ 0.12 gives g (1 - 1/4) ~ 1e-5 per step
    force = np.zeros_like(x)
    mob = ~fixed

    def one_step():
        v[mob, 2] -= g_net
        v[mob] += rng.normal(scale=2e-6, size=(mob.sum(), 3))
        start, partners = build_neighbours(x, fixed, 2 * a + 0.2 * a, box[0], box[1])
        force[:] = 0
        lubricate(x, v, fixed, a, mass, 1.0, nu, 0.2 * a, 2e-4 * a, 1.0, box[0], box[1], start, partners, force)
        return advance(x, v, w, fixed, a, 1.0, box, 1.0, 0.1, v_elastic=0.0, max_collisions=10**6, walls=(True, True),
                       neighbours=(start, partners, 2.2 * a))

    for _ in range(20):
        one_step()
    t = time.perf_counter()
    n = sum(one_step() for _ in range(steps))
    el = time.perf_counter() - t
    return {"particle_step_s": el / steps, "collisions_per_step": n / steps,
            "collisions_per_s": n / el if el > 0 else 0.0}


def _timed_calls(obj, names, into: dict, sync):
    """Wrap the methods (or kept launches) `names` of obj so that each call adds its seconds to
    into[name], ending with sync() (a GPU's synchronisation); returns the function that undoes the
    wrapping."""
    saved = {}
    for n in names:
        f = getattr(obj, n)
        saved[n] = obj.__dict__.get(n)

        def timed(*a, _f=f, _n=n):
            t = time.perf_counter()
            out = _f(*a)
            sync()
            into[_n] = into.get(_n, 0.0) + time.perf_counter() - t
            return out
        setattr(obj, n, timed)

    def undo():
        for n, f in saved.items():
            if f is None:
                delattr(obj, n)
            else:
                setattr(obj, n, f)
    return undo


def rung_step(bed_path, profile: str, backend: str, steps: int = 10, warmup: int = 3) -> dict:
    """The coupled step of case B at a profile's settings (config/profiles.yaml) on the bench's
    bed, after a few steps of shear: the seconds of each operator per step (Stepper.timed, the
    stepper's own hooks), the immersed boundary's kernels (its backend calls, timed one by one in
    a second pass), and, where the backend forces on per-sphere blocks, the point-by-point
    reference forcing in the stepper's place for as many steps more (the peer measured in the
    same run, on the same state)."""
    with xr.open_dataset(bed_path) as ds:
        h = float(ds.attrs["bed_height"])
    st = Stepper(load_scene(case_scene("B", profile, str(bed_path), h), [f"run.backend={backend}"]))
    st(warmup)
    ops = st.timed(steps)
    fluid, ibm = ops.pop("fluid"), ops.pop("immersed boundary")
    particles = sum(ops.values())
    B = st.fluid.backend
    kernels: dict[str, float] = {}
    if st.ibm.backend_step:  # the backend's own forcing step: its kernels
        obj = st.ibm.step
        names = list(obj.KERNELS)
    else:
        obj = B.points
        names = list(IBM_KERNELS)
    undo = _timed_calls(obj, names, kernels, B.synchronize)
    try:
        st.timed(steps)
    finally:
        undo()
    fl, sp, ib = st.fluid, st.spheres, st.ibm
    out = {"a": float(sp.a), "grid": [fl.nx, fl.ny, fl.nz], "spheres": len(sp.x), "points": len(sp.x) * len(ib.normals),
           "forcing": ib.forcing.describe(), "fluid_step_s": fluid / steps, "ibm_step_s": ibm / steps,
           "particles_step_s": particles / steps, "particles_ops_s": {k: v / steps for k, v in ops.items()},
           "coupled_step_s": (fluid + ibm + particles) / steps,
           "ibm_kernels_s": {k: v / steps for k, v in sorted(kernels.items(), key=lambda kv: -kv[1])}}
    out["ibm_over_fluid"] = out["ibm_step_s"] / out["fluid_step_s"]
    out["coupled_over_fluid"] = out["coupled_step_s"] / out["fluid_step_s"]
    if ib.backend_step and "ibm_prepare" in st.ibm.step.KERNELS:
        # the CPU's block forcing: its kernels against their work (the CUDA forcing has other kernels)
        out["ibm_work"] = forcing_work(st)
        out["ibm_ns_per_term"] = ns_per_term(out["ibm_kernels_s"], out["ibm_work"])
        out["ibm_prepare_split"] = prepare_split(st)
    if ib.backend_step:
        # the same run on with the point-by-point forcing in the stepper's place, after one
        # step that compiles it
        forcing_op = next(o for o in st.operators if o.name == "immersed boundary")
        forcing_op.boundary = SphereBoundary(ib.a_g, ib.forcing, blocks=False)
        st.timed(1)
        ref = st.timed(steps)
        forcing_op.boundary = ib
        out["ibm_reference_step_s"] = ref["immersed boundary"] / steps
        out["ibm_reference_over_fluid"] = ref["immersed boundary"] / ref["fluid"]
    return out


def forcing_work(st) -> dict:
    """What the stepper's block forcing must do a step, counted on its last step: the surface
    points, the terms of their supports (m^3 nodes a point: each forcing pass interpolates 3
    components there and spreads 3, the first pass also interpolates the row sums' volume field and
    the preparing kernel spreads it, 1 component each, where the forcing is row-sum scaled) and the
    nodes whose u* is computed (the rows the boxes cover), with the Q populations each reads. The
    floor of each kernel is set by these counts, not by the grid (the fluid's work)."""
    bf, ib = st.ibm.step, st.ibm
    points = len(st.spheres.x) * len(ib.normals)
    terms = points * ib.m**3
    volumes = bf.aux.shape[0]  # 1 with row-sum scaling, else 0
    rows = bf.rows_covered[0]  # after a step, the rows that step covered
    covered = int(np.maximum(rows[1] - rows[0], 0).sum())
    return {"points": points, "support_terms": terms, "ustar_nodes": covered,
            "fluid_nodes": st.fluid.nx * st.fluid.ny * st.fluid.nz,
            "terms": {"ibm_points": points, "ibm_correct": (3 * ib.iterations + volumes) * terms,
                      "ibm_spread": 3 * ib.iterations * terms,
                      "ibm_prepare": volumes * terms + st.fluid.h.shape[0] * covered}}


def ns_per_term(kernels_s: dict, work: dict) -> dict:
    """Nanoseconds of each block kernel per term of its work (forcing_work: a point, a support
    term of one component, a population read for u*), with every thread working: the rate to set
    beside a scattered scalar update's few cycles."""
    return {k: kernels_s[k] * 1e9 / n for k, n in work["terms"].items() if k in kernels_s and n}


def prepare_split(st, repeats: int = 15) -> dict:
    """`ibm_prepare` taken apart, on a copy of the state of the stepper's next step: the fraction of
    its time that u* takes (the kernel less the one with no rows to compute u* on), the point
    volumes' spreading (less the one with no volume field) and the clearing of the previous step's
    rows (the rest). Medians of `repeats` alternating calls; the copies are warm in the caches, which
    a run's are not (the fluid step has just streamed every population through them), so only the
    fractions carry over to the in-run time."""
    bf = st.ibm.step
    grabbed = {}
    kept = bf.ibm_prepare

    def grab(*args):
        grabbed["args"] = [a.copy() if isinstance(a, np.ndarray) else a for a in args]
        return kept(*args)

    bf.ibm_prepare = grab
    try:
        st(1)
    finally:
        bf.ibm_prepare = kept
    h, prev, cur, field, aux, dV, *boxes, uwall, g, ustar = grabbed["args"]
    none = cur.copy()
    none[0], none[1] = field.shape[3], 0  # no row covered
    no_aux = aux[:0]
    variants = {"full": (cur, aux), "no_ustar": (none, aux), "no_volumes": (cur, no_aux)}

    def timed(c, a):
        p = prev.copy()  # the kernel marks the previous rows cleared
        t = time.perf_counter()
        kept(h, p, c, field, a, dV, *boxes, uwall, g, ustar)
        return time.perf_counter() - t

    times = {k: [] for k in variants}
    for _ in range(repeats + 1):
        for k, (c, a) in variants.items():
            times[k].append(timed(c, a))
    med = {k: float(np.median(v[1:])) for k, v in times.items()}
    ustar_f = max(0.0, med["full"] - med["no_ustar"]) / med["full"]
    vol_f = max(0.0, med["full"] - med["no_volumes"]) / med["full"]
    return {"ustar": ustar_f, "volumes": vol_f, "clear": max(0.0, 1.0 - ustar_f - vol_f), "warm_full_s": med["full"]}
