"""The run loop of a scene: initial condition, steps (solver/coupling/stepper.py), stability guard,
sampling (solver/run/recorder.py), checkpoints (solver/run/checkpoint.py) and the dataset
(solver/run/dataset.py).

The run stops with InstabilityError (step and cause, plus the dataset recorded so far) as soon
as a stability check finds a non-finite or too fast cell. With a checkpoint path, the complete
state (populations, spheres, everything recorded) is written atomically every
checkpoint.interval steps; a run started with the same scene and path resumes from it and
produces the same dataset, bit for bit, as an uninterrupted run. With checkpoint.keep_final the
state at the run's end is written too (and the caller keeps it), so that the same scene with a
larger run.steps extends the finished run: the paper's runs "until (at least) 200/gamma" (Sec.
IV A), some of them to 300/gamma, are then one run and its extension.
"""
from __future__ import annotations

import time

import numpy as np
import xarray as xr
from tqdm.auto import tqdm

from ..coupling.stepper import Stepper
from ..contract.files import provenance
from ..errors import InstabilityError, TimeBudgetExhausted
from ..scene import scene_info
from . import checkpoint as ckpt
from .dataset import finish
from .recorder import Recorder


def _bar_postfix(step, gamma):
    return {"t*gamma": f"{step.time * gamma:.2f}"} if gamma else {}


def _check_spheres(step) -> None:
    """A sphere whose position or velocity is not finite stops the run like an unstable fluid."""
    sp = step.spheres
    if sp is None:
        return
    for name, a in (("position", sp.x), ("velocity", sp.v), ("angular velocity", sp.w)):
        bad = ~np.isfinite(a).all(axis=1)
        if bad.any():
            raise InstabilityError(step.fluid.time, f"non-finite sphere {name} (spheres {np.flatnonzero(bad)[:8].tolist()})")


def run_scene(scene: dict, progress: bool = True, checkpoint_path=None, deadline: float | None = None,
              resume_other_code: bool = False) -> xr.Dataset:
    """Run a validated scene (solver/scene.py) and return its dataset. With checkpoint_path and
    checkpoint.interval > 0, checkpoint and resume (module docstring). With a deadline (a
    time.monotonic() value: a cluster job's limit less a margin) the run stops at the first
    checkpoint after it, writes the checkpoint and raises TimeBudgetExhausted, so that a job ends
    cleanly before it is killed and its resubmission resumes from there. resume_other_code: resume
    a checkpoint that other solver code wrote (refused otherwise: solver/run/checkpoint.py)."""
    info = scene_info(scene)
    step = Stepper(scene)
    fl = step.fluid
    steps = scene["run"]["steps"]
    every = scene["output"]["interval"]
    check = scene["limits"]["check_interval"]
    abort = scene["limits"]["mach_abort"]
    snap = scene["diagnostics"]["snapshot_interval"]
    cp_every = scene["checkpoint"]["interval"] if checkpoint_path else 0
    # the state at the end kept as the checkpoint: a later run with more steps extends this one
    keep_final = scene["checkpoint"]["keep_final"]
    # the code that runs is the code loaded now: its revision (the dataset's provenance) and its
    # hash (the checkpoints') are taken before the first step, so that sources edited or committed
    # during a run stamp neither
    provenance()
    if cp_every:
        ckpt.source_hash()
    gamma = scene["run"]["shear_rate_nominal"]
    rec = Recorder(step, scene)
    wall_before = 0.0
    resumed = ckpt.load(checkpoint_path, scene, step, rec, other_code=resume_other_code) if cp_every else None
    if resumed is None:
        rec.sample()
        if snap:
            rec.snapshot()
    else:
        wall_before = resumed
    t0 = time.perf_counter()
    status = "complete"
    bar = tqdm(total=steps, initial=fl.time, desc=scene["name"], unit="step", disable=not progress, leave=False)
    try:
        while fl.time < steps:
            t = fl.time
            n = min(every - t % every, check - t % check, steps - t)
            if snap:
                n = min(n, snap - t % snap)
            if cp_every:
                n = min(n, cp_every - t % cp_every)
            try:
                step(n, residual=(t + n) % every == 0 or t + n == steps)
            except FloatingPointError as exc:  # the forcing found a sphere it cannot place
                raise InstabilityError(fl.time, str(exc)) from exc
            bar.update(n)
            if progress and gamma:
                bar.set_postfix(_bar_postfix(step, gamma), refresh=False)
            if fl.time % check == 0 or fl.time == steps:
                fl.check_stability(abort)
                _check_spheres(step)
            if fl.time % every == 0 or fl.time == steps:
                rec.sample()
            if snap and fl.time % snap == 0:
                rec.snapshot()
            if cp_every and (fl.time % cp_every == 0 and fl.time < steps or fl.time == steps and keep_final):
                ckpt.save(checkpoint_path, scene, step, rec, wall_before + time.perf_counter() - t0)
                if deadline is not None and fl.time < steps and time.monotonic() > deadline:
                    raise TimeBudgetExhausted(fl.time, checkpoint_path)
    except InstabilityError as exc:
        status = f"unstable at step {exc.step}: {exc.cause}"
        exc.partial = finish(scene, info, step, rec, wall_before + time.perf_counter() - t0, status)
        raise
    finally:
        bar.close()
    return finish(scene, info, step, rec, wall_before + time.perf_counter() - t0, status)
