# The workflow: scenes -> datasets -> analysis -> figures -> book. Rules stay thin: they call the
# solver's and the analysis' command lines. Expensive rules (bed, case) are kept apart from cheap
# ones (analyse, figure, numbers), so a changed plot never reruns a simulation; a changed solver
# source, case or profile does.
#
#   snakemake -c 2 figures                         every figure at the configured profile (quick)
#   snakemake -c 2 figures --config profile=paper  the paper's settings
#   snakemake -c 2 numbers                         results/<profile>/numbers.csv and costs.csv
#   snakemake -c 2 book                            the book (method chapters + validation)

import yaml
from snakemake.utils import validate

configfile: "config/workflow.yaml"
validate(config, "config/schema/workflow.schema.yaml")

from analysis.figures import FIGURES
from solver.cases import load_cases

PROFILE = config["profile"]
R = config.get("results", "results")  # output root
THREADS = config["threads"]
CASES = load_cases()
if config.get("cases"):
    # a subset: the figures whose cases it holds, and their numbers
    CASES = {n: c for n, c in CASES.items() if n in config["cases"] or c.get("same_as") in config["cases"]}
RUN = {name: c.get("same_as", name) for name, c in CASES.items()}  # figure name -> run that serves it
BEDS = {name: f"seed{c['bed_seed']}_layers{c['extra_layers']}" for name, c in CASES.items()}
SCENES = ["couette", "poiseuille", "taylor_green", "sphere_shear", "sphere_settling", "sphere_wall_shear"]
SOLVER_SRC = sorted(str(p) for p in Path("solver").rglob("*.py"))
CASE_CONFIG = ["config/cases.yaml", "config/profiles.yaml", "config/schema/scene.schema.yaml"]
wildcard_constraints:
    profile="smoke|quick|paper",
    nn=r"\d\d",


def case_bed(wildcards):
    return f"{R}/{wildcards.profile}/beds/{BEDS[wildcards.case]}.nc"


def figure_datasets(wildcards):
    mod = FIGURES[int(wildcards.nn)]
    return {c: f"{R}/{wildcards.profile}/cases/{RUN[c]}.nc" for c in mod.CASES}


def figure_script(wildcards):
    return str(Path(FIGURES[int(wildcards.nn)].__file__).relative_to(Path.cwd()))


def figure_args(wildcards, input):
    return " ".join(f"{c}={p}" for c, p in input.items() if c in FIGURES[int(wildcards.nn)].CASES)


FIGURE_FILES = [f"{R}/{PROFILE}/figures/fig{n:02d}.png" for n, m in sorted(FIGURES.items())
                if all(c in CASES for c in m.CASES)]
NUMBER_CASES = sorted({RUN[c] for c in CASES})


rule figures:
    input:
        FIGURE_FILES,


rule all:
    input:
        FIGURE_FILES,
        f"{R}/{PROFILE}/numbers.csv",
        "results/book/html/index.html",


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
        "python -m solver run {input.scene} -o {output} --no-progress > {log} 2>&1"


rule bed:
    input:
        "config/bed.yaml",
        "config/schema/bed.schema.yaml",
        src=SOLVER_SRC,
    output:
        R + "/{profile}/beds/seed{seed}_layers{layers}.nc",
    log:
        R + "/{profile}/logs/bed_seed{seed}_layers{layers}.log",
    shell:
        "python -m solver bed -o {output} --seed {wildcards.seed} --layers {wildcards.layers} "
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
        "-o {output} --no-progress > {log} 2>&1"


rule analyse:
    input:
        R + "/{profile}/cases/{case}.nc",
    output:
        R + "/{profile}/analysis/{case}.json",
    log:
        R + "/{profile}/logs/analyse_{case}.log",
    shell:
        "python -m analysis case {input} -o {output} > {log} 2>&1"


rule figure:
    input:
        unpack(figure_datasets),
        script=figure_script,
        common=["analysis/figures/common.py", "analysis/bedrun.py", "analysis/style.py"],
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
        expand(R + "/{profile}/analysis/{case}.json", profile=PROFILE, case=NUMBER_CASES),
    output:
        numbers=f"{R}/{PROFILE}/numbers.csv",
        costs=f"{R}/{PROFILE}/costs.csv",
    log:
        f"{R}/{PROFILE}/logs/numbers.log",
    shell:
        "python -m analysis numbers {input} -o {output.numbers} --costs {output.costs} > {log} 2>&1"


rule book:
    # the method chapters run their own small scenes; the results chapter shows whatever
    # results/<profile>/figures and numbers.csv exist (it does not trigger the simulations)
    input:
        pages=sorted(str(p) for p in Path("book").glob("*.md")),
        toc="book/_toc.yml",
        conf="book/_config.yml",
        src=SOLVER_SRC,
    output:
        "results/book/html/index.html",
    log:
        "results/logs/book.log",
    threads: THREADS
    shell:
        "jupyter-book build book -W -n --keep-going --path-output results/book > {log} 2>&1 "
        "&& test -f results/book/_build/html/index.html "
        "&& rm -rf results/book/html && mv results/book/_build/html results/book/html"
