import math
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


@pytest.fixture(scope="session", autouse=True)
def _kernel_cache(tmp_path_factory):
    # generated kernels go to a per-session directory unless the user chose one
    os.environ.setdefault("DERKSEN_KERNEL_CACHE", str(tmp_path_factory.mktemp("kernels")))


def assert_same_tree(a, b, rel=1e-9, abs_=0.0, path=""):
    """Nested dicts and lists equal, floats to rel/abs_ (NaN equals NaN), everything else exactly."""
    if isinstance(a, dict):
        assert set(a) == set(b), path
        for k in a:
            assert_same_tree(a[k], b[k], rel, abs_, f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_tree(x, y, rel, abs_, f"{path}[{i}]")
    elif isinstance(a, float) and not isinstance(a, bool):
        assert (math.isnan(a) and math.isnan(b)) or a == pytest.approx(b, rel=rel, abs=abs_), path
    else:
        assert a == b, path


def run_shipped(name, *overrides):
    """Run a shipped scene with --set style overrides and return its dataset."""
    from solver.scene import load_scene
    from solver.run.loop import run_scene

    return run_scene(load_scene(name, list(overrides)), progress=False)


def pytest_addoption(parser):
    parser.addoption("--results", default=None,
                     help="results/<profile> of a finished workflow run, or a stored folder such as "
                          "book/measured/steady: check its numbers against the paper's (default: book/measured/steady)")
    parser.addoption("--profile", default=None,
                     help="the profile whose tolerances judge --results (config/tolerances.yaml); required with --results")


def pytest_ignore_collect(collection_path, config):
    """tests/cuda_sim runs in a process of its own (tests/unit/backends/test_cuda_backend.py starts
    it under numba-cuda's simulator); it is collected directly only under the simulator or with
    DERKSEN_CUDA_TESTS=1 (a GPU machine: DERKSEN_CUDA_TESTS=1 python -m pytest tests/cuda_sim)."""
    if collection_path.name == "cuda_sim" and collection_path.parent == ROOT / "tests":
        wanted = os.environ.get("NUMBA_ENABLE_CUDASIM") == "1" or os.environ.get("DERKSEN_CUDA_TESTS") == "1"
        return not wanted
    return None
