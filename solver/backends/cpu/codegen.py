"""Generate the unrolled D3Q19 stream-collide kernel from the lattice tables.

As lbmpy/pystencils do, the collision is written once from the velocity set and emitted as
straight-line code per cell: terms with c = 0 vanish at generation time, every population lives
in a register and the x loop is vectorized by LLVM. Two things make that vectorization happen
in numba, which has no `restrict`:
- the kernel is specialised to the grid shape (nx, ny, nz are literals), so the 19 output
  streams and the 19 row-buffer rows are at constant distances and LLVM's loop-access analysis
  needs one run-time overlap check instead of hundreds;
- each (z, y) row is gathered first (solver/backends/cpu/fluid.py::_gather_row) into a row buffer,
  which turns the periodic / bounce-back streaming into contiguous copies.
It is also specialised to the forcing mode ("none", "uniform", "field") and the dtype, so that
a scene without forces computes no forcing terms.

Each specialisation is written once as a module under the kernel cache directory and imported
from there, so numba's on-disk cache (cache=True) spares later processes the compilation.

Physics of the emitted code (TRT with Guo forcing, halfway bounce-back with moving walls) is
documented in solver/backends/cpu/fluid.py, whose `stream_collide` is the readable reference
implementation of the same step.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

from ...contract.files import write_text
from ...lattice import C, OPP, Q, W

FORCE_MODES = ("none", "uniform", "field")
# Below this many cells a step takes microseconds and the cost of waking the thread pool (and,
# on a busy machine, of waiting for a descheduled thread at the barrier) dominates: such
# grids get a serial kernel.
PARALLEL_MIN_CELLS = 16384
GENERATOR_VERSION = "7"


def _lin(coeffs, names):
    """Sum of coefficient * name, skipping zeros and unit factors; '0.0' if empty."""
    out = ""
    for c, n in zip(coeffs, names):
        if c == 0:
            continue
        term = n if abs(c) == 1 else f"{abs(c)} * {n}"
        if out:
            out += (" + " if c > 0 else " - ") + term
        else:
            out = term if c > 0 else "-" + term
    return out


class _Consts:
    """Constants folded at generation time: the kernel is specialised to the relaxation rates
    too, so every coefficient is a literal (LLVM keeps literals in the constant pool instead of
    in the vector registers the 19 populations need). Literals are emitted as globals of the
    kernel's dtype, since a bare float literal would promote float32 arithmetic to float64."""

    def __init__(self, omega_p: float, omega_m: float):
        self.env = {"omega_p": omega_p, "omega_m": omega_m, "W": W,
                    "kp": 1.0 - 0.5 * omega_p, "km": 1.0 - 0.5 * omega_m}
        self.defs = {}

    def __call__(self, expr: str) -> str:
        value = float(eval(expr, {}, self.env))
        if value not in self.defs:
            self.defs[value] = f"K{len(self.defs)}"
        return self.defs[value]


def _cell(p: str, force: str, k: _Consts) -> list[str]:
    L = [f"{p}f{q} = buf[{q}, x]" for q in range(Q)]
    L.append(f"{p}drho = " + " + ".join(f"f{q}" for q in range(Q)))
    for a, ax in enumerate("xyz"):
        L.append(f"{p}j{ax} = " + _lin([int(C[q, a]) for q in range(Q)], [f"f{q}" for q in range(Q)]))
    L.append(f"{p}rho = {k('1.0')} + drho")
    L.append(f"{p}inv = {k('1.0')} / rho")
    if force == "none":
        for ax in "xyz":
            L.append(f"{p}u{ax} = j{ax} * inv")
    else:
        for a, ax in enumerate("xyz"):
            # flat, unsigned index into the field, as for the stores (module note), and in the
            # lattice's dtype so that a float32 lattice does not compute its forcing in float64
            src = f"g{ax} + DT(fv[np.uint64(row + {a} * PLANE + x)])" if force == "field" else f"g{ax}"
            L.append(f"{p}F{ax} = {src}")
            L.append(f"{p}u{ax} = (j{ax} + {k('0.5')} * F{ax}) * inv")
        L.append(f"{p}uF3 = {k('3.0')} * (ux * Fx + uy * Fy + uz * Fz)")
    L.append(f"{p}base = drho - {k('1.5')} * rho * (ux * ux + uy * uy + uz * uz)")
    rest = f"f0 + {k('omega_p * W[0]')} * base - {k('omega_p')} * f0"
    if force != "none":
        rest += f" - {k('kp * W[0]')} * uF3"
    # unsigned flat indices: numba then skips its negative-index wraparound select, which
    # would otherwise stop LLVM from vectorizing the stores
    L.append(f"{p}ho[np.uint64(row + x)] = {rest}")
    for q in range(1, Q, 2):
        qb = int(OPP[q])
        c = [int(v) for v in C[q]]
        L.append(f"{p}cu = " + _lin(c, ["ux", "uy", "uz"]))
        L.append(f"{p}rcu = rho * cu")
        dp = f"{k(f'omega_p * W[{q}]')} * (base + {k('4.5')} * rcu * cu) - {k('0.5 * omega_p')} * (f{q} + f{qb})"
        dm = f"{k(f'3.0 * omega_m * W[{q}]')} * rcu - {k('0.5 * omega_m')} * (f{q} - f{qb})"
        if force != "none":
            L.append(f"{p}cf = " + _lin(c, ["Fx", "Fy", "Fz"]))
            dp += f" + {k(f'kp * W[{q}]')} * ({k('9.0')} * cu * cf - uF3)"
            dm += f" + {k(f'3.0 * km * W[{q}]')} * cf"
        L.append(f"{p}dp = {dp}")
        L.append(f"{p}dm = {dm}")
        L.append(f"{p}ho[np.uint64(row + {q} * PLANE + x)] = f{q} + dp + dm")
        L.append(f"{p}ho[np.uint64(row + {qb} * PLANE + x)] = f{qb} + dp - dm")
    return L


