"""Command line: python -m solver run | check | bed | calibrate | case | ladder | stability | bench.

Exit codes: 0 success, 2 bad input (a refused scene), 3 stopped at its --time-budget after a
checkpoint (the same command resumes), 1 anything else. Errors are printed as one
line; set DERKSEN_DEBUG=1 for the traceback.

Each command imports what it runs inside its own function: `check` then never loads numba or
compiles a kernel, and a refused scene answers in well under a second.
"""
from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

from .cli_parser import parser
from .config.schema import default_of
from .config.settings import Forcing
from .errors import SceneError


STARTED = time.monotonic()  # the command's start: a time budget counts its start-up too


def _backend_set(args) -> list[str]:
    """--backend as the scene override it is (refused like any scene key, before any step)."""
    return [f"run.backend={args.backend}"] if getattr(args, "backend", None) else []


def _backend_or_default(args) -> str:
    """A command without a scene (bench, calibrate): --backend or the scene schema's run.backend
    (an unavailable one is refused when the command first asks for it: backends.get_backend)."""
    return args.backend or default_of("run.backend")


def _partial_path(out: Path) -> Path:
    return out.with_name(out.stem + ".partial" + out.suffix)


def _print_warnings(scene: dict, stream=None) -> None:
    from .scene import scene_warnings

    for w in scene_warnings(scene):
        print(f"warning: {w}", file=stream or sys.stderr)


def _check_outputs(outputs: dict, inputs: list, replace: bool = False) -> None:
    """Every path a command will write, checked before its first step: not a directory, in a
    directory that exists and is writable, distinct from each other and from the run's inputs
    (the scene file, the bed); the first (the output) not there already unless `replace`
    (--force); refused by option name (exit 2)."""
    seen = {}
    ins = {Path(i).resolve() for i in inputs}
    for opt, path in outputs.items():
        path = Path(path)
        real = path.resolve()
        if path.is_dir():
            raise SceneError(f"{opt} {path} is a directory; name a file")
        parent = real.parent
        if not parent.is_dir():
            raise SceneError(f"{opt} {path}: the directory {parent} does not exist")
        try:  # the writer makes a temporary file beside the output and renames it: try that
            tempfile.NamedTemporaryFile(dir=parent, prefix=".probe-").close()
        except OSError as exc:
            raise SceneError(f"{opt} {path} cannot be written: {exc.strerror or exc}") from None
        if real in ins:
            raise SceneError(f"{opt} {path} is an input of the run; name another file")
        if real in seen:
            raise SceneError(f"{opt} {path} is also {seen[real]}; name another file")
        if not seen and path.exists() and not replace:
            raise SceneError(f"{opt} {path} exists; --force replaces it")
        seen[real] = opt


def cmd_run(args) -> int:
    from .scene import load_scene

    scene = load_scene(args.scene, args.set + _backend_set(args))
    inputs = [args.scene] if Path(args.scene).is_file() else []
    return run_to_file(scene, Path(args.output), checkpoint=args.checkpoint, inputs=inputs, replace=args.force,
                       budget=args.time_budget, progress=not args.no_progress,
                       resume_other_code=args.resume_other_code)


