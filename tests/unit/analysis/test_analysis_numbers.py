"""analysis/numbers.py: our numbers beside the paper's, the critical interval of every sweep, the
force-exceedance statements, the developed flags, what each run cost."""
import csv

import pytest
import yaml

from analysis.numbers import cost_table, numbers_table, sweeps, write_table


def _sweep(prefix, re, rr, fluxes, developed=True):
    return {f"{prefix}_th{i}": {"theta": th, "theta_target": th, "Re_target": re, "density_ratio": rr,
                                "solids_flow_rate": q, "solids_flow_rate_stderr": q / 20, "developed": developed,
                                "not_developed_because": "" if developed else "k_star_drift = 0.4 (limit 0.25)",
                                "P_Fz_gt_1": 0.0 if th <= 0.1 else 0.05, "P_Fx_gt_1": 0.02}
            for i, (th, q) in enumerate(fluxes)}


def _catalogue(tmp_path, per_case, extra=()):
    """A config/cases.yaml for the runs: each sweep run (NAME_th<i>) a case with its targets, every
    prefix a Shields sweep of them; `extra` names members that did not run (theta above the rest)."""
    cases, members = {}, {}
    for n, d in per_case.items():
        cases[n] = ({"theta": d["theta_target"], "Re": d["Re_target"], "density_ratio": d["density_ratio"]}
                    if "theta_target" in d else {"theta": 0.2, "Re": 0.12})
    for i, n in enumerate(extra):
        twin = next(c for c in cases if c.rsplit("_th", 1)[0] == n.rsplit("_th", 1)[0])
        cases[n] = {**cases[twin], "theta": 1.0 + i}
    for n in cases:
        if "_th" in n:
            members.setdefault(n.rsplit("_th", 1)[0], []).append(n)
    sweeps = {p: {"figure": 14, "varies": "theta", "cases": sorted(m, key=lambda c: cases[c]["theta"])}
              for p, m in members.items()}
    f = tmp_path / "cases.yaml"
    f.write_text(yaml.safe_dump({"defaults": {"lubrication": True, "bed_seed": 1, "extra_layers": 0},
                                 "cases": cases, "sweeps": sweeps}))
    return f


def test_numbers_table_and_critical_interval_of_every_sweep(tmp_path):
    """Rows pair the paper's values with ours; each sweep (by Re and density ratio, Figs. 14 and
    15) gets its onset interval: a bed immobile to 0.10 and mobile from 0.15 gives the paper's
    interval, one still immobile at 0.15 gives (0.15, 0.2) there."""
    q = [(0.05, 1e-6), (0.10, 2e-6), (0.15, 1e-2), (0.2, 3e-2)]
    late = [(0.05, 1e-6), (0.10, 2e-6), (0.15, 1e-4), (0.2, 3e-2)]
    per_case = {"B": {"Re": 0.122 * 1.1, "theta": 0.204, "k_star_mean": 6.48e-4, "k_star_std": 5.19e-4,
                      "total_k_star_mean": 0.185, "total_k_star_rms": 0.148, "solids_flow_rate": 0.0326, "z_rms": 0.47,
                      "developed": False, "not_developed_because": "gamma0_drift = 0.08 (limit 0.05)"},
                **_sweep("S_Re0p12_rr4", 0.12, 4.0, q), **_sweep("S_Re0p12_rr3", 0.12, 3.0, late, developed=False),
                **_sweep("R_Re0p6", 0.6, 4.0, q[1:])}
    assert list(sweeps(per_case, _catalogue(tmp_path, per_case))) == [(0.12, 3.0), (0.12, 4.0), (0.6, 4.0)]
    rows = {(r["quantity"], r["case"]): r for r in numbers_table(per_case, cases_path=_catalogue(tmp_path, per_case))}
    assert rows[("Re", "B")]["relative_difference"] == pytest.approx(0.1)
    assert rows[("theta", "B")]["relative_difference"] == pytest.approx(0.0)
    assert rows[("Re", "B")]["developed"] == "no: gamma0_drift = 0.08 (limit 0.05)"
    lo, hi = rows[("critical_theta_low", "sweep Re 0.12, density ratio 4")], rows[("critical_theta_high", "sweep Re 0.12, density ratio 4")]
    assert (lo["ours"], hi["ours"]) == (0.10, 0.15) and lo["developed"] == "yes" and "noise floor" in lo["note"]
    # its sensitivity: the same interval at a third and at three times the threshold (3.3e-3),
    # and the largest rise of the flux, x5000 from 0.10 to 0.15
    assert "threshold /3: (0.1, 0.15), x3: (0.1, 0.15)" in lo["note"]
    assert "largest flux rise x5e+03 between theta 0.1 and 0.15" in lo["note"]
    # the onset from developed runs only: a sweep of undeveloped runs gives none, and the reading
    # from all of them in the note
    rr3 = rows[("critical_theta_low", "sweep Re 0.12, density ratio 3")]
    assert rr3["ours"] is None and "no onset: fewer than two developed runs" in rr3["note"]
    assert "from all 4 (ours, not stationary): (0.15, 0.2)" in rr3["note"] and rr3["developed"].startswith("no: 4 of 4")
    assert rows[("critical_theta_high", "sweep Re 0.6, density ratio 4")]["ours"] == 0.15
    assert rows[("Re", "A")]["ours"] is None  # not run: no number, no difference
    # a sweep with a run missing gives no interval, and says which is missing
    part = numbers_table(per_case, cases_path=_catalogue(tmp_path, per_case, ["S_Re0p12_rr4_th9"]))
    (lo,) = [r for r in part if (r["quantity"], r["case"]) == ("critical_theta_low", "sweep Re 0.12, density ratio 4")]
    assert lo["ours"] is None and "not run S_Re0p12_rr4_th9" in lo["note"]


