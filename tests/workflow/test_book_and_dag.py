"""The book builds offline with warnings as errors, loads nothing remote; the DAG is sound."""
import re
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT

BIN = Path(sys.executable).parent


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


def test_snakemake_dry_run_lists_the_validation_scenes():
    r = subprocess.run([str(BIN / "snakemake"), "-n", "-c1", "--quiet", "rules"], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    out = r.stdout + r.stderr
    assert "scene" in out and "book" in out
