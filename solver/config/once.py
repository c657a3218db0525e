"""A file's reading made once per content of the file: the catalogue and a bed are asked for
several times in one run (a case's refusals, then its scene; a bed's height, then its spheres)."""
from __future__ import annotations

import functools
import hashlib
from pathlib import Path


def per_content(read, path):
    """read(path), made once per content of the file (keyed by its bytes, not its modification
    time, whose granularity lets two quick writes look alike), the same object each time: a
    caller that may change it copies it. A file that cannot be read is passed to read, for its
    own refusal."""
    path = Path(path)
    try:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return read(path)
    return _read_version(read, str(path.resolve()), digest)


@functools.lru_cache(maxsize=32)
def _read_version(read, path: str, digest: str):
    return read(Path(path))