def run_to_file(scene: dict, out: Path, *, checkpoint: str | None = None, inputs=(), replace: bool = False,
                budget: float | None = None, progress: bool = True, resume_other_code: bool = False,
                attrs: dict | None = None) -> int:
    """Run a validated scene into the dataset `out` (atomically, under its lock), checkpointing
    where the scene says (to `checkpoint`, default OUT.ckpt) and stopping at a checkpoint once
    `budget` seconds have passed; attrs join the dataset's. The exit code of `run` and `case`."""
    from .contract.files import output_lock

    _print_warnings(scene)
    if checkpoint and not scene["checkpoint"]["interval"]:
        raise SceneError(f"--checkpoint {checkpoint}: the scene writes no checkpoints (checkpoint.interval = 0); "
                         f"set --set checkpoint.interval=STEPS")
    cp = checkpoint or (str(out) + ".ckpt" if scene["checkpoint"]["interval"] else None)
    inputs = list(inputs) + ([p["bed"]["path"]] if (p := scene.get("particles")) and p.get("bed") else [])
    _check_outputs({"-o/--output": out, **({"--checkpoint": Path(cp)} if cp else {})}, inputs, replace=replace)
    if budget is not None and not budget >= 0:
        raise SceneError(f"--time-budget {budget}: allowed: seconds >= 0")
    if budget is not None and not cp:
        raise SceneError("--time-budget needs checkpoints: set checkpoint.interval (or --checkpoint)")
    try:
        with output_lock(out):
            return _run_and_write(scene, out, cp, budget, progress, resume_other_code, attrs or {})
    except BlockingIOError:
        raise SceneError(f"-o/--output {out}: another run is writing it (it holds {out}.lock)") from None


def _run_and_write(scene, out, cp, budget, progress, resume_other_code, attrs) -> int:
    from .contract.files import write_netcdf
    from .errors import InstabilityError, TimeBudgetExhausted
    from .run.checkpoint import remove
    from .run.loop import run_scene

    try:
        ds = run_scene(scene, progress=progress, checkpoint_path=cp,
                       deadline=None if budget is None else STARTED + budget, resume_other_code=resume_other_code)
    except TimeBudgetExhausted as exc:
        print(f"stopped: {exc}; run the same command again to resume", file=sys.stderr)
        return 3
    except InstabilityError as exc:
        if exc.partial is not None:
            write_netcdf(exc.partial, _partial_path(out))
            print(f"error: {exc}; what was recorded is in {_partial_path(out)}", file=sys.stderr)
        else:
            print(f"error: {exc}", file=sys.stderr)
        return 1
    ds.attrs.update(attrs)
    write_netcdf(ds, out)
    if not scene["checkpoint"]["keep_final"]:
        remove(cp)
    print(f"wrote {out} ({ds.attrs['steps_done']} steps, {float(ds['mlups']):.1f} MLUPS)")
    return 0


def _bed_height(path) -> float:
    """The bed height of a bed dataset (python -m solver bed), or a refusal that names the file."""
    from .particles.layout import read_bed

    if not Path(path).is_file():
        raise SceneError(f"--bed {path}: no such file (make one with python -m solver bed -o {path})")
    try:
        # the read load_scene makes of the same file for the spheres (read once per content)
        return float(read_bed(path, 1.0).attrs["bed_height"])
    except (KeyError, AttributeError):  # no bed_height, or no sphere variables
        raise SceneError(f"--bed {path} is not a bed dataset (no bed_height or no spheres: make one with "
                         "python -m solver bed)") from None
    except (OSError, ValueError, RuntimeError) as exc:
        raise SceneError(f"--bed {path} cannot be read as netCDF ({' '.join(str(exc).split())})") from None


def cmd_case(args) -> int:
    from .cases import bed_config_overrides, case_scene, get, load_cases, load_profiles
    from .contract.files import write_netcdf
    from .particles.bed import generate, load_bed_config
    from .scene import dump_scene, load_scene

    if not args.print_scene and not args.output:
        raise SceneError("case: give -o OUT.nc (or --print-scene)")
    case = get(args.case, load_cases(), "case")
    prof = get(args.profile, load_profiles(), "profile")
    if args.lengths_of:
        get(args.lengths_of, load_profiles(), "profile")  # refused before anything is written
    out = args.output or "case.nc"
    if args.output:
        _check_outputs({"-o/--output": Path(out)}, [args.bed] if args.bed else [], replace=args.force)
    bed, h = args.bed, None
    if bed is None:  # the case's own bed, made once next to the output (in memory for --print-scene)
        bed = str(Path(out).with_name(Path(out).stem + ".bed.nc"))
        if not Path(bed).exists():
            made = generate(load_bed_config(bed_config_overrides(case, prof)), progress=not args.no_progress)
            if args.print_scene:
                h = float(made.attrs["bed_height"])
            else:
                write_netcdf(made, bed)
    h = _bed_height(bed) if h is None else h
    scene = load_scene(case_scene(args.case, args.profile, bed, h, args.lengths_of), args.set + _backend_set(args))
    if args.print_scene:
        print(dump_scene(scene), end="")
        return 0
    attrs = {"case": case.get("same_as", args.case), "profile": args.profile, "bed": bed,
             "theta_target": case["theta"], "Re_target": case["Re"]}
    if args.lengths_of:
        attrs["lengths_of"] = args.lengths_of
    return run_to_file(scene, Path(out), replace=args.force, budget=args.time_budget, progress=not args.no_progress,
                       resume_other_code=args.resume_other_code, attrs=attrs)


