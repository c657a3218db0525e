"""The prepared device check (config/gpu/check.py, solver/devicecheck.py) without a GPU: its
budget logic on a fake clock, a step's timeout, and the whole flow under numba-cuda's simulator
(in a process of its own: the simulator is chosen before numba is imported), with the install,
the equivalence tests and the bench left out and the profile on a tiny coupled scene."""
import json
import os
import shlex
import subprocess
import sys
import importlib.util

from tests.conftest import ROOT

spec = importlib.util.spec_from_file_location("gpu_check", ROOT / "config" / "gpu" / "check.py")
check = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check)

# the simulator runs each CUDA thread as a Python thread (one a node for the fluid): the grid is as
# small as two spheres of radius 3 allow, and the profile's cap is raised (CAPS) from the GPU's
TINY = ["domain.nx=10", "domain.ny=10", "domain.nz=16", "particles.radius=3.0", "walls.top.velocity=[0.01, 0.0]",
        "particles.ibm.iterations=1", "particles.ibm.scaling=row_sum",
        "particles.spheres=[{kind: fixed, position: [5, 5, 4]}, {kind: free, position: [5, 5, 10]}]"]


def test_summary_first_then_steps_within_the_budget(tmp_path):
    """summary.json exists before any step; a step gets min(cap, what is left less 5 s); one
    that outruns it is recorded as a timeout; with under 25 s left the rest are skipped, and SKIP
    leaves a step out by name."""
    now = [0.0]
    c = check.Check(tmp_path, budget=40, skip={"bench"}, clock=lambda: now[0])
    assert json.loads((tmp_path / "summary.json").read_text())["steps"] == []
    assert c.step("bench", 10, ["true"]) is None
    rc = c.step("slow", 60, [sys.executable, "-c", "import time; time.sleep(0.2)"])
    assert rc == 0 and c.summary["steps"][-1]["timeout_s"] == 35  # 40 left less 5
    now[0] = 12.0  # 28 s left, 23 after the margin: too few to start
    assert c.step("late", 10, ["true"]) is None
    steps = json.loads((tmp_path / "summary.json").read_text())["steps"]
    assert [s["status"] for s in steps] == ["skipped: SKIP", "ok", "skipped: budget (23 s left)"]
    c2 = check.Check(tmp_path / "t", budget=100)
    assert c2.step("hang", 1, [sys.executable, "-c", "import time; time.sleep(30)"]) == 124
    assert c2.summary["steps"][-1]["status"] == "timeout after 1 s"


def test_caps_replace_a_steps_cap_and_refuse_what_they_do_not_name(tmp_path):
    """CAPS="profile=600" raises the profile's cap (and only it); an unknown step, a value that is
    no number or not positive is refused with the entry named."""
    assert check.parse_caps("profile=600 tests=200.5") == {"profile": 600.0, "tests": 200.5}
    c = check.Check(tmp_path, budget=1000, caps={"profile": 600})
    c.step("profile", 150, ["true"])
    c.step("tests", 150, ["true"])
    assert [s["timeout_s"] for s in c.summary["steps"]] == [600, 150]
    for bad, word in (("profil=600", "unknown step"), ("profile=fast", "not name=seconds"), ("profile=0", "> 0")):
        try:
            check.Check(tmp_path / "x", budget=10, caps=check.parse_caps(bad))
        except SystemExit as exc:
            assert word in str(exc) and bad.split("=")[0] in str(exc), exc
        else:
            raise AssertionError(f"CAPS={bad!r} was taken")


def test_the_whole_check_runs_under_the_simulator(tmp_path):
    out = tmp_path / "out"
    env = dict(os.environ, NUMBA_ENABLE_CUDASIM="1", OUT=str(out), BUDGET="700", SKIP="install tests bench",
               CAPS="profile=600",
               PROFILE_SCENE="sphere_shear", STEPS="2",
               PROFILE_ARGS=shlex.join(["--warmup", "1"] + [f"--set={s}" for s in TINY]))
    r = subprocess.run([sys.executable, "config/gpu/check.py"], cwd=ROOT, env=env, capture_output=True, text=True,
                       timeout=800)
    assert r.returncode == 0, r.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    status = {s["name"]: s["status"] for s in summary["steps"]}
    assert status == {"info": "ok", "install": "skipped: SKIP", "smoke": "ok", "tests": "skipped: SKIP",
                      "bench": "skipped: SKIP", "profile": "ok"}, (status, (out / "profile.log").read_text()[-2000:])
    h = summary["headline"]
    assert h["smoke.kernel_runs"] is True and h["smoke.float64_atomics"]["exact"] is True
    assert h["profile.step_s"] > 0 and {"fluid", "immersed boundary"} <= set(h["profile.operators_s_per_step"])
    per = h["profile.per_step"]
    # a coupled step with one row-sum-scaled pass (solver/backends/cuda/forcing.py): the forcing's
    # four launches (points, marks and volumes, clear and u*, the per-sphere correction and totals,
    # the spread) and the fluid's one; the spheres' state goes over in one copy and comes back in one
    assert per["launches"]["stream_collide"] == 1 and per["launches"]["spread"] == 1, per
    assert per["launches"]["correct_spheres"] == 1 and "correction" not in per["launches"], per
    assert per["launches_total"] == 5 and per["to_device"] == 1 and per["to_host"] == 1, per
    assert h["profile.sample_s"] > 0 and h["profile.checkpoint_s"] > 0
