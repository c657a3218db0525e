"""Explicit vector code for the CPU kernels: several lattice nodes in the lanes of one vector,
each lane doing the scalar kernel's IEEE operations in the scalar kernel's order, so that every
result is the scalar one bit for bit.

Why by hand: numba leaves LLVM's SLP vectorizer off, and the loop vectorizer gives up on a loop
over nodes that reads 19 population rows and writes three velocity rows (it would need a runtime
alias check for every pair of them), so the moments of u* ran one node at a time, each node's four
sums chains of dependent scalar additions (solver/backends/cpu/ibm_blocks.py, `_moments_at`).
Written here as LLVM vector instructions (numba's `intrinsic`), the lanes are independent and the
order within each is unchanged: no reassociation, no fused multiply-add (LLVM contracts nothing
without fast-math flags). Vectors of WIDTH doubles lower to whatever the target has (AVX2: one
register; SSE2 or NEON: two).
"""
from __future__ import annotations

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.core.errors import TypingError
from numba.extending import intrinsic

from ..kernels.tables import CX, CY, CZ

# nodes per vector: four doubles, one AVX2 register
WIDTH = 4

_F64 = ir.DoubleType()
_I64 = ir.IntType(64)
_VEC = ir.VectorType(_F64, WIDTH)


def _splat(c: float) -> ir.Constant:
    return ir.Constant(_VEC, [ir.Constant(_F64, float(c))] * WIDTH)


def _broadcast(builder: ir.IRBuilder, x: ir.Value) -> ir.Value:
    v = builder.insert_element(ir.Constant(_VEC, ir.Undefined), x, ir.Constant(ir.IntType(32), 0))
    return builder.shuffle_vector(v, ir.Constant(_VEC, ir.Undefined),
                                  ir.Constant(ir.VectorType(ir.IntType(32), WIDTH), [0] * WIDTH))


def _load(builder, aty, data, index):
    """WIDTH consecutive elements of a contiguous array from `index`, as doubles."""
    p = builder.gep(data, [index])
    if aty.dtype == types.float64:
        return builder.load(builder.bitcast(p, _VEC.as_pointer()), align=8)
    v = builder.load(builder.bitcast(p, ir.VectorType(ir.FloatType(), WIDTH).as_pointer()), align=4)
    return builder.fpext(v, _VEC)  # the scalar kernel widens each float32 in its float64 sum


@intrinsic
def ustar_lanes(typingctx, rows, nx, i, u0, u1, u2, g0, g1, g2):
    """u* = (sum_q c_q f_q + g/2) / (1 + sum_q f_q) at nodes i .. i + WIDTH - 1 of a gathered row:
    rows is the flat (19 nx) row buffer (population q of node i at q nx + i, float64 or float32),
    u0, u1, u2 the contiguous float64 rows that receive the three components. Each lane sums
    q = 0..18 from 0.0 with the zero-velocity terms kept (0.0 * f), as `_moments_at` does."""
    arrays = (rows, u0, u1, u2)
    if not all(isinstance(a, types.Array) and a.ndim == 1 and a.layout == "C" for a in arrays):
        raise TypingError("ustar_lanes takes contiguous one-dimensional arrays")
    if rows.dtype not in (types.float64, types.float32) or any(u.dtype != types.float64 for u in (u0, u1, u2)):
        raise TypingError("ustar_lanes reads float64 or float32 populations and writes float64 velocities")
    sig = types.void(rows, types.int64, types.int64, u0, u1, u2, types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        src = context.make_array(signature.args[0])(context, builder, value=args[0])
        n, start = args[1], args[2]
        outs = [context.make_array(signature.args[3 + c])(context, builder, value=args[3 + c]) for c in range(3)]
        r = mx = my = mz = _splat(0.0)
        for q in range(len(CX)):
            f = _load(builder, signature.args[0], src.data,
                      builder.add(builder.mul(ir.Constant(_I64, q), n), start))
            r = builder.fadd(r, builder.fmul(_splat(1.0), f))
            mx = builder.fadd(mx, builder.fmul(_splat(CX[q]), f))
            my = builder.fadd(my, builder.fmul(_splat(CY[q]), f))
            mz = builder.fadd(mz, builder.fmul(_splat(CZ[q]), f))
        inv = builder.fdiv(_splat(1.0), builder.fadd(_splat(1.0), r))
        for c, m in enumerate((mx, my, mz)):
            val = builder.fmul(builder.fadd(m, builder.fmul(_splat(0.5), _broadcast(builder, args[6 + c]))), inv)
            builder.store(val, builder.bitcast(builder.gep(outs[c].data, [start]), _VEC.as_pointer()), align=8)
        return context.get_dummy_value()

    return sig, codegen


def _spread_lanes(ncomp: int):
    """The intrinsic that adds the 3-point kernel's spreading of one point onto three consecutive
    nodes of a row, for ncomp components (solver/backends/cpu/ibm_blocks.py, `_spread3`)."""

    @intrinsic
    def spread_lanes(typingctx, rows, q, wts, w0, wzy, f0, f1, f2):
        """rows[c][q + k] += (wzy * wts[w0 + k]) * f_c for k = 0, 1, 2 and c < ncomp (rows: a 2-D
        contiguous array, one row a component; wts flat): lane k the scalar's two products and
        its sum. A fourth lane rides along and is given back its own value (a select before the
        store), so the caller makes sure that rows[c][q + 3] and wts[w0 + 3] exist and that no
        other thread writes node q + 3 meanwhile (it lies in the same lattice row)."""
        if not (isinstance(rows, types.Array) and rows.ndim == 2 and rows.layout == "C"
                and rows.dtype == types.float64 and isinstance(wts, types.Array) and wts.ndim == 1
                and wts.layout == "C" and wts.dtype == types.float64):
            raise TypingError("spread_lanes takes a contiguous 2-D float64 field and flat float64 weights")
        sig = types.void(rows, types.uint64, wts, types.uint64, types.float64, types.float64, types.float64,
                         types.float64)

        def codegen(context, builder, signature, args):
            field = context.make_array(signature.args[0])(context, builder, value=args[0])
            weights = context.make_array(signature.args[2])(context, builder, value=args[2])
            q, w0, wzy = args[1], args[3], args[4]
            (_, width) = cgutils.unpack_tuple(builder, field.shape, 2)
            wv = builder.load(builder.bitcast(builder.gep(weights.data, [w0]), _VEC.as_pointer()), align=8)
            dd = builder.fmul(_broadcast(builder, wzy), wv)
            keep = ir.Constant(ir.VectorType(ir.IntType(1), WIDTH), [1, 1, 1] + [0] * (WIDTH - 3))
            for c in range(ncomp):
                at = builder.add(builder.mul(ir.Constant(_I64, c), width), q)
                p = builder.bitcast(builder.gep(field.data, [at]), _VEC.as_pointer())
                old = builder.load(p, align=8)
                new = builder.fadd(old, builder.fmul(dd, _broadcast(builder, args[5 + c])))
                builder.store(builder.select(keep, new, old), p, align=8)
            return context.get_dummy_value()

        return sig, codegen

    return spread_lanes


spread_lanes1 = _spread_lanes(1)
spread_lanes3 = _spread_lanes(3)
