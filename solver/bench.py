"""`python -m solver bench`: memory bandwidth and fluid MLUPS measured in one run.

Bandwidth is a STREAM 'copy' (b = a, counted as 16 bytes read plus written per element) over
two arrays of 1 GiB each, far larger than any cache, best of several repeats. The roofline of a
two-lattice D3Q19 update is bandwidth / (2 * 19 * bytes per value): 304 bytes per cell in
float64, 152 in float32.
"""
from __future__ import annotations

import json
import platform
import time

import numpy as np

from .fluid import Fluid
from .lattice import BYTES_PER_CELL

PAPER_GRID = (120, 60, 120)  # 20a x 10a x 20a at a = 6


def stream_bandwidth(nbytes: int = 2**30, repeats: int = 6) -> float:
    from .kernels.cpu import stream_copy

    n = nbytes // 8
    a = np.ones(n)
    b = np.ones(n)
    stream_copy(a, b)
    best = float("inf")
    for _ in range(repeats):
        t = time.perf_counter()
        stream_copy(a, b)
        best = min(best, time.perf_counter() - t)
    return 16 * n / best / 1e9


def fluid_mlups(dtype: str, shape=PAPER_GRID, steps: int = 40, warmup: int = 4) -> float:
    """Fluid step (TRT, walls with a moving top wall, no forcing: the paper's fluid-only grid)."""
    fl = Fluid(shape, nu=0.1, dtype=dtype, wall_velocity_top=(0.05, 0.0))
    fl.step(warmup)  # compiles, and touches every page of both lattices
    best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        fl.step(steps // 3 + 1)
        best = min(best, (time.perf_counter() - t) / (steps // 3 + 1))
    return fl.nx * fl.ny * fl.nz / best / 1e6


def run(shape=PAPER_GRID) -> dict:
    import numba

    bw = stream_bandwidth()
    res = {"bandwidth_GBps": bw, "grid": list(shape), "threads": numba.get_num_threads(),
           "machine": platform.processor() or platform.machine()}
    for dt in ("float64", "float32"):
        m = fluid_mlups(dt, shape)
        roof = bw * 1e9 / BYTES_PER_CELL[dt] / 1e6
        res[f"mlups_{dt}"] = m
        res[f"roofline_mlups_{dt}"] = roof
        res[f"roofline_fraction_{dt}"] = m / roof
    return res


def format_table(res: dict) -> str:
    lines = [f"grid {res['grid'][0]} x {res['grid'][1]} x {res['grid'][2]}, {res['threads']} threads",
             f"memory bandwidth (STREAM copy)  {res['bandwidth_GBps']:8.1f} GB/s"]
    for dt in ("float64", "float32"):
        lines.append(f"fluid step {dt}: {res[f'mlups_{dt}']:7.1f} MLUPS   roofline "
                     f"{res[f'roofline_mlups_{dt}']:7.1f} MLUPS   fraction {res[f'roofline_fraction_{dt}']:.2f}")
    return "\n".join(lines)


def main(as_json: bool = False) -> int:
    res = run()
    print(json.dumps(res) if as_json else format_table(res))
    return 0
