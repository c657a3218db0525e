# The workflow: scenes -> datasets -> analysis -> figures -> book. Rules stay thin: they call the
# solver's and the analysis' command lines. Expensive rules (bed, case) are kept apart from cheap
# ones (analyse, figure, numbers), so a changed plot never reruns a simulation; a changed solver
# source, case or profile does.
#
#   snakemake -c 2 figures                         every figure at the configured profile (quick)
#   snakemake -c 2 figures --config profile=paper  the paper's settings
#   snakemake -c 2 numbers                         results/<profile>/numbers.csv and costs.csv
#   snakemake -c 2 book                            the book, its results page showing the profile's figures and numbers
#   snakemake -c 2 book_methods                    the book's method chapters only (no case run)
#   snakemake -c 2 stability                       the stability map and the envelope it gives (results/stability/)
#   snakemake -c 2 bench                           this machine's speed: bandwidth, MLUPS, the coupled step (results/bench/)
#
# Which cases a figure reads is said once, by the figure's script (analysis/figures: CASES); the
# profile names are those of config/profiles.yaml.

import functools

import yaml
from snakemake.utils import validate

configfile: "config/workflow.yaml"
validate(config, "config/schema/workflow.schema.yaml")

from analysis.figures import FIGURES
from solver.cases import case_profile, case_scene, get, load_cases, load_profiles, run_steps, scaled_window_steps
from solver.config.schema import default_of, validate_structure, validated_file
from solver.errors import SceneError
from solver.scene import scene_info

PROFILES = load_profiles()
try:
    get(config["profile"], PROFILES, "profile")
except SceneError as exc:
    raise ValueError(f"config 'profile': {exc}") from None
PROFILE = config["profile"]
R = config["results"]  # output root
THREADS = config["threads"]
BACKEND = f"--backend {config['backend']}" if config.get("backend") else ""  # the scenes' run.backend
CASE_SET = " ".join(f"--set {s}" for s in config.get("case_set", []))  # overrides for every case
COSTS = yaml.safe_load(open("config/costs.yaml"))


def case_cost(wildcards):
    """(steps, output interval, ms per step, minutes) of a case run: the measured cost of its
    profile and backend (config/costs.yaml) times its steps, with the margin."""
    return _case_cost(RUN[wildcards.case], wildcards.profile)


@functools.lru_cache(maxsize=None)
def _case_cost(case_name, profile):
    case, prof = CASES[case_name], PROFILES[profile]
    steps, interval = run_steps(case, prof)
    for s in config.get("case_set", []):  # a run length set for every case counts too
        if s.startswith("run.steps="):
            steps = int(s.split("=", 1)[1])
    ms = ms_per_step(profile)
    minutes = COSTS["margin"] * steps * ms / 6e4 + COSTS["startup_minutes"]
    return steps, interval, ms, minutes


def ms_per_step(profile):
    """The measured cost of a step at a profile on the configured backend (config/costs.yaml)."""
    return COSTS["ms_per_step"][config.get("backend") or default_of("run.backend")][profile]


def job_minutes(minutes):
    """Minutes a job asks for; at most config job_minutes (longer runs go on in resubmitted jobs,
    from their checkpoints)."""
    minutes = int(minutes) + 1
    return min(minutes, config["job_minutes"]) if config.get("job_minutes") else minutes


def case_runtime(wildcards):
    return job_minutes(case_cost(wildcards)[3])


def case_mem_mb(wildcards):
    """The scene's own memory estimate (what `python -m solver check` prints) plus the Python,
    numba and dataset overhead of a run (1 GiB), in MB."""
    return _case_mem_mb(wildcards.case, wildcards.profile)


@functools.lru_cache(maxsize=None)
def _case_mem_mb(case_name, profile):
    scene = validate_structure(case_scene(case_name, profile, "bed.nc", 9.0))
    return int(scene_info(scene).memory_bytes / 2**20) + 1024