def generate(shape: tuple[int, int, int], force: str, dtype: str, omega_p: float, omega_m: float) -> str:
    """Source of a module with `stream_collide` specialised to shape = (nx, ny, nz), the
    forcing mode, the dtype and the two relaxation rates."""
    if force not in FORCE_MODES:
        raise ValueError(f"force mode {force!r} not in {FORCE_MODES}")
    nx, ny, nz = (int(n) for n in shape)
    k = _Consts(omega_p, omega_m)
    body = _cell(" " * 16, force, k)
    head = [
        f'"""GENERATED by solver/backends/cpu/codegen.py (v{GENERATOR_VERSION}): D3Q19 TRT stream-collide,',
        f'shape (nx, ny, nz) = ({nx}, {ny}, {nz}), force mode {force!r}, dtype {dtype}. Do not edit."""',
        "import numpy as np",
        "from numba import njit, prange",
        "from solver.backends.cpu.fluid import _gather_row",
        "from solver.lattice import W",
        "",
        f"NX = {nx}",
        f"NY = {ny}",
        f"NZ = {nz}",
        f"PLANE = {nx * ny * nz}",
        f"DT = np.{dtype}",
        f"OMEGA_P = {float(omega_p)!r}",
        f"OMEGA_M = {float(omega_m)!r}",
    ]
    for value, name in k.defs.items():
        head.append(f"{name} = DT({value!r})")
    head += [
        "",
        "",
        f"@njit(parallel={nx * ny * nz >= PARALLEL_MIN_CELLS}, boundscheck=False, fastmath={{'contract'}}, cache=True)",
        "def stream_collide(h_in, h_out, z_periodic, uwall, g, field):",
        '    """h_in (post-collision f*(t) - w) -> h_out (f*(t+1) - w); see cpu.stream_collide."""',
        "    gx = DT(g[0])",
        "    gy = DT(g[1])",
        "    gz = DT(g[2])",
        "    ho = h_out.reshape(-1)",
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
    return "\n".join(head + body) + "\n"


def cache_dir() -> Path:
    d = os.environ.get("DERKSEN_KERNEL_CACHE")
    return Path(d) if d else Path.home() / ".cache" / "derksen-lbm" / "kernels"


_loaded: dict = {}


def stream_collide_kernel(shape, force: str, dtype: str, omega_p: float, omega_m: float):
    """The compiled kernel for this specialisation (generated and imported once per process)."""
    key = (tuple(int(n) for n in shape), force, dtype, float(omega_p), float(omega_m))
    if key in _loaded:
        return _loaded[key]
    src = generate(*key)
    digest = hashlib.sha1(src.encode()).hexdigest()[:16]
    d = cache_dir()
    d.mkdir(parents=True, exist_ok=True)
    path = d / f"d3q19_{digest}.py"
    if not path.exists() or path.read_text() != src:
        write_text(src, path)  # atomic: concurrent runs never import half a file
    name = f"solver_generated_d3q19_{digest}"
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    _loaded[key] = mod.stream_collide
    return mod.stream_collide
