"""The paper's catalogue, config/cases.yaml (its cases and its sweeps), and the fidelity profiles,
config/profiles.yaml, read and checked once.

A case names physics (targets theta and Re, density ratio, collisions, lubrication, which bed);
a sweep names the cases of one figure's curve that differ in one setting only. The figures that
draw a sweep (analysis/figures: SWEEPS) and the onset read from every Shields sweep ("it would be
between the second and third data point, i.e., 0.10 < theta_c < 0.15", Sec. IV C) both take its
members from here, so a sweep is written once. This module reads configuration only (no scene
is built here; solver/cases.py does that), so analysis and the workflow may use it.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path

from ..errors import SceneError
from .once import per_content
from .paths import CASES, PROFILES
from .schema import default_of, fill_defaults, load_schema, validated_file

# case keys whose default is the scene schema's (the paper's values are the scene defaults)
PHYSICS_KEYS = {"density_ratio": "particles.density_ratio", "restitution": "particles.collisions.restitution",
                "friction": "particles.collisions.friction", "eps": "particles.lubrication.eps",
                "delta": "particles.lubrication.delta"}
# keys that name or describe an entry without changing its run
_LABELS = ("name", "same_as", "note")


def load_cases(path: Path = CASES) -> dict:
    """Every case with its defaults filled in (cases.yaml `defaults`, then the scene schema's for
    PHYSICS_KEYS); `same_as` entries resolve to their case's settings. Read and checked once per
    content of the file (per_content: a case asked twice, validating every case each time); a
    caller gets its own copy."""
    return copy.deepcopy(per_content(_read_cases, path))


def _read_cases(path: Path) -> dict:
    data = validated_file(Path(path), "cases.schema.yaml")
    physics = {k: default_of(dotted) for k, dotted in PHYSICS_KEYS.items()}
    out = {}
    for name, c in data["cases"].items():
        base = c
        if "same_as" in c:
            if c["same_as"] not in data["cases"]:
                raise SceneError(f"cases.yaml: '{name}.same_as' = {c['same_as']!r} is not a case")
            base = data["cases"][c["same_as"]]
        merged = {**physics, **copy.deepcopy(data["defaults"]), **base, "name": name}
        if "same_as" in c:
            merged["same_as"] = c["same_as"]
        for key in ("theta", "Re"):
            if key not in merged:
                raise SceneError(f"cases.yaml: case {name!r} has no '{key}'")
        out[name] = merged
    return out


def load_profiles(path: Path = PROFILES) -> dict:
    """Every profile, with the profiles schema's own defaults (snapshots, checkpoints) filled;
    the keys that are scene keys (ibm, dtype, mach_max) stay as given, so that the scene schema
    fills what a profile leaves out. Read and checked once per content of the file, handed out
    as a copy."""
    return copy.deepcopy(per_content(_read_profiles, path))


def _read_profiles(path: Path) -> dict:
    profiles = validated_file(Path(path), "profiles.schema.yaml")["profiles"]
    sub = load_schema("profiles.schema.yaml")["properties"]["profiles"]["additionalProperties"]
    return {name: fill_defaults(copy.deepcopy(p), sub) for name, p in profiles.items()}


@dataclass(frozen=True)
class Sweep:
    """One sweep of config/cases.yaml: its members in the order of the setting they vary, and the
    targets they share (the varied one None)."""
    name: str
    figure: int
    varies: str
    cases: tuple[str, ...]
    theta: float | None
    Re: float | None
    density_ratio: float

    @property
    def key(self) -> tuple[float, float]:
        """(Re, density ratio) of a Shields sweep: how the results table names it."""
        if self.varies != "theta":
            raise ValueError(f"sweep {self.name!r} varies {self.varies}, not theta")
        return (float(self.Re), float(self.density_ratio))


def _checked(name: str, spec: dict, cases: dict) -> Sweep:
    where = f"cases.yaml: sweeps.{name}"
    unknown = [c for c in spec["cases"] if c not in cases]
    if unknown:
        raise SceneError(f"{where}.cases: {', '.join(map(repr, unknown))} not a case; allowed: the names under 'cases'")
    varies, members = spec["varies"], [cases[c] for c in spec["cases"]]
    first = members[0]
    for m in members[1:]:
        for k in sorted(set(first) | set(m)):
            if k in (varies, *_LABELS):
                continue
            if first.get(k) != m.get(k):
                raise SceneError(f"{where}: its members differ in '{k}' ({first.get(k)!r} for {first['name']!r}, "
                                 f"{m.get(k)!r} for {m['name']!r}); only '{varies}' may vary")
    values = [m[varies] for m in members]
    if any(b <= a for a, b in zip(values, values[1:])):
        raise SceneError(f"{where}.cases: must be listed in increasing '{varies}' without repeats; "
                         f"got {', '.join(f'{v:g}' for v in values)}")
    shared = lambda k: None if k == varies else float(first[k])  # noqa: E731
    return Sweep(name, int(spec["figure"]), varies, tuple(spec["cases"]), shared("theta"), shared("Re"),
                 float(first["density_ratio"]))


def _read_sweeps(path: Path) -> tuple[Sweep, ...]:
    data = validated_file(Path(path), "cases.schema.yaml")
    cases = load_cases(Path(path))
    found = tuple(_checked(n, s, cases) for n, s in data.get("sweeps", {}).items())
    keys = [s.key for s in found if s.varies == "theta"]
    twice = sorted({k for k in keys if keys.count(k) > 1})
    if twice:
        raise SceneError(f"cases.yaml: sweeps: two Shields sweeps at (Re, density ratio) = {twice[0]}; one each")
    return found


def load_sweeps(path: Path = CASES) -> dict[str, Sweep]:
    """Every sweep by name, its members checked: each a case, agreeing in every setting but the
    varied one (after defaults and `same_as`), listed in increasing order of it; one Shields sweep
    per (Re, density ratio). Read and checked once per content of the file, as the cases are (a
    modification time would let a quick rewrite of the same size pass for the old file); the
    sweeps are frozen, the dict the caller's own."""
    return {s.name: s for s in per_content(_read_sweeps, path)}


def shields_sweeps(path: Path = CASES) -> dict[tuple[float, float], Sweep]:
    """The sweeps that vary theta, by (Re, density ratio): those an onset is read from."""
    return {s.key: s for s in load_sweeps(path).values() if s.varies == "theta"}
