"""The workflow's plan (workflow/plan.py): what each job runs, reads and asks for, against the
definitions it implements (the cases' run lengths, the cost model of config/costs.yaml, the
trade table's variants), without running Snakemake."""
import subprocess
import sys

import pytest

from analysis.figures import catalogue
from solver.cases import case_profile, load_cases, run_steps, scaled_window_steps
from solver.errors import SceneError
from tests.conftest import ROOT
from workflow.plan import VARIANT_SEP, Plan

BASE = {"profile": "quick", "threads": 2, "results": "res"}


def plan(**config) -> Plan:
    return Plan({**BASE, **config}, root=ROOT)


def test_a_run_is_as_long_as_its_case_and_profile_say():
    cases = load_cases()
    for name, profile in (("B", "quick"), ("A", "steady"), ("S_Re0p37_rr4_th0p8", "quick"), ("B_plus", "paper")):
        steps, interval = run_steps(cases[name], case_profile(profile))
        run = plan().run(profile, name)
        assert (run.steps, run.interval) == (steps, interval)
        assert run.bed == f"res/{profile}/beds/seed{cases[name]['bed_seed']}_layers{cases[name]['extra_layers']}.nc"
        assert run.command("out.nc").startswith(f"python -m solver case {name} --profile {profile} --bed {run.bed} -o out.nc")


def test_the_minutes_asked_follow_the_measured_cost_and_the_job_limit():
    p = plan()
    run = p.run("steady", "B")
    ms = p.costs["ms_per_step"]["cpu"]["steady"]
    expected = p.costs["margin"] * run.steps * ms / 6e4 + p.costs["startup_minutes"]
    assert run.ms_per_step == ms and run.minutes == int(expected) + 1
    assert plan(job_minutes=30).run("steady", "B").minutes == 30
    assert plan(backend="cuda").run("paper", "B").ms_per_step == p.costs["ms_per_step"]["cuda"]["paper"]


def test_a_run_longer_than_its_job_checkpoints_four_times_per_job():
    p = plan(job_minutes=20)
    run = p.run("steady", "B")
    n = int(run.options.split("checkpoint.interval=")[1].split()[0])
    assert n % run.interval == 0
    # four checkpoints fit in one job at the margin's pessimistic speed
    assert 4 * n * p.costs["margin"] * run.ms_per_step <= 20 * 60e3
    assert "--time-budget 840" in run.options  # 70% of the job: the case stops at a checkpoint before Slurm kills it


def test_the_workflow_overrides_set_every_run_and_its_length():
    p = plan(case_set=["run.steps=6000", "fluid.dtype=float32"], backend="cuda")
    for name, profile in (("B", "quick"), (f"B{VARIANT_SEP}quick_window2", "quick")):
        run = p.run(profile, name)
        assert run.steps == 6000
        opts = run.options.split()
        assert opts.index("run.steps=6000") > max((i for i, o in enumerate(opts) if o.startswith("run.steps=") and o != "run.steps=6000"), default=-1)
        assert "--backend cuda" in run.options and "--set fluid.dtype=float32" in run.options


def test_a_malformed_workflow_override_is_refused_when_planned():
    with pytest.raises(SceneError, match="expected dotted.key=value"):
        plan(case_set=["run.steps"])


def test_trade_variants_are_runs_of_their_profile():
    p = plan()
    trade, cases = p.trade, load_cases()
    own = [v for v, s in trade["variants"].items() if set(s) == {"profile"}]
    assert own and all(p.trade_dataset(v) == f"res/{trade['variants'][v]['profile']}/cases/B.nc" for v in own)
    run = p.run("quick", f"B{VARIANT_SEP}quick_window2")
    assert p.trade_dataset("quick_window2") == f"res/quick/cases/B{VARIANT_SEP}quick_window2.nc"
    assert run.steps == scaled_window_steps(cases["B"], case_profile("quick"), 2.0) and run.variant == "quick_window2"
    assert "--set run.steps=" in run.options
    lengths = p.run("paper", f"B{VARIANT_SEP}paper_quick_lengths")
    assert "--lengths-of quick" in lengths.options
    assert lengths.steps == run_steps(cases["B"], case_profile("paper", "quick"))[0]
    assert "--set particles.lubrication.delta=0.4" in p.run("quick", f"B{VARIANT_SEP}quick_lub12").options
    # every row of the table: each variant of the main case, then the `also` cases
    assert len(p.trade_inputs()) == len(trade["variants"]) + sum(len(v) for v in trade["also"].values())


