"""solver/cases.py: a case at a profile is the scene the paper's definitions imply (Sec. II):
Re = gamma a^2 / nu, theta = rho nu gamma / (g (rho_p - rho) 2a), the free liquid layer above
the bed sheared at the nominal rate, one layer more or less moving the top wall."""
import pytest

from solver.cases import LAYER_THICKNESS, case_scene, get, load_cases, load_profiles
from solver.errors import SceneError


def _scene(case, profile="quick", h=9.0):
    return case_scene(case, profile, "bed.nc", h)


def test_the_scene_reproduces_the_target_numbers_at_the_nominal_shear_rate():
    cases, prof = load_cases(), load_profiles()["quick"]
    for name in ("A", "C", "S_Re0p12_rr3_th0p2", "R_th0p1_Re0p6"):
        c, s = cases[name], _scene(name)
        a, nu = prof["a"], prof["nu"]
        gamma = s["run"]["shear_rate_nominal"]
        assert gamma * a * a / nu == pytest.approx(c["Re"])
        g = -s["particles"]["gravity"][2]
        assert nu * gamma / (g * (s["particles"]["density_ratio"] - 1) * 2 * a) == pytest.approx(c["theta"])
        # top wall: u0 = gamma (H - h_top), h_top = (bed height + 1) a
        H = s["domain"]["nz"]
        assert s["walls"]["top"]["velocity"][0] == pytest.approx(gamma * (H - 10.0 * a))
        assert s["run"]["steps"] >= prof["run"] / gamma and s["run"]["steps"] % s["output"]["interval"] == 0


def test_layers_move_the_top_wall_and_the_physics_keys_reach_the_scene():
    base, plus, minus = _scene("B"), _scene("B_plus"), _scene("B_minus")
    a = load_profiles()["quick"]["a"]
    assert plus["domain"]["nz"] - base["domain"]["nz"] == round((20 + LAYER_THICKNESS) * a) - round(20 * a)
    assert minus["domain"]["nz"] < base["domain"]["nz"]
    c0 = _scene("C_mu0")["particles"]
    assert c0["collisions"]["friction"] == 0.0 and c0["lubrication"]["enabled"]
    assert _scene("C_nlub")["particles"]["lubrication"]["enabled"] is False
    assert _scene("C_rlub")["particles"]["lubrication"]["eps"] == 2e-3


def test_same_as_and_unknown_names():
    cases = load_cases()
    assert cases["S_Re0p12_rr4_th0p2"]["theta"] == cases["B"]["theta"] and cases["S_Re0p12_rr4_th0p2"]["same_as"] == "B"
    with pytest.raises(SceneError, match="unknown case 'Z'; allowed: A, B"):
        get("Z", cases, "case")
    with pytest.raises(SceneError, match="unknown profile"):
        _scene("A", profile="fast")


def test_the_profile_sets_only_the_scene_keys_it_names():
    s = _scene("B", "paper")
    assert s["particles"]["ibm"] == load_profiles()["paper"]["ibm"]
    assert s["fluid"]["dtype"] == "float64" and s["limits"] == {"mach_max": load_profiles()["paper"]["mach_max"]}


def test_run_length_holds_in_both_time_scales():
    """The paper: momentum needs ~30 a^2/nu to reach the bed (Sec. IV A). At quick, a Re 0.6 run
    of 6/gamma would be 10 a^2/nu and average from 5 a^2/nu; the viscous floors make it start its
    averages at 30 a^2/nu and average over 15 a^2/nu, while a Re 0.04 run keeps its 3/gamma + 3/gamma
    (75 + 75 a^2/nu)."""
    cases, prof = load_cases(), load_profiles()["quick"]
    t_visc = prof["a"] ** 2 / prof["nu"]
    fast, slow = _scene("R_th0p1_Re0p6"), _scene("S_Re0p04_rr4_th0p2")
    assert fast["diagnostics"]["average_from"] == pytest.approx(30 * t_visc, abs=1)
    assert fast["run"]["steps"] >= 45 * t_visc
    assert 45 * t_visc <= fast["run"]["steps"] < 45 * t_visc + fast["output"]["interval"]
    g = slow["run"]["shear_rate_nominal"]
    assert cases["S_Re0p04_rr4_th0p2"]["Re"] == 0.04
    assert slow["diagnostics"]["average_from"] == pytest.approx(3 / g, abs=1)
    assert 6 / g <= slow["run"]["steps"] < 6 / g + slow["output"]["interval"]


