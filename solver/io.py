"""Datasets: building xarray datasets with units and long names, and atomic netCDF writes."""
from __future__ import annotations

import csv
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

from . import __version__

REPO = Path(__file__).resolve().parent.parent


def git_revision() -> str:
    try:
        out = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=10)
        rev = out.stdout.strip() if out.returncode == 0 else "unknown"
        dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return rev + ("-dirty" if dirty and rev != "unknown" else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def provenance() -> dict:
    return {"solver_version": __version__, "git_revision": git_revision()}


def variable(dims, data, units: str, long_name: str) -> xr.Variable:
    return xr.Variable(dims, np.asarray(data), attrs={"units": units, "long_name": long_name})


def _atomic_write(path, write) -> Path:
    """write(tmp) to a temporary file in the target directory, then os.replace it onto path, so a
    reader (or a killed run) never sees a half-written file; the temporary is removed on failure."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    """Write compressed netCDF4 atomically."""
    enc = {name: {"zlib": True, "complevel": 4} for name in ds.data_vars
           if np.issubdtype(ds[name].dtype, np.number)}
    return _atomic_write(path, lambda tmp: ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=enc))


def write_csv(rows: list[dict], path: str | os.PathLike) -> Path:
    """Write rows (dicts with the same keys) as CSV atomically."""
    def write(tmp):
        with open(tmp, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)

    return _atomic_write(path, write)
