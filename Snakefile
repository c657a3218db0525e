# The workflow: scenes -> datasets -> analysis -> figures -> book. Rules stay thin: they call the
# solver's and the analysis' command lines; what each job runs, reads and asks a cluster for is
# planned in workflow/plan.py. Expensive rules (bed, case) are kept apart from cheap ones (analyse,
# figure, numbers), so a changed plot never reruns a simulation; a changed kernel, case or profile
# does, and a changed help string or benchmark does not (workflow/plan.py: run_sources).
#
#   snakemake -c 2 figures                         every figure at the configured profile (quick)
#   snakemake -c 2 figures --config profile=paper  the paper's settings
#   snakemake -c 2 numbers                         results/<profile>/numbers.csv and costs.csv
#   snakemake -c 2 book                            the book, its results page showing the profile's figures and numbers
#   snakemake -c 2 book_methods                    the book's method chapters only (no case run)
#   snakemake -c 2 trade                           the speed-against-accuracy table (config/trade.yaml)
#   snakemake -c 2 steady --config profile=steady  the stationary rung's compact results (book/measured/steady)
#   snakemake -c 2 stability                       the stability map and the envelope it gives (results/stability/)
#   snakemake -c 2 bench                           this machine's speed: bandwidth, MLUPS, the coupled step (results/bench/)
#
# Which cases a figure reads is said once, by the figure's script (analysis/figures: CASES); the
# profile names are those of config/profiles.yaml.

from snakemake.utils import validate

configfile: "config/workflow.yaml"
validate(config, "config/schema/workflow.schema.yaml")

from analysis.figures import catalogue
from workflow.plan import VALIDATION_SCENES, Plan

PLAN = Plan(config)
PROFILE, R, THREADS = PLAN.profile, PLAN.results, config["threads"]
BACKEND = f"--backend {config['backend']}" if config.get("backend") else ""  # the scenes' run.backend
GPU = 1 if config.get("backend") == "cuda" else 0  # a cluster gives each case job a GPU
RUN_SOURCES, ANALYSIS_SRC, SCHEMAS = PLAN.run_sources(), PLAN.analysis_sources(), PLAN.schemas()
NUMBER_CASES = PLAN.number_cases
FIGURE_FILES = PLAN.figure_files()
BOOK_PAGES = sorted(str(p) for p in Path("book").glob("*.md")) + ["book/_toc.yml", "book/_config.yml"]

localrules: figures, all, validation, analyse, figure, numbers, steady, trade, book, book_methods, book_build
wildcard_constraints:
    profile="|".join(PLAN.profiles),
    run=r"[A-Za-z0-9_]+(--[A-Za-z0-9_]+)?",
    nn=r"\d\d",
    which="|".join([*PLAN.profiles, "methods"]),


def run_of(wildcards):
    """The plan of the run behind a case rule's output (workflow/plan.py: Run)."""
    return PLAN.run(wildcards.profile, wildcards.run)


rule figures:
    input:
        FIGURE_FILES,


rule all:
    input:
        FIGURE_FILES,
        f"{R}/{PROFILE}/numbers.csv",
        f"{R}/trade/trade.csv",
        f"{R}/book/{PROFILE}/html/index.html",


rule validation:
    input:
        expand(R + "/validation/{scene}.nc", scene=VALIDATION_SCENES),


rule scene:
    input:
        scene="config/scenes/{scene}.yaml",
        src=RUN_SOURCES,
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
        src=RUN_SOURCES,
    output:
        R + "/{profile}/beds/seed{seed}_layers{layers}.nc",
    params:
        box=lambda w: PLAN.bed_options(w.profile),
    log:
        R + "/{profile}/logs/bed_seed{seed}_layers{layers}.log",
    resources:
        runtime=10,
        mem_mb=1024,
    shell:
        "python -m solver bed -o {output} --seed {wildcards.seed} --layers {wildcards.layers} {params.box} "
        "--no-progress > {log} 2>&1"


rule case:
    # a case of config/cases.yaml ({run} = its name) or a trade variant that changes its profile's
    # run ({run} = case--variant, config/trade.yaml); a resubmitted job finds OUTPUT.ckpt and
    # resumes from it (solver/run/checkpoint.py)
    input:
        variant=lambda w: ["config/trade.yaml"] if run_of(w).variant else [],
        bed=lambda w: run_of(w).bed,
        src=RUN_SOURCES,
    output:
        R + "/{profile}/cases/{run}.nc",
    log:
        R + "/{profile}/logs/case_{run}.log",
    threads: THREADS
    resources:
        runtime=lambda w: run_of(w).minutes,
        mem_mb=lambda w: run_of(w).mem_mb,
        cpus_per_task=THREADS,
        # one unit per case: on one GPU machine `--resources gpu=N` runs N cases on it at once
        # (a case leaves it idle most of each step)
        gpu=GPU,
    params:
        command=lambda w, output: run_of(w).command(output[0]),
    shell:
        "{params.command} >> {log} 2>&1"


