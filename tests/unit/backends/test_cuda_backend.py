"""The CUDA backend without a GPU: its kernels against the CPU's under numba-cuda's simulator (in a
process of its own, since the simulator must be chosen before numba is imported), the offline PTX
check's coverage, and a clear refusal of run.backend = cuda where no GPU is found."""
import json
import os
import subprocess
import sys

import pytest

from solver.backends.probe import problem
from tests.conftest import ROOT


# The simulator runs a CUDA thread as a Python thread (tests/cuda_sim: 8 minutes on 2 cores in
# all). The default run takes the kernels' own equivalences (the fluid step in every forcing mode,
# float32, the stability guard, the device's forcing step with row-sum scaling, the wrap, the
# bench's paths: about 3 minutes); the runs of several coupled steps (a bed's trajectories, a
# restart, two plain forcing passes: about 5) are slow ones.
COUPLED = "coupled_bed or restarted or plain"


@pytest.mark.parametrize("selection", [pytest.param(f"not ({COUPLED})", id="kernels"),
                                       pytest.param(COUPLED, id="coupled", marks=pytest.mark.slow)])
def test_cuda_kernels_match_the_cpu_in_the_simulator(selection):
    env = dict(os.environ, NUMBA_ENABLE_CUDASIM="1")
    r = subprocess.run([sys.executable, "-m", "pytest", "tests/cuda_sim", "-q", "-p", "no:cacheprovider",
                        "-k", selection], cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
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


@pytest.mark.slow  # its scene under the simulator: about 2 minutes on 2 cores
def test_the_offline_ptx_check_launches_every_cuda_kernel(tmp_path):
    """solver/ptxcheck.py compiles for the device what its scene launches under the simulator, so
    that scene must launch every kernel the backend defines, with arguments of known numba types,
    or a kernel would go unchecked (a new kernel the scene misses fails here)."""
    from solver.ptxcheck import defined_kernels

    env = dict(os.environ, NUMBA_ENABLE_CUDASIM="1")
    r = subprocess.run([sys.executable, "-m", "solver.ptxcheck", str(tmp_path), "--record-only"], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    launched = json.loads((tmp_path / "launches.json").read_text())
    assert sorted(launched) == defined_kernels() and len(launched) >= 16
    assert all(d[0] != "unknown" for sigs in launched.values() for sig in sigs for d in sig)
    # float64 and float32 populations both reach the emitted fluid kernel, each from its module
    sigs = launched["solver.backends.cuda.codegen:stream_collide"]
    assert {sig[1][1] for sig in sigs} == {"float32", "float64"} and all(sig[0][0] == "module" for sig in sigs)


def test_the_offline_ptx_check_says_what_it_needs_where_the_toolkit_is_missing(tmp_path):
    from solver.ptxcheck import toolkit_problem

    if not toolkit_problem():
        pytest.skip("this machine compiles CUDA kernels to PTX: python -m solver.ptxcheck runs in full here")
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_ENABLE_CUDASIM"}
    r = subprocess.run([sys.executable, "-m", "solver.ptxcheck", str(tmp_path)], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 3 and "config/gpu/requirements.txt" in r.stderr, r.stderr[-2000:]
    assert not (tmp_path / "ptx.json").exists()
