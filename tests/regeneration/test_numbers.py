"""Regeneration checks: the numbers of a finished workflow run beside the paper's, each judged
by tests/regeneration/judge.py with the tolerance config/tolerances.yaml gives for the run's
profile (with its reason; null where the profile cannot support the number).

    python -m pytest tests/regeneration --results results/quick

Without --results the row tests are skipped (the default run has no finished workflow); the
mutation tests in test_judge.py always run."""
import csv
import math
from pathlib import Path

import pytest

from tests.regeneration.judge import TOL, Unsupported, judge, value


def _rows(results: Path):
    with open(results / "numbers.csv") as fh:
        return list(csv.DictReader(fh))


def pytest_generate_tests(metafunc):
    if "row" in metafunc.fixturenames:
        res = metafunc.config.getoption("--results")
        rows = _rows(Path(res)) if res and (Path(res) / "numbers.csv").exists() else []
        metafunc.parametrize("row", rows, ids=[f"{r['quantity']}-{r['case']}" for r in rows])


def test_every_published_quantity_has_a_tolerance():
    from analysis.numbers import numbers_table

    quantities = {r["quantity"] for r in numbers_table({})}
    assert quantities <= set(TOL), quantities - set(TOL)
    for q, t in TOL.items():
        assert {"paper", "quick", "smoke", "reason"} <= set(t), q
        for profile in ("paper", "quick", "smoke"):
            assert t[profile] is None or t[profile] >= 0, (q, profile)
            if t[profile] is None:
                assert t.get("unsupported"), f"{q}: a null tolerance needs its `unsupported` reason"
        assert t["paper"] is not None, f"{q}: the paper's own settings must support every number"


def test_number_matches_the_paper(row, request):
    profile = Path(request.config.getoption("--results")).name
    if not math.isfinite(value(row["ours"])):
        pytest.skip(f"{row['case']} not in this run")
    try:
        ok, what = judge(row, profile)
    except Unsupported as e:
        pytest.skip(str(e))
    assert ok, what