def test_the_onset_is_read_between_the_developed_runs_alone(tmp_path):
    """Runs whose windows are not stationary are left out of the onset, whichever side their flux
    lies on: a sweep at rest at 0.05, stopping at 0.10 and 0.15 (not developed: a flux that still
    falls) and moving from 0.2 gives (0.05, 0.2) from its developed runs, not the (0.15, 0.2) that
    all four would give, and the row counts as developed; its note names what was left out."""
    q = [(0.05, 1e-6), (0.10, 2e-3), (0.15, 1e-4), (0.2, 3e-2), (0.3, 5e-2)]
    per_case = _sweep("S_Re0p12_rr4", 0.12, 4.0, q)
    for i in (1, 2):
        per_case[f"S_Re0p12_rr4_th{i}"].update(developed=False, not_developed_because="flux_trend = -2.8 (limit 0.5)")
    rows = {(r["quantity"], r["case"]): r for r in numbers_table(per_case, cases_path=_catalogue(tmp_path, per_case))}
    lo, hi = (rows[(k, "sweep Re 0.12, density ratio 4")] for k in ("critical_theta_low", "critical_theta_high"))
    assert (lo["ours"], hi["ours"]) == (0.05, 0.2) and lo["developed"] == hi["developed"] == "yes"
    assert "from the 3 developed runs" in lo["note"] and "2 of 5 runs not developed, left out: S_Re0p12_rr4_th1, S_Re0p12_rr4_th2" in lo["note"]
    assert "from all 5 (ours, not stationary): (0.15, 0.2)" in lo["note"]
    assert sorted(lo["needs"].split()) == sorted(per_case)  # judged only with every run of the sweep at hand


def test_a_sweep_finds_the_runs_it_shares_with_named_cases(tmp_path):
    """S_Re0p12_rr4_th0p1 is case A's run (config/cases.yaml: same_as), stored under A: the sweep
    must count it as run, not as missing, and read its flux."""
    q = [(0.05, 1e-6), (0.10, 2e-6), (0.15, 1e-2), (0.2, 3e-2)]
    per_case = _sweep("S_Re0p12_rr4", 0.12, 4.0, q)
    f = _catalogue(tmp_path, per_case)
    per_case["A"] = per_case.pop("S_Re0p12_rr4_th1")  # theta 0.10, run as case A
    text = yaml.safe_load(f.read_text())
    text["cases"]["A"] = text["cases"].pop("S_Re0p12_rr4_th1")
    text["cases"]["S_Re0p12_rr4_th1"] = {"same_as": "A"}
    f.write_text(yaml.safe_dump(text))
    rows = {(r["quantity"], r["case"]): r for r in numbers_table(per_case, cases_path=f)}
    lo = rows[("critical_theta_low", "sweep Re 0.12, density ratio 4")]
    assert "not run" not in lo["note"] and lo["ours"] == 0.10


def test_force_exceedance_rows_judge_the_papers_statements(tmp_path):
    """P(F_z* > 1) "practically zero for theta <= 0.1, significant for theta >= 0.15" (Sec. IV D):
    the rows carry the bound (config/analysis.yaml) and how to judge it."""
    per_case = _sweep("S_Re0p12_rr4", 0.12, 4.0, [(0.05, 0.0), (0.10, 0.0), (0.15, 1e-2), (0.2, 3e-2)])
    cat = _catalogue(tmp_path, per_case)
    rows = {r["quantity"]: r for r in numbers_table(per_case, cases_path=cat) if r["quantity"].startswith("P_F")}
    assert rows["P_Fz_gt_1_max_theta_le_0p1"]["ours"] == 0.0 and rows["P_Fz_gt_1_max_theta_le_0p1"]["check"] == "below"
    assert rows["P_Fz_gt_1_min_theta_ge_0p15"]["ours"] == 0.05 and rows["P_Fz_gt_1_min_theta_ge_0p15"]["check"] == "at_least"
    assert "keeps to it" in rows["P_Fz_gt_1_min_theta_ge_0p15"]["note"]
    per_case["S_Re0p12_rr4_th1"]["P_Fz_gt_1"] = 0.2  # theta 0.10: not practically zero
    bad = {r["quantity"]: r for r in numbers_table(per_case, cases_path=cat)}["P_Fz_gt_1_max_theta_le_0p1"]
    assert bad["ours"] == 0.2 and "does NOT keep" in bad["note"]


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
