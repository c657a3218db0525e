"""The plan of every job of the workflow (the Snakefile asks, its rules stay thin).

A *run* is one `python -m solver case` job: a case of config/cases.yaml at a profile of
config/profiles.yaml, or a trade variant of config/trade.yaml (a profile's case run with scene
overrides, a scaled averaging window or another profile's run lengths). Its dataset is
`{results}/{profile}/cases/{name}.nc`, where `name` is the case, or `{case}--{variant}` for a variant
that changes its profile's run. For each run the plan gives the options of its command, its bed,
its length, and what a cluster is asked for: minutes from the measured cost of a step
(config/costs.yaml), memory from the scene's own estimate, and with `job_minutes` the checkpoint
interval and time budget that let a run longer than a job finish through resubmission.
"""
from __future__ import annotations

import argparse
import csv
import functools
import math
import sys
from dataclasses import dataclass
from pathlib import Path

from analysis.figures import catalogue
from analysis.protocol import needed, protocol, shortfall
from solver.cases import case_profile, case_scene, get, load_cases, load_profiles, run_steps, scaled_window_steps
from solver.config.overrides import parse_override
from solver.config.schema import default_of, validate_structure, validated_file
from solver.errors import SceneError
from solver.scene import scene_info

VARIANT_SEP = "--"  # a variant's run name: case--variant (case and variant names are identifiers)
VALIDATION_SCENES = ("couette", "poiseuille", "taylor_green", "sphere_shear", "sphere_settling", "sphere_wall_shear")

# solver sources that cannot change a dataset: the other commands, the command line's help text
# and the refusal of unstable input (a scene it lets through runs the same); every other source
# under solver/ is an input of every run, so that a changed kernel reruns the cases and a changed
# help string or benchmark does not
NOT_RUN_SOURCES = ("solver/bench.py", "solver/ladder.py", "solver/devicecheck.py", "solver/stability/",
                   "solver/calibration/measure.py", "solver/cli_parser.py", "solver/envelope.py", "solver/errors.py")
# the kernels a backend never loads (the CUDA backend reuses some of the CPU's tables, so it keeps both)
UNUSED_BACKEND = {"cpu": "solver/backends/cuda/", "cuda": None}
# the configuration a run's scene is made from
RUN_CONFIG = ("config/cases.yaml", "config/profiles.yaml", "config/calibration.yaml")
ANALYSIS_CONFIG = ("config/schema/dataset.contract.yaml", "config/analysis.yaml", "config/schema/analysis.schema.yaml")


@dataclass(frozen=True)
class Run:
    """One case run as a job: what it runs, how long, and what it asks a cluster for."""
    name: str           # the dataset's stem: a case, or case--variant
    case: str           # the case of config/cases.yaml it runs
    profile: str
    variant: str | None
    bed: str            # the bed dataset it starts from
    steps: int
    interval: int       # sampling interval (steps)
    ms_per_step: float  # the measured cost of a step at its profile and backend (config/costs.yaml)
    minutes: int        # the job's runtime request, capped at job_minutes
    mem_mb: int
    options: str        # `solver case` options after -o OUT

    def command(self, output: str) -> str:
        """The job's command line, writing the dataset `output`."""
        return (f"python -m solver case {self.case} --profile {self.profile} --bed {self.bed} -o {output} "
                f"--no-progress {self.options}").rstrip()


