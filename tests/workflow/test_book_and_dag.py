"""The book builds offline with warnings as errors, loads nothing remote; the DAG is sound."""
import csv
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from solver.cases import load_cases
from tests.conftest import ROOT

BIN = Path(sys.executable).parent


# the whole book, its notebooks executed: about 6 minutes on 2 cores (python -m pytest -m slow);
# the default run builds the results page alone (below)
@pytest.mark.slow
def test_book_builds_offline(tmp_path):
    r = subprocess.run([str(BIN / "jupyter-book"), "build", str(ROOT / "book"), "-W", "-n", "--keep-going",
                        "--path-output", str(tmp_path)], capture_output=True, text=True, timeout=1500)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    html = tmp_path / "_build" / "html"
    pages = list(html.glob("*.html"))
    assert (html / "fluid.html").exists()
    remote = re.compile(r"<(?:script|link|img|iframe)[^>]*(?:src|href)=\"(?:https?:)?//", re.I)
    for page in pages:
        assert not remote.search(page.read_text()), f"{page.name} loads a remote resource"
    assert (html / "_static" / "mathjax" / "tex-svg.js").stat().st_size > 1e6
    assert "mathjax/tex-svg.js" in (html / "fluid.html").read_text()
    # the validation plots were made when the book was built
    assert len(re.findall(r"<img", (html / "fluid.html").read_text())) >= 3
    # the tables a cell prints as Markdown are tables, not text: the case catalogue (a row per entry of config/cases.yaml) and
    # the ladder's tables, in a container that scrolls where a table is wider than the page
    coupled = (html / "coupled.html").read_text()
    assert len(re.findall(r"<table", coupled)) >= 4 and "<p>| case |" not in coupled
    assert coupled.count("pst-scrollable-table-container") >= 4
    catalogue = coupled[coupled.index("Every case of the paper"):]
    catalogue = catalogue[:catalogue.index("</table>")]
    assert catalogue.count("<tr") == 1 + len(load_cases())


def test_the_results_page_builds_offline_with_the_stored_numbers(tmp_path):
    """book/results.md alone (about 30 s): warnings are errors, nothing remote; its tables of our
    numbers beside the paper's and its figures from book/measured are on the page."""
    r = subprocess.run([str(BIN / "jupyter-book"), "build", str(ROOT / "book" / "results.md"), "-W", "-n",
                        "--path-output", str(tmp_path)], capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    page = (tmp_path / "_build" / "_page" / "results" / "html" / "results.html").read_text()
    assert not re.search(r"<(?:script|link|img|iframe)[^>]*(?:src|href)=\"(?:https?:)?//", page, re.I)
    assert "The stationary rung" in page and "Our numbers beside the paper" in page
    assert len(re.findall(r"<table", page)) >= 3 and len(re.findall(r"<img", page)) >= 4


def _snakemake(*args, timeout=300):
    # the rules call `python`: the one running the tests, whatever PATH says
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    return subprocess.run([str(BIN / "snakemake"), *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout,
                          env=env)


def test_dry_run_of_figures_lists_every_figure_and_case():
    """`snakemake figures` (the README's main job) plans every figure of the paper, every case
    run once (entries `same_as` another case reuse its run) and one bed per seed and layer count."""
    r = _snakemake("-n", "-c1", "figures")
    assert r.returncode == 0, r.stderr[-2000:]
    out = r.stdout + r.stderr
    figs = set(re.findall(r"results/quick/figures/fig(\d\d)\.png", out))
    assert figs == {f"{n:02d}" for n in range(1, 19)}
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", out, re.M))
    assert counts["figure"] == "18" and counts["case"] == "52" and counts["bed"] == "4"


def test_config_is_validated_with_a_clear_message():
    r = _snakemake("-n", "-c1", "figures", "--config", "profile=fast")
    assert r.returncode != 0 and "profile" in (r.stdout + r.stderr)


def test_smoke_pipeline_end_to_end(tmp_path):
    """A bed, three cases at the smoke profile, the figures that need only them, and their
    numbers: the whole DAG on a subset (about a minute)."""
    r = _snakemake("-c2", "figures", "numbers", "--config", "profile=smoke", "cases=[A,B,C]",
                   f"results={tmp_path}", timeout=1200)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    figs = tmp_path / "smoke" / "figures"
    for n in (1, 2, 3, 4, 5):
        for ext in ("png", "pdf", "json"):
            assert (figs / f"fig{n:02d}.{ext}").stat().st_size > 0
    meta = json.loads((figs / "fig02.json").read_text())
    assert meta["rule"] == "figure" and "A" in meta["inputs"] and meta["paper_caption"] and meta["note"]
    costs = list(csv.DictReader(open(tmp_path / "smoke" / "costs.csv")))
    assert sorted(r["case"] for r in costs) == ["A", "B", "C"] and all(float(r["ms_per_step"]) > 0 for r in costs)
    rows = list(csv.DictReader(open(tmp_path / "smoke" / "numbers.csv")))
    ours = {(r["quantity"], r["case"]): r["ours"] for r in rows}
    assert float(ours[("Re", "B")]) > 0 and float(ours[("theta", "C")]) > 0
