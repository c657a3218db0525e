"""Where the project's configuration lives, found in one place for every layer (config, the dataset
contract, analysis): config/ at the repository root in a checkout; the copy shipped inside the
package (solver/shipped_config, pyproject.toml's package-dir) in an installed wheel; or the folder
named by DERKSEN_CONFIG, for a user who keeps an edited copy elsewhere."""
from __future__ import annotations

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHIPPED = Path(__file__).resolve().parent / "shipped_config"
ENV = "DERKSEN_CONFIG"
# a folder is a configuration only if it holds these (what every run reads)
_MARKS = ("cases.yaml", "profiles.yaml", "schema/scene.schema.yaml", "schema/dataset.contract.yaml")


def _complete(folder: Path) -> list[str]:
    return [m for m in _MARKS if not (folder / m).is_file()]


def locate(env: dict | None = None, repo: Path = REPO, shipped: Path = SHIPPED) -> Path:
    """The configuration folder: $DERKSEN_CONFIG if set (refused unless complete), else the
    checkout's config/, else the shipped copy; a clear error when none is there."""
    env = os.environ if env is None else env
    named = env.get(ENV)
    if named:
        folder = Path(named).expanduser().resolve()
        missing = _complete(folder)
        if missing:
            raise FileNotFoundError(f"{ENV}={named!r} is not a configuration folder: it lacks "
                                    f"{', '.join(missing)} (allowed: a copy of the repository's config/)")
        return folder
    for folder in (repo / "config", shipped):
        if not _complete(folder):
            return folder
    raise FileNotFoundError(f"no configuration found: neither {repo / 'config'} (a checkout) nor {shipped} "
                            f"(an installed wheel) holds {', '.join(_MARKS)}; set {ENV} to a copy of config/")


CONFIG_DIR = locate()
