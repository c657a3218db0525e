"""Explicit vector code for the CPU kernels: several lattice nodes (or the four values of a
node's record) in the lanes of one vector, each lane doing the scalar kernel's IEEE operations in
the scalar kernel's order, so that every result is the scalar one bit for bit.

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


def _ustar_vectors(builder, aty, data, n, start, gs):
    """u*'s three components at nodes start .. start + WIDTH - 1 of a gathered row (flat (19 n),
    population q of node i at q n + i), each a vector: every lane sums q = 0..18 from 0.0 with
    the zero-velocity terms kept (0.0 * f), as `_moments_at` does, then (m + g/2) / (1 + r)."""
    r = mx = my = mz = _splat(0.0)
    for q in range(len(CX)):
        f = _load(builder, aty, data, builder.add(builder.mul(ir.Constant(_I64, q), n), start))
        r = builder.fadd(r, builder.fmul(_splat(1.0), f))
        mx = builder.fadd(mx, builder.fmul(_splat(CX[q]), f))
        my = builder.fadd(my, builder.fmul(_splat(CY[q]), f))
        mz = builder.fadd(mz, builder.fmul(_splat(CZ[q]), f))
    inv = builder.fdiv(_splat(1.0), builder.fadd(_splat(1.0), r))
    return [builder.fmul(builder.fadd(m, builder.fmul(_splat(0.5), _broadcast(builder, gc))), inv)
            for m, gc in zip((mx, my, mz), gs)]


def _shuffle(builder, a, b, lanes):
    return builder.shuffle_vector(a, b, ir.Constant(ir.VectorType(ir.IntType(32), WIDTH), lanes))


def _ustar_records(with_volumes: bool):
    """The intrinsic that writes u* at WIDTH nodes of a gathered row as records (u*_x, u*_y, u*_z,
    v) of four doubles a node, v the spread point volume of the node (with_volumes) or 0.0."""

    @intrinsic
    def ustar_records(typingctx, rows, nx, i, rec, at, vol, vat, g0, g1, g2):
        """rec[at + 4 k + c] = u*_c of node i + k of the gathered row (rows: flat (19 nx),
        float64 or float32 populations) for k < WIDTH, c < 3, and rec[at + 4 k + 3] = vol[vat + k]
        (or 0.0): the lanes of `_ustar_vectors`, transposed by shuffles (which move bits only)."""
        if not all(isinstance(a, types.Array) and a.ndim == 1 and a.layout == "C" for a in (rows, rec, vol)):
            raise TypingError("ustar_records takes contiguous one-dimensional arrays")
        if rows.dtype not in (types.float64, types.float32) or rec.dtype != types.float64 \
                or vol.dtype != types.float64:
            raise TypingError("ustar_records reads float64 or float32 populations and writes float64 records")
        sig = types.void(rows, types.int64, types.int64, rec, types.int64, vol, types.int64, types.float64,
                         types.float64, types.float64)

        def codegen(context, builder, signature, args):
            src = context.make_array(signature.args[0])(context, builder, value=args[0])
            out = context.make_array(signature.args[3])(context, builder, value=args[3])
            u0, u1, u2 = _ustar_vectors(builder, signature.args[0], src.data, args[1], args[2], args[7:10])
            if with_volumes:
                va = context.make_array(signature.args[5])(context, builder, value=args[5])
                v = _load(builder, signature.args[5], va.data, args[6])
            else:
                v = _splat(0.0)
            # 4 x 4 transpose: component rows -> node records
            t0 = _shuffle(builder, u0, u1, [0, 4, 1, 5])
            t1 = _shuffle(builder, u0, u1, [2, 6, 3, 7])
            t2 = _shuffle(builder, u2, v, [0, 4, 1, 5])
            t3 = _shuffle(builder, u2, v, [2, 6, 3, 7])
            recs = (_shuffle(builder, t0, t2, [0, 1, 4, 5]), _shuffle(builder, t0, t2, [2, 3, 6, 7]),
                    _shuffle(builder, t1, t3, [0, 1, 4, 5]), _shuffle(builder, t1, t3, [2, 3, 6, 7]))
            for k, val in enumerate(recs):
                p = builder.gep(out.data, [builder.add(args[4], ir.Constant(_I64, 4 * k))])
                builder.store(val, builder.bitcast(p, _VEC.as_pointer()), align=8)
            return context.get_dummy_value()

        return sig, codegen

    return ustar_records


ustar_records0 = _ustar_records(False)
ustar_records1 = _ustar_records(True)


@intrinsic
def interp_records(typingctx, rec, kk, ny, nx, j0, j1, j2, i0, i1, i2, wts, w0):
    """The 3-point kernel's interpolation of records (four doubles a node: solver/backends/cpu/
    ibm_blocks.py, prepare_slabs) over the support planes kk[0..2] (kk[a] < 0: beyond a wall,
    skipped), rows j0..j2 and columns i0..i2: returns sum d rec[node] lane by lane, d = (wz wy)
    wx with wx, wy, wz = wts[w0 + c], wts[w0 + 3 + b], wts[w0 + 6 + a] (flat weights), nodes
    plane, row, column, as `_interp3` sums each component: the same bits per lane."""
    if not (isinstance(rec, types.Array) and rec.ndim == 1 and rec.layout == "C" and rec.dtype == types.float64
            and isinstance(wts, types.Array) and wts.ndim == 1 and wts.layout == "C"
            and wts.dtype == types.float64 and isinstance(kk, types.Array) and kk.ndim == 1
            and kk.dtype == types.int64):
        raise TypingError("interp_records takes flat float64 records and weights and int64 planes")
    ret = types.UniTuple(types.float64, WIDTH)
    idx = types.uint64
    sig = ret(rec, kk, idx, idx, idx, idx, idx, idx, idx, idx, wts, idx)

    def codegen(context, builder, signature, args):
        R = context.make_array(signature.args[0])(context, builder, value=args[0])
        KK = context.make_array(signature.args[1])(context, builder, value=args[1])
        Wt = context.make_array(signature.args[10])(context, builder, value=args[10])
        ny_, nx_ = args[2], args[3]
        js, cols, w0 = args[4:7], args[7:10], args[11]

        def weight(off):
            return builder.load(builder.gep(Wt.data, [builder.add(w0, ir.Constant(_I64, off))]))

        acc = cgutils.alloca_once_value(builder, _splat(0.0))
        for a in range(3):
            k = builder.load(builder.gep(KK.data, [ir.Constant(_I64, a)]))
            with builder.if_then(builder.icmp_signed(">=", k, ir.Constant(_I64, 0))):
                rk = builder.mul(k, ny_)
                wz = weight(6 + a)
                for b in range(3):
                    wzy = builder.fmul(wz, weight(3 + b))
                    r = builder.mul(builder.add(rk, js[b]), nx_)
                    for c in range(3):
                        d = _broadcast(builder, builder.fmul(wzy, weight(c)))
                        p = builder.gep(R.data, [builder.mul(builder.add(r, cols[c]), ir.Constant(_I64, 4))])
                        v = builder.load(builder.bitcast(p, _VEC.as_pointer()), align=8)
                        builder.store(builder.fadd(builder.load(acc), builder.fmul(d, v)), acc)
        s = builder.load(acc)
        lanes = [builder.extract_element(s, ir.Constant(ir.IntType(32), c)) for c in range(WIDTH)]
        return context.make_tuple(builder, signature.return_type, lanes)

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
