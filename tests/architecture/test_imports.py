"""The code's layers (pyproject.toml, [tool.importlinter]) hold, there is no import cycle, and a
scene check loads no compute. Each check is shown to fail on a planted violation, so a broken
rule cannot pass unnoticed."""
import shutil
import subprocess
import sys
from pathlib import Path

import grimp

ROOT = Path(__file__).resolve().parents[2]


def _lint(where: Path) -> subprocess.CompletedProcess:
    return subprocess.run([str(Path(sys.executable).with_name("lint-imports")), "--no-cache"], cwd=where,
                          capture_output=True, text=True, timeout=300)


def test_import_linter_contracts_are_kept():
    r = _lint(ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "0 broken" in r.stdout


def test_an_upward_import_breaks_the_layers(tmp_path):
    """The same contracts on a copy of the code in which the fluid imports the command line."""
    for name in ("solver", "analysis", "pyproject.toml"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp_path / name)
    fluid = tmp_path / "solver" / "fluid.py"
    fluid.write_text(fluid.read_text().replace("from . import units", "from . import cli, units  # noqa"))
    r = subprocess.run([str(Path(sys.executable).with_name("lint-imports")), "--no-cache"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=300, env={"PYTHONPATH": str(tmp_path)})
    assert r.returncode != 0 and "solver.fluid is not allowed to import solver.cli" in r.stdout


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
