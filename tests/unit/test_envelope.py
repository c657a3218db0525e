"""The stability envelope: the limits the scene check enforces are the stored map's (derived
again here from book/measured/stability.csv), the check refuses and warns where they say,
every case of the paper at every profile lies inside, and the derivation follows the rows
(a failing point planted in the rows moves the limit)."""
import copy
import math
import subprocess
import sys

import pytest

from solver import envelope
from solver.cases import case_scene, load_cases, load_profiles
from solver.config.schema import default_of, validate_structure
from solver.yamlio import read_yaml_file
from solver.errors import SceneError
from solver.scene import expected_speed, load_scene, scene_warnings
from solver.stability.map import load_settings
from tests.conftest import assert_same_tree

ROOT = envelope.REPO


@pytest.fixture(scope="module")
def rows():
    return envelope.read_rows()


@pytest.fixture(scope="module")
def env():
    return envelope.load()


def test_stored_envelope_is_what_the_stored_map_gives(rows, env):
    assert_same_tree(envelope.derive(rows, load_settings()["levels"]), env)


def test_the_command_derives_the_same_envelope(tmp_path, env):
    out = tmp_path / "env.yaml"
    r = subprocess.run([sys.executable, "-m", "solver", "stability", "--from", str(envelope.MAP_CSV), "--envelope", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert_same_tree(read_yaml_file(out), env)


def test_every_axis_of_the_issue_is_in_the_map(rows):
    axes = {r["axis"] for r in rows}
    assert axes == {"tau", "mach", "float32", "density_ratio", "sphere_speed", "lubrication", "collisions", "forcing"}
    tau = [r for r in rows if r["axis"] == "tau"]
    assert {r["collision"] for r in tau} == {"trt", "bgk"}
    assert min(r["tau"] for r in tau) <= 0.5 + 1e-3 and max(r["tau"] for r in tau) >= 2.0
    dr = [r["density_ratio"] for r in rows if r["axis"] == "density_ratio"]
    assert min(dr) == 1.0 and max(dr) >= 10.0
    eps = [r["eps"] for r in rows if r.get("probe") == "approach"]
    assert min(eps) <= 1e-5 and max(eps) >= 1e-2


def test_schema_limits_agree_with_the_map(env):
    """limits.tau_min never admits a tau the map has not probed, and limits.mach_max never admits
    a speed the map saw unstable at the tau every profile runs at."""
    for col, table in env["tau_speed"].items():
        assert default_of("limits.tau_min") >= min(r["tau"] for r in table), col
    cs = 1 / math.sqrt(3)
    for prof in load_profiles().values():
        tau = 3 * prof["nu"] + 0.5
        row = envelope._row_for_tau(env["tau_speed"]["trt"], tau)
        assert default_of("limits.mach_max") * cs <= row["stable_speed"] + 1e-12


def test_a_planted_failure_moves_the_limit(rows):
    """The derivation reads the rows: an unstable point at the density ratio the envelope admits
    raises the limit above it, an unstable Taylor-Green point lowers the stable speed."""
    levels = load_settings()["levels"]
    env = envelope.derive(rows, levels)
    bad = copy.deepcopy(rows)
    for r in bad:
        if r["axis"] == "density_ratio" and r["density_ratio"] == env["density_ratio_min"] and r["virtual_mass"] and r["internal_fluid"]:
            r["stable"] = False
    assert envelope.derive(bad, levels)["density_ratio_min"] > env["density_ratio_min"]
    bad = copy.deepcopy(rows)
    row = env["tau_speed"]["trt"][-1]
    speeds = sorted(r["speed"] for r in bad if r["axis"] == "tau" and r.get("collision") == "trt"
                    and r["measure"].startswith("Taylor") and r["tau"] == row["tau"])
    for r in bad:
        if r["axis"] == "tau" and r.get("collision") == "trt" and r["measure"].startswith("Taylor") \
                and r["tau"] == row["tau"] and r["speed"] == speeds[1]:
            r["stable"] = False
    assert envelope.derive(bad, levels)["tau_speed"]["trt"][-1]["stable_speed"] == speeds[0]


# bed heights (radii) of the generated beds of config/cases.yaml, keyed by (bed_seed, extra_layers):
# measured on the beds the quick workflow made (results/quick/beds, 2026-12-15); the bed is
# deterministic in its seed. The wall speed, and so the envelope's verdict, depends on it.
BED_HEIGHTS = {(1, 0): 9.203, (2, 0): 9.285, (3, 1): 10.681, (4, -1): 7.761}


def bed_height(case: dict) -> float:
    return BED_HEIGHTS[(case["bed_seed"], case["extra_layers"])]


def test_every_case_at_every_profile_is_inside_the_envelope(env):
    """No case of the paper at any profile is refused by the envelope; what it warns about is
    listed in the book's stability chapter."""
    cases = load_cases()
    for prof in load_profiles():
        for case in cases:
            scene = validate_structure(case_scene(case, prof, "bed.nc", bed_height(cases[case])))
            refuse, _ = envelope.assess(scene, *expected_speed(scene), env)
            assert refuse == [], (case, prof, refuse)


def _tg(amplitude, tau, collision="bgk", mode="enforce"):
    nu = (tau - 0.5) / 3
    return ["fluid.collision=" + collision, f"fluid.nu={nu!r}", f"initial.amplitude={amplitude}",
            "limits.tau_min=0.5000001", f"limits.envelope={mode}", "limits.mach_max=0.5"]


def _edge(env, collision):
    """A mapped tau at which some probed speed was unstable, with its last stable speed."""
    for r in env["tau_speed"][collision]:
        if r["stable_speed"] < 0.25:
            return r
    return None


def test_speed_above_the_stable_one_at_its_tau_is_refused(env):
    r = _edge(env, "bgk") or _edge(env, "trt")
    if r is None:
        pytest.skip("the map found every probed speed stable at every tau")
    col = "bgk" if _edge(env, "bgk") else "trt"
    with pytest.raises(SceneError) as exc:
        load_scene("taylor_green", _tg(r["stable_speed"] * 1.5 + 1e-3, r["tau"], col))
    msg = " ".join(exc.value.problems)
    assert "largest speed stable" in msg and "'fluid.nu'" in msg
    # warn mode lets it through, and says so
    scene = load_scene("taylor_green", _tg(r["stable_speed"] * 1.5 + 1e-3, r["tau"], col, "warn"))
    assert any("largest speed stable" in w for w in scene_warnings(scene))
    if r["stable_speed"] > 0:
        load_scene("taylor_green", _tg(r["stable_speed"], r["tau"], col))


def test_unmapped_tau_is_refused(env):
    lo = min(r["tau"] for r in env["tau_speed"]["trt"])
    with pytest.raises(SceneError) as exc:
        load_scene("taylor_green", ["fluid.nu=" + repr((lo - 0.5) / 3 * 0.5), "limits.tau_min=0.5000001"])
    assert "below the smallest mapped tau" in " ".join(exc.value.problems)


def test_too_light_free_spheres_are_refused_at_the_measured_ratio(env):
    r = env["density_ratio_min"]
    below = r - 0.05
    with pytest.raises(SceneError) as exc:
        load_scene("sphere_shear", [f"particles.density_ratio={below!r}"])
    msg = " ".join(exc.value.problems)
    assert "'particles.density_ratio'" in msg and f">= {r:g}" in msg
    load_scene("sphere_shear", [f"particles.density_ratio={r!r}"])
    # the explicit update (no virtual-mass terms) would need far heavier spheres: what the scheme buys
    assert env["density_ratio_min_explicit"] > 4 * r


def test_prescribed_sphere_faster_than_the_map_is_refused(env):
    v = env["sphere_speed_stable"]
    sets = ["particles.spheres=[{kind: prescribed, position: [20.0, 20.0, 20.0], velocity: [%r, 0.0, 0.0]}]" % (v * 1.2),
            "walls.bottom.velocity=[0.0, 0.0]", "walls.top.velocity=[0.0, 0.0]", "limits.mach_max=0.5"]
    if v >= 0.5:
        pytest.skip("every probed speed was stable")
    with pytest.raises(SceneError) as exc:
        load_scene("sphere_shear", sets)
    assert "largest stable in the stability map" in " ".join(exc.value.problems)


def test_lubrication_cutoff_below_the_resolved_gap_warns(env):
    g = env["resolved_gap"]
    a = 4.0  # sphere_shear's radius
    base = ["particles.lubrication.enabled=true"]
    low = load_scene("sphere_shear", base + [f"particles.lubrication.delta={0.9 * g / a!r}"])
    assert any("under-resolved" in w for w in scene_warnings(low))
    high = load_scene("sphere_shear", base + [f"particles.lubrication.delta={min(1.0, 1.1 * g / a)!r}"])
    assert not any("under-resolved" in w for w in scene_warnings(high))


def test_bgk_walls_above_the_slip_limit_warn(env):
    t = env["bgk_wall_tau_max"]
    above = load_scene("poiseuille", ["fluid.collision=bgk", f"fluid.nu={(t + 0.2 - 0.5) / 3!r}"])
    assert any("bounce-back slips" in w for w in scene_warnings(above))
    at = load_scene("poiseuille", ["fluid.collision=bgk", f"fluid.nu={(t - 0.5) / 3!r}"])
    assert not any("bounce-back slips" in w for w in scene_warnings(at))


def test_lubrication_without_collisions_warns(env):
    if not math.isfinite(env["lubrication_crossing_speed"]):
        pytest.skip("no probed approach crossed contact")
    lone = load_scene("sphere_shear", ["particles.lubrication.enabled=true"])
    assert any("crossed contact" in w for w in scene_warnings(lone))


def test_collision_speed_edge_is_beyond_what_the_speed_check_admits(env):
    """Event-driven collisions overlap only above collision_speed_max radii per step; the fluid's
    Mach check keeps every admitted sphere far slower (a sphere in a bed moves at most at the
    wall's speed), at any radius of a profile."""
    cs = 1 / math.sqrt(3)
    for prof in load_profiles().values():
        assert default_of("limits.mach_max") * cs < env["collision_speed_max"] * prof["a"]


def test_check_prints_the_warnings(env):
    g = env["resolved_gap"]
    r = subprocess.run([sys.executable, "-m", "solver", "check", "sphere_shear", "--set", "particles.lubrication.enabled=true",
                        "--set", f"particles.lubrication.delta={0.5 * g / 4.0!r}"], cwd=ROOT, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0 and "warning:" in r.stdout and "under-resolved" in r.stdout
