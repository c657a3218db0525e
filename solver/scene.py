"""Load, override and validate a scene (one YAML file = one simulation).

Validation has two layers, both run before any step, and neither imports the compute stack:
1. structure: the JSON Schema in config/schema/scene.schema.yaml (unknown keys, types, ranges),
   with every default filled from it (solver/config/schema.py);
2. physics: what the values imply (relaxation time, expected Mach number, memory), in
   `physics_problems`, and what the spheres imply (solver/particles/checks.py).
Every refusal names the dotted key and what is allowed.
"""
from __future__ import annotations

import math
import os
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path

from . import envelope, units
from .config.frozen import Section, thaw
from .config.overrides import apply_overrides
from .config.paths import SCENES_DIR
from .config.schema import validate_structure
from .yamlio import YAMLError, dump_yaml, read_yaml_file
from .errors import SceneError
from .lattice import BYTES_PER_CELL
from .backends.probe import problem as backend_problem
from .particles import checks as sphere_checks
from .particles.layout import Bed, read_bed


# ----------------------------------------------------------------------------- the scene
class Scene(Section):
    """A scene validated once by `load_scene` and read-only from then on, so that no value can
    change after the checks that admitted it: its sections as the schema filled them, what they
    imply (`info`: cells, steps, relaxation times, the expected Mach number and its source,
    memory; `speed`: the expected largest speed and its source) and, for a scene on a bed, the
    bed dataset read once (`bed`). Everything that runs a scene reads it from here."""

    __slots__ = ("info", "speed", "bed")

    def __init__(self, data: Mapping, info: "SceneInfo", speed: tuple[float, str], bed: Bed | None):
        super().__init__(data)
        for name, value in (("info", info), ("speed", speed), ("bed", bed)):
            object.__setattr__(self, name, value)

    def __reduce__(self):
        return Scene, (thaw(self), self.info, self.speed, self.bed)

    def as_dict(self) -> dict:
        """The scene as plain YAML data (a new dict, free to change and to load again)."""
        return thaw(self)


# ----------------------------------------------------------------------------- physics
@dataclass(frozen=True)
class SceneInfo:
    """What a scene implies, for `check` and for the dataset attributes."""

    cells: int
    steps: int
    tau: float
    tau_minus: float
    magic: float
    mach_expected: float
    mach_source: str
    memory_bytes: int

    def as_dict(self) -> dict:
        return asdict(self)


def _relaxation(scene: dict) -> tuple[float, float, float]:
    tau = units.tau_from_nu(scene["fluid"]["nu"])
    if scene["fluid"]["collision"] == "bgk":
        return tau, tau, units.bgk_magic(tau)
    magic = scene["fluid"]["magic"]
    return tau, units.trt_tau_minus(tau, magic), magic


def expected_speed(scene: dict) -> tuple[float, str]:
    """The largest fluid speed the scene can be expected to reach, and where it comes from."""
    cands = [(0.0, "fluid at rest")]
    walls = scene["boundaries"]["z"] == "walls"
    if walls:
        for side in ("bottom", "top"):
            ux, uy = scene["walls"][side]["velocity"]
            cands.append((math.hypot(ux, uy), f"{side} wall speed"))
    init = scene["initial"]
    if init["kind"] == "taylor_green":
        cands.append((init["amplitude"], "Taylor-Green amplitude"))
    g = scene["body_force"]
    gpar = math.hypot(g[0], g[1])
    if gpar > 0:
        if walls:
            nz, nu = scene["domain"]["nz"], scene["fluid"]["nu"]
            cands.append((gpar * nz**2 / (8 * nu), "Poiseuille centre-line speed g H^2 / (8 nu)"))
        else:
            cands.append((gpar * scene["run"]["steps"], "free acceleration g t of a periodic box"))
    if not walls and abs(g[2]) > 0:
        cands.append((abs(g[2]) * scene["run"]["steps"], "free acceleration g t of a periodic box"))
    cands.append(sphere_checks.expected_speed(scene))
    return max(cands, key=lambda c: c[0])


def scene_info(scene: Mapping) -> SceneInfo:
    """What a scene implies (a Scene's own, computed once by load_scene)."""
    if isinstance(scene, Scene):
        return scene.info
    return _info(scene, expected_speed(scene))


def _info(scene: Mapping, expected: tuple[float, str]) -> SceneInfo:
    d = scene["domain"]
    cells = d["nx"] * d["ny"] * d["nz"]
    tau, tau_m, magic = _relaxation(scene)
    speed, source = expected
    nbytes = BYTES_PER_CELL[scene["fluid"]["dtype"]] * cells + 4 * 8 * cells  # 2 lattices + moments
    if scene.get("particles"):
        nbytes += (3 + 3) * 8 * cells + cells  # force field, u* at the supports, support mask
    return SceneInfo(cells, scene["run"]["steps"], tau, tau_m, magic, units.mach(speed), source, nbytes)