@pytest.mark.parametrize("profile, name, says", [
    ("paper", f"B{VARIANT_SEP}quick_window2", "runs at profile 'quick'"),
    ("quick", f"B{VARIANT_SEP}nosuch", "unknown trade variant 'nosuch'"),
    ("quick", "Z", "unknown case 'Z'"),
])
def test_a_run_the_plan_does_not_know_is_refused_by_name(profile, name, says):
    with pytest.raises(SceneError, match=says):
        plan().run(profile, name)


def test_a_subset_of_cases_keeps_the_entries_that_reuse_its_runs():
    p = plan(cases=["A", "B"])
    assert {"A", "B", "S_Re0p12_rr4_th0p1", "S_Re0p12_rr4_th0p2"} == set(p.cases)
    assert p.number_cases == ["A", "B"]
    assert p.figure_numbers() == [1]  # fig01 reads no case; every other figure needs a case outside A, B
    with pytest.raises(SceneError, match="unknown case"):
        plan(cases=["A", "nosuch"])


def test_a_run_reads_the_sources_that_can_change_it_and_no_other():
    src = plan().run_sources()
    for needed in ("solver/backends/cpu/fluid.py", "solver/backends/cpu/ibm_blocks.py", "solver/particles/events.py",
                   "solver/cli.py", "solver/cases.py", "config/cases.yaml", "config/profiles.yaml",
                   "config/calibration.yaml", "config/schema/scene.schema.yaml"):
        assert needed in src, needed
    for never in ("solver/cli_parser.py", "solver/bench.py", "solver/ladder.py", "solver/devicecheck.py",
                  "solver/stability/probes.py", "solver/calibration/measure.py", "solver/backends/cuda/fluid.py"):
        assert never not in src, never
    assert "solver/backends/cuda/fluid.py" in plan(backend="cuda").run_sources()  # it loads the CPU's tables too


def test_the_book_waits_for_its_profile_not_for_the_trade_set():
    p = plan(cases=["A", "B", "C"])
    shown = p.book_inputs("quick")
    assert "res/quick/numbers.csv" in shown and all("fig" in s or s.endswith("numbers.csv") for s in shown)
    assert p.book_inputs("methods") == [] and p.book_results("methods") == "none"


def test_the_figure_catalogue_reads_what_each_script_declares():
    """The catalogue parses the scripts' source; importing them must give the same numbers and
    cases, a sweep's members being the figure's cases too (Fig. 14: the four Shields sweeps of
    config/cases.yaml, 32 runs; Fig. 15: its three Reynolds sweeps, Fig. 14's Re 0.12 points among them)."""
    import importlib

    from solver.config.catalogue import load_sweeps

    sweeps = load_sweeps()
    for n, fig in catalogue().items():
        mod = importlib.import_module(fig.module)
        members = [c for w in getattr(mod, "SWEEPS", []) for c in sweeps[w].cases]
        assert (mod.NUMBER, list(dict.fromkeys([*mod.CASES, *members]))) == (n, list(fig.cases))
        assert list(getattr(mod, "CONFIG", [])) + (["config/cases.yaml"] if members else []) == list(fig.config)
        assert (ROOT / fig.script).exists()
    assert sorted(catalogue()) == list(range(1, 19))
    assert len(catalogue()[14].cases) == 32 and "S_Re0p12_rr3_th0p8" in catalogue()[14].cases
    assert len(catalogue()[15].cases) == 15 and "S_Re0p12_rr4_th0p15" in catalogue()[15].cases
    assert catalogue()[18].cases == sweeps["shields_Re0p12_rr4"].cases


