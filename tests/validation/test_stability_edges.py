"""Both sides of the measured edges (config/envelope.yaml), each re-measured by the map's own
probe (solver/stability/probes.py) against its known answer: just inside is stable with its
error within the level of config/stability.yaml; just outside fails with the stated cause or
carries the error the warning names. The probe settings are the map's, so a solver change that
moves an edge fails here before the stored map is refreshed."""
import math

import pytest

from solver import envelope
from solver.stability import probes as P
from solver.stability.map import load_settings
from tests.conftest import assert_same_tree

CFG = load_settings()
LV = CFG["levels"]
SPH = CFG["sphere"]


@pytest.fixture(scope="module")
def env():
    return envelope.load()


def test_taylor_green_at_the_speed_edge(env):
    """The last stable speed at a tau where the map saw a larger one fail: stable, and (one
    probed speed up) unstable with a named cause."""
    tg = CFG["fluid"]["taylor_green"]
    for col in ("bgk", "trt"):
        for r in env["tau_speed"][col]:
            speeds = [s for s in tg["speeds"] if s > r["stable_speed"]]
            if r["stable_speed"] > 0 and speeds:
                inside = P.taylor_green(r["tau"], col, r["stable_speed"], tg["n"], tg["decay"], tg["max_steps"])
                assert inside["stable"], inside
                outside = P.taylor_green(r["tau"], col, speeds[0], tg["n"], tg["decay"], tg["max_steps"])
                assert not outside["stable"] and outside["cause"], outside
                return
    pytest.skip("no speed edge inside the probed range")


def test_spheres_at_the_density_ratio_edge(env):
    """At the smallest admitted ratio the virtual-mass update is stable and within the level
    (settling against the drag balance, spin against gamma/2); the explicit update at the same
    ratio is not, when the map says so."""
    r = env["density_ratio_min"]
    s, rot = CFG["density_ratio"]["settling"], CFG["density_ratio"]["rotation"]
    a, nu, ibm = SPH["a"], SPH["nu"], SPH["ibm"]
    if r > 1.0:
        settle = P.settling(r, True, True, a, s["box"], nu, s["re_p"], s["steps"], ibm)
        assert settle["stable"] and settle["error"] <= LV["spheres"], settle
    spin = P.rotation(r, True, True, a, rot["box"], nu, rot["wall_speed"], rot["steps"], ibm)
    assert spin["stable"] and spin["error"] <= LV["spheres"], spin
    if env["density_ratio_min_explicit"] > r:
        explicit = P.rotation(r, False, True, a, rot["box"], nu, rot["wall_speed"], rot["steps"], ibm)
        assert not explicit["stable"] or explicit["error"] > LV["spheres"], explicit


def test_prescribed_sphere_at_the_speed_edge(env):
    sp = CFG["sphere_speed"]
    row = P.sphere_speed(env["sphere_speed_accurate"], SPH["a"], sp["box"], SPH["nu"], sp["steps"], SPH["ibm"])
    assert row["stable"] and row["error"] <= LV["residual"], row


def test_collisions_do_not_overlap_up_to_the_edge(env):
    """At collision_speed_max radii per step no step leaves an overlap (other seed than the map's)."""
    sp = CFG["sphere_speed"]
    row = P.collision_speed(env["collision_speed_max"], sp["collision_spheres"], sp["collision_steps"], 3)
    assert row["stable"] and row["error"] == 0, row


def test_lubrication_at_the_eps_edge_and_at_the_fastest_approach(env):
    lub = CFG["lubrication"]
    row = P.lubrication_approach(env["eps_accurate_min"], 0.2, SPH["a"], SPH["nu"], lub["density_ratio"], 1e-3)
    assert row["stable"] and row["min_gap"] > 0 and row["error"] <= LV["lubrication"], row
    # the crossing edge: below it the pair stays apart, at it the pair crossed contact within a step
    # (what the check's warning about lubrication without collisions says)
    v = env["lubrication_crossing_speed"]
    below = max(x for x in lub["speeds"] if x < v)
    slow = P.lubrication_approach(2e-4, 0.2, SPH["a"], SPH["nu"], lub["density_ratio"], below)
    assert slow["stable"] and slow["min_gap"] > 0, slow
    fast = P.lubrication_approach(2e-4, 0.2, SPH["a"], SPH["nu"], lub["density_ratio"], v)
    assert fast["stable"] and fast["min_gap"] <= 0, fast


def test_pour_at_the_restitution_edge(env):
    """With sticking friction (the largest mapped mu) and no v_elastic: at the smallest admitted
    restitution the pour comes to rest within the budget share and without an energy rise;
    below it (the next mapped restitution down) it does not."""
    edge = env["restitution_min_without_v_elastic"][-1]
    e, mu = edge["restitution"], edge["friction"]
    c = CFG["collisions"]
    if not math.isfinite(e):
        pytest.skip("no restitution came to rest without v_elastic")
    row = P.pour(e, mu, 0.0, c["bed"], c["max_per_step"])
    assert row["stable"] and row["at_rest"], row
    assert row["most_collisions_per_step"] <= LV["collision_share"] * c["max_per_step"], row
    assert row["error"] <= LV["energy_gain"], row
    below = [x for x in c["restitution"] if x < e]
    if below:
        out = P.pour(max(below), mu, 0.0, c["bed"], c["max_per_step"])
        assert not (out["stable"] and out["at_rest"]) or out["most_collisions_per_step"] > LV["collision_share"] * c["max_per_step"], out


def test_bgk_wall_slip_at_its_edge(env):
    t = env["bgk_wall_tau_max"]
    p = CFG["fluid"]["poiseuille"]
    row = P.poiseuille(t, "bgk", p["speed"], p["nz"], p["viscous_times"], p["max_steps"])
    assert row["stable"] and row["error"] <= LV["poiseuille"], row
    above = [x for x in CFG["fluid"]["taus"] if x > t]
    if above:
        out = P.poiseuille(above[0], "bgk", p["speed"], p["nz"], p["viscous_times"], p["max_steps"])
        assert out["error"] > LV["poiseuille"], out


def test_float32_at_the_smallest_mapped_speed(env):
    f = CFG["float32"]
    row = P.float_drift(env["float32_speed_min"], 10000, f["couette"]["nz"], f["tau"])
    assert row["stable"] and row["error"] <= LV["float32"], row


def test_the_profiles_forcing_at_contact_does_not_grow(env):
    fc = CFG["forcing"]
    ibm = SPH["ibm"]
    row = P.forcing_contact(ibm["iterations"], ibm["scaling"], ibm["fraction"], SPH["a"], SPH["nu"], fc["wall_speed"],
                            fc["steps"], ibm)
    assert row["stable"] and row["residual_growth"] <= LV["residual_growth"], row


@pytest.mark.slow
def test_the_whole_map_gives_the_stored_envelope(tmp_path):
    """The map run again (about ten minutes on 2 cores) gives the stored envelope's limits: the
    edges, the stable flags and the lists are exact; measured errors agree to 1e-6 or 1% of themselves
    (the same code on the same numbers is bit-identical; another machine's libm may differ in the
    last digits)."""
    from solver.stability.map import run_map

    got = envelope.derive(run_map(progress=False), LV)
    want = envelope.load()

    assert_same_tree(got, want, rel=1e-2, abs_=1e-6)
