"""The CPU's page-padded population arrays (solver/backends/cpu/lattice.py): the layout the
generated kernel's flat stores assume, and the guarantees that keep a padded lattice's results
those of an unpadded one."""
import numpy as np
import pytest

from solver.backends.cpu import CpuBackend
from solver.backends.cpu.lattice import PAGE, flat, lattice, q_stride


@pytest.mark.parametrize("shape,dtype", [((19, 60, 30, 60), "float64"), ((19, 60, 30, 60), "float32"),
                                         ((19, 80, 40, 80), "float64"), ((19, 6, 5, 7), "float64")])
def test_population_planes_are_a_whole_number_of_pages_apart_and_flat_finds_each(shape, dtype):
    h = lattice(shape, dtype)
    nq, nz, ny, nx = shape
    stride = q_stride(nx, ny, nz, h.itemsize)
    assert h.shape == shape and h.dtype == np.dtype(dtype)
    assert h.strides[0] == stride * h.itemsize and h.strides[0] % PAGE == 0
    assert 0 <= stride - nx * ny * nz < PAGE // h.itemsize  # at most a page of padding per population
    assert h.ctypes.data % PAGE == 0
    h[...] = np.arange(h.size, dtype=dtype).reshape(shape)
    f = flat(h)
    for q in (0, 1, nq - 1):  # population q's cell c at q * stride + c, as the kernel writes it
        assert np.array_equal(f[q * stride:q * stride + nx * ny * nz], h[q].reshape(-1))


def test_an_array_of_another_layout_is_refused_by_name():
    with pytest.raises(ValueError, match="q stride of 108032 elements"):
        flat(np.zeros((19, 60, 30, 60)))


def test_the_total_mass_of_a_padded_lattice_is_the_unpadded_sum_to_the_bit():
    """numpy sums a strided array block by block, in another order than a contiguous one: the
    backend sums a contiguous copy, so mass and the samples' totals do not change with the layout."""
    h = lattice((19, 60, 30, 60), "float64")
    differs = 0
    for seed in range(4):
        h[...] = 1e-2 + 1e-3 * np.random.default_rng(seed).standard_normal(h.shape)
        plain = float(np.sum(np.ascontiguousarray(h), dtype=np.float64))
        assert CpuBackend().total(h) == plain
        differs += float(np.sum(h, dtype=np.float64)) != plain
    assert differs  # why it must: the strided sum is another number (3 of these 4 lattices)