class Plan:
    """The workflow's configuration (config/workflow.yaml with its --config overrides, validated)
    resolved against the project's config files."""

    def __init__(self, config: dict, root: Path | str = "."):
        self.root = Path(root)
        self.config = config
        self.profiles = load_profiles()
        try:
            get(config["profile"], self.profiles, "profile")
        except SceneError as exc:
            raise ValueError(f"config 'profile': {exc}") from None
        self.profile = config["profile"]
        self.results = config["results"]
        self.backend = config.get("backend") or default_of("run.backend")
        self.costs = validated_file(self.root / "config/costs.yaml", "costs.schema.yaml")
        self.trade = validated_file(self.root / "config/trade.yaml", "trade.schema.yaml")
        self.all_cases = load_cases()
        self.cases = self._selected(config.get("cases"))
        self.overrides = [parse_override(s) for s in config.get("case_set", [])]  # refused here if malformed

    def _selected(self, names) -> dict:
        """Every case, or the subset `cases` and the entries that reuse its runs; a name that is no
        case is refused here, before any job (it would fail late, inside a rule)."""
        if not names:
            return dict(self.all_cases)
        unknown = sorted(set(names) - set(self.all_cases))
        if unknown:
            raise SceneError(f"config cases: unknown case(s) {', '.join(map(str, unknown))}; "
                             f"allowed: {', '.join(self.all_cases)}")
        return {n: c for n, c in self.all_cases.items() if n in names or c.get("same_as") in names}

    # --- what exists -----------------------------------------------------------------------------
    def run_of(self, case: str) -> str:
        """The run that serves a case (an entry `same_as` another reuses its run)."""
        return self.all_cases[case].get("same_as", case)

    @property
    def number_cases(self) -> list[str]:
        """The runs of the selected cases, each once."""
        return sorted({self.run_of(c) for c in self.cases})

    def dataset(self, profile: str, name: str) -> str:
        return f"{self.results}/{profile}/cases/{name}.nc"

    def bed_name(self, case: str) -> str:
        c = self.all_cases[case]
        return f"seed{c['bed_seed']}_layers{c['extra_layers']}"

    def bed_options(self, profile: str) -> str:
        """The profile's bed box, in radii: the bed is poured for the box its cases run in."""
        p = self.profiles[profile]
        return f"--set L_over_a={p['L_over_a']} --set W_over_a={p['W_over_a']}"

    # --- sources ---------------------------------------------------------------------------------
    def run_sources(self) -> list[str]:
        """The files whose change can change a run's dataset (its Snakemake inputs besides the bed):
        the solver's sources but NOT_RUN_SOURCES and the backend it does not load, the scene's
        config files and every schema."""
        skip = NOT_RUN_SOURCES + ((UNUSED_BACKEND[self.backend],) if UNUSED_BACKEND[self.backend] else ())
        src = sorted(p.relative_to(self.root).as_posix() for p in (self.root / "solver").rglob("*.py"))
        return [p for p in src if not p.startswith(skip)] + list(RUN_CONFIG) + self.schemas()

    def schemas(self) -> list[str]:
        return sorted(p.relative_to(self.root).as_posix() for p in (self.root / "config/schema").glob("*.yaml"))

    def analysis_sources(self) -> list[str]:
        """What an analysis rule reads besides its datasets: analysis/, the dataset contract and its config."""
        return (sorted(p.relative_to(self.root).as_posix() for p in (self.root / "analysis").glob("*.py"))
                + sorted(p.relative_to(self.root).as_posix() for p in (self.root / "solver/contract").glob("*.py"))
                + list(ANALYSIS_CONFIG))

    # --- runs ------------------------------------------------------------------------------------
    @functools.lru_cache(maxsize=None)
    def run(self, profile: str, name: str) -> Run:
        """The job of the dataset {profile}/cases/{name}.nc."""
        case, _, variant = name.partition(VARIANT_SEP)
        get(case, self.all_cases, "case")
        spec = get(variant, self.trade["variants"], "trade variant") if variant else {}
        if variant and spec["profile"] != profile:
            raise SceneError(f"run {name!r}: variant {variant!r} runs at profile {spec['profile']!r}, not {profile!r}")
        prof = case_profile(profile, spec.get("lengths_of"))
        steps, interval = run_steps(self.all_cases[case], prof)
        sets = list(spec.get("set", []))
        if spec.get("window_factor"):
            steps = scaled_window_steps(self.all_cases[case], prof, spec["window_factor"])
            sets.append(f"run.steps={steps}")
        sets += self.config.get("case_set", [])  # the workflow's overrides for every run come last, and win
        steps = int(dict(self.overrides).get("run.steps", steps))
        ms = self.ms_per_step(profile)
        minutes = self.costs["margin"] * steps * ms / 6e4 + self.costs["startup_minutes"]
        options = ([f"--lengths-of {spec['lengths_of']}"] if spec.get("lengths_of") else []) + [f"--set {s}" for s in sets]
        if self.config.get("backend"):
            options.append(f"--backend {self.config['backend']}")
        if self.config.get("job_minutes"):
            options.append(self.checkpoint_options(interval, ms))
        bed = f"{self.results}/{profile}/beds/{self.bed_name(case)}.nc"
        return Run(name, case, profile, variant or None, bed, steps, interval, ms, self.job_minutes(minutes),
                   self.mem_mb(case, profile), " ".join(options))

    def protocol_sets(self, row: dict) -> list[str] | None:
        """The overrides (run.steps, diagnostics.average_from) of the shortest run of a stored
        run's scene that reaches the paper's run lengths (analysis/protocol.py), planned from the
        gamma0 per step that run measured (row: a row of runs.csv) with protocol.margin to spare,
        in whole sampling intervals; None when the stored run reaches them. The same bed and code
        give the same trajectory, so only the window's gamma0 can differ, and by less than the
        margin."""
        profile, case = row["profile"], row["case"]
        if not shortfall(row, profile):
            return None
        start, window, end = needed(case, profile)
        spare = 1.0 + protocol()["margin"]
        _, interval = run_steps(self.all_cases[case], case_profile(profile))
        per_step = float(row["run_gamma0_t"]) / float(row["steps"])  # the measured gamma0, per time step

        def steps_for(t: float) -> int:
            return interval * math.ceil(t * spare / per_step / interval)

        first = steps_for(start)
        return [f"run.steps={max(steps_for(end), first + steps_for(window))}", f"diagnostics.average_from={first}"]

    def ms_per_step(self, profile: str) -> float:
        """The measured cost of a step at a profile on the configured backend (config/costs.yaml)."""
        return self.costs["ms_per_step"][self.backend][profile]

    def job_minutes(self, minutes: float) -> int:
        """Minutes a job asks for; at most config job_minutes (longer runs go on in resubmitted jobs,
        from their checkpoints)."""
        minutes = int(minutes) + 1
        return min(minutes, self.config["job_minutes"]) if self.config.get("job_minutes") else minutes

    @functools.lru_cache(maxsize=None)
    def mem_mb(self, case: str, profile: str) -> int:
        """The scene's own memory estimate (what `python -m solver check` prints) plus the Python,
        numba and dataset overhead of a run (1 GiB), in MB."""
        scene = validate_structure(case_scene(case, profile, "bed.nc", 9.0))
        return int(scene_info(scene).memory_bytes / 2**20) + 1024

    def checkpoint_options(self, interval: int, ms: float) -> str:
        """With config job_minutes: a checkpoint at least four times per job (whole sampling
        intervals), and a time budget of 70% of the job, after which the case stops at its next
        checkpoint with exit code 3 (before Slurm would kill it); Snakemake's retries resubmit it
        and it resumes from that checkpoint."""
        per_job = self.config["job_minutes"] * 60e3 / 4 / (self.costs["margin"] * ms)
        n = max(1, int(per_job // interval)) * interval
        return f"--set checkpoint.interval={n} --time-budget {0.7 * 60 * self.config['job_minutes']:.0f}"

    # --- trade -----------------------------------------------------------------------------------
    def trade_dataset(self, variant: str) -> str:
        """A trade variant's dataset: the profile's own case run when the variant changes nothing."""
        v = self.trade["variants"][variant]
        own = not (v.get("set") or v.get("window_factor") or v.get("lengths_of"))
        return self.dataset(v["profile"], self.trade["case"] if own else f"{self.trade['case']}{VARIANT_SEP}{variant}")

    def trade_inputs(self) -> list[tuple[str, str]]:
        """(variant, dataset) of every row of the trade table: the main case at every variant, then
        config/trade.yaml's `also` cases at theirs (each a profile's own case run)."""
        pairs = [(v, self.trade_dataset(v)) for v in self.trade["variants"]]
        for case, variants in self.trade.get("also", {}).items():
            run = get(case, self.all_cases, "case").get("same_as", case)
            for v in variants:
                spec = get(v, self.trade["variants"], "trade variant")
                if set(spec) != {"profile"}:
                    raise ValueError(f"config/trade.yaml also.{case}: variant {v!r} changes its profile's run; "
                                     "only a profile's own case run can be added for another case")
                pairs.append((v, self.dataset(spec["profile"], run)))
        return pairs

    # --- figures and the book --------------------------------------------------------------------
    def figure_numbers(self) -> list[int]:
        """The figures whose cases the selection holds."""
        return [n for n, f in sorted(catalogue().items()) if all(c in self.cases for c in f.cases)]

    def figure_datasets(self, profile: str, number: int) -> dict[str, str]:
        return {c: self.dataset(profile, self.run_of(c)) for c in catalogue()[number].cases}

    def figure_files(self, profile: str | None = None) -> list[str]:
        """The figures of the selection at a profile (default the configured one)."""
        return [f"{self.results}/{profile or self.profile}/figures/fig{n:02d}.png" for n in self.figure_numbers()]

    def book_inputs(self, which: str) -> list[str]:
        """What the book built for `which` shows: a profile's figures and numbers (its results page),
        or nothing computed for `methods` (the method chapters run their own small scenes). The
        trade table is not among them: the page shows the stored one where none was made."""
        if which == "methods":
            return []
        return self.figure_files(which) + [f"{self.results}/{which}/numbers.csv"]

    def book_results(self, which: str) -> str:
        """DERKSEN_RESULTS of the book's build: the profile's results folder, or none."""
        return "none" if which == "methods" else f"{self.results}/{which}"


def main(argv=None) -> int:
    """python -m workflow.plan protocol RUNS.csv: for each stored run short of the paper's run
    lengths, the command that makes it again long enough (Plan.protocol_sets)."""
    p = argparse.ArgumentParser(prog="python -m workflow.plan")
    sub = p.add_subparsers(dest="command", required=True)
    pr = sub.add_parser("protocol", help="the runs of a stationary folder to make again, and how")
    pr.add_argument("runs", help="runs.csv of a stationary folder (book/measured/steady/runs.csv)")
    args = p.parse_args(argv)
    with open(args.runs, newline="") as fh:
        rows = list(csv.DictReader(fh))
    plans = {}  # one plan per profile: each reads the config files
    for row in rows:
        if row["profile"] not in plans:
            plans[row["profile"]] = Plan({"profile": row["profile"], "threads": 2, "results": "results"})
        plan = plans[row["profile"]]
        sets = plan.protocol_sets(row)
        if sets:
            print(f"{row['case']} at {row['profile']} ({'; '.join(shortfall(row, row['profile']))}): "
                  f"snakemake -c 2 results/{row['profile']}/cases/{row['case']}.nc --config profile={row['profile']} "
                  f"'case_set=[{','.join(sets)}]'")
    return 0


if __name__ == "__main__":
    sys.exit(main())
