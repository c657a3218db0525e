"""The CUDA backend without a GPU: its kernels against the CPU's under numba-cuda's simulator (in a
process of its own, since the simulator must be chosen before numba is imported), and a clear
refusal of run.backend = cuda where no GPU is found."""
import os
import subprocess
import sys

import pytest

from solver.backends.probe import problem
from tests.conftest import ROOT


def test_cuda_kernels_match_the_cpu_in_the_simulator():
    env = dict(os.environ, NUMBA_ENABLE_CUDASIM="1")
    r = subprocess.run([sys.executable, "-m", "pytest", "tests/cuda_sim", "-q", "-p", "no:cacheprovider"],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]
    assert " passed" in r.stdout and "skipped" not in r.stdout and "failed" not in r.stdout


@pytest.mark.skipif(problem("cuda") is None, reason="this machine has a CUDA GPU (or runs the simulator)")
def test_cuda_is_refused_before_any_step_without_a_gpu(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_ENABLE_CUDASIM"}
    for cmd in (["check", "couette"], ["run", "couette", "-o", str(tmp_path / "c.nc")]):
        r = subprocess.run([sys.executable, "-m", "solver", *cmd, "--set", "run.backend=cuda"], cwd=ROOT, env=env,
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 2, r.stderr
        assert "'run.backend' = cuda" in r.stderr and "no CUDA GPU" in r.stderr and "allowed here: cpu" in r.stderr
    assert not (tmp_path / "c.nc").exists()
