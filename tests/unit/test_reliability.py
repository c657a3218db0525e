"""Nothing lost, nothing executed from a file (the defects a new user met, each reproduced here):
paths a run will write are checked before its first step, a checkpoint cannot delete or
execute anything, and no number of a scene that must be finite passes as NaN or infinity."""
import pickle

import numpy as np
import pytest

from solver.errors import InstabilityError, SceneError
from solver.run import checkpoint as ckpt
from solver.run.loop import _check_spheres, run_scene
from solver.scene import load_scene
from tests.unit.test_cli import cli

SHORT = ["--set", "run.steps=200", "--no-progress"]


def test_a_checkpoint_named_like_the_output_is_refused_and_nothing_is_deleted(tmp_path):
    out = tmp_path / "x.nc"
    r = cli("run", "couette", "-o", str(out), "--checkpoint", str(out), *SHORT, "--set", "checkpoint.interval=50")
    assert r.returncode == 2 and "--checkpoint" in r.stderr and "-o/--output" in r.stderr
    keep = tmp_path / "keep.nc"
    keep.write_text("mine")
    r = cli("run", "couette", "-o", str(tmp_path / "y.nc"), "--checkpoint", str(keep), *SHORT)
    assert r.returncode == 2 and "checkpoint.interval" in r.stderr
    assert keep.read_text() == "mine" and not (tmp_path / "y.nc").exists()


@pytest.mark.parametrize("where", ["directory", "missing", "unwritable", "scene"])
def test_an_output_that_cannot_be_written_is_refused_before_any_step(tmp_path, where):
    scene = tmp_path / "s.yaml"
    scene.write_text(_couette_text())
    out = {"directory": tmp_path, "missing": tmp_path / "no" / "x.nc", "unwritable": "/proc/x.nc",
           "scene": scene}[where]
    r = cli("run", str(scene), "-o", str(out), *SHORT)
    assert r.returncode == 2 and "-o/--output" in r.stderr and "Traceback" not in r.stderr
    assert "steps" not in r.stdout  # refused, not run
    assert scene.read_text() == _couette_text()


def _couette_text():
    from tests.conftest import ROOT

    return (ROOT / "config" / "scenes" / "couette.yaml").read_text()


def _run_with_checkpoint(tmp_path, steps=40, **kw):
    scene = load_scene("couette", [f"run.steps={steps}", "output.interval=10", "checkpoint.interval=20"])
    return scene, run_scene(scene, progress=False, checkpoint_path=tmp_path / "run.ckpt", **kw)


def test_a_crafted_checkpoint_runs_no_code_and_is_refused_by_name(tmp_path):
    marker = tmp_path / "ran"

    class Payload:
        def __reduce__(self):
            return (open, (str(marker), "w"))

    (tmp_path / "run.ckpt").write_bytes(pickle.dumps({"version": 1, "payload": Payload()}))
    with pytest.raises(SceneError, match="run.ckpt is damaged or not a checkpoint"):
        _run_with_checkpoint(tmp_path)
    assert not marker.exists()


