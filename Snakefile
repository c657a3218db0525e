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
#
# Which cases a figure reads is said once, by the figure's script (analysis/figures: CASES); the
# profile names are those of config/profiles.yaml.

from snakemake.utils import validate

configfile: "config/workflow.yaml"
validate(config, "config/schema/workflow.schema.yaml")

from analysis.figures import FIGURES
from solver.cases import get, load_cases, load_profiles
from solver.errors import SceneError

PROFILES = load_profiles()
try:
    get(config["profile"], PROFILES, "profile")
except SceneError as exc:
    raise ValueError(f"config 'profile': {exc}") from None
PROFILE = config["profile"]
R = config["results"]  # output root
THREADS = config["threads"]
BACKEND = f"--backend {config['backend']}" if config.get("backend") else ""  # the scenes' run.backend
CASES = load_cases()
if config.get("cases"):
    # a subset: the figures whose cases it holds, and their numbers
    CASES = {n: c for n, c in CASES.items() if n in config["cases"] or c.get("same_as") in config["cases"]}
RUN = {name: c.get("same_as", name) for name, c in CASES.items()}  # figure name -> run that serves it
BEDS = {name: f"seed{c['bed_seed']}_layers{c['extra_layers']}" for name, c in CASES.items()}
SCENES = ["couette", "poiseuille", "taylor_green", "sphere_shear", "sphere_settling", "sphere_wall_shear"]
SOLVER_SRC = sorted(str(p) for p in Path("solver").rglob("*.py"))
ANALYSIS_SRC = sorted(str(p) for p in Path("analysis").glob("*.py")) + sorted(
    str(p) for p in Path("solver/contract").glob("*.py")) + ["config/schema/dataset.contract.yaml"]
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
    shell:
        "python -m solver case {wildcards.case} --profile {wildcards.profile} --bed {input.bed} "
        "-o {output} --no-progress " + BACKEND + " > {log} 2>&1"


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


rule book:
    # the results page shows this profile's figures and numbers: they are its inputs, so the book
    # is built after the cases, never beside them
    input:
        pages=BOOK_PAGES,
        src=SOLVER_SRC,
        figures=FIGURE_FILES,
        numbers=f"{R}/{PROFILE}/numbers.csv",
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