rule analyse:
    input:
        dataset=R + "/{profile}/cases/{run}.nc",
        src=ANALYSIS_SRC,
    output:
        R + "/{profile}/analysis/{run}.json",
    log:
        R + "/{profile}/logs/analyse_{run}.log",
    shell:
        "python -m analysis case {input.dataset} -o {output} > {log} 2>&1"


rule figure:
    input:
        unpack(lambda w: PLAN.figure_datasets(w.profile, int(w.nn))),
        script=lambda w: catalogue()[int(w.nn)].script,
        config=lambda w: catalogue()[int(w.nn)].config,
        common=["analysis/figures/common.py", *ANALYSIS_SRC],
    output:
        png=R + "/{profile}/figures/fig{nn}.png",
        pdf=R + "/{profile}/figures/fig{nn}.pdf",
        meta=R + "/{profile}/figures/fig{nn}.json",
    params:
        datasets=lambda w: " ".join(f"{c}={p}" for c, p in PLAN.figure_datasets(w.profile, int(w.nn)).items()),
    log:
        R + "/{profile}/logs/figure_{nn}.log",
    shell:
        "python -m analysis.figures {wildcards.nn} -o " + R + "/{wildcards.profile}/figures/fig{wildcards.nn} "
        "{params.datasets} > {log} 2>&1"


rule numbers:
    input:
        per_case=expand(R + "/{profile}/analysis/{run}.json", profile=PROFILE, run=NUMBER_CASES),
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
    # those of the stationary rungs:  snakemake -c 2 steady --config profile=steady 'cases=[B,B2]';
    # with steady_keep=DIR the runs of DIR whose datasets are not among these (other cases, or
    # other profiles' runs) stay as DIR has them
    input:
        datasets=expand(R + "/{profile}/cases/{run}.nc", profile=PROFILE, run=NUMBER_CASES),
        src=ANALYSIS_SRC + ["analysis/figures/motion.py"],
    output:
        runs=f"{R}/{PROFILE}/steady/runs.csv",
        numbers=f"{R}/{PROFILE}/steady/numbers.csv",
        case_numbers=f"{R}/{PROFILE}/steady/case_numbers.json",
    params:
        args=" ".join(f"{c}={PLAN.dataset(PROFILE, c)}" for c in NUMBER_CASES),
        keep=f"--keep {config['steady_keep']}" if config.get("steady_keep") else "",
        out=f"{R}/{PROFILE}/steady",
    log:
        f"{R}/{PROFILE}/logs/steady.log",
    shell:
        "python -m analysis steady {params.args} -o {params.out} {params.keep} --animation > {log} 2>&1"


rule trade:
    # speed against accuracy on the paper's observables: one table and one plot (book results page)
    input:
        datasets=[path for _, path in PLAN.trade_inputs()],
        trade="config/trade.yaml",
        src=ANALYSIS_SRC,
    output:
        table=f"{R}/trade/trade.csv",
        figure=f"{R}/trade/trade.png",
        series=f"{R}/trade/kstar_series.csv",
    params:
        args=" ".join(f"{v}={path}" for v, path in PLAN.trade_inputs()),
    log:
        f"{R}/logs/trade.log",
    shell:
        "python -m analysis trade {params.args} -o {output.table} --figure {output.figure} --series {output.series} > {log} 2>&1"


rule stability:
    # the stability map (about ten minutes on 2 cores) and the envelope derived from it; compare
    # with the stored ones (book/measured/stability.csv, config/envelope.yaml) before replacing them
    input:
        "config/stability.yaml",
        src=RUN_SOURCES + ["solver/stability/map.py", "solver/stability/probes.py", "solver/envelope.py"],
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
        src=RUN_SOURCES + ["solver/bench.py"],
    output:
        f"{R}/bench/bench.json",
    log:
        f"{R}/logs/bench.log",
    threads: THREADS
    shell:
        "python -m solver bench --json > {output} 2> {log}"


rule book:
    # the results page shows this profile's figures and numbers (and the trade table stored in
    # book/measured/ where none was made): they are its inputs, so the book is built after the
    # cases, never beside them
    input:
        f"{R}/book/{PROFILE}/html/index.html",


rule book_methods:
    # the method chapters run their own small scenes; the results page says no results are shown
    input:
        f"{R}/book/methods/html/index.html",


rule book_build:
    input:
        pages=BOOK_PAGES,
        src=RUN_SOURCES,
        shown=lambda w: PLAN.book_inputs(w.which),
    output:
        R + "/book/{which}/html/index.html",
    params:
        out=R + "/book/{which}",
        results=lambda w: PLAN.book_results(w.which),
    log:
        R + "/logs/book_{which}.log",
    threads: THREADS
    shell:
        "DERKSEN_RESULTS={params.results} jupyter-book build book -W -n --keep-going --path-output {params.out} "
        "> {log} 2>&1 && test -f {params.out}/_build/html/index.html "
        "&& rm -rf {params.out}/html && mv {params.out}/_build/html {params.out}/html"
