"""The stationary rung's folder keeps the runs it holds when new runs join it (analysis/steady.py:
kept_rows): runs too long to make again on one machine must not be lost, nor changed, nor mixed
into the numbers of another run."""
import csv
import shutil

import pytest

from analysis.numbers import numbers_table
from analysis.steady import kept_rows, with_profile
from tests.conftest import ROOT

STORED = ROOT / "book" / "measured" / "steady"


def _read(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _new_run(case, profile="steady"):
    """Tables of one new run, in the folder's columns, its values recognisable."""
    old = {n: _read(STORED / f"{n}.csv") for n in ("runs", "series", "profiles")}
    tables = {n: [{**rows[0], "case": case, "profile": profile}] for n, rows in old.items()}
    tables["runs"][0]["steps"] = 12345.0
    tables["numbers"] = [with_profile(r, profile)
                         for r in numbers_table({case: {"solids_flow_rate": 0.03, "developed": True}})]
    return tables


def _stored_tables_where(keep, into):
    """The stored folder's four tables written into `into` with the rows keep(table, row) accepts."""
    for n in ("runs", "series", "profiles", "numbers"):
        rows = _read(STORED / f"{n}.csv")
        with open(into / f"{n}.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\n")
            w.writeheader()
            w.writerows(r for r in rows if keep(n, r))
    return into


def _folder_without(case, into):
    """The stored folder as it was before `case` joined it: its rows of runs, series and profiles
    dropped (its numbers rows stay; a row that needs it is not a kept one)."""
    return _stored_tables_where(lambda n, r: n == "numbers" or r["case"] != case, into)


def _folder_at(profile, into):
    """The stored folder with the runs of one profile only (its rows of every table and its
    entry of case_numbers.json): the folder as it was before another profile's runs joined it."""
    import json

    from analysis.steady import NUMBERS_FILE, write_numbers

    _stored_tables_where(lambda n, r: r["profile"] == profile, into)
    write_numbers({profile: json.loads((STORED / NUMBERS_FILE).read_text())[profile]}, into / NUMBERS_FILE)
    return into


def test_a_new_run_joins_the_stored_ones_which_stay_byte_for_byte(tmp_path):
    folder = _folder_without("B_plus", tmp_path)
    stored = {n: _read(folder / f"{n}.csv") for n in ("runs", "series", "profiles", "numbers")}
    have = {(r["profile"], r["case"]) for r in stored["runs"]}
    assert ("steady", "B") in have and ("steady", "B_plus") not in have  # the folder before B+ joined; the test adds B+
    out = kept_rows(folder, _new_run("B_plus"), made={"B_plus"}, profile="steady")
    assert out["kept"] == have  # every stored run, at every profile
    for name in ("runs", "series", "profiles"):
        # the kept rows, as text and in their order (a profile's rows together, the new one among its own)
        assert [r for r in out[name] if r["case"] != "B_plus"] == stored[name]
        assert [(r["profile"], r["case"]) for r in out[name] if r["case"] == "B_plus"] == [("steady", "B_plus")]
    numbers = {(r["profile"], r["quantity"], r["case"]): r for r in out["numbers"]}
    for r in stored["numbers"]:
        if {(r["profile"], c) for c in r["needs"].split()} <= have:
            assert numbers[(r["profile"], r["quantity"], r["case"])] == r
    assert numbers[("steady", "solids_flow_rate", "B_plus")]["ours"] == 0.03  # the new run's, beside B's stored one


def test_a_run_made_again_replaces_its_stored_rows():
    stored = {(r["profile"], r["case"]) for r in _read(STORED / "runs.csv")}
    out = kept_rows(STORED, _new_run("B"), made={"B"}, profile="steady")
    assert out["kept"] == stored - {("steady", "B")}  # B at steady_a4 is another run, and stays
    assert [r["steps"] for r in out["runs"] if (r["profile"], r["case"]) == ("steady", "B")] == [12345.0]
    # B's stored flux (0.0203) gives way to the new run's
    assert [r["ours"] for r in out["numbers"]
            if (r["profile"], r["quantity"], r["case"]) == ("steady", "solids_flow_rate", "B")] == [0.03]


def test_a_folder_in_other_columns_is_refused(tmp_path):
    for p in STORED.glob("*.csv"):
        shutil.copy(p, tmp_path / p.name)
    runs = (tmp_path / "runs.csv").read_text().splitlines()
    runs[0] = runs[0].replace("wall_time_s", "wall_s")
    (tmp_path / "runs.csv").write_text("\n".join(runs) + "\n")
    with pytest.raises(ValueError, match="runs.csv: its columns are not today's"):
        kept_rows(tmp_path, _new_run("B_plus"), made={"B_plus"}, profile="steady")


def test_a_number_over_several_runs_is_made_from_kept_and_new_runs_together(tmp_path):
    """The sweep's P(F_z* > 1) over theta >= 0.15 reads every run of the Re 0.12 sweep: with case C
    kept (its numbers in case_numbers.json) and only B+ new, it is C's value, not empty; a run
    made again replaces its stored numbers; a folder without the file gives what its runs.csv rows
    hold (below)."""
    from analysis.steady import NUMBERS_FILE, stored_numbers, write_numbers

    for p in STORED.glob("*.csv"):
        shutil.copy(p, tmp_path / p.name)
    assert set(stored_numbers(tmp_path, {"B_plus"}, "steady")) == \
        {r["case"] for r in _read(STORED / "runs.csv") if r["profile"] == "steady"} - {"B_plus"}
    c = {"theta_target": 0.42, "Re_target": 0.12, "developed": True, "P_Fz_gt_1": 0.0995, "P_Fx_gt_1": 0.393,
         "k_star_mean": float("nan"), "solids_flow_rate": 0.0813, "solids_flow_rate_stderr": 0.0084}
    write_numbers({"steady": {"C": c}}, tmp_path / NUMBERS_FILE)
    kept = stored_numbers(tmp_path, {"B_plus"}, "steady")
    assert kept["C"]["P_Fz_gt_1"] == 0.0995 and kept["C"]["k_star_mean"] != kept["C"]["k_star_mean"]  # NaN back
    assert "C" not in stored_numbers(tmp_path, {"C"}, "steady")  # a run made again: its stored numbers give way
    new = {"B_plus": {"solids_flow_rate": 0.03, "developed": True}}
    tables = _new_run("B_plus")
    tables["numbers"] = [with_profile(r, "steady") for r in numbers_table({**kept, **new})]
    out = kept_rows(tmp_path, tables, made={"B_plus"}, profile="steady")
    rows = {r["quantity"]: r for r in out["numbers"] if r["profile"] == "steady" and r["case"].startswith("sweep Re 0.12")}
    assert rows["P_Fz_gt_1_min_theta_ge_0p15"]["ours"] == 0.0995
    assert rows["P_Fx_gt_1_min_theta_ge_0p1"]["ours"] == 0.393
    # without C's numbers the row would be empty: the join must not depend on which datasets are given
    alone = {r["quantity"]: r for r in numbers_table(new) if r["case"].startswith("sweep Re 0.12")}
    assert alone["P_Fz_gt_1_min_theta_ge_0p15"]["ours"] is None


def test_a_kept_run_without_stored_numbers_joins_its_sweep_through_its_row(tmp_path):
    """A run joined before case_numbers.json existed (B2 of the stored folder at steady) is in its
    runs.csv only; its row gives what an onset reads (flux, its standard error, the moving
    fraction, developed, the targets), and what needs its dataset (the force statistics) stays
    missing, not zero. A (theta 0.10) and B (theta 0.20), joined again since with their datasets,
    come from the stored numbers, forces and all, and the Re 0.12 sweep counts both (B `same_as`
    its theta 0.20) among its runs instead of calling them not run."""
    import math

    from analysis.numbers import onset_intervals, with_aliases
    from analysis.steady import NUMBERS_FILE, stored_numbers

    for p in list(STORED.glob("*.csv")) + [STORED / NUMBERS_FILE]:
        shutil.copy(p, tmp_path / p.name)
    runs = {r["case"]: r for r in _read(STORED / "runs.csv") if r["profile"] == "steady"}
    kept = stored_numbers(tmp_path, set(), "steady")
    b2 = kept["B2"]
    assert b2["solids_flow_rate"] == float(runs["B2"]["solids_flow_rate"]) and b2["developed"] is True
    assert b2["not_developed_because"] == runs["B2"]["not_developed_because"]
    assert (b2["theta_target"], b2["Re_target"]) == (0.20, 0.12)
    assert math.isnan(b2.get("P_Fz_gt_1", math.nan))
    # the stored file's own numbers win over the row's
    assert all("P_Fz_gt_1" in kept[c] for c in ("A", "B", "C"))
    assert kept["B"]["solids_flow_rate"] == float(runs["B"]["solids_flow_rate"])
    sweep = onset_intervals(with_aliases(kept))[(0.12, 4.0)]
    # counted among the sweep's runs: B (0.20) and A (0.10), both developed, in its onset;
    # theta 0.15 left out as not developed
    assert {"S_Re0p12_rr4_th0p1", "S_Re0p12_rr4_th0p2"} <= set(sweep["all_cases"])
    assert {"S_Re0p12_rr4_th0p1", "S_Re0p12_rr4_th0p2"} <= set(sweep["cases"])
    assert "S_Re0p12_rr4_th0p15" in sweep["undeveloped"]
    assert not {"S_Re0p12_rr4_th0p1", "S_Re0p12_rr4_th0p2"} & set(sweep.get("missing", []))


def test_the_same_case_at_another_profile_is_another_run(tmp_path):
    """B at steady_a4 (a = 4) joins a folder that holds B at steady (a = 3): both stay, the
    steady rows byte for byte; this profile's numbers are made from its own runs only (B's a = 3
    numbers are not an a = 4 run's: stored_numbers at steady_a4 finds none in a folder of steady
    runs, and in the stored folder, which holds both, B's a = 4 numbers); and a later join at
    steady leaves the steady_a4 rows as they are."""
    from analysis.steady import stored_numbers

    a3 = {r["case"]: r for r in _read(STORED / "runs.csv") if r["profile"] == "steady"}
    a4 = stored_numbers(STORED, set(), "steady_a4")
    # the stored B at a = 4: its own flux, not the a = 3 run's
    assert a4["B"]["solids_flow_rate"] != float(a3["B"]["solids_flow_rate"])
    assert stored_numbers(STORED, set(), "steady")["B"]["solids_flow_rate"] == float(a3["B"]["solids_flow_rate"])
    _folder_at("steady", tmp_path)
    stored = {n: _read(tmp_path / f"{n}.csv") for n in ("runs", "series", "profiles", "numbers")}
    assert stored_numbers(tmp_path, set(), "steady_a4") == {}
    out = kept_rows(tmp_path, _new_run("B", "steady_a4"), made={"B"}, profile="steady_a4")
    assert ("steady", "B") in out["kept"]
    for name in ("runs", "series", "profiles", "numbers"):
        assert [r for r in out[name] if r["profile"] == "steady"] == stored[name]
    a4 = [r for r in out["runs"] if r["profile"] == "steady_a4"]
    assert [(r["case"], r["steps"]) for r in a4] == [("B", 12345.0)]
    flux = {(r["profile"], r["case"]): r["ours"] for r in out["numbers"] if r["quantity"] == "solids_flow_rate"}
    assert flux[("steady_a4", "B")] == 0.03 and flux[("steady", "B")] == next(
        r["ours"] for r in stored["numbers"] if (r["quantity"], r["case"]) == ("solids_flow_rate", "B"))
    # the folder as that join left it, then B at steady made again: the a = 4 rows stay
    for name, rows in out.items():
        if name != "kept":
            with open(tmp_path / f"{name}.csv", "w", newline="") as fh:
                w = csv.DictWriter(fh, fieldnames=list(rows[0]))
                w.writeheader()
                w.writerows(rows)
    again = kept_rows(tmp_path, _new_run("B", "steady"), made={"B"}, profile="steady")
    for name in ("runs", "series", "profiles", "numbers"):
        assert [r for r in again[name] if r["profile"] == "steady_a4"] == \
            [{k: "" if v is None else str(v) for k, v in r.items()} for r in out[name] if r["profile"] == "steady_a4"]


def test_a_folder_of_runs_not_keyed_by_profile_is_refused(tmp_path):
    """A folder written before runs were keyed by profile (no profile column beside the case,
    case_numbers.json by case alone) cannot be joined: its rows would be taken for any profile's."""
    from analysis.steady import NUMBERS_FILE, stored_numbers, write_numbers

    for p in STORED.glob("*.csv"):
        shutil.copy(p, tmp_path / p.name)
    rows = _read(STORED / "series.csv")
    with open(tmp_path / "series.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=[k for k in rows[0] if k != "profile"])
        w.writeheader()
        w.writerows({k: v for k, v in r.items() if k != "profile"} for r in rows[:3])
    with pytest.raises(ValueError, match="series.csv: its columns are not today's"):
        kept_rows(tmp_path, _new_run("B_plus"), made={"B_plus"}, profile="steady")
    write_numbers({"C": {"case": "C", "solids_flow_rate": 0.08}}, tmp_path / NUMBERS_FILE)
    with pytest.raises(ValueError, match="not keyed by profile"):
        stored_numbers(tmp_path, set(), "steady")