def cmd_check(args) -> int:
    from .scene import load_scene, scene_info

    scene = load_scene(args.scene, args.set)
    info = scene_info(scene)
    d = scene["domain"]
    print(f"scene {scene['name']}: runnable")
    print(f"  cells        {d['nx']} x {d['ny']} x {d['nz']} = {info.cells}")
    print(f"  steps        {info.steps}")
    print(f"  tau          {info.tau:.6g} (tau_minus {info.tau_minus:.6g}, Lambda {info.magic:.6g}, "
          f"{scene['fluid']['collision']})")
    print(f"  Mach (max)   {info.mach_expected:.3g}  [{info.mach_source}; limit {scene['limits']['mach_max']}]")
    print(f"  memory       {info.memory_bytes / 2**20:.1f} MiB ({scene['fluid']['dtype']})")
    _print_warnings(scene, sys.stdout)
    p = scene.get("particles")
    if p:
        from .calibration.table import a_g_for_scene
        from .config.enums import SphereKind
        from .particles.layout import sphere_list
        from .surface import point_count

        kinds = [SphereKind.parse(k) for k in sphere_list(scene)[3]]
        forcing = Forcing.of_scene(scene)
        a_g = a_g_for_scene(scene)
        n_pts = point_count(a_g, forcing.spacing)
        counts = ", ".join(f"{kinds.count(k)} {k.label}" for k in SphereKind if kinds.count(k))
        print(f"  spheres      {len(kinds)} ({counts}); a = {p['radius']:g}, a_g = {a_g:.4f}, "
              f"{n_pts} surface points each, {forcing.describe()}")
        on = [m for m in ("collisions", "lubrication") if p[m]["enabled"]]
        print(f"  particle models  {', '.join(on) if on else 'none besides the fluid coupling'}; "
              f"density ratio {p['density_ratio']:g}, gravity {p['gravity']}")
    return 0


def cmd_bed(args) -> int:
    from .contract.files import write_netcdf
    from .particles.bed import generate, load_bed_config

    sets = list(args.set)
    if args.seed is not None:
        sets.append(f"seed={args.seed}")
    if args.layers is not None:
        sets.append(f"extra_layers={args.layers}")
    ds = generate(load_bed_config(sets), progress=not args.no_progress)
    write_netcdf(ds, args.output)
    a = ds.attrs
    print(f"wrote {args.output}: {a['n_fixed']} fixed + {a['n_mobile']} mobile spheres, sigma {a['sigma']:.3f}, "
          f"phi {a['phi_envelope']:.3f} (envelope; {a['phi']:.3f} to the mean top), bed height {a['bed_height']:.2f} a, z_rms {a['z_rms']:.2f} a")
    return 0


