"""Lattice-unit relations used throughout the solver (everything here is in lattice units:
grid spacing, time step and reference density are 1)."""
from __future__ import annotations

import math

from .lattice import CS2

CS = math.sqrt(CS2)


def tau_from_nu(nu: float) -> float:
    """Relaxation time of the shear mode: nu = c_s^2 (tau - 1/2)."""
    return nu / CS2 + 0.5


def nu_from_tau(tau: float) -> float:
    return CS2 * (tau - 0.5)


def trt_tau_minus(tau_plus: float, magic: float) -> float:
    """Odd-mode relaxation time of TRT for a magic parameter
    Lambda = (tau_plus - 1/2)(tau_minus - 1/2) (Ginzburg, Verhaeghe & d'Humieres 2008)."""
    return 0.5 + magic / (tau_plus - 0.5)


def bgk_magic(tau: float) -> float:
    """The magic parameter BGK implies: Lambda = (tau - 1/2)^2."""
    return (tau - 0.5) ** 2


def mach(speed: float) -> float:
    return speed / CS
