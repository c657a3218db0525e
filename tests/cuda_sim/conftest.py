"""The CUDA backend's equivalence tests. They need the cuda backend: a GPU, or numba-cuda's
simulator (NUMBA_ENABLE_CUDASIM=1 set before numba is imported, so in a process of their own:
tests/unit/backends/test_cuda_backend.py runs them that way in the default suite). On a GPU machine:
python -m pytest tests/cuda_sim."""
import pytest

from solver.backends.probe import problem


def pytest_collection_modifyitems(config, items):
    why = problem("cuda")
    if why:
        for item in items:
            item.add_marker(pytest.mark.skip(reason=why))
