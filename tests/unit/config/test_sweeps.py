"""config/cases.yaml `sweeps`: each sweep written once, its members checked (solver/config/catalogue.py)."""
import pytest
import yaml

from solver.config.catalogue import load_cases, load_sweeps, shields_sweeps
from solver.config.paths import CASES
from solver.errors import SceneError


def test_the_papers_sweeps_hold_every_sweep_case_once_per_grid():
    """Fig. 14: theta 0.05-0.8 at (Re, density ratio) (0.04, 4), (0.12, 4), (0.37, 4), (0.12, 3);
    Fig. 15: Re 0.02-0.6 at theta 0.10, 0.15, 0.20. Every S_ and R_ case of the catalogue is in
    a sweep of its own figure, and case A, B and C are the Re 0.12 sweep's theta 0.1, 0.2, 0.42."""
    sweeps, cases = load_sweeps(), load_cases()
    fig14 = {c for s in sweeps.values() if s.figure == 14 for c in s.cases}
    fig15 = {c for s in sweeps.values() if s.figure == 15 and s.varies == "Re" for c in s.cases}
    assert fig14 == {n for n in cases if n.startswith("S_")}
    assert {n for n in cases if n.startswith("R_")} <= fig15
    s = shields_sweeps()[(0.12, 4.0)]
    assert [cases[c]["theta"] for c in s.cases] == [0.05, 0.1, 0.15, 0.2, 0.3, 0.42, 0.64, 0.8]
    assert {cases[c].get("same_as") for c in s.cases} >= {"A", "B", "C"}
    assert sorted(shields_sweeps()) == [(0.02, 4.0), (0.04, 4.0), (0.06, 4.0), (0.12, 3.0), (0.12, 4.0),
                                        (0.2, 4.0), (0.37, 4.0), (0.6, 4.0)]
    assert all(s.Re is None and s.theta in (0.1, 0.15, 0.2) for s in sweeps.values() if s.varies == "Re")


def _write(tmp_path, sweep, **member_settings):
    text = yaml.safe_load(CASES.read_text())
    for name, settings in member_settings.items():
        text["cases"][name] = settings
    text["sweeps"] = {"mine": sweep}
    f = tmp_path / "cases.yaml"
    f.write_text(yaml.safe_dump(text))
    return f


@pytest.mark.parametrize("sweep, extra, says", [
    ({"figure": 14, "varies": "theta", "cases": ["A", "B", "nope"]}, {}, "sweeps.mine.cases: 'nope' not a case"),
    # a member at another density ratio is a different curve of Fig. 14
    ({"figure": 14, "varies": "theta", "cases": ["A", "B", "X"]},
     {"X": {"theta": 0.42, "Re": 0.12, "density_ratio": 3.0}}, "differ in 'density_ratio'"),
    ({"figure": 14, "varies": "theta", "cases": ["A", "C", "B"]}, {}, "increasing 'theta'"),
    ({"figure": 14, "varies": "theta", "cases": ["A", "B"]}, {}, "sweeps.mine.cases"),
    ({"figure": 14, "varies": "bed_seed", "cases": ["A", "B", "C"]}, {}, "sweeps.mine.varies"),
    # a second Shields sweep at (Re, density ratio) = (0.12, 4): the onset would be read twice
    ({"figure": 14, "varies": "theta", "cases": ["A", "B", "C"]}, {}, "two Shields sweeps"),
])
def test_a_wrong_sweep_is_refused_by_name(tmp_path, sweep, extra, says):
    f = _write(tmp_path, sweep, **extra)
    if says == "two Shields sweeps":
        text = yaml.safe_load(f.read_text())
        text["sweeps"]["shields_Re0p12_rr4"] = yaml.safe_load(CASES.read_text())["sweeps"]["shields_Re0p12_rr4"]
        f.write_text(yaml.safe_dump(text))
    with pytest.raises(SceneError, match=says.replace("(", r"\(")):
        load_sweeps(f)


def test_the_sweeps_are_read_again_when_the_file_changes_at_the_same_size_and_time(counted_catalogue):
    # load_sweeps was cached by (path, mtime_ns): a rewrite of the same size inside the clock's
    # granularity kept the old sweeps; it is now keyed by the file's bytes, as the cases are
    import os

    f, calls = counted_catalogue
    stamp = os.stat(f).st_mtime_ns
    first = load_sweeps(f)
    assert first["shields_Re0p12_rr4"].figure == 14
    load_sweeps(f)
    assert len(calls) == 2  # once for the sweeps, once for the cases they check; not again
    text = f.read_text()
    f.write_text(text.replace("shields_Re0p12_rr4: {figure: 14,", "shields_Re0p12_rr4: {figure: 15,"))
    os.utime(f, ns=(stamp, stamp))  # the same size and modification time as before
    assert load_sweeps(f)["shields_Re0p12_rr4"].figure == 15
