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
