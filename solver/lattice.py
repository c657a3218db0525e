"""D3Q19 velocity set: velocities, weights, opposites.

The set and weights are the standard ones (Qian, d'Humieres & Lallemand 1992):
w = 1/3 for the rest population, 1/18 for the six axis directions and 1/36 for the
twelve face diagonals; the lattice speed of sound is c_s^2 = 1/3.

Ordering: index 0 is the rest population; for every q > 0 the opposite direction is
q + 1 for odd q and q - 1 for even q, so (1, 2), (3, 4), ... are the nine
opposite pairs the TRT collision works on.
"""
from __future__ import annotations

import numpy as np

Q = 19
CS2 = 1.0 / 3.0

_C = [
    (0, 0, 0),
    (1, 0, 0), (-1, 0, 0),
    (0, 1, 0), (0, -1, 0),
    (0, 0, 1), (0, 0, -1),
    (1, 1, 0), (-1, -1, 0),
    (1, -1, 0), (-1, 1, 0),
    (1, 0, 1), (-1, 0, -1),
    (1, 0, -1), (-1, 0, 1),
    (0, 1, 1), (0, -1, -1),
    (0, 1, -1), (0, -1, 1),
]

C = np.array(_C, dtype=np.int64)          # shape (19, 3): (cx, cy, cz)
CX = np.ascontiguousarray(C[:, 0])
CY = np.ascontiguousarray(C[:, 1])
CZ = np.ascontiguousarray(C[:, 2])
W = np.array([1.0 / 3.0] + [1.0 / 18.0] * 6 + [1.0 / 36.0] * 12)
OPP = np.array([0] + [q + 1 if q % 2 else q - 1 for q in range(1, Q)], dtype=np.int64)

# Bytes moved per cell update by a two-lattice (A-B) stream-collide: every population
# is read once and written once.
BYTES_PER_CELL = {"float64": 2 * Q * 8, "float32": 2 * Q * 4}


def check_lattice() -> None:
    """Raise if the tables above violate the isotropy conditions they must satisfy."""
    if not np.all(C[OPP] == -C):
        raise AssertionError("OPP is not the opposite of C")
    if not np.isclose(W.sum(), 1.0):
        raise AssertionError("weights do not sum to one")
    second = np.einsum("q,qa,qb->ab", W, C, C)
    if not np.allclose(second, CS2 * np.eye(3)):
        raise AssertionError("second moment of the weights is not c_s^2 I")
