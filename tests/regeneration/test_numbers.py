"""Regeneration checks: the numbers of a finished workflow run beside the paper's, each judged
by tests/regeneration/judge.py with the tolerance config/tolerances.yaml gives for the profile
named on the command line (with its reason).

    python -m pytest tests/regeneration --results results/quick --profile quick
    python -m pytest tests/regeneration --results book/measured/steady --profile steady

Without --results they judge the stored stationary rungs, book/measured/steady/, at every profile
it holds runs of (steady, steady_a4; the default suite runs them there); a profile with a
`judged_as` in config/profiles.yaml (steady_a4) is judged by that profile's tolerances, its known
disagreements its own. A row is judged when the profile supports it (its
tolerance is not null) and the folder holds every run it needs (numbers.csv `needs`, against
runs.csv or the per-case analysis of a workflow run): then a missing number fails, and a number
config/tolerances.yaml lists under `disagrees` for the profile and case is a strict expected
failure whose reason is what was measured. Rows whose runs the folder does not hold are not
collected; test_rows_left_out names them. Each run of a stationary folder (runs.csv) is judged on
the paper's run lengths in its own measured gamma0 (config/analysis.yaml `protocol`; a run listed
there as short is a strict expected failure). The mutation tests in test_judge.py always run."""
import csv
import math
from pathlib import Path

import pytest
import yaml

from analysis.protocol import protocol, shortfall
from tests.conftest import ROOT
from tests.regeneration.judge import JUDGED_AS, TOL, judge, tolerance_profile, value

STORED = ROOT / "book" / "measured" / "steady"


def _read(path: Path) -> list[dict]:
    with open(path) as fh:
        return list(csv.DictReader(fh))


def folder_and_profiles(config) -> tuple[Path, list[str]]:
    """The folder judged and the profiles it is judged at: --results at --profile, or without
    them the stored stationary folder at every profile it holds runs of (runs.csv)."""
    res, prof = config.getoption("--results"), config.getoption("--profile")
    if res is None:
        held = sorted({r["profile"] for r in _read(STORED / "runs.csv")}) if (STORED / "runs.csv").exists() else []
        return STORED, [prof] if prof is not None else (held or ["steady"])
    if prof is None:
        raise pytest.UsageError("--results needs --profile: the profile whose tolerances judge it (config/tolerances.yaml)")
    return Path(res), [prof]


def runs_in(folder: Path, profile: str) -> set[str]:
    """The catalogue's cases the folder holds at `profile`: runs.csv's rows of that profile (a
    stationary folder, which may hold several profiles' runs), else the per-case analysis files
    of a workflow run (results/<profile>/analysis/*.json), with every case that is `same_as` one
    of them."""
    if (folder / "runs.csv").exists():
        runs = {r["case"] for r in _read(folder / "runs.csv") if r.get("profile", profile) == profile}
    else:
        runs = {p.stem for p in (folder / "analysis").glob("*.json")}
    cases = yaml.safe_load((ROOT / "config" / "cases.yaml").read_text())["cases"]
    return runs | {n for n, c in cases.items() if (c or {}).get("same_as") in runs}


def select(rows: list[dict], profile: str, runs: set[str]) -> tuple[list[dict], list[dict]]:
    """(rows judged, rows left out) of the rows at `profile` (a stationary folder's numbers.csv
    says each row's profile; a workflow run's is all of one): judged when supported at the
    profile and all its runs held."""
    judged, left = [], []
    for r in rows:
        if r.get("profile", profile) != profile:
            continue
        supported = TOL.get(r["quantity"], {}).get(tolerance_profile(profile)) is not None
        (judged if supported and set((r.get("needs") or r["case"]).split()) <= runs else left).append(r)
    return judged, left