def test_planning_loads_neither_pyplot_nor_numba():
    code = ("import sys; from workflow.plan import Plan; "
            "p = Plan({'profile': 'quick', 'threads': 2, 'results': 'r'}); p.run('quick', 'B'); p.figure_files(); "
            "print(sorted(m for m in ('matplotlib.pyplot', 'numba') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stdout + r.stderr


def _planned(row, sets, gamma_factor=1.0):
    """The row a run made with `sets` would store, its gamma0 per step that of `row` times gamma_factor."""
    per_step = float(row["run_gamma0_t"]) / float(row["steps"]) * gamma_factor
    steps, first = (int(s.split("=")[1]) for s in sets)
    return {**row, "steps": str(steps), "average_from_gamma0_t": str(first * per_step),
            "run_gamma0_t": str(steps * per_step)}, steps, first


def test_a_run_made_again_from_a_short_one_reaches_the_papers_run_lengths():
    """Plan.protocol_sets plans from the gamma0 per step a stored run measured: the run it plans
    reaches the paper's lengths (analysis/protocol.py) even with a gamma0 lower by the margin, in
    whole sampling intervals; a run that reaches them is not planned again."""
    from analysis.protocol import needed, protocol, shortfall

    p = plan(profile="steady")
    margin = protocol()["margin"]
    # gamma0 1.1% below the nominal shear rate at the paper's minimum (theta 0.15 stored such a run),
    # 0.005% below at the full length (B), 2.5% above (C)
    rows = [{"case": "S_Re0p12_rr4_th0p15", "profile": "steady", "steps": "150000", "run_gamma0_t": "197.757",
             "average_from_gamma0_t": "98.878"},
            {"case": "B", "profile": "steady", "steps": "225000", "run_gamma0_t": "299.985",
             "average_from_gamma0_t": "99.995"},
            {"case": "C", "profile": "steady", "steps": "150000", "run_gamma0_t": "204.981",
             "average_from_gamma0_t": "102.491"}]
    for row in rows:
        assert shortfall(row, "steady"), row
        sets = p.protocol_sets(row)
        _, interval = run_steps(load_cases()[row["case"]], case_profile("steady"))
        for factor in (1.0, 1.0 / (1.0 + margin)):
            made, steps, first = _planned(row, sets, factor)
            assert shortfall(made, "steady") == [], (row["case"], factor, made)
        assert steps % interval == 0 and first % interval == 0
        # no more than the margin to spare: one sampling interval less would not keep it
        made_exact, *_ = _planned(row, sets)
        per_step = float(made_exact["run_gamma0_t"]) / steps
        start = needed(row["case"], "steady")[0]
        assert (first - interval) * per_step < start * (1.0 + margin) <= first * per_step
        assert p.protocol_sets({**made_exact}) is None
    assert p.protocol_sets({**rows[0], "run_gamma0_t": "201.0", "average_from_gamma0_t": "100.5"}) is None


def test_the_rerun_plan_names_each_short_stored_run_with_its_command(tmp_path):
    runs = tmp_path / "runs.csv"
    runs.write_text("case,profile,steps,run_gamma0_t,average_from_gamma0_t\n"
                    "B_plus,steady,150000,199.287,99.643\nB2,steady,225000,300.568,100.189\n")
    out = subprocess.run([sys.executable, "-m", "workflow.plan", "protocol", str(runs)], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout.splitlines()
    assert len(out) == 1 and out[0].startswith("B_plus at steady (averages from 99.643/gamma0")
    assert "snakemake -c 2 results/steady/cases/B_plus.nc --config profile=steady 'case_set=[run.steps=" in out[0]
