"""The workflow on a real (one-node) Slurm cluster started on this machine
(config/slurm/local_cluster.sh), through the project's Snakemake profile (config/slurm/profile):
its jobs go through sbatch and give the same numbers and datasets as a local run, and a case
that outlives its job's time limit finishes through resubmission with the dataset of an
uninterrupted run. About 8 minutes on 2 cores; needs root and Debian's slurm-wlm and munge (the
script installs them):

    python -m pytest -m cluster tests/cluster
"""
import hashlib
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tests.conftest import ROOT

pytestmark = pytest.mark.cluster
BIN = Path(sys.executable).parent
SCRIPT = ROOT / "config" / "slurm" / "local_cluster.sh"


def _env():
    return dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    if os.geteuid() != 0:
        pytest.skip("the test cluster's daemons need root")
    state = tmp_path_factory.mktemp("slurm")
    r = subprocess.run(["bash", str(SCRIPT), "start", str(state)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    yield state
    subprocess.run(["bash", str(SCRIPT), "stop", str(state)], timeout=120)
    assert not any((state / f"{n}.pid").exists() for n in ("slurmd", "slurmctld", "munged"))


def _snakemake(*args, timeout=1800):
    return subprocess.run([str(BIN / "snakemake"), *args], cwd=ROOT, env=_env(), capture_output=True, text=True,
                          timeout=timeout)


def _digest(path) -> str:
    """Every variable and attribute of a dataset but the run's timing and provenance."""
    h = hashlib.sha256()
    with xr.open_dataset(path) as ds:
        for name in sorted(ds.variables):
            if name not in ("wall_time", "mlups"):
                h.update(name.encode() + ds[name].values.tobytes())
        for k in sorted(ds.attrs):
            if k not in ("git_revision", "solver_version"):
                h.update(f"{k}={ds.attrs[k]}".encode())
    return h.hexdigest()


def test_the_smoke_workflow_through_slurm_equals_a_local_run(cluster, tmp_path):
    slurm, local = tmp_path / "slurm", tmp_path / "local"
    r = _snakemake("--profile", "config/slurm/profile", "figures", "numbers", "--config", "profile=smoke",
                   "cases=[A,B,C]", f"results={slurm}")
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-4000:]
    # the bed and the three cases went through sbatch; the cheap rules ran locally
    assert len(re.findall(r"has been submitted with SLURM jobid", out)) == 4
    assert "localrule figure:" in out and "localrule numbers:" in out
    r = _snakemake("-c2", "figures", "numbers", "--config", "profile=smoke", "cases=[A,B,C]", f"results={local}")
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    assert (slurm / "smoke" / "numbers.csv").read_text() == (local / "smoke" / "numbers.csv").read_text()
    for n in (1, 2, 3, 4, 5):
        assert (slurm / "smoke" / "figures" / f"fig{n:02d}.png").stat().st_size > 0
    for case in "ABC":
        with xr.open_dataset(slurm / "smoke" / "cases" / f"{case}.nc") as a, \
                xr.open_dataset(local / "smoke" / "cases" / f"{case}.nc") as b:
            for name in a.data_vars:
                if name not in ("wall_time", "mlups"):
                    assert np.array_equal(a[name].values, b[name].values, equal_nan=True), (case, name)


def test_a_case_longer_than_its_job_finishes_through_resubmission(cluster, tmp_path):
    """Case B at smoke made 6000 steps long (about 80 s here) under a 1-minute job limit: the
    first job is killed at its limit, Snakemake resubmits it, the case resumes from its last
    checkpoint, and the dataset is the one an uninterrupted run of the same scene writes."""
    res = tmp_path / "res"
    r = _snakemake("--profile", "config/slurm/profile", str(res / "smoke" / "cases" / "B.nc"), "--config",
                   "profile=smoke", "cases=[B]", f"results={res}", "job_minutes=1", "case_set=[run.steps=6000]")
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-4000:]
    assert len(re.findall(r"has been submitted with SLURM jobid", out)) >= 3  # bed, case, the case again
    log = (res / "smoke" / "logs" / "case_B.log").read_text()
    ckpt = re.search(r"--set checkpoint.interval=(\d+)", out).group(1)
    bed = res / "smoke" / "beds" / "seed1_layers0.nc"
    direct = tmp_path / "direct.nc"
    r = subprocess.run([sys.executable, "-m", "solver", "case", "B", "--profile", "smoke", "--bed", str(bed), "-o",
                        str(direct), "--no-progress", "--set", "run.steps=6000", "--set",
                        f"checkpoint.interval={ckpt}"], cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    with xr.open_dataset(res / "smoke" / "cases" / "B.nc") as a:
        assert a.attrs["steps_done"] == 6000 and "wrote" in log
    assert _digest(res / "smoke" / "cases" / "B.nc") == _digest(direct)
