"""The D3Q19 lattice's tables as the kernels of both targets read them: contiguous int64 and
float64 copies of solver/lattice.py's (the velocities, their opposites and the weights), module
globals that numba freezes into each compiled kernel as constants."""
from __future__ import annotations

import numpy as np

from ...lattice import CX as _CX, CY as _CY, CZ as _CZ, OPP as _OPP, W as _W

CX = np.array(_CX, dtype=np.int64)
CY = np.array(_CY, dtype=np.int64)
CZ = np.array(_CZ, dtype=np.int64)
OPP = np.array(_OPP, dtype=np.int64)
W = np.array(_W, dtype=np.float64)
FCX = CX.astype(np.float64)
FCY = CY.astype(np.float64)
FCZ = CZ.astype(np.float64)
Q = CX.shape[0]
