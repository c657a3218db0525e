"""The collision law of two hard spheres (Yamamoto et al. 2001; paper Sec. III, Eqs. (1)-(3)).

For spheres i, j of radius a and equal mass, n the unit vector from i to j:
  J_n = (1 + e)/2 (u_j - u_i).n,                                     Eq. (3)
  c_c = (u_j - u_i) - [(u_j - u_i).n] n - a w_i x n - a w_j x n,      Eq. (2)
  J_t = min(-mu J_n, |c_c| / 7),  J = J_n n + J_t c_c / |c_c|,         Eq. (3)
  u_i += J, u_j -= J, w_i += 5/(2a) n x J, w_j += 5/(2a) n x J;       Eq. (1)
with a fixed sphere j (or a wall): u_i += 2J, w_i += (5/a) n x J. mu = inf always sticks.
Impacts slower than v_elastic are elastic (e -> 1), the inelastic-collapse remedy of
solver/particles/advance.py.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

INF = np.inf


@njit(cache=True)
def collide_pair(v, w, i, j, nx, ny, nz, a, e, mu, v_elastic, j_fixed):
    """Apply Eqs. (1)-(3) to spheres i and j (j fixed or a wall if j_fixed, then j < 0 allowed)
    with n = (nx, ny, nz) pointing from i to j. Returns the normal impact speed."""
    if j_fixed:
        dux = -v[i, 0]
        duy = -v[i, 1]
        duz = -v[i, 2]
        wjx = 0.0
        wjy = 0.0
        wjz = 0.0
    else:
        dux = v[j, 0] - v[i, 0]
        duy = v[j, 1] - v[i, 1]
        duz = v[j, 2] - v[i, 2]
        wjx = w[j, 0]
        wjy = w[j, 1]
        wjz = w[j, 2]
    vn = dux * nx + duy * ny + duz * nz
    ee = e if -vn >= v_elastic else 1.0
    Jn = 0.5 * (1.0 + ee) * vn
    # c_c = du - vn n - a (w_i + w_j) x n
    sx = w[i, 0] + wjx
    sy = w[i, 1] + wjy
    sz = w[i, 2] + wjz
    ccx = dux - vn * nx - a * (sy * nz - sz * ny)
    ccy = duy - vn * ny - a * (sz * nx - sx * nz)
    ccz = duz - vn * nz - a * (sx * ny - sy * nx)
    cc = math.sqrt(ccx * ccx + ccy * ccy + ccz * ccz)
    Ttx = 0.0
    Tty = 0.0
    Ttz = 0.0
    if cc > 0.0:
        Jt = cc / 7.0
        if mu < INF:
            Jt = min(-mu * Jn, Jt)
        Ttx = Jt * ccx / cc
        Tty = Jt * ccy / cc
        Ttz = Jt * ccz / cc
    Jx = Jn * nx + Ttx
    Jy = Jn * ny + Tty
    Jz = Jn * nz + Ttz
    # n x J = n x J_t t exactly (n x n = 0): no spin from round-off when mu = 0
    tx = ny * Ttz - nz * Tty
    ty = nz * Ttx - nx * Ttz
    tz = nx * Tty - ny * Ttx
    if j_fixed:
        v[i, 0] += 2.0 * Jx
        v[i, 1] += 2.0 * Jy
        v[i, 2] += 2.0 * Jz
        k = 5.0 / a
        w[i, 0] += k * tx
        w[i, 1] += k * ty
        w[i, 2] += k * tz
    else:
        v[i, 0] += Jx
        v[i, 1] += Jy
        v[i, 2] += Jz
        v[j, 0] -= Jx
        v[j, 1] -= Jy
        v[j, 2] -= Jz
        k = 2.5 / a
        w[i, 0] += k * tx
        w[i, 1] += k * ty
        w[i, 2] += k * tz
        w[j, 0] += k * tx
        w[j, 1] += k * ty
        w[j, 2] += k * tz
    return -vn


