"""How a regenerated number is judged against the paper's: the one rule the regeneration checks
(test_numbers.py) and their mutation tests (test_judge.py) share.

A row of numbers.csv (analysis/numbers.py) carries `check`:
- relative: |ours - paper| / |paper| <= tolerance (config/tolerances.yaml, per quantity and profile);
- below / at_least: the paper states a bound; ours <= paper + tolerance / ours >= paper - tolerance.
A tolerance of null says the profile cannot support the number (its `unsupported` says why): the
row is not judged there. A tolerance {spread: S, sigmas: K} (the stationary rung) is the paper's
own spread between realizations S plus K standard errors of our window mean (the row's
ours_stderr, relative to the paper's value): both measured, neither from the result judged.

A run of a stationary folder (runs.csv) is judged on the paper's run lengths by
analysis/protocol.py (config/analysis.yaml `protocol`)."""
from __future__ import annotations

import math

from solver.config.catalogue import load_profiles
from solver.config.schema import validated_file
from tests.conftest import ROOT

TOL = validated_file(ROOT / "config" / "tolerances.yaml", "tolerances.schema.yaml")
# a profile whose numbers another profile's tolerances judge (config/profiles.yaml: judged_as)
JUDGED_AS = {name: p["judged_as"] for name, p in load_profiles().items() if p.get("judged_as")}


def tolerance_profile(profile: str) -> str:
    """The profile whose tolerances judge `profile`'s numbers: its judged_as, else itself."""
    return JUDGED_AS.get(profile, profile)


class Unsupported(Exception):
    pass


def value(text) -> float:
    if text is None or text in ("", "None"):
        return math.nan
    return float(text)


def judge(row: dict, profile: str, tolerances: dict = TOL) -> tuple[bool, str]:
    """(passes, what was compared); raises Unsupported where the profile's tolerance is null, or
    where none was measured for the profile (quick_a4, long: one case run each so far, too few
    to set a tolerance from). A profile with a judged_as is judged by that profile's tolerances."""
    q = row["quantity"]
    t = tolerances[q]
    if tolerance_profile(profile) not in t:
        raise Unsupported(f"{q} at {profile}: no tolerance measured for this profile (config/tolerances.yaml)")
    tol = t[tolerance_profile(profile)]
    if tol is None:
        raise Unsupported(f"{q} at {profile}: {t.get('unsupported', 'not supported at this profile')}")
    ours, paper = value(row["ours"]), value(row["paper"])
    check = row.get("check") or "relative"
    if isinstance(tol, dict):
        se = value(row.get("ours_stderr"))
        noise = tol["sigmas"] * se / abs(paper) if math.isfinite(se) and paper else 0.0
        # at most 0.9: a zero or doubled number must still fail, however noisy the run
        tol = min(tol["spread"] + noise, 0.9)
    if not math.isfinite(ours):
        return False, f"{q} of {row['case']}: no number of ours"
    if check == "below":
        return ours <= paper + tol, f"{q} of {row['case']}: ours {ours:.4g} <= {paper:g} + {tol:g} ({t['reason']})"
    if check == "at_least":
        return ours >= paper - tol, f"{q} of {row['case']}: ours {ours:.4g} >= {paper:g} - {tol:g} ({t['reason']})"
    rel = abs(ours - paper) / abs(paper)
    return rel <= tol, (f"{q} of {row['case']}: ours {ours:.4g}, paper {paper:.4g} ({rel:.0%} against "
                        f"{tol:.0%}: {t['reason']})")
