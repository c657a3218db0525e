"""The enumerations a scene may name. The scene schema lists the same values (its `enum`s are what
a scene is validated against); tests/unit/config/test_enums.py checks that both agree, so a new
value is added in the schema and here, nowhere else."""
from __future__ import annotations

from enum import Enum, IntEnum


class SphereKind(IntEnum):
    """How a sphere moves: fixed (at rest), prescribed (constant given velocities), free (moved
    by the fluid, its net weight, lubrication and collisions). The integer is what datasets store."""

    FIXED = 0
    PRESCRIBED = 1
    FREE = 2

    @classmethod
    def parse(cls, kind) -> "SphereKind":
        """A kind from its scene name ('free') or its stored integer."""
        return cls[kind.upper()] if isinstance(kind, str) else cls(int(kind))

    @property
    def label(self) -> str:
        return self.name.lower()


class DeltaKernel(Enum):
    """Regularized delta kernels of the immersed boundary (solver/backends/kernels/ibm.py::delta1)."""

    ROMA3 = "roma3"      # 3-point kernel of Roma, Peskin & Berger (1999)
    PESKIN4 = "peskin4"  # 4-point kernel of Peskin (2002)

    @property
    def code(self) -> int:
        """The kernel's number inside the numba kernels."""
        return list(DeltaKernel).index(self)

    @property
    def support(self) -> int:
        """Lattice nodes per direction the kernel reaches."""
        return {DeltaKernel.ROMA3: 3, DeltaKernel.PESKIN4: 4}[self]


class Scaling(Enum):
    """Scaling of the direct-forcing correction (solver/ibm.py, 'Row-sum scaling')."""

    NONE = "none"
    ROW_SUM = "row_sum"


class Collision(Enum):
    """Collision operator of the lattice Boltzmann fluid (solver/fluid.py)."""

    TRT = "trt"
    BGK = "bgk"


class Backend(Enum):
    """Where a run computes (solver/backends/)."""

    CPU = "cpu"
    CUDA = "cuda"


class FluidDtype(Enum):
    FLOAT64 = "float64"
    FLOAT32 = "float32"


def values(enum) -> list[str]:
    """The names a scene or a command line uses for the members of `enum`."""
    return [m.value for m in enum]