def cmd_calibrate(args) -> int:
    from .calibration.measure import calibrate
    from .calibration.table import add_entry, calibrate_command

    # the forcing options go through the scene schema's particles.ibm section: same ranges, same refusals
    forcing = Forcing.from_section({"kernel": args.kernel, "iterations": args.iterations, "spacing": args.spacing,
                                    "scaling": args.scaling, "fraction": args.fraction})
    bad = [f"--a {args.a}: allowed: a finite radius >= 1 lattice spacing" for _ in [0] if not 1.0 <= args.a < 1e3]
    bad += [f"--nu {args.nu}: allowed: a finite viscosity > 0 (tau = 3 nu + 1/2 > 1/2)" for _ in [0]
            if not 0.0 < args.nu < 1e3]
    bad += [f"--box {args.box}: allowed: a box side > 2 (in radii: the array's spheres must not overlap)" for _ in [0]
            if not 2.0 < args.box < 1e3]
    if bad:
        raise SceneError(bad)
    m = calibrate(args.a, args.nu, args.dtype, forcing, args.box, backend=_backend_or_default(args))
    add_entry(m, calibrate_command(args.a, args.nu, args.dtype, forcing, box=args.box))
    print(f"a = {m['a']:.4f} for a_g = {m['a_g']:.4f} (a - a_g = {m['a'] - m['a_g']:.4f}); "
          f"no-slip residual {100 * m['residual_over_U']:.2f}% of U; written to config/calibration.yaml")
    return 0


def cmd_ladder(args) -> int:
    from .cases import get, load_profiles
    from .ladder import case_costs, format_costs, format_rows, format_wall_rows, rung_errors, wall_errors

    profiles = load_profiles()
    if args.profile:
        profiles = {n: get(n, profiles, "profile") for n in args.profile}
    if args.cost:
        rows = []
        for name in profiles:
            part = case_costs(name, steps=args.steps, progress=print)
            print(format_costs(part))
            rows += part
    elif args.wall:
        rows = wall_errors(profiles, variants=not args.no_variants, progress=print)
        print(format_wall_rows(rows))
    else:
        rows = rung_errors(profiles, variants=not args.no_variants)
        print(format_rows(rows))
    if args.output:
        from .contract.files import write_csv

        write_csv(rows, args.output)
    return 0


def cmd_stability(args) -> int:
    from .contract.files import write_csv, write_text
    from .yamlio import dump_yaml
    from .envelope import ENVELOPE, derive, read_rows
    from .stability.map import format_rows, load_settings, run_map

    cfg = load_settings()
    if args.source:
        rows = read_rows(args.source)
    else:
        rows = run_map(cfg, axes=args.axis, progress=not args.no_progress)
        print(format_rows(rows))
    if args.output:
        write_csv(rows, args.output)
    if args.envelope:
        if args.axis:
            raise SceneError("--envelope needs the whole map (no --axis)")
        head = ("# The measured stability envelope: derived by `python -m solver stability --envelope` from the map's\n"
                "# rows (book/measured/stability.csv) and the levels of config/stability.yaml (solver/envelope.py).\n"
                "# Do not edit: rerun the map, or derive again from its CSV (--from). Lattice units.\n")
        target = ENVELOPE if args.envelope == "config/envelope.yaml" else Path(args.envelope)
        write_text(head + dump_yaml(derive(rows, cfg["levels"])), target)
        print(f"wrote {target}")
    return 0


def main(argv=None) -> int:
    args = parser(__doc__.splitlines()[0]).parse_args(argv)
    try:
        if args.command == "run":
            return cmd_run(args)
        if args.command == "check":
            return cmd_check(args)
        if args.command == "bed":
            return cmd_bed(args)
        if args.command == "calibrate":
            return cmd_calibrate(args)
        if args.command == "case":
            return cmd_case(args)
        if args.command == "ladder":
            return cmd_ladder(args)
        if args.command == "stability":
            return cmd_stability(args)
        if args.command == "bench":
            from .bench import main as bench_main

            return bench_main(_backend_or_default(args), args.json)
    except SceneError as exc:
        print("error: refused: " + "; ".join(exc.problems), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 1
    except Exception as exc:  # one clear line, not a traceback
        if os.environ.get("DERKSEN_DEBUG"):
            raise
        print(f"error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    return 1