def physics_problems(scene: Mapping, info: SceneInfo, speed: tuple[float, str], bed: Bed | None) -> list[str]:
    """What the values of a structurally valid scene make impossible (info, speed and bed: what
    load_scene computed once for it)."""
    lim = scene["limits"]
    problems = []
    if info.tau <= lim["tau_min"]:
        nu_min = units.nu_from_tau(lim["tau_min"])
        problems.append(
            f"'fluid.nu' = {scene['fluid']['nu']} gives tau = {info.tau:.6g}, at or below "
            f"limits.tau_min = {lim['tau_min']}; allowed: fluid.nu > {nu_min:.6g}")
    if info.tau_minus <= 0.5 + 1e-12:
        problems.append(f"'fluid.magic' = {info.magic} gives tau_minus = {info.tau_minus:.6g}; allowed: tau_minus > 0.5")
    if info.mach_expected > lim["mach_max"]:
        problems.append(
            f"expected Mach number {info.mach_expected:.3g} ({info.mach_source}) exceeds "
            f"'limits.mach_max' = {lim['mach_max']}; lower the speed or refine the lattice")
    if lim["mach_abort"] < lim["mach_max"]:
        problems.append(f"'limits.mach_abort' = {lim['mach_abort']} is below 'limits.mach_max' = {lim['mach_max']}")
    cp, out = scene["checkpoint"]["interval"], scene["output"]["interval"]
    if cp and out and cp % out:
        problems.append(f"'checkpoint.interval' = {cp} is not a multiple of 'output.interval' = {out} (a resumed run "
                        f"would sample at other steps); allowed: a multiple of {out}")
    if scene["checkpoint"]["keep_final"]:
        steps = scene["run"]["steps"]
        if not cp:
            problems.append("'checkpoint.keep_final' = true needs 'checkpoint.interval' > 0 (the kept state is a checkpoint)")
        elif out and steps % out:
            problems.append(f"'checkpoint.keep_final' = true needs 'run.steps' = {steps} to be a multiple of "
                            f"'output.interval' = {out} (an extension would sample at other steps); allowed: "
                            f"a multiple of {out}")
    init = scene["initial"]
    if init["kind"] == "taylor_green":
        d = scene["domain"]
        if scene["boundaries"]["z"] != "periodic":
            problems.append("'initial.kind' = taylor_green needs 'boundaries.z' = periodic")
        if d["nx"] != d["nz"]:
            problems.append(f"'initial.kind' = taylor_green needs nx == nz, got {d['nx']} and {d['nz']}")
    if init["kind"] == "random" and not init["amplitude"] < 0.5:
        problems.append(f"'initial.amplitude' = {init['amplitude']} for random density noise; allowed: < 0.5")
    if init["kind"] == "shear" and scene["boundaries"]["z"] != "walls":
        problems.append("'initial.kind' = shear needs 'boundaries.z' = walls (the profile runs between them)")
    problems.extend(sphere_checks.scene_problems(scene, bed))
    refuse, _ = envelope.assess(scene, *speed)
    if lim["envelope"] == "enforce":
        problems.extend(refuse)
    why = backend_problem(scene["run"]["backend"])
    if why:
        problems.append(why)
    avail = _available_memory()
    if avail and info.memory_bytes > 0.8 * avail:
        problems.append(
            f"the domain needs {info.memory_bytes / 2**30:.2f} GiB, more than 80% of the "
            f"{avail / 2**30:.1f} GiB this machine has; shrink 'domain' or use fluid.dtype = float32")
    return problems


def envelope_findings(scene: Mapping) -> tuple[list[str], list[str]]:
    """(refusals, warnings) of the measured stability envelope (solver/envelope.py) at the
    scene's largest expected speed."""
    speed, source = scene.speed if isinstance(scene, Scene) else expected_speed(scene)
    return envelope.assess(scene, speed, source)


def scene_warnings(scene: dict) -> list[str]:
    """What a runnable scene should be told: the envelope's warnings, its refusals when
    limits.envelope = warn, and a sphere forcing its own periodic image."""
    refuse, warn = envelope_findings(scene)
    return (refuse if scene["limits"]["envelope"] == "warn" else []) + warn + sphere_checks.scene_warnings(scene)


def _available_memory() -> int | None:
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return None


# ----------------------------------------------------------------------------- entry points
def resolve_scene_path(name_or_path: str | os.PathLike) -> Path:
    """A path, or the name of a shipped scene in config/scenes/."""
    p = Path(name_or_path)
    if p.exists():
        return p
    shipped = SCENES_DIR / f"{p.name}.yaml" if not p.suffix else SCENES_DIR / p.name
    if shipped.exists():
        return shipped
    raise SceneError(f"scene file {str(name_or_path)!r} not found (shipped scenes: "
                     + ", ".join(sorted(s.stem for s in SCENES_DIR.glob("*.yaml"))) + ")")


def load_scene(source: str | os.PathLike | Mapping, overrides: list[str] | None = None) -> Scene:
    """Read (path, dict or Scene), apply --set overrides, validate structure and physics; returns the
    complete scene with defaults filled, frozen, with what it implies (Scene). Raises SceneError
    with every problem found."""
    if isinstance(source, Mapping):
        raw = thaw(source)
    else:
        path = resolve_scene_path(source)
        try:
            raw = read_yaml_file(path)
        except YAMLError as exc:
            raise SceneError(f"{path}: not valid YAML ({' '.join(str(exc).split())})") from None
        except (UnicodeDecodeError, OSError) as exc:
            raise SceneError(f"{path}: not a readable YAML text file ({exc.__class__.__name__}: {exc})") from None
    if not isinstance(raw, dict):
        raise SceneError("a scene must be a YAML mapping of sections")
    raw = apply_overrides(raw, overrides)
    scene = validate_structure(raw)
    bed = _bed_of(scene)
    speed = expected_speed(scene)
    info = _info(scene, speed)
    problems = physics_problems(scene, info, speed, bed)
    if problems:
        raise SceneError(problems)
    return Scene(scene, info, speed, bed)


def _bed_of(scene: dict) -> Bed | None:
    """The scene's bed dataset, read once (None without one, or where it is missing: refused by
    the sphere checks by name)."""
    p = scene.get("particles") or {}
    if not p.get("bed") or not os.path.exists(p["bed"]["path"]):
        return None
    return read_bed(p["bed"]["path"], p["radius"])


def dump_scene(scene: Mapping) -> str:
    return dump_yaml(thaw(scene))
