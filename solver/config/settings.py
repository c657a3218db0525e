"""Frozen settings of the models, built from a validated scene section: the code that runs a
model reads these, not loose dictionaries, and none of them has a default of its own (a
missing key is filled from the scene schema by `config.schema.section_defaults`)."""
from __future__ import annotations

from dataclasses import dataclass

from .enums import DeltaKernel, Scaling
from .schema import section_defaults


@dataclass(frozen=True)
class Forcing:
    """The direct forcing of the immersed boundary: scene section particles.ibm."""

    kernel: str
    spacing: float
    iterations: int
    scaling: str
    fraction: float

    @classmethod
    def from_section(cls, section: dict | None = None) -> "Forcing":
        """From a (partial) particles.ibm section; what it leaves out takes the schema's default."""
        s = section_defaults("particles.ibm", section)
        return cls(kernel=s["kernel"], spacing=float(s["spacing"]), iterations=int(s["iterations"]),
                   scaling=s["scaling"], fraction=float(s["fraction"]))

    def as_section(self) -> dict:
        """The scene's particles.ibm section of this forcing (the inverse of from_section)."""
        return {"kernel": self.kernel, "spacing": self.spacing, "iterations": self.iterations,
                "scaling": self.scaling, "fraction": self.fraction}

    @classmethod
    def of_scene(cls, scene: dict) -> "Forcing":
        return cls.from_section(scene["particles"]["ibm"])

    @property
    def delta(self) -> DeltaKernel:
        return DeltaKernel(self.kernel)

    @property
    def scaled(self) -> bool:
        return Scaling(self.scaling) is Scaling.ROW_SUM

    def describe(self) -> str:
        """'roma3, 1 pass(es), row_sum scaling 0.9' (what `check`, the bench and the ladder print)."""
        out = f"{self.kernel}, {self.iterations} pass(es)"
        return out + (f", {self.scaling} scaling {self.fraction:g}" if self.scaled else "")


@dataclass(frozen=True)
class Collisions:
    """Hard-sphere collisions: scene section particles.collisions (paper Eqs. (1)-(3))."""

    restitution: float
    friction: float
    v_elastic: float
    max_per_step: int

    @classmethod
    def of_scene(cls, scene: dict) -> "Collisions | None":
        c = scene["particles"]["collisions"]
        if not c["enabled"]:
            return None
        return cls(float(c["restitution"]), float(c["friction"]), float(c["v_elastic"]), int(c["max_per_step"]))


@dataclass(frozen=True)
class Lubrication:
    """Radial lubrication: scene section particles.lubrication, gaps in radii (paper Eqs. (4)-(5))."""

    delta: float
    eps: float
    list_skin: float

    @classmethod
    def of_scene(cls, scene: dict) -> "Lubrication | None":
        lub = scene["particles"]["lubrication"]
        return cls(float(lub["delta"]), float(lub["eps"]), float(lub["list_skin"])) if lub["enabled"] else None
