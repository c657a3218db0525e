"""How the CUDA backend's launches are sized and fed: threads per block, blocks for n items, and
the scalars a kernel takes for the walls and the body force (numba-cuda passes no small host
arrays by value)."""
from __future__ import annotations

TPB = 128  # threads per block of the point and node kernels


def blocks(n: int) -> int:
    return max(1, (int(n) + TPB - 1) // TPB)


def walls_and_force(uwall, g):
    """The scalars the kernels take for the wall velocities (2, 3) and the body force (3,)."""
    return (float(uwall[0, 0]), float(uwall[0, 1]), float(uwall[1, 0]), float(uwall[1, 1]),
            float(g[0]), float(g[1]), float(g[2]))
