"""The command line's options and help text (solver/cli.py runs the commands). Kept apart so
that the workflow can tell a changed help string from a changed run: this file is no input of a
case run (workflow/plan.py: NOT_RUN_SOURCES); a default here that could change a dataset belongs
in the scene schema instead."""
from __future__ import annotations

import argparse

from .config.enums import Backend, DeltaKernel, FluidDtype, Scaling, values
from .config.schema import default_of
from .config.settings import Forcing


def _backend_option(parser):
    parser.add_argument("--backend", choices=values(Backend), default=None,
                        help="where to compute (the scene's run.backend; default: the scene's, cpu unless it says)")


def _budget_option(parser):
    parser.add_argument("--time-budget", type=float, metavar="SECONDS",
                        help="stop cleanly after this long (from the command's start) at the next checkpoint, "
                             "exit 3; the same command resumes (a cluster job's time limit less a margin)")


def _force_option(parser):
    parser.add_argument("--force", action="store_true", help="replace an existing output (refused otherwise)")


def _resume_option(parser):
    parser.add_argument("--resume-other-code", action="store_true",
                        help="resume a checkpoint that other solver code wrote (refused otherwise)")


def parser(description: str) -> argparse.ArgumentParser:
    f0 = Forcing.from_section()  # the scene schema's forcing defaults
    p = argparse.ArgumentParser(prog="python -m solver", description=description)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a scene and write its dataset (netCDF)")
    r.add_argument("scene", help="scene YAML file, or the name of a scene in config/scenes/")
    r.add_argument("-o", "--output", required=True, help="output netCDF file")
    _force_option(r)
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scene key, e.g. --set fluid.nu=0.05 (repeatable)")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.add_argument("--checkpoint", help="checkpoint file (default OUT.ckpt when the scene sets checkpoint.interval); "
                                        "a run finding one of its own scene resumes from it")
    _resume_option(r)
    _backend_option(r)
    _budget_option(r)
    c = sub.add_parser("check", help="validate a scene and print what it implies, without running")
    c.add_argument("scene")
    c.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    d = sub.add_parser("bed", help="generate a granular bed (fixed monolayer + poured spheres) as a dataset")
    d.add_argument("-o", "--output", required=True, help="output netCDF file")
    d.add_argument("--seed", type=int, help="random seed (independent seeds: independent beds)")
    d.add_argument("--layers", type=int, help="sphere layers more (+1, case B+) or less (-1, case B-)")
    d.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a key of config/bed.yaml, e.g. --set pour.friction=0.2")
    d.add_argument("--no-progress", action="store_true")
    k = sub.add_parser("calibrate", help="hydrodynamic-radius calibration: add an entry to config/calibration.yaml")
    k.add_argument("--a", type=float, required=True, help="target hydrodynamic radius (lattice spacings)")
    k.add_argument("--nu", type=float, default=0.1, help="kinematic viscosity (default 0.1, every profile's)")
    k.add_argument("--kernel", default=f0.kernel, choices=values(DeltaKernel))
    k.add_argument("--dtype", default=default_of("fluid.dtype"), choices=values(FluidDtype))
    k.add_argument("--box", type=float, default=4.0, help="box side in units of a (default 4)")
    k.add_argument("--iterations", type=int, default=f0.iterations,
                   help=f"direct-forcing iterations per step (default {f0.iterations})")
    k.add_argument("--spacing", type=float, default=f0.spacing, help=f"surface-point spacing (default {f0.spacing})")
    k.add_argument("--scaling", default=f0.scaling, choices=values(Scaling),
                   help=f"scale each point's correction by fraction / its row sum (default {f0.scaling})")
    k.add_argument("--fraction", type=float, default=f0.fraction,
                   help=f"fraction of the row-sum scaling (default {f0.fraction})")
    _backend_option(k)
    cs = sub.add_parser("case", help="run a case of the paper (config/cases.yaml) at a fidelity profile")
    cs.add_argument("case", help="case name, e.g. B")
    cs.add_argument("--profile", default="quick", help="profile of config/profiles.yaml (default quick)")
    cs.add_argument("-o", "--output", help="output netCDF file")
    cs.add_argument("--bed", help="bed dataset (default: made with the case's seed next to the output)")
    cs.add_argument("--lengths-of", metavar="PROFILE",
                    help="run for this profile's run lengths and sampling, with --profile's numerics")
    cs.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a key of the scene")
    cs.add_argument("--print-scene", action="store_true", help="print the scene YAML and exit")
    cs.add_argument("--no-progress", action="store_true")
    _backend_option(cs)
    _budget_option(cs)
    _resume_option(cs)
    _force_option(cs)
    lad = sub.add_parser("ladder", help="the error each fidelity profile carries: dense-array drag against Sangani-Acrivos")
    lad.add_argument("--profile", action="append", help="profile of config/profiles.yaml (repeatable; default all)")
    lad.add_argument("--no-variants", action="store_true", help="without the forcing variants of config/ladder.yaml")
    lad.add_argument("-o", "--output", help="also write the rows as CSV")
    lad.add_argument("--cost", action="store_true",
                     help="instead: the measured cost of every case at each profile (step timed per bed variant)")
    lad.add_argument("--steps", type=int, default=10, help="steps timed per bed variant with --cost (default 10)")
    lad.add_argument("--wall", action="store_true",
                     help="instead: drag and torque of a sphere resting on the wall in shear (O'Neill; Goldman, Cox & Brenner)")
    sm = sub.add_parser("stability", help="the stability map: probe runs along every axis (config/stability.yaml)")
    sm.add_argument("--axis", action="append", help="only this axis (repeatable): tau, mach, float32, density_ratio, "
                                                    "sphere_speed, lubrication, collisions, forcing")
    sm.add_argument("-o", "--output", help="write the rows as CSV (the stored map: book/measured/stability.csv)")
    sm.add_argument("--from", dest="source", metavar="CSV", help="read the rows of a stored map instead of running it")
    sm.add_argument("--envelope", nargs="?", const="config/envelope.yaml", metavar="YAML",
                    help="derive the limits the scene check enforces from the rows (default file: config/envelope.yaml)")
    sm.add_argument("--no-progress", action="store_true")
    b = sub.add_parser("bench", help="memory bandwidth and fluid MLUPS on the paper's grid")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    _backend_option(b)
    return p
