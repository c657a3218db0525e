"""The code's layers (pyproject.toml, [tool.importlinter]) hold, there is no import cycle, and a
scene check loads no compute. Each check is shown to fail on a planted violation, so a broken
rule cannot pass unnoticed."""
import shutil
import subprocess
import sys
from pathlib import Path

import grimp
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _lint(where: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(Path(sys.executable).with_name("lint-imports")), "--no-cache"], cwd=where,
                          capture_output=True, text=True, timeout=300)


def test_import_linter_contracts_are_kept():
    r = _lint(ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "0 broken" in r.stdout


def _lint_planted(tmp_path, path: str, old: str, new: str) -> subprocess.CompletedProcess:
    """The contracts on a copy of the code in which `path` has `old` replaced by `new`."""
    for name in ("solver", "analysis", "workflow", "pyproject.toml"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp_path / name)
    planted = tmp_path / path
    assert old in planted.read_text()
    planted.write_text(planted.read_text().replace(old, new, 1))
    return subprocess.run([str(Path(sys.executable).with_name("lint-imports")), "--no-cache"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300, env={"PYTHONPATH": str(tmp_path)})


@pytest.mark.parametrize("path, old, new, says", [
    # the fluid imports the command line: an upward import across the solver's layers
    ("solver/fluid.py", "from . import units", "from . import cli, units  # noqa",
     "solver.fluid is not allowed to import solver.cli"),
    # the workflow's plan loads the kernels (planning a DAG would compile numba)
    ("workflow/plan.py", "from solver.errors import SceneError",
     "from solver.errors import SceneError\nimport solver.backends.cpu.fluid  # noqa",
     "workflow is not allowed to import solver.backends.cpu"),
    # the GPU's loops borrow the CPU's (the backends share only solver/backends/kernels)
    ("solver/backends/cuda/reduce.py", "from ..kernels import reduce as R",
     "from ..kernels import reduce as R\nfrom ..cpu import reduce as _cpu  # noqa",
     "solver.backends.cuda is not allowed to import solver.backends.cpu"),
    # a shared kernel body depends on one target's loops
    ("solver/backends/kernels/ibm.py", "from numba import njit", "from numba import njit\nfrom ..cpu import memory  # noqa",
     "solver.backends.kernels is not allowed to import solver.backends.cpu"),
    # a model names a backend instead of asking get_backend for the scene's
    ("solver/ibm.py", "from .backends import get_backend",
     "from .backends import get_backend\nfrom .backends.cpu import ibm as _K  # noqa",
     "solver.ibm is not allowed to import solver.backends.cpu"),
    # the solver asks the workflow
    ("solver/units.py", "from __future__ import annotations", "from __future__ import annotations\nimport workflow.plan  # noqa",
     "solver is not allowed to import workflow"),
])
def test_a_planted_violation_breaks_its_contract(tmp_path, path, old, new, says):
    r = _lint_planted(tmp_path, path, old, new)
    assert r.returncode != 0 and says in r.stdout, r.stdout[-2000:]


def _cycles(graph, modules) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(m):
        index[m] = low[m] = counter[0]
        counter[0] += 1
        stack.append(m)
        on.add(m)
        for n in graph.find_modules_directly_imported_by(m):
            if n not in modules:
                continue
            if n not in index:
                visit(n)
                low[m] = min(low[m], low[n])
            elif n in on:
                low[m] = min(low[m], index[n])
        if low[m] == index[m]:
            comp = []
            while True:
                n = stack.pop()
                on.discard(n)
                comp.append(n)
                if n == m:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for m in sorted(modules):
        if m not in index:
            visit(m)
    return out


def test_no_import_cycles():
    graph = grimp.build_graph("solver", "analysis")
    modules = {m for m in graph.modules if m.split(".")[0] in ("solver", "analysis")}
    assert _cycles(graph, modules) == []
    graph.add_import(importer="solver.fluid", imported="solver.coupling.stepper")  # a planted cycle
    assert any("solver.fluid" in c for c in _cycles(graph, modules))


def test_checking_a_scene_loads_no_compute():
    """`python -m solver check` of a bed-free sphere scene validates everything, calibration
    entry included, without importing numba (the compute stack costs seconds to load)."""
    code = ("import sys\nfrom solver.scene import load_scene, scene_info\n"
            "s = load_scene('sphere_settling')\nscene_info(s)\n"
            "print('numba' in sys.modules, 'solver.backends.cpu' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.stdout.split() == ["False", "False"], r.stderr
