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


def run_shipped(name, *overrides):
    """Run a shipped scene with --set style overrides and return its dataset."""
    from solver.scene import load_scene
    from solver.run.loop import run_scene

    return run_scene(load_scene(name, list(overrides)), progress=False)


def pytest_addoption(parser):
    parser.addoption("--results", default=None,
                     help="results/<profile> of a finished workflow run: check its numbers against the paper's")
