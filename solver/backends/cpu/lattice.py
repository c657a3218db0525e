"""The CPU's population arrays: h[q, z, y, x] with the distance between two populations' planes
(the q stride) rounded up to a whole number of memory pages.

A row's stream-collide reads 19 shifted source rows and writes 19 destination rows, one per
population, a q stride apart. When that stride is not a multiple of the 4 KiB page, the 38
streams sit at scattered offsets within a page, and on x86 cores a load whose address matches an
earlier, unrelated store's in its low 12 bits waits for that store ("4K aliasing"): with 38
streams such near-coincidences happen in most rows. With a page-multiple stride every
population's row sits at the same page offset, and they do not (the book's fluid chapter has the
measurement, at the a = 3 grid 60 x 30 x 60, whose planes are 14,400 bytes). The padding is at
most a page per population, and the arithmetic is untouched: the same sums in the same order,
every bit as with an unpadded array.

`lattice` makes such an array (a view of shape (19, nz, ny, nx) into a (19, stride) buffer) and
`flat` hands the generated stream-collide, which writes through flat indices, its memory as one
1-D array; `q_stride` is the one rule both and the kernel's generator follow."""
from __future__ import annotations

import numpy as np

PAGE = 4096  # bytes


def q_stride(nx: int, ny: int, nz: int, itemsize: int) -> int:
    """Elements between the planes of two populations: the cells, rounded up to whole pages."""
    per_page = max(PAGE // int(itemsize), 1)
    cells = int(nx) * int(ny) * int(nz)
    return -(-cells // per_page) * per_page


def lattice(shape, dtype) -> np.ndarray:
    """An uninitialised population array of shape (nq, nz, ny, nx) whose q stride is q_stride
    (a view into a (nq, stride) buffer, page-aligned; C-contiguous where no padding is needed)."""
    nq, nz, ny, nx = (int(n) for n in shape)
    dt = np.dtype(dtype)
    stride = q_stride(nx, ny, nz, dt.itemsize)
    raw = np.empty(nq * stride * dt.itemsize + PAGE, dtype=np.uint8)
    start = (-raw.ctypes.data) % PAGE
    buf = raw[start:start + nq * stride * dt.itemsize].view(dt).reshape(nq, stride)
    return buf[:, :nx * ny * nz].reshape(nq, nz, ny, nx)


def flat(h: np.ndarray) -> np.ndarray:
    """The memory of a population array made by `lattice` as one 1-D array, from its first element
    to its last (population q's cell c at q * q_stride + c), which the generated kernel writes
    through flat indices; refused, naming what it found, for an array of another layout."""
    nq, nz, ny, nx = h.shape
    stride = q_stride(nx, ny, nz, h.itemsize)
    it = h.itemsize
    if h.strides != (stride * it, ny * nx * it, nx * it, it):
        raise ValueError(f"population array with strides {h.strides}: the CPU kernels expect a q stride of "
                         f"{stride} elements (solver/backends/cpu/lattice.py: lattice)")
    # every element of this view lies within h's own extent (its first to its last element)
    return np.lib.stride_tricks.as_strided(h, shape=((nq - 1) * stride + nx * ny * nz,), strides=(it,))
