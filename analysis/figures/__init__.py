"""One script per figure of the paper (figNN_<what>.py): each names the cases it reads (CASES, and
SWEEPS: sweeps of config/cases.yaml, whose members it reads too),
carries the paper's caption verbatim (PAPER_CAPTION) and our note apart (NOTE: what we draw
differently, values the paper does not state), and writes PNG + PDF + metadata with `make(paths, prefix)`.
Figure scripts read datasets and call analysis functions; no physics in them.

`catalogue()` says which figures exist and what each reads by reading the scripts' literal
NUMBER, CASES, SWEEPS and CONFIG, without importing them (a workflow plans its DAG without matplotlib);
`FIGURES` (number -> module) imports them, on first use."""
from __future__ import annotations

import ast
import functools
import importlib
import pkgutil
from dataclasses import dataclass
from pathlib import Path

from solver.config.catalogue import load_sweeps
from solver.config.paths import CASES, REPO


@dataclass(frozen=True)
class Figure:
    number: int
    module: str             # analysis.figures.figNN_...
    script: str             # its path, relative to the repository root
    cases: tuple[str, ...]  # the cases it reads: its CASES, then its sweeps' members
    config: tuple[str, ...]  # config files it reads itself (config/cases.yaml where it draws a sweep)
    sweeps: tuple[str, ...] = ()  # the sweeps of config/cases.yaml it draws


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
    """Every figure script's number, cases and config files, read from its source (NUMBER, CASES
    and SWEEPS must be literals: a script whose are not is refused here); a sweep's members come
    from config/cases.yaml, where each sweep is declared once."""
    here = Path(__file__).parent
    declared = load_sweeps()
    out = {}
    for m in sorted(pkgutil.iter_modules([str(here)]), key=lambda m: m.name):
        if not m.name.startswith("fig"):
            continue
        path = here / f"{m.name}.py"
        lit = _literals(path)
        if not isinstance(lit.get("NUMBER"), int) or not isinstance(lit.get("CASES"), list):
            raise ValueError(f"{path}: NUMBER and CASES must be literals (an int and a list of case names)")
        sweeps = lit.get("SWEEPS", [])
        unknown = [w for w in sweeps if w not in declared] if isinstance(sweeps, list) else sweeps
        if unknown:
            raise ValueError(f"{path}: SWEEPS must be a literal list of the sweeps of config/cases.yaml; "
                             f"not one: {unknown!r}; allowed: {', '.join(declared)}")
        cases = list(dict.fromkeys([*lit["CASES"], *(c for w in sweeps for c in declared[w].cases)]))
        config = [*lit.get("CONFIG", ())] + ([str(CASES.relative_to(REPO))] if sweeps else [])
        out[lit["NUMBER"]] = Figure(lit["NUMBER"], f"{__name__}.{m.name}", f"analysis/figures/{m.name}.py",
                                    tuple(cases), tuple(config), tuple(sweeps))
    return out


def __getattr__(name):
    if name == "FIGURES":
        return {n: importlib.import_module(f.module) for n, f in catalogue().items()}
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