def case_checkpoints(wildcards):
    """With config job_minutes: a checkpoint at least four times per job (whole sampling
    intervals), and a time budget of 70% of the job, after which the case stops at its next
    checkpoint with exit code 3 (before Slurm would kill it); Snakemake's retries resubmit it
    and it resumes from that checkpoint."""
    if not config.get("job_minutes"):
        return ""
    steps, interval, ms, _ = case_cost(wildcards)
    return checkpoint_options(interval, ms)


def checkpoint_options(interval, ms):
    """--set checkpoint.interval and --time-budget for a run sampled every `interval` steps of
    `ms` milliseconds each (case_checkpoints)."""
    per_job = config["job_minutes"] * 60e3 / 4 / (COSTS["margin"] * ms)
    n = max(1, int(per_job // interval)) * interval
    return f"--set checkpoint.interval={n} --time-budget {0.7 * 60 * config['job_minutes']:.0f}"


localrules: figures, all, validation, analyse, figure, numbers, steady, trade, book, book_methods
CASES = load_cases()
if config.get("cases"):
    # a subset: the figures whose cases it holds, and their numbers; a name that is no case is
    # refused here, before any job (it would fail late, inside a rule)
    unknown = sorted(set(config["cases"]) - set(CASES))
    if unknown:
        raise SceneError(f"config cases: unknown case(s) {', '.join(map(str, unknown))}; "
                         f"allowed: {', '.join(CASES)}")
    CASES = {n: c for n, c in CASES.items() if n in config["cases"] or c.get("same_as") in config["cases"]}
RUN = {name: c.get("same_as", name) for name, c in CASES.items()}  # figure name -> run that serves it
BEDS = {name: f"seed{c['bed_seed']}_layers{c['extra_layers']}" for name, c in CASES.items()}
SCENES = ["couette", "poiseuille", "taylor_green", "sphere_shear", "sphere_settling", "sphere_wall_shear"]
SOLVER_SRC = sorted(str(p) for p in Path("solver").rglob("*.py"))
ANALYSIS_SRC = sorted(str(p) for p in Path("analysis").glob("*.py")) + sorted(
    str(p) for p in Path("solver/contract").glob("*.py")) + ["config/schema/dataset.contract.yaml",
    "config/analysis.yaml", "config/schema/analysis.schema.yaml"]
SCHEMAS = sorted(str(p) for p in Path("config/schema").glob("*.yaml"))
CASE_CONFIG = ["config/cases.yaml", "config/profiles.yaml", "config/calibration.yaml", *SCHEMAS]
wildcard_constraints:
    profile="|".join(PROFILES),
    nn=r"\d\d",


def case_bed(wildcards):
    return f"{R}/{wildcards.profile}/beds/{BEDS[wildcards.case]}.nc"


def figure_datasets(wildcards):
    mod = FIGURES[int(wildcards.nn)]
    return {c: f"{R}/{wildcards.profile}/cases/{RUN[c]}.nc" for c in mod.CASES}


def figure_script(wildcards):
    return str(Path(FIGURES[int(wildcards.nn)].__file__).relative_to(Path.cwd()))


def figure_config(wildcards):
    """Config files a figure script reads itself (Fig. 1 draws the paper profile's box)."""
    return getattr(FIGURES[int(wildcards.nn)], "CONFIG", [])


def bed_box(wildcards):
    """The profile's bed box, in radii: the bed is poured for the box the cases run in."""
    p = PROFILES[wildcards.profile]
    return f"--set L_over_a={p['L_over_a']} --set W_over_a={p['W_over_a']}"


def figure_args(wildcards, input):
    return " ".join(f"{c}={p}" for c, p in input.items() if c in FIGURES[int(wildcards.nn)].CASES)


TRADE = validated_file(Path("config/trade.yaml"), "trade.schema.yaml")


def trade_dataset(variant: str) -> str:
    """A trade variant's dataset: the profile's own case run when the variant changes nothing."""
    v = TRADE["variants"][variant]
    if not v.get("set") and not v.get("window_factor") and not v.get("lengths_of"):
        return f"{R}/{v['profile']}/cases/{TRADE['case']}.nc"
    return f"{R}/trade/{variant}.nc"


def trade_inputs() -> list:
    """(variant, dataset) of every row of the trade table: the main case at every variant, then
    config/trade.yaml's `also` cases at theirs (each a profile's own case run)."""
    pairs = [(v, trade_dataset(v)) for v in TRADE["variants"]]
    cases = load_cases()
    for case, variants in TRADE.get("also", {}).items():
        run = get(case, cases, "case").get("same_as", case)
        for v in variants:
            spec = get(v, TRADE["variants"], "trade variant")
            if set(spec) != {"profile"}:
                raise ValueError(f"config/trade.yaml also.{case}: variant {v!r} changes its profile's run; "
                                 "only a profile's own case run can be added for another case")
            pairs.append((v, f"{R}/{spec['profile']}/cases/{run}.nc"))
    return pairs


def trade_profile(variant: str) -> dict:
    v = TRADE["variants"][variant]
    return case_profile(v["profile"], v.get("lengths_of"))


def trade_overrides(wildcards) -> str:
    """The variant's scene overrides and run lengths, then the workflow's own options as the case
    rule gives them (backend, overrides for every case, checkpoints and time budget)."""
    v = TRADE["variants"][wildcards.variant]
    sets = list(v.get("set", [])) + config.get("case_set", [])
    case, prof = load_cases()[TRADE["case"]], trade_profile(wildcards.variant)
    steps, interval = run_steps(case, prof)
    if v.get("window_factor"):
        steps = scaled_window_steps(case, prof, v["window_factor"])
        sets.append(f"run.steps={steps}")
    args = [f"--lengths-of {v['lengths_of']}"] if v.get("lengths_of") else []
    args += [f"--set {s}" for s in sets] + ([BACKEND] if BACKEND else [])
    if config.get("job_minutes"):
        args.append(checkpoint_options(interval, ms_per_step(v["profile"])))
    return " ".join(args)


def trade_runtime(wildcards):
    """Minutes a trade variant's job asks for, as case_runtime."""
    v = TRADE["variants"][wildcards.variant]
    steps = scaled_window_steps(load_cases()[TRADE["case"]], trade_profile(wildcards.variant), v.get("window_factor", 1.0))
    return job_minutes(COSTS["margin"] * steps * ms_per_step(v["profile"]) / 6e4 + COSTS["startup_minutes"])


FIGURE_FILES = [f"{R}/{PROFILE}/figures/fig{n:02d}.png" for n, m in sorted(FIGURES.items())
                if all(c in CASES for c in m.CASES)]
NUMBER_CASES = sorted({RUN[c] for c in CASES})


rule figures:
    input:
        FIGURE_FILES,


BOOK = f"{R}/book/{PROFILE}/html/index.html"
BOOK_METHODS = f"{R}/book/methods/html/index.html"
BOOK_PAGES = sorted(str(p) for p in Path("book").glob("*.md")) + ["book/_toc.yml", "book/_config.yml"]


rule all:
    input:
        FIGURE_FILES,
        f"{R}/{PROFILE}/numbers.csv",
        f"{R}/trade/trade.csv",
        BOOK,


rule validation:
    input:
        expand(R + "/validation/{scene}.nc", scene=SCENES),


rule scene:
    input:
        scene="config/scenes/{scene}.yaml",
        schema="config/schema/scene.schema.yaml",
        src=SOLVER_SRC,
    output:
        R + "/validation/{scene}.nc",
    log:
        R + "/logs/scene_{scene}.log",
    threads: THREADS
    shell:
        "python -m solver run {input.scene} -o {output} --no-progress " + BACKEND + " > {log} 2>&1"


rule bed:
    input:
        "config/bed.yaml",
        "config/profiles.yaml",
        SCHEMAS,
        src=SOLVER_SRC,
    output:
        R + "/{profile}/beds/seed{seed}_layers{layers}.nc",
    params:
        box=bed_box,
    log:
        R + "/{profile}/logs/bed_seed{seed}_layers{layers}.log",
    resources:
        runtime=10,
        mem_mb=1024,
    shell:
        "python -m solver bed -o {output} --seed {wildcards.seed} --layers {wildcards.layers} {params.box} "
        "--no-progress > {log} 2>&1"


rule case:
    input:
        CASE_CONFIG,
        bed=case_bed,
        src=SOLVER_SRC,
    output:
        R + "/{profile}/cases/{case}.nc",
    log:
        R + "/{profile}/logs/case_{case}.log",
    threads: THREADS
    resources:
        runtime=case_runtime,
        mem_mb=case_mem_mb,
        cpus_per_task=THREADS,
        # one unit per case: a cluster gives each job a GPU; on one GPU machine
        # `--resources gpu=N` runs N cases on it at once (a case leaves it idle most of each step)
        gpu=1 if config.get("backend") == "cuda" else 0,
    params:
        checkpoints=case_checkpoints,
    shell:
        # a resubmitted job finds OUTPUT.ckpt and resumes from it (solver/run/checkpoint.py)
        "python -m solver case {wildcards.case} --profile {wildcards.profile} --bed {input.bed} "
        "-o {output} --no-progress " + BACKEND + " " + CASE_SET + " {params.checkpoints} >> {log} 2>&1"


rule analyse:
    input:
        dataset=R + "/{profile}/cases/{case}.nc",
        src=ANALYSIS_SRC,
    output:
        R + "/{profile}/analysis/{case}.json",
    log:
        R + "/{profile}/logs/analyse_{case}.log",
    shell:
        "python -m analysis case {input.dataset} -o {output} > {log} 2>&1"


rule figure:
    input:
        unpack(figure_datasets),
        script=figure_script,
        config=figure_config,
        common=["analysis/figures/common.py", *ANALYSIS_SRC],
    output:
        png=R + "/{profile}/figures/fig{nn}.png",
        pdf=R + "/{profile}/figures/fig{nn}.pdf",
        meta=R + "/{profile}/figures/fig{nn}.json",
    params:
        datasets=figure_args,
    log:
        R + "/{profile}/logs/figure_{nn}.log",
    shell:
        "python -m analysis.figures {wildcards.nn} -o " + R + "/{wildcards.profile}/figures/fig{wildcards.nn} "
        "{params.datasets} > {log} 2>&1"


rule numbers:
    input:
        per_case=expand(R + "/{profile}/analysis/{case}.json", profile=PROFILE, case=NUMBER_CASES),
        paper="config/paper_numbers.yaml",
        src=ANALYSIS_SRC,
    output:
        numbers=f"{R}/{PROFILE}/numbers.csv",
        costs=f"{R}/{PROFILE}/costs.csv",
    log:
        f"{R}/{PROFILE}/logs/numbers.log",
    shell:
        "python -m analysis numbers {input.per_case} -o {output.numbers} --costs {output.costs} > {log} 2>&1"


rule steady:
    # the compact results of a rung's runs (analysis/steady.py): numbers, runs with their
    # stationarity, time series, profiles and case B's bed in motion; book/measured/steady/ holds
    # those of the stationary rung:  snakemake -c 2 steady --config profile=steady cases=[B,B2]
    input:
        datasets=expand(R + "/{profile}/cases/{case}.nc", profile=PROFILE, case=NUMBER_CASES),
        src=ANALYSIS_SRC + ["analysis/figures/motion.py"],
    output:
        runs=f"{R}/{PROFILE}/steady/runs.csv",
        numbers=f"{R}/{PROFILE}/steady/numbers.csv",
    params:
        args=" ".join(f"{c}={R}/{PROFILE}/cases/{c}.nc" for c in NUMBER_CASES),
        out=f"{R}/{PROFILE}/steady",
    log:
        f"{R}/{PROFILE}/logs/steady.log",
    shell:
        "python -m analysis steady {params.args} -o {params.out} --animation > {log} 2>&1"


rule trade_case:
    # a trade variant that changes its profile's case run (config/trade.yaml)
    input:
        CASE_CONFIG,
        "config/trade.yaml",
        bed=lambda w: f"{R}/{TRADE['variants'][w.variant]['profile']}/beds/{BEDS[TRADE['case']]}.nc",
        src=SOLVER_SRC,
    output:
        R + "/trade/{variant}.nc",
    log:
        R + "/logs/trade_{variant}.log",
    threads: THREADS
    resources:
        runtime=trade_runtime,
        mem_mb=lambda w: _case_mem_mb(TRADE["case"], TRADE["variants"][w.variant]["profile"]),
        cpus_per_task=THREADS,
        gpu=1 if config.get("backend") == "cuda" else 0,
    params:
        case=TRADE["case"],
        profile=lambda w: TRADE["variants"][w.variant]["profile"],
        options=trade_overrides,
    shell:
        "python -m solver case {params.case} --profile {params.profile} --bed {input.bed} -o {output} "
        "--no-progress {params.options} >> {log} 2>&1"


rule trade:
    # speed against accuracy on the paper's observables: one table and one plot (book results page)
    input:
        datasets=[path for _, path in trade_inputs()],
        trade="config/trade.yaml",
        src=ANALYSIS_SRC,
    output:
        table=f"{R}/trade/trade.csv",
        figure=f"{R}/trade/trade.png",
        series=f"{R}/trade/kstar_series.csv",
    params:
        args=" ".join(f"{v}={path}" for v, path in trade_inputs()),
    log:
        f"{R}/logs/trade.log",
    shell:
        "python -m analysis trade {params.args} -o {output.table} --figure {output.figure} --series {output.series} > {log} 2>&1"


rule stability:
    # the stability map (about ten minutes on 2 cores) and the envelope derived from it; compare
    # with the stored ones (book/measured/stability.csv, config/envelope.yaml) before replacing them
    input:
        "config/stability.yaml",
        src=SOLVER_SRC,
    output:
        rows=f"{R}/stability/stability.csv",
        envelope=f"{R}/stability/envelope.yaml",
    log:
        f"{R}/logs/stability.log",
    threads: THREADS
    shell:
        "python -m solver stability --no-progress -o {output.rows} --envelope {output.envelope} > {log} 2>&1"


rule bench:
    # bandwidth, fluid MLUPS and the coupled step of case B at the quick and paper rungs, operator
    # by operator and kernel by kernel, beside the point-by-point forcing (about a minute once
    # compiled); compare with the stored one (book/measured/bench.json) before replacing it
    input:
        src=SOLVER_SRC,
    output:
        f"{R}/bench/bench.json",
    log:
        f"{R}/logs/bench.log",
    threads: THREADS
    shell:
        "python -m solver bench --json > {output} 2> {log}"


rule book:
    # the results page shows this profile's figures and numbers: they are its inputs, so the book
    # is built after the cases, never beside them
    input:
        pages=BOOK_PAGES,
        src=SOLVER_SRC,
        figures=FIGURE_FILES,
        numbers=f"{R}/{PROFILE}/numbers.csv",
        trade=f"{R}/trade/trade.csv",
    output:
        BOOK,
    params:
        out=f"{R}/book/{PROFILE}",
        results=f"{R}/{PROFILE}",
    log:
        f"{R}/logs/book_{PROFILE}.log",
    threads: THREADS
    shell:
        "DERKSEN_RESULTS={params.results} jupyter-book build book -W -n --keep-going --path-output {params.out} "
        "> {log} 2>&1 && test -f {params.out}/_build/html/index.html "
        "&& rm -rf {params.out}/html && mv {params.out}/_build/html {params.out}/html"


rule book_methods:
    # the method chapters run their own small scenes; the results page says no results are shown
    input:
        pages=BOOK_PAGES,
        src=SOLVER_SRC,
    output:
        BOOK_METHODS,
    params:
        out=f"{R}/book/methods",
    log:
        f"{R}/logs/book_methods.log",
    threads: THREADS
    shell:
        "DERKSEN_RESULTS=none jupyter-book build book -W -n --keep-going --path-output {params.out} "
        "> {log} 2>&1 && test -f {params.out}/_build/html/index.html "
        "&& rm -rf {params.out}/html && mv {params.out}/_build/html {params.out}/html"