def test_a_truncated_or_empty_checkpoint_is_refused_by_name(tmp_path):
    scene = load_scene("couette", ["run.steps=40", "output.interval=10", "checkpoint.interval=20"])
    from solver.coupling.stepper import Stepper
    from solver.run.recorder import Recorder

    step = Stepper(scene)
    rec = Recorder(step, scene)
    rec.sample()
    path = tmp_path / "run.ckpt"
    ckpt.save(path, scene, step, rec, 1.0)
    whole = path.read_bytes()
    for damaged in (whole[: len(whole) // 2], b"", b"garbage"):
        path.write_bytes(damaged)
        with pytest.raises(SceneError, match="remove it to start the run afresh"):
            ckpt.load(path, scene, Stepper(scene), Recorder(step, scene))


def test_a_checkpoint_of_other_code_is_refused_unless_asked(tmp_path, monkeypatch):
    """The checkpoint carries the solver sources' hash; a resumed run of the same code equals the
    uninterrupted one bit for bit (the step-20 checkpoint is left behind by a run stopped early)."""
    from solver.errors import TimeBudgetExhausted

    scene = load_scene("couette", ["run.steps=40", "output.interval=10", "checkpoint.interval=20"])
    path = tmp_path / "run.ckpt"
    with pytest.raises(TimeBudgetExhausted):
        run_scene(scene, progress=False, checkpoint_path=path, deadline=0.0)  # stops at step 20
    monkeypatch.setattr(ckpt, "source_hash", lambda: "0" * 64)
    with pytest.raises(SceneError, match="other solver code.*--resume-other-code"):
        run_scene(scene, progress=False, checkpoint_path=path)
    resumed = run_scene(scene, progress=False, checkpoint_path=path, resume_other_code=True)
    monkeypatch.undo()
    full = run_scene(scene, progress=False)
    for name in ("ux_mean", "mass"):
        assert np.array_equal(resumed[name].values, full[name].values)


def test_a_checkpoint_ends_a_run_early_or_extends_it(tmp_path):
    """The run's length is not part of the scene a checkpoint names: a run stopped at its step-20
    checkpoint and resumed with run.steps = 20 is the 20-step run, and resumed with run.steps =
    60 the 60-step run, bit for bit; one resumed with fewer steps than it holds is refused."""
    from solver.errors import TimeBudgetExhausted

    def scene(steps):
        return load_scene("couette", [f"run.steps={steps}", "output.interval=10", "checkpoint.interval=20"])

    path = tmp_path / "run.ckpt"
    with pytest.raises(TimeBudgetExhausted):
        run_scene(scene(40), progress=False, checkpoint_path=path, deadline=0.0)  # stops at step 20
    with pytest.raises(SceneError, match="at step 20, past run.steps = 10"):
        run_scene(scene(10), progress=False, checkpoint_path=path)
    for steps in (20, 60):
        resumed = run_scene(scene(steps), progress=False, checkpoint_path=path)
        full = run_scene(scene(steps), progress=False)
        assert int(resumed.attrs["steps_done"]) == steps
        for name in ("ux_mean", "mass", "time"):
            assert np.array_equal(resumed[name].values, full[name].values), (steps, name)


def test_a_finished_run_that_keeps_its_final_state_is_extended_bit_for_bit(tmp_path):
    """checkpoint.keep_final: the finished run leaves its end state as the checkpoint (the CLI
    keeps the file), the same scene with more steps extends it into the run that had been
    planned that long from the start, spheres and all (positions, velocities and the previous
    velocities of the virtual-mass scheme), and the same scene again gives its own dataset."""
    sets = ["output.interval=10", "checkpoint.interval=20", "checkpoint.keep_final=true"]
    out, cp = tmp_path / "s.nc", tmp_path / "s.nc.ckpt"
    r = cli("run", "sphere_settling", "-o", str(out), "--no-progress", *[a for s in ["run.steps=30", *sets]
                                                                         for a in ("--set", s)])
    assert r.returncode == 0, r.stderr
    assert cp.exists(), "the final state was not kept"
    scene = lambda n: load_scene("sphere_settling", [f"run.steps={n}", *sets])  # noqa: E731
    again = run_scene(scene(30), progress=False, checkpoint_path=cp)
    extended = run_scene(scene(70), progress=False, checkpoint_path=cp)
    full = run_scene(scene(70), progress=False)
    first = run_scene(scene(30), progress=False)
    assert int(extended.attrs["steps_done"]) == 70
    for name in ("position", "velocity", "angular_velocity", "force", "ux_mean", "mass", "time"):
        assert np.array_equal(extended[name].values, full[name].values), name
        assert np.array_equal(again[name].values, first[name].values), name
    assert not np.array_equal(extended["position"].values[-1], first["position"].values[-1])  # it moved on


def test_a_run_past_its_time_budget_at_its_last_step_finishes_and_keeps_its_state(tmp_path):
    """The time budget stops a run at a checkpoint before its end (to resume in the next job); at
    the end itself the run is done: it writes its dataset, and its kept final state is there."""
    scene = load_scene("couette", ["run.steps=20", "output.interval=10", "checkpoint.interval=20",
                                   "checkpoint.keep_final=true"])
    ds = run_scene(scene, progress=False, checkpoint_path=tmp_path / "run.ckpt", deadline=0.0)
    assert int(ds.attrs["steps_done"]) == 20 and (tmp_path / "run.ckpt").exists()


@pytest.mark.parametrize("sets, says", [
    (["checkpoint.keep_final=true"], "'checkpoint.keep_final' = true needs 'checkpoint.interval' > 0"),
    (["checkpoint.keep_final=true", "checkpoint.interval=100", "output.interval=100", "run.steps=250"],
     "needs 'run.steps' = 250 to be a multiple of 'output.interval' = 100")])
def test_a_final_state_that_no_extension_could_use_is_refused(sets, says):
    r = cli("check", "couette", *[a for s in sets for a in ("--set", s)])
    assert r.returncode == 2 and says in r.stderr, r.stderr


def test_the_code_hash_is_taken_before_the_first_step(tmp_path, monkeypatch):
    """A run's checkpoints name the code it loaded: the sources' hash is taken before the first
    step, so that a source edited while a long run goes on (a new file in solver/, as happened to
    the first stationary run) does not stamp its later checkpoints with code it is not running."""
    from solver.run import loop

    ckpt.source_hash.cache_clear()
    seen = []
    step = loop.Stepper.__call__

    def spy(self, *args, **kw):
        seen.append(ckpt.source_hash.cache_info().currsize)
        return step(self, *args, **kw)

    monkeypatch.setattr(loop.Stepper, "__call__", spy)
    _run_with_checkpoint(tmp_path)
    assert seen and seen[0] == 1


@pytest.mark.parametrize("override", [
    "particles.density_ratio=.nan", "particles.density_ratio=.inf", "particles.spheres.0.position=[.nan, 8, 12]",
    "walls.top.velocity=[.nan, 0]", "particles.gravity=[0, 0, .nan]", "fluid.nu=.inf", "body_force=[.nan, 0, 0]"])
def test_a_number_that_is_not_finite_is_refused_by_its_key(override):
    r = cli("check", "sphere_settling", "--set", override)
    key = override.split("=")[0]
    assert r.returncode == 2 and f"'{key}" in r.stderr and "not a finite number" in r.stderr, r.stderr


def test_an_infinite_friction_is_what_always_sticking_means():
    assert cli("check", "sphere_settling", "--set", "particles.collisions.friction=.inf").returncode == 0


def test_a_sphere_that_is_not_finite_stops_the_run_with_its_step():
    from solver.coupling.stepper import Stepper

    step = Stepper(load_scene("sphere_settling", ["run.steps=10"]))
    _check_spheres(step)  # finite: nothing to say
    step.spheres.v[0, 1] = np.inf
    with pytest.raises(InstabilityError, match="non-finite sphere velocity"):
        _check_spheres(step)


def test_an_existing_output_is_replaced_only_when_asked_and_a_second_writer_is_refused(tmp_path):
    from solver.contract.files import output_lock

    out = tmp_path / "c.nc"
    out.write_text("an earlier result")
    r = cli("run", "couette", "-o", str(out), *SHORT)
    assert r.returncode == 2 and "exists; --force replaces it" in r.stderr and out.read_text() == "an earlier result"
    other = tmp_path / "d.nc"
    with output_lock(other):  # as a run writing d.nc holds it
        r = cli("run", "couette", "-o", str(other), *SHORT)
    assert r.returncode == 2 and "another run is writing it" in r.stderr
    assert cli("run", "couette", "-o", str(out), "--force", *SHORT).returncode == 0
    assert out.stat().st_size > 100 and not (tmp_path / "c.nc.lock").exists()


def test_outputs_are_made_with_the_users_umask(tmp_path):
    import os

    from solver.contract.files import write_text

    old = os.umask(0o022)
    try:
        write_text("x", tmp_path / "t.txt")
    finally:
        os.umask(old)
    assert (tmp_path / "t.txt").stat().st_mode & 0o777 == 0o644


def test_a_workflow_with_an_unknown_case_is_refused_when_parsed():
    import subprocess
    import sys

    from tests.conftest import ROOT

    r = subprocess.run([sys.executable, "-m", "snakemake", "-n", "numbers", "--config", "cases=[Z]"], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode != 0 and "unknown case(s) Z" in r.stdout + r.stderr


@pytest.mark.parametrize("args, says", [
    (["calibrate", "--a", "-1"], "--a -1.0"), (["calibrate", "--a", "nan"], "--a nan"),
    (["calibrate", "--a", "3", "--nu", "0"], "--nu 0.0"), (["calibrate", "--a", "3", "--box", "0.5"], "--box 0.5")])
def test_a_bad_calibration_argument_is_refused_by_name(args, says):
    r = cli(*args)
    assert r.returncode == 2 and says in r.stderr and "Traceback" not in r.stderr


def test_a_bed_that_is_missing_or_no_bed_is_refused_by_name(tmp_path):
    notbed = tmp_path / "notbed.nc"
    import xarray as xr

    xr.Dataset({"u": ("x", np.zeros(3))}).to_netcdf(notbed)
    broken = tmp_path / "broken.nc"
    broken.write_bytes(notbed.read_bytes()[:40])
    for bed, says in ((tmp_path / "none.nc", "no such file"), (notbed, "is not a bed dataset"),
                      (broken, "cannot be read as netCDF")):
        r = cli("case", "B", "--profile", "smoke", "-o", str(tmp_path / "B.nc"), "--bed", str(bed), "--no-progress")
        assert r.returncode == 2 and says in r.stderr, r.stderr


def test_refusals_of_a_case_write_no_bed(tmp_path):
    r = cli("case", "B", "--profile", "smoke", "-o", str(tmp_path / "B.nc"), "--lengths-of", "fast")
    assert r.returncode == 2 and "fast" in r.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("text, says", [
    ("fluid:\n  nu: 0.1\nfluid:\n  nu: 0.2\n", "duplicate key 'fluid'"),
    (b"\x7fELF\x02\x01\x01\x00\xd0\xff", "not a readable YAML text file")])
def test_a_scene_file_with_a_key_twice_or_no_text_is_refused(tmp_path, text, says):
    path = tmp_path / "s.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    r = cli("check", str(path))
    assert r.returncode == 2 and says in r.stderr and len(r.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("sets, says", [
    (["run.steps=100.0"], "'run.steps' = 100.0 must be an integer"),
    (["checkpoint.interval=150", "output.interval=100"], "'checkpoint.interval' = 150 is not a multiple")])
def test_counts_must_be_whole_and_checkpoints_on_samples(sets, says):
    r = cli("check", "couette", *[a for s in sets for a in ("--set", s)])
    assert r.returncode == 2 and says in r.stderr


def test_a_negative_time_budget_is_refused(tmp_path):
    r = cli("run", "couette", "-o", str(tmp_path / "c.nc"), "--time-budget", "-5", "--set", "checkpoint.interval=100")
    assert r.returncode == 2 and "--time-budget -5.0" in r.stderr


def test_a_sphere_forcing_its_own_periodic_image_is_warned_of():
    r = cli("check", "sphere_settling", "--set", "domain.nx=9")  # a = 4: diameter 8 fits, the forcing's 10 does not
    assert r.returncode == 0 and "'domain.nx' = 9" in r.stdout and "own periodic image" in r.stdout
    assert "periodic image" not in cli("check", "sphere_settling").stdout
