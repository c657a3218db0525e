"""solver/ladder.py: rungs with the same numerics are measured once, variants change the forcing
alone, and the measure's settings come from config/ladder.yaml (its values are checked by
tests/validation/test_sphere_array.py)."""
import pytest

from solver import ladder
from solver.cases import load_profiles
from solver.config.settings import Forcing
from solver.errors import SceneError


def test_rungs_with_the_same_numerics_are_measured_once(monkeypatch):
    calls = []

    def fake(a, nu, dtype, forcing, boxes, re_p, relax_times):
        calls.append((a, nu, dtype, forcing))
        return [{"a": a, "L": int(round(b * a)), "drag_error": 0.0} for b in boxes]

    monkeypatch.setattr(ladder, "array_drag_errors", fake)
    m = ladder.load_measure()
    rows = ladder.rung_errors(load_profiles(), m, variants=True)
    rungs = [r["rung"] for r in rows]
    # smoke, quick, long and steady have the same a, nu and forcing: one rung (steady's wider
    # lubrication cutoff does not enter the drag of a sphere array); quick_a4 and steady_a4 another
    assert rungs.count("smoke, quick, long, steady") == len(m["array_box_over_a"])
    assert "paper" in rungs and "quick_a4, steady_a4" in rungs
    assert rungs.count("variant") == len(m["variants"]) * len(m["array_box_over_a"])
    assert len(calls) == 3 + len(m["variants"])
    assert (6.0, 0.1, "float64", Forcing.from_section({"iterations": 3})) in calls  # the old paper forcing


def test_the_measure_is_validated(tmp_path):
    bad = tmp_path / "ladder.yaml"
    bad.write_text("array_box_over_a: [1.5]\nre_p: 0.01\nrelax_times: 16\nvariants: [{a: 3, ibm: {scaling: cubic}}]\n")
    with pytest.raises(SceneError) as err:
        ladder.load_measure(bad)
    assert "array_box_over_a.0" in str(err.value) and "variants.0.ibm.scaling" in str(err.value)


def test_tables_print_every_row():
    rows = [{"rung": "quick", "a": 3.0, "iterations": 1, "scaling": "row_sum", "fraction": 0.9, "L": 7,
             "phi": 0.33, "drag_error": -0.0225, "residual_over_U": 0.05}]
    text = ladder.format_rows(rows)
    assert "-2.25%" in text and "row_sum 0.9" in text and len(text.splitlines()) == 2
