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
    tables["numbers"] = numbers_table({case: {"solids_flow_rate": 0.03, "developed": True}})
    return tables


def test_a_new_run_joins_the_stored_ones_which_stay_byte_for_byte(tmp_path):
    stored = {n: _read(STORED / f"{n}.csv") for n in ("runs", "series", "profiles", "numbers")}
    have = {r["case"] for r in stored["runs"]}
    assert "B" in have and "B_plus" not in have  # what the folder holds today; the test adds B+
    out = kept_rows(STORED, _new_run("B_plus"), made={"B_plus"})
    assert out["cases"] == have
    for name in ("runs", "series", "profiles"):
        assert out[name][:len(stored[name])] == stored[name]  # the kept rows, as text
        assert [r["case"] for r in out[name][len(stored[name]):]] == ["B_plus"]
    numbers = {(r["quantity"], r["case"]): r for r in out["numbers"]}
    for r in stored["numbers"]:
        if set(r["needs"].split()) <= have:
            assert numbers[(r["quantity"], r["case"])] == r
    assert numbers[("solids_flow_rate", "B_plus")]["ours"] == 0.03  # the new run's, beside B's stored one


def test_a_run_made_again_replaces_its_stored_rows():
    stored = {r["case"] for r in _read(STORED / "runs.csv")}
    out = kept_rows(STORED, _new_run("B"), made={"B"})
    assert out["cases"] == stored - {"B"}
    assert [r["case"] for r in out["runs"] if r["case"] == "B"] == ["B"] and out["runs"][-1]["steps"] == 12345.0
    # B's stored flux (0.0203) gives way to the new run's
    assert [r["ours"] for r in out["numbers"] if (r["quantity"], r["case"]) == ("solids_flow_rate", "B")] == [0.03]


def test_a_folder_in_other_columns_is_refused(tmp_path):
    for p in STORED.glob("*.csv"):
        shutil.copy(p, tmp_path / p.name)
    runs = (tmp_path / "runs.csv").read_text().splitlines()
    runs[0] = runs[0].replace("wall_time_s", "wall_s")
    (tmp_path / "runs.csv").write_text("\n".join(runs) + "\n")
    with pytest.raises(ValueError, match="runs.csv: its columns are not today's"):
        kept_rows(tmp_path, _new_run("B_plus"), made={"B_plus"})
