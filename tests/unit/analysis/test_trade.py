"""analysis/trade.py: each case is compared with the paper's values of that case (the paper
publishes k* and the flux for B only), and the stored table reads back as it was written (the
book draws the stored measurement's plot from it)."""
import math

import pytest

from analysis.numbers import write_table
from analysis.trade import OBSERVABLES, paper_values, read_table, trade_figure


def test_paper_values_are_the_cases_own():
    b, a = paper_values("B"), paper_values("A")
    assert (b["Re"], b["theta"], b["k_star_mean"], b["solids_flow_rate"]) == (0.122, 0.204, 6.48e-4, 0.0326)
    assert (a["Re"], a["theta"]) == (0.121, 0.101) and a["k_star_mean"] is None and a["solids_flow_rate"] is None
    assert b["bed_height"] is None  # drawn in Fig. 5, not stated


def test_a_stored_table_reads_back_and_plots(tmp_path):
    rows = []
    for case, variant, wall, k in (("B", "quick", 80.0, 1.9e-4), ("B", "long", 600.0, 5.0e-4), ("A", "quick", 79.0, 1e-5)):
        r = {"case": case, "variant": variant, "profile": variant, "a": 3.0, "dtype": "float64",
             "forcing": "1 pass(es), row_sum", "steps": 5000.0, "run_gamma0_t": 6.7, "run_viscous_t": 56.0,
             "wall_time_s": wall, "developed": "False"}
        for q in OBSERVABLES:
            r[q] = k if q == "k_star_mean" else 0.1
            r[f"{q}_vs_paper"] = (k - 6.48e-4) / 6.48e-4 if (q == "k_star_mean" and case == "B") else float("nan")
        rows.append(r)
    write_table(rows, tmp_path / "trade.csv")
    back = read_table(tmp_path / "trade.csv")
    for r, b in zip(rows, back):
        assert set(r) == set(b)
        for k, v in r.items():
            assert (math.isnan(b[k]) if isinstance(v, float) and math.isnan(v) else b[k] == v), k
    trade_figure(back, tmp_path / "trade.png")
    assert (tmp_path / "trade.png").stat().st_size > 1000


def test_the_k_star_series_marks_the_averaging_window(tmp_path):
    """Times in 1/gamma0 from the run's own gamma0; a sample is in the window from average_from on."""
    import numpy as np
    import xarray as xr

    from analysis.trade import k_star_series, series_figure

    ds = xr.Dataset({"gamma0": ((), 1e-3), "k_star": (("time",), np.linspace(0.0, 1e-3, 5))},
                    coords={"time": [0, 1000, 2000, 3000, 4000]}, attrs={"case": "B", "average_from": 2000})
    rows = k_star_series([("quick", ds)])
    assert [r["t_gamma0"] for r in rows] == [0.0, 1.0, 2.0, 3.0, 4.0]
    assert [r["averaged"] for r in rows] == [False, False, True, True, True]
    series_figure(rows, tmp_path / "k.png")
    assert (tmp_path / "k.png").stat().st_size > 1000
