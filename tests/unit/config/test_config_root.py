"""Where the configuration is found (solver/config_root.py): a checkout's config/, the copy a
wheel ships, or $DERKSEN_CONFIG; and the wheel does ship it (pyproject.toml)."""
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from solver.config_root import ENV, REPO, locate

CONFIG = REPO / "config"


def _copy(dst: Path) -> Path:
    shutil.copytree(CONFIG, dst, ignore=shutil.ignore_patterns("gpu", "slurm"))
    return dst


def test_the_checkout_then_the_shipped_copy_then_a_clear_error(tmp_path):
    assert locate(env={}) == CONFIG
    shipped = _copy(tmp_path / "shipped")
    assert locate(env={}, repo=tmp_path / "no_checkout", shipped=shipped) == shipped
    with pytest.raises(FileNotFoundError, match=f"set {ENV}"):
        locate(env={}, repo=tmp_path / "no_checkout", shipped=tmp_path / "nothing")


def test_a_named_folder_wins_and_an_incomplete_one_is_refused_by_what_it_lacks(tmp_path):
    mine = _copy(tmp_path / "mine")
    assert locate(env={ENV: str(mine)}) == mine.resolve()
    (mine / "profiles.yaml").unlink()
    with pytest.raises(FileNotFoundError, match=f"{ENV}=.*lacks profiles.yaml"):
        locate(env={ENV: str(mine)})


def test_an_installed_wheel_carries_its_configuration_and_runs_without_the_checkout(tmp_path):
    # pyproject.toml shipped no config/: an installed package found no cases, profiles or schemas
    pytest.importorskip("setuptools", minversion="61")
    src = tmp_path / "src"
    src.mkdir()
    shutil.copy(REPO / "pyproject.toml", src)
    for d in ("solver", "analysis", "workflow", "config"):
        shutil.copytree(REPO / d, src / d, ignore=shutil.ignore_patterns("__pycache__"))
    out = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                          "-w", str(tmp_path / "dist"), str(src)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    wheel = next((tmp_path / "dist").glob("*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    wanted = {f"solver/shipped_config/{p.relative_to(CONFIG).as_posix()}"
              for p in CONFIG.rglob("*.yaml") if p.relative_to(CONFIG).parts[0] not in ("gpu", "slurm")}
    assert wanted and wanted <= names, sorted(wanted - names)[:5]
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)  # a pure-Python wheel installs by unpacking
    probe = ("from solver.config.paths import CONFIG_DIR; from solver.config.catalogue import load_cases; "
             "from solver.contract.layout import contract; "
             "print(CONFIG_DIR); print(len(load_cases())); print(len(contract('run')['variables']))")
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(site), "HOME": str(tmp_path)}
    run = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    where, ncases, nvars = run.stdout.split()
    assert Path(where) == site / "solver" / "shipped_config"
    assert int(ncases) > 50 and int(nvars) > 10
