"""python -m analysis case DATASET -o NUMBERS.json | numbers JSON... -o numbers.csv [--costs costs.csv]
| trade VARIANT=DATASET... -o trade.csv --figure trade.png --series kstar.csv
| steady CASE=DATASET... -o DIR [--machine TEXT] [--motion CASE...] [--animation] [--keep DIR]"""
import argparse
import sys

import xarray as xr

from solver.contract.files import write_json
from solver.contract.layout import require

from .numbers import case_numbers, cost_table, load_case_numbers, numbers_table, write_table


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m analysis")
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("case", help="the numbers of one case dataset, as JSON")
    c.add_argument("dataset")
    c.add_argument("-o", "--output", required=True)
    n = sub.add_parser("numbers", help="our numbers beside the paper's, as CSV")
    n.add_argument("inputs", nargs="+", help="per-case JSON files (named CASE.json)")
    n.add_argument("-o", "--output", required=True)
    n.add_argument("--costs", help="also write what each run cost (steps, wall time, ms per step, MLUPS) as CSV")
    t = sub.add_parser("trade", help="speed against accuracy: cases at each rung and variant (config/trade.yaml)")
    t.add_argument("inputs", nargs="+", metavar="VARIANT=DATASET")
    t.add_argument("-o", "--output", required=True)
    t.add_argument("--figure", help="also draw the error against the cost (PNG)")
    t.add_argument("--series", help="also write <k_p*>(t) of every run (CSV)")
    st = sub.add_parser("steady", help="the compact results of a stationary rung (analysis/steady.py)")
    st.add_argument("inputs", nargs="+", metavar="CASE=DATASET")
    st.add_argument("-o", "--output", required=True, help="folder (book/measured/steady/ holds the stored one)")
    st.add_argument("--machine", help="the machine, for datasets that do not record it")
    st.add_argument("--motion", nargs="*", default=["B"], metavar="CASE",
                    help="the cases whose bed in motion is stored (motion_<profile>_<case>.npz; default B)")
    st.add_argument("--animation", action="store_true", help="also draw them (motion_<profile>_<case>.gif)")
    st.add_argument("--keep", metavar="DIR", help="a folder of this command whose runs not given here stay as it has them")
    args = p.parse_args(argv)
    if args.command == "trade":
        return _trade(args)
    if args.command == "steady":
        return _steady(args)
    if args.command == "case":
        with xr.open_dataset(args.dataset) as ds:
            ds = require(ds.load(), what=args.dataset)
        write_json(case_numbers(ds), args.output)
        return 0
    per_case = load_case_numbers(args.inputs)
    write_table(numbers_table(per_case), args.output)
    if args.costs:
        write_table(cost_table(per_case), args.costs)
    return 0


def _trade(args) -> int:
    from .trade import k_star_series, trade_figure, trade_table

    data = []
    for spec in args.inputs:
        variant, path = spec.split("=", 1)
        with xr.open_dataset(path) as ds:
            data.append((variant, require(ds.load(), what=path)))
    rows = trade_table(data)
    write_table(rows, args.output)
    if args.series:
        write_table(k_star_series(data), args.series)
    if args.figure:
        trade_figure(rows, args.figure)
    return 0


def _steady(args) -> int:
    from pathlib import Path

    from .steady import write_steady

    data = {}
    for spec in args.inputs:
        name, path = spec.split("=", 1)
        with xr.open_dataset(path) as ds:
            data[name] = require(ds.load(), what=path)
    for path in write_steady(data, Path(args.output), args.machine, motion_cases=args.motion, keep=args.keep,
                             animation=args.animation):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
