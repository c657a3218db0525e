"""One script per figure of the paper (figNN_<what>.py): each names the cases it reads (CASES),
carries the paper's caption verbatim (PAPER_CAPTION) and our note apart (NOTE: what we draw
differently, values the paper does not state), and writes PNG + PDF + metadata with `make(paths, prefix)`.
Figure scripts read datasets and call analysis functions; no physics in them."""
from __future__ import annotations

import importlib
import pkgutil

FIGURES = {}
for _m in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
    if _m.name.startswith("fig"):
        _mod = importlib.import_module(f"{__name__}.{_m.name}")
        FIGURES[_mod.NUMBER] = _mod
