"""python -m analysis.figures N -o PREFIX CASE=PATH ...: make figure N from the case datasets."""
import argparse
import sys

from . import FIGURES, catalogue


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m analysis.figures")
    p.add_argument("number", type=int, choices=sorted(FIGURES))
    p.add_argument("-o", "--output", required=True, help="output prefix (PREFIX.png, .pdf, .json)")
    p.add_argument("inputs", nargs="*", metavar="CASE=PATH")
    args = p.parse_intermixed_args(argv)
    paths = dict(s.split("=", 1) for s in args.inputs)
    mod = FIGURES[args.number]
    missing = [c for c in catalogue()[args.number].cases if c not in paths]
    if missing:
        print(f"error: figure {args.number} needs datasets of {', '.join(missing)}", file=sys.stderr)
        return 2
    mod.make(paths, args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
