"""Checkpoint and restart: the complete state of a run in one file, written atomically.

State: the populations and time of the fluid; positions, velocities and the previous velocities
(virtual-mass scheme) of the spheres; everything the recorder has sampled; the wall time so far.
Nothing else carries over a step: the force field is consumed by each stream-collide and cleared
where the previous step spread before the next forcing (solver/ibm.py), and neighbour lists are
rebuilt every step, so a resumed run repeats the uninterrupted one bit for bit.

The file is numpy's .npz (a zip of .npy arrays) read with allow_pickle=False, so a crafted
checkpoint cannot run code; a JSON header inside it names the scene it belongs to (a hash of the
complete scene) and the solver code that wrote it (a hash of solver/'s sources). A checkpoint of
another scene, of other code, or a damaged file is refused by name with the remedy; one of other
code is resumed only when asked (run --resume-other-code). The run's length is not part of the
scene a checkpoint names: `--set run.steps=N` with N at the checkpoint's step ends a run there
(its dataset is that of an N-step run), a larger N extends it.
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
import zipfile
from pathlib import Path

import numpy as np

from ..contract.files import stale_temporaries, write_arrays
from ..errors import SceneError
from ..scene import dump_scene

VERSION = 3  # 3: the scene hash leaves out run.steps (2 held it)
SOLVER_DIR = Path(__file__).resolve().parents[1]
SPHERE_STATE = ("x", "v", "w", "v_last", "w_last")


def scene_hash(scene: dict) -> str:
    """What a checkpoint must match: the complete scene less the checkpoint interval (it may
    change between attempts) and the run's length (the state at step N does not depend on how
    many steps were planned, so a checkpoint ends a run early at its step or extends it)."""
    s = dict(scene)
    s.pop("checkpoint", None)
    s["run"] = {k: v for k, v in s.get("run", {}).items() if k != "steps"}
    return hashlib.sha256(dump_scene(s).encode()).hexdigest()


@functools.lru_cache(maxsize=1)
def source_hash() -> str:
    """sha256 of the solver's Python sources (paths and contents), the code a checkpoint needs."""
    h = hashlib.sha256()
    for p in sorted(SOLVER_DIR.rglob("*.py")):
        h.update(str(p.relative_to(SOLVER_DIR)).encode())
        h.update(p.read_bytes())
    return h.hexdigest()


def save(path, scene, step, rec, wall_time: float) -> None:
    fl, sp = step.fluid, step.spheres
    header = {"version": VERSION, "scene_hash": scene_hash(scene), "source_hash": source_hash(), "time": int(fl.time),
              "wall_time": float(wall_time), "series": list(rec.series)}
    arrays = {"header": np.frombuffer(json.dumps(header).encode(), dtype=np.uint8), "h": fl.populations()}
    for i, (k, values) in enumerate(rec.series.items()):
        arrays[f"series{i}"] = np.stack([np.asarray(v) for v in values])  # one array per recorded name
    if sp is not None:
        arrays.update({"x": sp.x, "v": sp.v, "w": sp.w, "v_last": sp._v_last, "w_last": sp._w_last})
    write_arrays(arrays, path)  # atomic: a kill leaves the old checkpoint or the new one


def _read(path) -> tuple[dict, dict]:
    """Header and arrays of a checkpoint file; a file that is not one is refused by name."""
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
        header = json.loads(arrays.pop("header").tobytes().decode())
        if not isinstance(header, dict):
            raise ValueError("no header")
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, UnicodeDecodeError) as exc:
        raise SceneError(f"checkpoint {path} is damaged or not a checkpoint of this solver ({exc}); remove it "
                         f"to start the run afresh") from None
    return header, arrays


def load(path, scene, step, rec, other_code: bool = False):
    """Restore a checkpoint into a freshly built step and recorder; returns the wall time
    already spent, or None when there is no checkpoint. other_code: resume a checkpoint that
    other solver code wrote (refused otherwise)."""
    if path is None:
        return None
    for stale in stale_temporaries(path):
        stale.unlink()  # a save that was killed half-way; the checkpoint itself is whole
    if not Path(path).exists():
        return None
    header, arrays = _read(path)
    if header.get("version") != VERSION or header.get("scene_hash") != scene_hash(scene):
        raise SceneError(f"checkpoint {path} belongs to another scene or checkpoint version; remove it to start "
                         f"afresh")
    if int(header["time"]) > scene["run"]["steps"]:
        raise SceneError(f"checkpoint {path} is at step {header['time']}, past run.steps = {scene['run']['steps']}: "
                         f"resume with run.steps >= {header['time']} (at {header['time']} the run ends there)")
    if header.get("source_hash") != source_hash() and not other_code:
        raise SceneError(f"checkpoint {path} was written by other solver code (its sources have changed since); "
                         f"remove it to start afresh, or resume it anyway with --resume-other-code")
    fl, sp = step.fluid, step.spheres
    names = header.get("series", [])
    needed = ["h", *(SPHERE_STATE if sp is not None else ())] + [f"series{i}" for i in range(len(names))]
    missing = [k for k in needed if k not in arrays]
    if missing:
        raise SceneError(f"checkpoint {path} lacks {', '.join(missing)}; remove it to start afresh")
    fl.load_populations(arrays["h"])
    fl.time = int(header["time"])
    if sp is not None:
        sp.x[...] = arrays["x"]
        sp.v[...] = arrays["v"]
        sp.w[...] = arrays["w"]
        sp._v_last[...] = arrays["v_last"]
        sp._w_last[...] = arrays["w_last"]
    rec.series = {k: list(arrays[f"series{i}"]) for i, k in enumerate(names)}
    return float(header["wall_time"])


def remove(path) -> None:
    if path is not None and Path(path).exists():
        os.unlink(path)
