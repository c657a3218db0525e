"""Particle-resolved simulation of granular bed erosion by laminar shear flow
(a reproduction of J. J. Derksen, Phys. Fluids 23, 113303 (2011)).

Lattice units everywhere inside the solver. `python -m solver --help` lists the commands."""
__version__ = "0.1.0"
