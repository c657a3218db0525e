"""The calibration table (config/calibration.yaml): (kernel, dtype, nu, forcing, a_g) -> a.

Scenes state the hydrodynamic radius a; `a_g_for` inverts the table by interpolation. A
combination that is not in the table is refused with the command that makes the entry
(solver/calibration/measure.py documents the measurement)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..config.paths import CALIBRATION_TABLE
from ..config.settings import Forcing
from ..config.schema import validated_file
from ..yamlio import dump_yaml
from ..contract.files import write_text
from ..errors import SceneError

CAL_TOL = 2e-3  # secant tolerance of `calibrate` on a


def load_table(path: Path = CALIBRATION_TABLE) -> list[dict]:
    if not Path(path).exists():
        return []
    return validated_file(Path(path), "calibration.schema.yaml")["entries"]


def forcing_keys(forcing: Forcing) -> dict:
    """The table keys of the forcing's scaling: none for plain forcing (entries without them are
    plain), the scaling and its fraction otherwise."""
    return {"scaling": forcing.scaling, "fraction": forcing.fraction} if forcing.scaled else {}


def _same_forcing(e: dict, nu: float, dtype: str, f: Forcing) -> bool:
    return (e["kernel"] == f.kernel and e["dtype"] == dtype and math.isclose(e["nu"], nu)
            and e["iterations"] == f.iterations and math.isclose(e["spacing"], f.spacing)
            and e.get("scaling", "none") == f.scaling and math.isclose(e.get("fraction", f.fraction), f.fraction))


def entry_forcing(entry: dict) -> Forcing:
    """The forcing a table entry (or a measurement) was made with."""
    return Forcing.from_section({k: entry[k] for k in ("kernel", "spacing", "iterations", "scaling", "fraction")
                                 if k in entry})


def add_entry(entry: dict, command: str, path: Path = CALIBRATION_TABLE) -> None:
    f = entry_forcing(entry)
    entries = [e for e in load_table(path) if not (_same_forcing(e, entry["nu"], entry["dtype"], f)
                                                   and e["a_g"] == entry["a_g"])]
    entries.append({**{k: entry[k] for k in ("kernel", "dtype", "nu", "a_g", "a", "L", "iterations", "spacing")},
                    **forcing_keys(f), "steps": entry["steps"], "residual_over_U": entry["residual_over_U"],
                    "command": command})
    entries.sort(key=lambda e: (e["kernel"], e["dtype"], e["nu"], e["iterations"], e["spacing"],
                                e.get("scaling", "none"), e.get("fraction", 0.0), e["a_g"]))
    text = ("# Hydrodynamic radius a for input radius a_g (solver/calibration/); made by the\n"
            "# command stored with each entry. Lattice units.\n")
    write_text(text + dump_yaml({"entries": entries}), path)


def calibrate_command(a, nu, dtype: str, forcing: Forcing, box=None) -> str:
    """The `python -m solver calibrate` command line that makes an entry (options at the scene
    schema's defaults left out)."""
    base = Forcing.from_section()
    cmd = f"python -m solver calibrate --a {a} --nu {nu} --kernel {forcing.kernel} --dtype {dtype}"
    if box is not None:
        cmd += f" --box {box}"
    if (forcing.iterations, forcing.spacing) != (base.iterations, base.spacing):
        cmd += f" --iterations {forcing.iterations} --spacing {forcing.spacing}"
    if forcing.scaled:
        cmd += f" --scaling {forcing.scaling} --fraction {forcing.fraction}"
    return cmd


def a_g_for(a, nu, dtype: str, forcing: Forcing, path: Path = CALIBRATION_TABLE) -> float:
    """Input radius that gives hydrodynamic radius a, interpolated linearly in the table between
    entries with the same kernel, dtype, nu, forcing iterations, point spacing and scaling; never
    extrapolated."""
    f = forcing
    rows = sorted((e["a"], e["a_g"]) for e in load_table(path) if _same_forcing(e, nu, dtype, f))
    cmd = calibrate_command(a, nu, dtype, f)
    what = f"nu = {nu}, kernel {f.kernel}, {dtype}, {f.iterations} iterations, spacing {f.spacing}"
    if f.scaled:
        what += f", {f.scaling} scaling (fraction {f.fraction})"
    if not rows:
        raise SceneError(f"no hydrodynamic-radius calibration for {what}; make it with: {cmd}")
    ha = np.array([r[0] for r in rows])
    ag = np.array([r[1] for r in rows])
    # an entry is good to the secant tolerance of `calibrate` (2e-3 in a), so a within that of
    # the table's ends takes the end's a_g
    if not (ha[0] - CAL_TOL <= a <= ha[-1] + CAL_TOL):
        raise SceneError(f"hydrodynamic radius a = {a} is outside the calibration table for {what} "
                         f"(calibrated: {', '.join(f'{v:.3f}' for v in ha)}); make it with: {cmd}")
    return float(np.interp(a, ha, ag))


def a_g_for_scene(scene: dict) -> float:
    """a_g for a scene's spheres: its radius, fluid viscosity and dtype, and the forcing of its
    particles.ibm section (what the stepper builds its boundary with)."""
    return a_g_for(scene["particles"]["radius"], scene["fluid"]["nu"], scene["fluid"]["dtype"], Forcing.of_scene(scene))
