"""Regeneration checks: the numbers of a finished workflow run beside the paper's, each within
the tolerance config/tolerances.yaml gives for the run's profile (with its reason).

    python -m pytest tests/regeneration --results results/quick

Without --results these tests are skipped (the default run has no finished workflow)."""
import csv
import math
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT

TOL = yaml.safe_load((ROOT / "config" / "tolerances.yaml").read_text())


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


def test_number_matches_the_paper(row, request):
    profile = Path(request.config.getoption("--results")).name
    ours = float(row["ours"]) if row["ours"] not in ("", "None") else math.nan
    if not math.isfinite(ours):
        pytest.skip(f"{row['case']} not in this run")
    tol = TOL[row["quantity"]][profile]
    rel = abs(ours - float(row["paper"])) / abs(float(row["paper"]))
    assert rel <= tol, (f"{row['quantity']} of {row['case']}: ours {ours:.4g}, paper {row['paper']} "
                        f"({rel:.0%} > {tol:.0%}: {TOL[row['quantity']]['reason']})")
