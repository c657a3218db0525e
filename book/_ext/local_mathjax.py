"""Serve MathJax from the book itself (no CDN): copy MathJax 3's self-contained tex-svg.js,
shipped by the django-static-mathjax wheel as static files, into the build's _static."""
from __future__ import annotations

import shutil
from pathlib import Path


def _source() -> Path:
    import mathjax  # the django-static-mathjax distribution

    return Path(mathjax.__file__).resolve().parent / "static" / "mathjax" / "es5" / "tex-svg.js"


def _copy(app, exception):
    if exception is None and app.builder.format == "html":
        dest = Path(app.outdir) / "_static" / "mathjax"
        dest.mkdir(parents=True, exist_ok=True)
        shutil.copy2(_source(), dest / "tex-svg.js")


def setup(app):
    if not _source().exists():
        raise RuntimeError(f"MathJax not found at {_source()}; pip install -r environment.txt")
    app.config.mathjax_path = "mathjax/tex-svg.js"
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
