"""The stationary rung's folder keeps the runs it holds when new runs join it (analysis/steady.py:
kept_rows): runs too long to make again on one machine must not be lost, nor changed, nor mixed
into the numbers of another run."""
import csv
import shutil

import pytest

from analysis.numbers import numbers_table
from analysis.steady import kept_rows
from tests.conftest import ROOT

STORED = ROOT / "book" / "measured" / "steady"


def _read(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _new_run(case):
    """Tables of one new run, in the folder's columns, its values recognisable."""
    old = {n: _read(STORED / f"{n}.csv") for n in ("runs", "series", "profiles")}
    tables = {n: [{**rows[0], "case": case}] for n, rows in old.items()}
    tables["runs"][0]["steps"] = 12345.0
    tables["numbers"] = numbers_table({case: {"k_star_mean": 5e-4, "developed": True}})
    return tables


def test_a_new_run_joins_the_stored_ones_which_stay_byte_for_byte(tmp_path):
    stored = {n: _read(STORED / f"{n}.csv") for n in ("runs", "series", "profiles", "numbers")}
    have = {r["case"] for r in stored["runs"]}
    assert "B" in have and "B2" not in have  # what the folder holds today; the test adds B2
    out = kept_rows(STORED, _new_run("B2"), made={"B2"})
    assert out["cases"] == have
    for name in ("runs", "series", "profiles"):
        assert out[name][:len(stored[name])] == stored[name]  # the kept rows, as text
        assert [r["case"] for r in out[name][len(stored[name]):]] == ["B2"]
    numbers = {(r["quantity"], r["case"]): r for r in out["numbers"]}
    for r in stored["numbers"]:
        if set(r["needs"].split()) <= have:
            assert numbers[(r["quantity"], r["case"])] == r
    assert numbers[("k_star_mean", "B2")]["ours"] == 5e-4  # the new run's, beside B's stored one


def test_a_run_made_again_replaces_its_stored_rows():
    out = kept_rows(STORED, _new_run("B"), made={"B"})
    assert out["cases"] == set() and [r["case"] for r in out["runs"]] == ["B"] and out["runs"][0]["steps"] == 12345.0
    assert {r["case"] for r in out["numbers"] if r["quantity"] == "k_star_mean" and r["ours"] is not None} == {"B"}


def test_a_folder_in_other_columns_is_refused(tmp_path):
    for p in STORED.glob("*.csv"):
        shutil.copy(p, tmp_path / p.name)
    runs = (tmp_path / "runs.csv").read_text().splitlines()
    runs[0] = runs[0].replace("wall_time_s", "wall_s")
    (tmp_path / "runs.csv").write_text("\n".join(runs) + "\n")
    with pytest.raises(ValueError, match="runs.csv: its columns are not today's"):
        kept_rows(tmp_path, _new_run("B2"), made={"B2"})
