"""analysis/numbers.py: our numbers beside the paper's, the critical interval, what each run cost."""
import csv

import pytest

from analysis.numbers import cost_table, critical_interval, numbers_table, write_table


def test_numbers_table_and_critical_interval():
    """Rows pair the paper's values with ours; the critical interval is where the Re 0.12 sweep's
    solids flow rate rises most between neighbouring Shields numbers."""
    sweep = {f"S_Re0p12_rr4_th{t}": {"theta": th, "solids_flow_rate": q}
             for t, th, q in (("0p05", 0.05, 1e-6), ("0p1", 0.10, 2e-6), ("0p15", 0.15, 1e-3), ("0p2", 0.2, 3e-3))}
    assert critical_interval(sweep) == (0.10, 0.15)
    per_case = {"B": {"Re": 0.122 * 1.1, "theta": 0.204, "k_star_mean": 6.48e-4, "k_star_std": 5.19e-4,
                      "total_k_star_mean": 0.185, "total_k_star_rms": 0.148, "solids_flow_rate": 0.0326, "z_rms": 0.47},
                **sweep}
    rows = {(r["quantity"], r["case"]): r for r in numbers_table(per_case)}
    assert rows[("Re", "B")]["relative_difference"] == pytest.approx(0.1)
    assert rows[("theta", "B")]["relative_difference"] == pytest.approx(0.0)
    assert rows[("critical_theta_low", "sweep Re 0.12")]["ours"] == 0.10
    assert rows[("Re", "A")]["ours"] is None  # not run: no number, no difference


def test_cost_table_and_atomic_csv(tmp_path):
    """Per-run cost: time per step from wall time and steps, most expensive first; runs without a
    wall time are left out; the CSV is written whole or not at all."""
    per_case = {"A": {"profile": "quick", "Re_target": 0.12, "steps": 4500, "wall_time_s": 58.5, "mlups": 8.3},
                "R": {"profile": "quick", "Re_target": 0.02, "steps": 27000, "wall_time_s": 351.0, "mlups": 8.3},
                "X": {"profile": "quick", "steps": 0, "wall_time_s": None}}
    rows = cost_table(per_case)
    assert [r["case"] for r in rows] == ["R", "A"]
    assert rows[1]["ms_per_step"] == pytest.approx(13.0)
    write_table(rows, tmp_path / "costs.csv")
    assert [p.name for p in tmp_path.iterdir()] == ["costs.csv"]
    back = list(csv.DictReader(open(tmp_path / "costs.csv")))
    assert back[0]["case"] == "R" and float(back[0]["ms_per_step"]) == pytest.approx(13.0)


def test_every_row_names_its_source_and_a_wrong_number_shows():
    """Every row says where in the paper its value comes from; a number of ours twice the paper's
    shows as a relative difference of +1 (what the regeneration tolerances then judge)."""
    rows = numbers_table({"B": {"k_star_mean": 2 * 6.48e-4}})
    assert all(r["source"] for r in rows)
    (k,) = [r for r in rows if (r["quantity"], r["case"]) == ("k_star_mean", "B")]
    assert k["paper"] == pytest.approx(6.48e-4) and k["relative_difference"] == pytest.approx(1.0)
