"""One script per figure of the paper (figNN_<what>.py): each names the cases it reads (CASES),
carries the paper's caption verbatim (PAPER_CAPTION) and our note apart (NOTE: what we draw
differently, values the paper does not state), and writes PNG + PDF + metadata with `make(paths, prefix)`.
Figure scripts read datasets and call analysis functions; no physics in them.

`catalogue()` says which figures exist and what each reads by reading the scripts' literal
NUMBER, CASES and CONFIG, without importing them (a workflow plans its DAG without matplotlib);
`FIGURES` (number -> module) imports them, on first use."""
from __future__ import annotations

import ast
import functools
import importlib
import pkgutil
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Figure:
    number: int
    module: str             # analysis.figures.figNN_...
    script: str             # its path, relative to the repository root
    cases: tuple[str, ...]  # the cases it reads
    config: tuple[str, ...]  # config files it reads itself


def _literals(path: Path) -> dict:
    """The module-level NAME = literal assignments of a script."""
    out = {}
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
            try:
                out[node.targets[0].id] = ast.literal_eval(node.value)
            except ValueError:
                pass
    return out


@functools.lru_cache(maxsize=None)
def catalogue() -> dict[int, Figure]:
    """Every figure script's number, cases and config files, read from its source (CASES and
    NUMBER must be literals: a script whose are not is refused here)."""
    here = Path(__file__).parent
    out = {}
    for m in sorted(pkgutil.iter_modules([str(here)]), key=lambda m: m.name):
        if not m.name.startswith("fig"):
            continue
        path = here / f"{m.name}.py"
        lit = _literals(path)
        if not isinstance(lit.get("NUMBER"), int) or not isinstance(lit.get("CASES"), list):
            raise ValueError(f"{path}: NUMBER and CASES must be literals (an int and a list of case names)")
        out[lit["NUMBER"]] = Figure(lit["NUMBER"], f"{__name__}.{m.name}", f"analysis/figures/{m.name}.py",
                                    tuple(lit["CASES"]), tuple(lit.get("CONFIG", ())))
    return out


def __getattr__(name):
    if name == "FIGURES":
        return {n: importlib.import_module(f.module) for n, f in catalogue().items()}
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
