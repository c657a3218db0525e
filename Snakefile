# The workflow: scenes -> datasets -> book. Rules stay thin: they call the solver's command line
# and jupyter-book. Default target: every validation dataset and the book.
# (Figures of the paper and the case catalogue join this DAG as they land.)

SCENES = ["couette", "poiseuille", "taylor_green"]
SOLVER_SRC = sorted(str(p) for p in Path("solver").rglob("*.py"))


rule all:
    input:
        expand("results/validation/{scene}.nc", scene=SCENES),
        "results/book/html/index.html",


rule validation:
    input:
        expand("results/validation/{scene}.nc", scene=SCENES),


rule scene:
    input:
        scene="config/scenes/{scene}.yaml",
        schema="config/schema/scene.schema.yaml",
        src=SOLVER_SRC,
    output:
        "results/validation/{scene}.nc",
    log:
        "results/logs/scene_{scene}.log",
    threads: 2
    shell:
        "python -m solver run {input.scene} -o {output} --no-progress > {log} 2>&1"


rule book:
    input:
        pages=sorted(str(p) for p in Path("book").glob("*.md")),
        toc="book/_toc.yml",
        conf="book/_config.yml",
        src=SOLVER_SRC,
    output:
        "results/book/html/index.html",
    log:
        "results/logs/book.log",
    threads: 2
    shell:
        "jupyter-book build book -W -n --keep-going --path-output results/book > {log} 2>&1 "
        "&& test -f results/book/_build/html/index.html "
        "&& rm -rf results/book/html && mv results/book/_build/html results/book/html"