def test_a_trade_variant_doubles_the_averaging_window():
    """config/trade.yaml's window_factor: case B at quick averages from 30 a^2/nu (2700 steps)
    over 3/gamma (2250 steps); twice the window is 2700 + 4500 steps, in whole sampling intervals."""
    from solver.cases import run_steps, run_window, scaled_window_steps

    c, prof = load_cases()["B"], load_profiles()["quick"]
    start, end = run_window(c, prof)
    assert (round(start), round(end)) == (2700, 4950)
    steps = scaled_window_steps(c, prof, 2.0)
    interval = run_steps(c, prof)[1]
    assert steps % interval == 0 and 7200 <= steps < 7200 + interval


def test_lengths_of_another_profile_keep_its_run_in_both_time_scales():
    """config/trade.yaml's lengths_of: case B with the paper's numerics (a = 6) for quick's run
    lengths runs as long in 1/gamma and in a^2/nu as quick's own run; at a = 6 and the same nu
    and Re, gamma is a quarter of quick's, so the steps are four times as many (to the sampling
    interval), and the grid and forcing stay the paper's."""
    quick, paper = _scene("B"), case_scene("B", "paper", "bed.nc", 9.0, lengths_of="quick")
    own = _scene("B", "paper")
    for s in (quick, paper):
        g = s["run"]["shear_rate_nominal"]
        s["_t"] = (s["run"]["steps"] * g, s["diagnostics"]["average_from"] * g)
    assert paper["run"]["shear_rate_nominal"] == pytest.approx(quick["run"]["shear_rate_nominal"] / 4)
    assert paper["_t"][1] == pytest.approx(quick["_t"][1], rel=1e-3)
    assert paper["_t"][0] == pytest.approx(quick["_t"][0], rel=0.02)  # whole sampling intervals of 1/60 of the run
    assert paper["domain"] == own["domain"] and paper["particles"]["ibm"] == own["particles"]["ibm"]
    assert own["run"]["steps"] > 40 * paper["run"]["steps"]  # the paper's own 300/gamma
    with pytest.raises(SceneError, match="unknown profile"):
        case_scene("B", "paper", "bed.nc", 9.0, lengths_of="fast")


def test_the_catalogue_is_validated_once_per_content_and_handed_out_as_copies(counted_catalogue):
    # a `case` run used to validate cases.yaml twice (its refusals, then the scene); the read is
    # now made once per content of the file, and what a caller changes stays its own
    f, calls = counted_catalogue
    first = load_cases(f)
    first["B"]["theta"] = 99.0
    second = load_cases(f)
    assert len(calls) == 1 and second["B"]["theta"] == 0.20
    # the same size and (within the clock's granularity) the same time, other bytes: read again
    f.write_text(f.read_text().replace("B: {theta: 0.20,", "B: {theta: 0.25,"))
    assert load_cases(f)["B"]["theta"] == 0.25 and len(calls) == 2
    f.unlink()  # a missing file is still refused by the reader, naming it
    with pytest.raises(FileNotFoundError, match="cases.yaml"):
        load_cases(f)


def test_the_stationary_rungs_keep_their_final_state_for_an_extension():
    """The paper averages "starting at t = 100/gamma until (at least) 200/gamma" (Sec. IV A), its
    longest runs reaching 300/gamma: a steady run made to the minimum (case_set run.steps) must be
    extendable to the profile's full length, so its scene keeps the final state, on a sampling
    step, under a checkpoint name that the run's length does not change; the quick rung, run many
    times over, keeps none."""
    from solver.run.checkpoint import scene_hash

    for profile in ("steady", "steady_a4"):
        s = _scene("A", profile)
        assert s["checkpoint"]["keep_final"] and s["checkpoint"]["interval"] > 0
        minimum = {**s, "run": {**s["run"], "steps": s["run"]["steps"] * 2 // 3}}
        assert scene_hash(minimum) == scene_hash(s)
        assert s["run"]["steps"] % s["output"]["interval"] == 0
    assert not _scene("A", "quick")["checkpoint"]["keep_final"]
