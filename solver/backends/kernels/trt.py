"""The D3Q19 stream-collide written once, as a generator of straight-line per-cell code from the
lattice tables, that each backend's emitter wraps in its own loop (solver/backends/cpu/codegen.py:
rows of a z-plane per CPU thread, x vectorized; solver/backends/cuda/codegen.py: one GPU thread
per cell). As lbmpy/pystencils do, the update rule is one and the target an option: terms with
c = 0 vanish at generation time, every population lives in a register, and each specialisation
(forcing mode, dtype, relaxation rates; the emitters add the grid shape) folds its coefficients
into literals.

The physics of the emitted cell, with h_q = f_q - w_q the stored deviations from the rest
equilibrium (rho = 1 + sum_q h_q) and f the pre-collision populations the stream delivers:

- moments with the half-force shift of Guo et al. (2002, Eq. 19): u = (sum_q c_q f_q + F/2) / rho,
  F the uniform body force g plus, in mode "field", the immersed boundary's force density;
- the two-relaxation-time collision (Ginzburg 2005): for each opposite pair (q, qb) with
  f+- = (f_q +- f_qb)/2,
    f*_q = f_q - omega_p (f+ - feq+) - omega_m (f- - feq-) + (1 - omega_p/2) S+ + (1 - omega_m/2) S-,
  feq the second-order equilibrium w_q rho (1 + 3 c.u + 9/2 (c.u)^2 - 3/2 u^2) and
  S = w_q [3 (c - u) + 9 (c.u) c] . F the Guo forcing term split into its even (S+) and odd (S-)
  parts; BGK is the special case omega_m = omega_p.

Why TRT and not Somers' (1993) scheme, which the paper used: Somers' is a moment-space
(regularized, MRT-like) method without published code; TRT with Guo forcing is its open,
well-analysed equivalent here: second order in space, with the wall location of halfway
bounce-back independent of the viscosity when Lambda = 3/16 (Ginzburg & d'Humieres 2003), the
property that matters for a wall-bounded shear flow.

An emitter says how a cell reads and writes: `load(q)`, the expression of the pre-collision f_q
(the CPU: a row buffer its stream gathered; CUDA: the pull from the neighbour, with halfway
bounce-back at a wall), `force(a)`, the force field's component a at the cell, and `store(q)`,
the place f*_q goes. Literals are emitted as globals of the kernel's dtype (`Consts.defs`), since
a bare float literal would promote float32 arithmetic to float64.
"""
from __future__ import annotations

from ...lattice import C, OPP, Q, W

FORCE_MODES = ("none", "uniform", "field")


def lin(coeffs, names) -> str:
    """Sum of coefficient * name, skipping zeros and unit factors; '' if every coefficient is 0."""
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


class Consts:
    """Constants folded at generation time: every coefficient of the relaxation rates is a literal
    (LLVM keeps literals in the constant pool instead of in the registers the 19 populations need).
    Calling it with an expression of omega_p, omega_m, W, kp, km returns the name of its value's
    global; `defs` maps each value to its name, for the emitter to declare."""

    def __init__(self, omega_p: float, omega_m: float):
        self.env = {"omega_p": omega_p, "omega_m": omega_m, "W": W,
                    "kp": 1.0 - 0.5 * omega_p, "km": 1.0 - 0.5 * omega_m}
        self.defs = {}

    def __call__(self, expr: str) -> str:
        value = float(eval(expr, {}, self.env))
        if value not in self.defs:
            self.defs[value] = f"K{len(self.defs)}"
        return self.defs[value]


def check_force(force: str):
    if force not in FORCE_MODES:
        raise ValueError(f"force mode {force!r} not in {FORCE_MODES}")