def pytest_generate_tests(metafunc):
    if "run" in metafunc.fixturenames:
        folder, profiles = folder_and_profiles(metafunc.config)
        held = _read(folder / "runs.csv") if (folder / "runs.csv").exists() else []
        runs = [r for r in held if r.get("profile") in profiles]
        metafunc.parametrize("run", runs, ids=[f"{r['case']}-{r['profile']}" for r in runs])
    if "row" not in metafunc.fixturenames:
        return
    folder, profiles = folder_and_profiles(metafunc.config)
    rows = _read(folder / "numbers.csv") if (folder / "numbers.csv").exists() else []
    judged = [(p, r) for p in profiles for r in select(rows, p, runs_in(folder, p))[0]] if rows else []
    metafunc.parametrize("profile,row", judged, ids=[f"{r['quantity']}-{r['case']}-{p}" for p, r in judged])


def test_the_folder_has_numbers_and_the_profile_tolerances(request):
    folder, profiles = folder_and_profiles(request.config)
    assert (folder / "numbers.csv").exists(), f"{folder}: no numbers.csv (snakemake numbers / steady)"
    for profile in profiles:
        assert any(tolerance_profile(profile) in t for t in TOL.values()), \
            f"no tolerances for profile {profile!r} in config/tolerances.yaml"


def test_rows_left_out(request):
    """What the folder cannot be judged on, said: the rows whose runs it does not hold or that the
    profile does not support (never counted as passes); at every profile, some row is judged."""
    folder, profiles = folder_and_profiles(request.config)
    if not (folder / "numbers.csv").exists():
        pytest.fail(f"{folder}: no numbers.csv")
    for profile in profiles:
        judged, left = select(_read(folder / "numbers.csv"), profile, runs_in(folder, profile))
        assert judged, f"{folder} at {profile}: no row can be judged"
        print(f"{profile}: {len(judged)} rows judged, {len(left)} left out: "
              + ", ".join(f"{r['quantity']}-{r['case']}" for r in left))


def test_every_published_quantity_has_a_tolerance():
    from analysis.numbers import numbers_table

    quantities = {r["quantity"] for r in numbers_table({})}
    assert quantities <= set(TOL), quantities - set(TOL)
    for q, t in TOL.items():
        assert {"paper", "quick", "smoke", "steady", "reason"} <= set(t), q
        for profile in ("paper", "quick", "smoke", "steady"):
            tol = t[profile]
            if isinstance(tol, dict):
                assert set(tol) == {"spread", "sigmas"} and 0 <= tol["spread"] < 1 and tol["sigmas"] >= 0, (q, profile)
            else:
                assert tol is None or tol >= 0, (q, profile)
            if tol is None:
                assert t.get("unsupported"), f"{q}: a null tolerance needs its `unsupported` reason"
        assert t["paper"] is not None, f"{q}: the paper's own settings must support every number"


def test_a_profile_judged_as_another_names_one_with_tolerances():
    """judged_as (config/profiles.yaml) borrows measured tolerances: the profile it names has them."""
    assert JUDGED_AS, "no profile is judged as another (steady_a4 by steady's tolerances)"
    for profile, base in JUDGED_AS.items():
        assert base not in JUDGED_AS, f"{profile}: judged as {base}, itself judged as another"
        assert all(base in t for t in TOL.values()), f"{profile}: judged as {base}, which lacks tolerances"


def test_number_matches_the_paper(profile, row, request):
    known = TOL[row["quantity"]].get("disagrees", {}).get(profile, {}).get(row["case"])
    if known:
        request.applymarker(pytest.mark.xfail(strict=True, reason=f"measured: {known}"))
    assert math.isfinite(value(row["ours"])), f"{row['quantity']} of {row['case']}: missing, though its runs are held"
    ok, what = judge(row, profile)
    assert ok, what


def test_a_stored_run_follows_the_papers_run_lengths(run, request):
    """Every run of a stationary folder averages from >= 100/gamma0 over >= 100/gamma0 and runs to
    >= 200/gamma0 (A, B, C, B2 at steady to 300/gamma0), in its own measured gamma0
    (analysis/protocol.py); a run config/analysis.yaml lists under protocol.short is a strict
    expected failure whose reason is what it measured."""
    known = protocol()["short"].get(run["profile"], {}).get(run["case"])
    if known:
        request.applymarker(pytest.mark.xfail(strict=True, reason=f"measured: {known}"))
    short = shortfall(run, run["profile"])
    assert not short, f"{run['case']} at {run['profile']}: " + "; ".join(short)
