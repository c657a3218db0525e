"""Checkpoint and restart: the complete state of a run in one file, written atomically.

State: the populations and time of the fluid; positions, velocities and the previous velocities
(virtual-mass scheme) of the spheres; everything the recorder has sampled; the wall time so far.
Nothing else carries over a step: the force field is consumed by each stream-collide and cleared
at the marked nodes before the next forcing (solver/ibm.py), and neighbour lists are rebuilt
every step, so a resumed run repeats the uninterrupted one bit for bit. The file names the
scene it belongs to (a hash of the complete scene); a checkpoint of another scene is refused.
"""
from __future__ import annotations

import hashlib
import os
import pickle
from pathlib import Path

from ..contract.files import stale_temporaries, write_pickle
from ..errors import SceneError
from ..scene import dump_scene

VERSION = 1


def scene_hash(scene: dict) -> str:
    s = dict(scene)
    s.pop("checkpoint", None)  # the interval may change between attempts
    return hashlib.sha256(dump_scene(s).encode()).hexdigest()


def save(path, scene, step, rec, wall_time: float) -> None:
    fl, sp = step.fluid, step.spheres
    state = {"version": VERSION, "scene_hash": scene_hash(scene), "time": fl.time, "h": fl.populations(),
             "series": rec.series, "wall_time": wall_time}
    if sp is not None:
        state.update({"x": sp.x, "v": sp.v, "w": sp.w, "v_last": sp._v_last, "w_last": sp._w_last})
    write_pickle(state, path)  # atomic: a kill leaves the old checkpoint or the new one


def load(path, scene, step, rec):
    """Restore a checkpoint into a freshly built step and recorder; returns the wall time
    already spent, or None when there is no checkpoint."""
    if path is None:
        return None
    for stale in stale_temporaries(path):
        stale.unlink()  # a save that was killed half-way; the checkpoint itself is whole
    if not Path(path).exists():
        return None
    with open(path, "rb") as fh:
        state = pickle.load(fh)
    if state.get("version") != VERSION or state.get("scene_hash") != scene_hash(scene):
        raise SceneError(f"checkpoint {path} belongs to another scene or version; remove it to start afresh")
    fl, sp = step.fluid, step.spheres
    fl.load_populations(state["h"])
    fl.time = state["time"]
    if sp is not None:
        sp.x[...] = state["x"]
        sp.v[...] = state["v"]
        sp.w[...] = state["w"]
        sp._v_last[...] = state["v_last"]
        sp._w_last[...] = state["w_last"]
    rec.series = state["series"]
    return state["wall_time"]


def remove(path) -> None:
    if path is not None and Path(path).exists():
        os.unlink(path)