def cell(p: str, force: str, k: Consts, load, field, store) -> list[str]:
    """The statements of one cell update, each indented by p (module docstring): load(q) the
    pre-collision f_q, field(a) the force field's component a (mode "field"), store(q) the target
    of f*_q. The body force components are the names gx, gy, gz."""
    check_force(force)
    L = [f"{p}f{q} = {load(q)}" for q in range(Q)]
    L.append(f"{p}drho = " + " + ".join(f"f{q}" for q in range(Q)))
    for a, ax in enumerate("xyz"):
        L.append(f"{p}j{ax} = " + lin([int(C[q, a]) for q in range(Q)], [f"f{q}" for q in range(Q)]))
    L.append(f"{p}rho = {k('1.0')} + drho")
    L.append(f"{p}inv = {k('1.0')} / rho")
    if force == "none":
        for ax in "xyz":
            L.append(f"{p}u{ax} = j{ax} * inv")
    else:
        for a, ax in enumerate("xyz"):
            src = f"g{ax} + {field(a)}" if force == "field" else f"g{ax}"
            L.append(f"{p}F{ax} = {src}")
            L.append(f"{p}u{ax} = (j{ax} + {k('0.5')} * F{ax}) * inv")
        L.append(f"{p}uF3 = {k('3.0')} * (ux * Fx + uy * Fy + uz * Fz)")
    L.append(f"{p}base = drho - {k('1.5')} * rho * (ux * ux + uy * uy + uz * uz)")
    rest = f"f0 + {k('omega_p * W[0]')} * base - {k('omega_p')} * f0"
    if force != "none":
        rest += f" - {k('kp * W[0]')} * uF3"
    L.append(f"{p}{store(0)} = {rest}")
    for q in range(1, Q, 2):
        qb = int(OPP[q])
        c = [int(v) for v in C[q]]
        L.append(f"{p}cu = " + lin(c, ["ux", "uy", "uz"]))
        L.append(f"{p}rcu = rho * cu")
        dp = f"{k(f'omega_p * W[{q}]')} * (base + {k('4.5')} * rcu * cu) - {k('0.5 * omega_p')} * (f{q} + f{qb})"
        dm = f"{k(f'3.0 * omega_m * W[{q}]')} * rcu - {k('0.5 * omega_m')} * (f{q} - f{qb})"
        if force != "none":
            L.append(f"{p}cf = " + lin(c, ["Fx", "Fy", "Fz"]))
            dp += f" + {k(f'kp * W[{q}]')} * ({k('9.0')} * cu * cf - uF3)"
            dm += f" + {k(f'3.0 * km * W[{q}]')} * cf"
        L.append(f"{p}dp = {dp}")
        L.append(f"{p}dm = {dm}")
        L.append(f"{p}{store(q)} = f{q} + dp + dm")
        L.append(f"{p}{store(qb)} = f{qb} + dp - dm")
    return L


def module(emitter: str, version: str, shape, force: str, dtype: str, omega_p: float, omega_m: float,
           imports: list[str], decorator: str, signature: str, kernel: list[str], indent: int, load, field,
           store) -> str:
    """The source of a generated module: its head (module_head), the kernel `stream_collide`
    (its decorator line and parameters as the emitter writes them), the lines `kernel` that open
    its loop, and the cell (indented by `indent`, reading and writing as load, field and store
    say) in the innermost loop."""
    check_force(force)
    k = Consts(omega_p, omega_m)
    body = cell(" " * indent, force, k, load, field, store)
    head = module_head(emitter, version, shape, force, dtype, omega_p, omega_m, k, imports)
    opening = ["", "", decorator, f"def stream_collide({signature}):",
               '    """h_in (post-collision f*(t) - w) -> h_out (f*(t+1) - w): solver/backends/kernels/trt.py."""']
    return "\n".join(head + opening + kernel + body) + "\n"


def module_head(emitter: str, version: str, shape, force: str, dtype: str, omega_p: float, omega_m: float,
                k: Consts, imports: list[str]) -> list[str]:
    """The lines a generated module starts with: its docstring (who generated it, for what), the
    imports, the grid's sizes (NX, NY, NZ, PLANE = the cells), the dtype DT, the relaxation rates
    and the literals the cell uses (k, after the cell is generated), in DT."""
    nx, ny, nz = (int(n) for n in shape)
    return [
        f'"""GENERATED by {emitter} (v{version}): D3Q19 TRT stream-collide (the',
        f'cell of solver/backends/kernels/trt.py), shape (nx, ny, nz) = ({nx}, {ny}, {nz}), force mode {force!r}, '
        f'dtype {dtype}. Do not edit."""',
        *imports,
        "",
        f"NX = {nx}",
        f"NY = {ny}",
        f"NZ = {nz}",
        f"PLANE = {nx * ny * nz}",
        f"DT = np.{dtype}",
        f"OMEGA_P = {float(omega_p)!r}",
        f"OMEGA_M = {float(omega_m)!r}",
    ] + [f"{name} = DT({value!r})" for value, name in k.defs.items()]
