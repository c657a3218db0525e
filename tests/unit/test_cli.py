"""The command line: exit codes, one-line errors, atomic outputs, stopping on instability."""
import os
import subprocess
import sys

import xarray as xr

from tests.conftest import ROOT


def cli(*args, env=None):
    e = dict(os.environ, **(env or {}))
    return subprocess.run([sys.executable, "-m", "solver", *args], cwd=ROOT, capture_output=True,
                          text=True, env=e, timeout=600)


def test_check_ok_and_refused():
    ok = cli("check", "couette")
    assert ok.returncode == 0 and "tau          0.8" in ok.stdout and "Mach" in ok.stdout
    bad = cli("check", "couette", "--set", "fluid.nu=0", "--set", "walls.top.velocity=[1, 0]")
    assert bad.returncode == 2
    lines = bad.stderr.strip().splitlines()
    assert len(lines) == 1 and "fluid.nu" in lines[0] and "Traceback" not in bad.stderr


def test_missing_scene_file():
    r = cli("check", "no_such_scene")
    assert r.returncode == 2 and "not found" in r.stderr and "couette" in r.stderr


def test_run_writes_a_complete_dataset(tmp_path):
    out = tmp_path / "c.nc"
    r = cli("run", "couette", "-o", str(out), "--set", "run.steps=200", "--no-progress")
    assert r.returncode == 0, r.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["c.nc"]  # no temporary left behind
    with xr.open_dataset(out) as ds:
        assert ds.attrs["status"] == "complete" and ds.attrs["steps_done"] == 200
        for name in list(ds.data_vars) + list(ds.coords):
            assert ds[name].attrs.get("units") and ds[name].attrs.get("long_name"), name
        assert "nu: 0.1" in ds.attrs["scene"]


def test_unstable_run_stops_with_step_and_cause(tmp_path):
    """A BGK Taylor-Green vortex at tau = 0.5001 and Mach 0.26 blows up; the run must stop at a
    stability check, say so in one line, exit 1 and keep what it had recorded."""
    out = tmp_path / "tg.nc"
    r = cli("run", "taylor_green", "-o", str(out), "--no-progress",
            "--set", "fluid.collision=bgk", "--set", "limits.tau_min=0.50001", "--set", "limits.envelope=warn", "--set", "fluid.nu=3e-5",
            "--set", "initial.amplitude=0.15", "--set", "run.steps=20000",
            "--set", "limits.check_interval=20", "--set", "output.interval=20")
    assert r.returncode == 1
    assert "unstable at step" in r.stderr and ("Mach" in r.stderr or "non-finite" in r.stderr)
    assert not out.exists()
    partial = tmp_path / "tg.partial.nc"
    with xr.open_dataset(partial) as ds:
        assert ds.attrs["status"].startswith("unstable at step")
        assert ds.attrs["steps_done"] < 20000 and ds.time.size >= 1


def test_ladder_refuses_an_unknown_profile_and_a_bad_measure(tmp_path):
    r = cli("ladder", "--profile", "fast")
    assert r.returncode == 2 and "unknown profile 'fast'" in r.stderr and "quick" in r.stderr
    from solver.errors import SceneError
    from solver.ladder import load_measure

    bad = tmp_path / "ladder.yaml"
    bad.write_text("array_box_over_a: [1.5]\nre_p: 0.01\nrelax_times: 16\n")
    try:
        load_measure(bad)
    except SceneError as exc:
        assert "array_box_over_a" in str(exc) and "1.5" in str(exc)
    else:
        raise AssertionError("a period of 1.5a (overlapping spheres) was accepted")


def test_a_run_stops_at_its_time_budget_and_the_same_command_resumes(tmp_path):
    """--time-budget (a cluster job's limit): the run stops at the first checkpoint after the
    budget, exit code 3, no output; the same command without it resumes and writes the dataset an
    uninterrupted run writes, bit for bit."""
    import numpy as np
    import xarray as xr

    sets = ["--set", "run.steps=2000", "--set", "checkpoint.interval=500"]
    out, ref = tmp_path / "c.nc", tmp_path / "ref.nc"
    r = cli("run", "couette", "-o", str(out), "--no-progress", *sets, "--time-budget", "0")
    assert r.returncode == 3 and "stopped at step 500" in r.stderr
    assert not out.exists() and (tmp_path / "c.nc.ckpt").exists()
    assert cli("run", "couette", "-o", str(out), "--no-progress", *sets).returncode == 0
    assert cli("run", "couette", "-o", str(ref), "--no-progress", *sets).returncode == 0
    with xr.open_dataset(out) as a, xr.open_dataset(ref) as b:
        for name in ("ux_mean", "mass", "fluid_momentum"):
            assert np.array_equal(a[name].values, b[name].values)
    r = cli("run", "couette", "-o", str(tmp_path / "x.nc"), "--time-budget", "10")
    assert r.returncode == 2 and "--time-budget needs checkpoints" in r.stderr
