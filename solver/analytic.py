"""Exact solutions and published correlations that tests and calibration compare with.

Coordinates: walls at z = 0 and z = H (= nz with halfway bounce-back); lattice units.
"""
from __future__ import annotations

import math

import numpy as np


def couette_steady(z, H, U):
    """Plane Couette flow, bottom wall at rest, top wall at speed U: u = U z / H."""
    return U * np.asarray(z, dtype=float) / H


def couette_startup(z, t, H, U, nu, nterms: int = 2000):
    """Impulsively started plane Couette flow (top wall set moving at t = 0 over fluid at rest):
    u(z, t) = U z/H - (2U/pi) sum_n (-1)^(n+1)/n sin(n pi z/H) exp(-n^2 pi^2 nu t / H^2)
    (separation of variables, e.g. Pozrikidis, Introduction to Theoretical and Computational
    Fluid Dynamics, Sec. 6.12)."""
    z = np.asarray(z, dtype=float)[..., None]
    n = np.arange(1, nterms + 1)
    series = ((-1.0) ** (n + 1) / n) * np.sin(n * math.pi * z / H) * np.exp(-(n * math.pi / H) ** 2 * nu * t)
    return U * z[..., 0] / H - (2 * U / math.pi) * series.sum(axis=-1)


def poiseuille(z, H, g, nu):
    """Body-force-driven plane Poiseuille flow: u = g z (H - z) / (2 nu) (rho = 1)."""
    z = np.asarray(z, dtype=float)
    return g * z * (H - z) / (2 * nu)


def poiseuille_slip_error(g, nu, magic):
    """Uniform velocity error of halfway bounce-back in force-driven Poiseuille flow:
    u_LB - u_exact = (g / 2 nu) (16 Lambda - 3) / 12 (Ginzburg & d'Humieres 2003; zero for
    Lambda = 3/16; for BGK Lambda = (tau - 1/2)^2)."""
    return g / (2 * nu) * (16 * magic - 3) / 12


def taylor_green_rate(nu, k):
    """Decay rate of the velocity of the 2-D Taylor-Green vortex with wavenumber k in both
    directions: u ~ exp(-2 nu k^2 t)."""
    return 2 * nu * k * k


# Sangani & Acrivos (1982), Int. J. Multiphase Flow 8, 343: drag on a simple cubic array,
# F = 6 pi mu a U K(chi), chi = (c / c_max)^(1/3) = 2a/L, U the superficial velocity (their Eq. (60),
# coefficients of their Table 1, as transcribed in the project's validation reference).
SANGANI_ACRIVOS_Q = (1.000000, 1.418649, 2.012564, 2.331523, 2.564809, 2.584787, 2.873609, 3.340163,
                     3.536763, 3.504092, 3.253622, 2.689757, 2.037769, 1.809341, 1.877347, 1.534685,
                     0.9034708, 0.2857896, -0.5512626, -1.278724, 1.013350, 5.492491, 4.615388,
                     -0.5736023, -2.865924, -4.709215, -6.870076, 0.1455304, 12.51891, 9.742811,
                     -5.566269)


def sangani_acrivos_K(chi):
    """K = sum_{s=0}^{30} q_s chi^s (the full series)."""
    chi = np.asarray(chi, dtype=float)
    return sum(q * chi**s for s, q in enumerate(SANGANI_ACRIVOS_Q))


def hasimoto_K(c):
    """Dilute form, K = 1 / (1 - 1.7601 c^(1/3) + c - 1.5593 c^2 + 3.9799 c^(8/3) - 3.0734 c^(10/3))."""
    c = np.asarray(c, dtype=float)
    return 1.0 / (1 - 1.7601 * c ** (1 / 3) + c - 1.5593 * c**2 + 3.9799 * c ** (8 / 3) - 3.0734 * c ** (10 / 3))


def array_drag(a, L, mu, U):
    """Drag on a sphere of radius a in a simple cubic array of period L at superficial velocity U."""
    return 6 * math.pi * mu * a * U * sangani_acrivos_K(2 * a / L)


def hydrodynamic_radius(F, L, mu, U, lo=0.5, hi=None, tol=1e-12):
    """The radius a whose array drag 6 pi mu a U K(2a/L) equals F (bisection; a K(2a/L) is
    increasing in a)."""
    target = F / (6 * math.pi * mu * U)
    hi = 0.499 * L if hi is None else hi
    f = lambda a: a * float(sangani_acrivos_K(2 * a / L)) - target
    if f(lo) > 0 or f(hi) < 0:
        raise ValueError(f"no radius in [{lo}, {hi}] gives drag {F}")
    while hi - lo > tol * max(1.0, hi):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def brenner_wall_factor(h_over_a, nterms: int = 200):
    """Drag factor lambda = F / (6 pi mu a U) of a sphere moving at U towards (or away from) a
    plane wall in Stokes flow, centre at height h above the wall (Brenner 1961, Chem. Eng.
    Sci. 16, 242; the series of his bispherical-coordinate solution): with cosh(alpha) = h / a,
      lambda = (4/3) sinh(alpha) sum_{n>=1} n(n+1) / ((2n-1)(2n+3))
               [(2 sinh((2n+1) alpha) + (2n+1) sinh(2 alpha))
                / (4 sinh^2((n+1/2) alpha) - (2n+1)^2 sinh^2(alpha)) - 1].
    Far from the wall lambda -> 1 + (9/8) a/h; at a small gap s = h - a, lambda -> a/s."""
    alpha = math.acosh(float(h_over_a))
    n = np.arange(1, nterms + 1, dtype=float)
    with np.errstate(over="ignore", invalid="ignore"):
        num = 2 * np.sinh((2 * n + 1) * alpha) + (2 * n + 1) * np.sinh(2 * alpha)
        den = 4 * np.sinh((n + 0.5) * alpha) ** 2 - (2 * n + 1) ** 2 * np.sinh(alpha) ** 2
        term = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * (num / den - 1)
    term = term[np.isfinite(term)]
    return float(4.0 / 3.0 * math.sinh(alpha) * term.sum())
