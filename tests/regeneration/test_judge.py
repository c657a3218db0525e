"""Mutation tests of the regeneration checks: numbers of ours that are zero, doubled or of the
wrong sign must fail at every profile that supports the number, and the paper's own value must
pass; a bound the paper states must fail when ours lies well on its wrong side. These run by
default (no workflow results needed): they check the checks, with the tolerances as shipped."""
import pytest

from analysis.numbers import numbers_table
from analysis.protocol import shortfall as protocol_shortfall
from tests.regeneration.judge import TOL, Unsupported, judge

ROWS = numbers_table({})
PROFILES = ("paper", "quick", "smoke", "steady")


def _cases():
    for r in ROWS:
        for prof in PROFILES:
            if TOL[r["quantity"]][prof] is not None:
                yield pytest.param(r, prof, id=f"{r['quantity']}-{r['case']}-{prof}")


def _with(row, ours):
    return {**row, "ours": ours}


@pytest.mark.parametrize("row,profile", list(_cases()))
def test_corrupted_numbers_fail(row, profile):
    paper = float(row["paper"])
    if row["check"] == "relative":
        assert judge(_with(row, paper), profile)[0], "the paper's own value must pass"
        for name, bad in (("zero", 0.0), ("doubled", 2 * paper), ("sign-flipped", -paper)):
            ok, what = judge(_with(row, bad), profile)
            assert not ok, f"a {name} number passes: {what}"
    elif row["check"] == "below":
        assert judge(_with(row, 0.0), profile)[0]
        assert not judge(_with(row, paper + 0.3), profile)[0], "a probability 0.3 above the bound passes"
    else:
        assert judge(_with(row, paper + 0.3), profile)[0]
        assert not judge(_with(row, 0.0), profile)[0], "zero passes a lower bound"


def test_a_missing_number_fails_and_an_unsupported_one_says_why():
    row = next(r for r in ROWS if r["check"] == "relative")
    assert not judge(_with(row, None), "paper")[0]
    tol = {row["quantity"]: {"paper": 0.1, "quick": None, "smoke": None, "reason": "r", "unsupported": "too short"}}
    with pytest.raises(Unsupported, match="too short"):
        judge(_with(row, 1.0), "quick", tol)
    with pytest.raises(Unsupported, match="no tolerance measured"):  # a profile without tolerances is not judged
        judge(_with(row, 1.0), "long", tol)


def test_end_to_end_a_zero_kinetic_energy_fails():
    """From the per-case numbers on: a case B whose k* came out zero fails its Fig. 6 row."""
    (row,) = [r for r in numbers_table({"B": {"k_star_mean": 0.0}}) if (r["quantity"], r["case"]) == ("k_star_mean", "B")]
    for prof in PROFILES:
        if TOL["k_star_mean"][prof] is not None:
            assert not judge(row, prof)[0]


def test_a_noisy_run_widens_a_stationary_tolerance_but_never_past_a_doubled_number():
    """At steady the tolerance is the paper's realization spread plus 2 of our standard errors
    (relative to the paper's value), capped at 0.9: k* of B 30% off passes with a 10% standard
    error (0.15 + 0.2 = 0.35), fails with none, and a doubled k* fails however noisy the run."""
    row = next(r for r in ROWS if (r["quantity"], r["case"]) == ("k_star_mean", "B"))
    paper = float(row["paper"])
    assert judge({**row, "ours": 1.3 * paper, "ours_stderr": 0.1 * paper}, "steady")[0]
    assert not judge({**row, "ours": 1.3 * paper, "ours_stderr": float("nan")}, "steady")[0]
    assert not judge({**row, "ours": 2.0 * paper, "ours_stderr": 10 * paper}, "steady")[0]


def test_a_profile_judged_as_another_gets_its_verdicts_and_keeps_its_own_disagreements():
    """steady_a4 (config/profiles.yaml: judged_as steady) is judged by steady's tolerances: the
    same verdicts on the same numbers, noisy or not; a profile without one judges by its own."""
    from tests.regeneration.judge import JUDGED_AS, tolerance_profile

    assert JUDGED_AS.get("steady_a4") == "steady" and tolerance_profile("long") == "long"
    row = next(r for r in ROWS if (r["quantity"], r["case"]) == ("k_star_mean", "B"))
    paper = float(row["paper"])
    for ours, se in ((1.3 * paper, 0.1 * paper), (1.3 * paper, float("nan")), (2.0 * paper, 10 * paper), (paper, 0.0)):
        case = {**row, "ours": ours, "ours_stderr": se}
        assert judge(case, "steady_a4")[0] == judge(case, "steady")[0]
    assert not judge({**row, "ours": 0.0}, "steady_a4")[0]


def test_the_run_length_check_fails_a_short_run_and_passes_a_long_enough_one():
    """protocol_shortfall on made-up rows of runs.csv: the paper's window (100-200/gamma0) and
    run length (300/gamma0 for the full-length cases) as shipped; each way of falling short is
    named, a run just long enough passes."""
    ok = {"case": "B2", "average_from_gamma0_t": "100.0", "run_gamma0_t": "300.0"}
    assert protocol_shortfall(ok, "steady") == []
    assert protocol_shortfall({**ok, "case": "B_plus", "run_gamma0_t": "200.0"}, "steady") == []
    late = protocol_shortfall({**ok, "average_from_gamma0_t": "99.9"}, "steady")
    assert len(late) == 1 and late[0].startswith("averages from")
    assert protocol_shortfall({**ok, "run_gamma0_t": "299.9"}, "steady")[0].startswith("runs to")
    # the minimum run, its window shortened by a late start
    brief = protocol_shortfall({"case": "B_plus", "average_from_gamma0_t": "101.0", "run_gamma0_t": "200.5"}, "steady")
    assert len(brief) == 1 and brief[0].startswith("averages over")
    # B2 needs 300 at steady, not at a profile that does not name it
    assert protocol_shortfall({**ok, "run_gamma0_t": "250.0"}, "steady")
    assert protocol_shortfall({**ok, "run_gamma0_t": "250.0"}, "steady_a4") == []
    # a missing number is a shortfall, never a pass
    assert len(protocol_shortfall({"case": "B"}, "steady")) == 3
