"""Case B at the smoke profile from the command line (the coupled simulation end to end), and
the checkpoint/restart guarantee: a run killed at any moment and restarted gives the same
dataset, bit for bit, and never leaves a corrupt output."""
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr

from tests.conftest import ROOT


def _case(out, bed, *extra):
    return [sys.executable, "-m", "solver", "case", "B", "--profile", "smoke", "-o", str(out), "--bed", str(bed),
            "--no-progress", *extra]


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("smoke")
    bed = d / "bed.nc"
    r = subprocess.run([sys.executable, "-m", "solver", "bed", "-o", str(bed), "--seed", "1", "--no-progress",
                        "--set", "L_over_a=20.0"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    out = d / "B.nc"
    t = time.perf_counter()
    r = subprocess.run(_case(out, bed), cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    return d, bed, out, time.perf_counter() - t


def test_case_B_smoke_runs_and_reports_the_paper_quantities(smoke_run):
    d, bed, out, wall = smoke_run
    with xr.open_dataset(out) as ds:
        assert ds.attrs["status"] == "complete"
        assert ds.attrs["models"] == "fluid, walls, fixed spheres, free spheres, gravity, collisions, lubrication"
        assert int(ds.fixed.sum()) == 44 and ds.particle.size == 286
        for name in ("ux_interstitial", "phi", "solids_flux", "phi_omega_y", "bed_height", "k_star",
                     "position", "velocity", "angular_velocity", "force", "torque", "snapshot_pressure"):
            assert name in ds and ds[name].attrs["units"] and ds[name].attrs["long_name"], name
        # the measured shear rate is near the nominal one the wall speed was set for (1/gamma
        # is too short for a steady bed: a loose 25%), and Re, theta follow from it
        scene_gamma = 0.12 * 0.1 / 9
        assert abs(float(ds.gamma0) / scene_gamma - 1) < 0.25
        assert float(ds.Re) == pytest.approx(float(ds.gamma0) * 9 / 0.1)
        # the solids fraction integrates to the spheres' volume (exact slice volumes)
        vol = float(ds.phi[-1].sum()) * 60 * 30
        assert vol == pytest.approx(286 * 4 / 3 * np.pi * 27, rel=1e-9)
        # hard spheres never overlap, and stay between the walls
        x = ds.position.values[-1]
        r = x[:, None] - x[None]
        r[..., 0] -= 60 * np.round(r[..., 0] / 60)
        r[..., 1] -= 30 * np.round(r[..., 1] / 30)
        dist = np.sqrt((r**2).sum(-1)) + 1e9 * np.eye(len(x))
        assert dist.min() > 6.0 * (1 - 1e-9)
        assert x[:, 2].min() >= 3.0 - 1e-9


def test_killed_run_restarts_bit_identical(smoke_run):
    d, bed, ref, _ = smoke_run
    out = d / "B_restart.nc"
    ckpt = d / "B_restart.nc.ckpt"
    p = subprocess.Popen(_case(out, bed), cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t0 = time.perf_counter()
    while not ckpt.exists() and p.poll() is None and time.perf_counter() - t0 < 600:
        time.sleep(0.05)
    time.sleep(1.3)  # then at an arbitrary moment between checkpoints
    p.send_signal(signal.SIGKILL)
    p.wait()
    assert ckpt.exists() and not out.exists()  # no output, corrupt or otherwise, only the checkpoint
    r = subprocess.run(_case(out, bed), cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr[-2000:]
    assert not ckpt.exists()  # removed once the output is written
    with xr.open_dataset(ref) as a, xr.open_dataset(out) as b:
        for name in a.data_vars:
            if name in ("wall_time", "mlups"):
                continue
            assert np.array_equal(a[name].values, b[name].values, equal_nan=True), name
        assert a.attrs["steps_done"] == b.attrs["steps_done"]
