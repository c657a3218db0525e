"""Files written atomically (a reader, or a killed run, never sees a half-written one) and the
provenance every dataset carries. This is the project's one atomic writer."""
from __future__ import annotations

import contextlib
import csv
import functools
import fcntl
import json
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

from .. import __version__
from ..config_root import REPO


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


@functools.lru_cache(maxsize=1)
def _provenance() -> tuple:
    return __version__, git_revision(), machine()


def provenance() -> dict:
    """The solver's version, the git revision and the machine, as the process first saw them: a
    run asks before its first step (solver/run/loop.py), so that a commit made while it runs does
    not stamp its dataset (case B2 at steady recorded the revision of its last hour's commit)."""
    version, rev, where = _provenance()
    return {"solver_version": version, "git_revision": rev, "machine": where}


def machine() -> str:
    """The machine a run was made on, in words: processor model, cores, host OS."""
    import platform

    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, {platform.system()}"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write(path, write, fsync: bool = False) -> Path:
    """write(tmp) to a temporary file in the target directory, then os.replace it onto path; the
    temporary is removed on failure. With fsync the data reach the disk before the rename (a
    checkpoint must survive a crash of the machine, not only of the process)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; an output is the user's as any file
        if fsync:
            with open(tmp, "rb") as fh:
                os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


@contextlib.contextmanager
def output_lock(path):
    """Hold an exclusive lock on path's `.lock` file beside it for as long as a run writes path: a
    second run to the same output is refused (BlockingIOError) instead of racing it. The kernel
    drops the lock when the process ends, however it ends, so a killed run leaves none held."""
    lock = Path(path).with_name(Path(path).name + ".lock")
    fh = open(lock, "a")
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        fh.close()
        raise
    try:
        yield lock
    finally:
        with contextlib.suppress(OSError):
            lock.unlink()
        fh.close()


def stale_temporaries(path) -> list[Path]:
    """Temporaries of `atomic_write` onto path that a killed writer left behind."""
    path = Path(path)
    return sorted(path.parent.glob(f".{path.name}.*.tmp"))


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    """Write compressed netCDF4 atomically."""
    enc = {name: {"zlib": True, "complevel": 4} for name in ds.data_vars
           if np.issubdtype(ds[name].dtype, np.number)}
    return atomic_write(path, lambda tmp: ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=enc))


def write_csv(rows: list[dict], path: str | os.PathLike) -> Path:
    """Write rows (dicts with the same keys) as CSV atomically."""
    def write(tmp):
        with open(tmp, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)

    return atomic_write(path, write)


def write_text(text: str, path: str | os.PathLike) -> Path:
    return atomic_write(path, lambda tmp: Path(tmp).write_text(text))


def write_json(data, path: str | os.PathLike) -> Path:
    return write_text(json.dumps(data, indent=1), path)


def write_arrays(arrays: dict, path: str | os.PathLike) -> Path:
    """Numeric arrays in one .npz file (numpy's zip of .npy, read back with allow_pickle=False:
    nothing in it can execute), synced to disk before it replaces the old file (checkpoints)."""
    def write(tmp):
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)

    return atomic_write(path, write, fsync=True)
