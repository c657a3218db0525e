"""The layout of the datasets, read from config/schema/dataset.contract.yaml (the contract):
`variable` builds a variable with the contract's dimensions, units and long name; `problems`
and `require` check a dataset against it."""
from __future__ import annotations

import functools

import numpy as np
import xarray as xr

from ..config_root import CONFIG_DIR
from ..yamlio import read_yaml_file

CONTRACT = CONFIG_DIR / "schema" / "dataset.contract.yaml"


@functools.lru_cache(maxsize=None)
def contract(kind: str = "run") -> dict:
    """The contract of one kind of dataset ('run' or 'bed'): coordinates, variables, attributes."""
    return read_yaml_file(CONTRACT)["datasets"][kind]


def _spec(name: str, kind: str) -> dict:
    c = contract(kind)
    spec = c["coordinates"].get(name) or c["variables"].get(name)
    if spec is None:
        raise KeyError(f"{name!r} is not a {kind} dataset variable of the contract ({CONTRACT.name})")
    return spec


def variable(name: str, data, kind: str = "run") -> xr.Variable:
    """The contract's variable `name` holding data (its dims, units and long name)."""
    s = _spec(name, kind)
    return xr.Variable(tuple(s["dims"]), np.asarray(data), attrs={"units": s["units"], "long_name": s["long_name"]})


def _groups(spec: dict) -> list[str]:
    g = spec["group"]
    return g if isinstance(g, list) else [g]


def problems(ds: xr.Dataset, kind: str = "run") -> list[str]:
    """How ds departs from the contract: unknown variables, wrong dims, units or long names,
    groups present in part, missing attributes of a group that is present."""
    c = contract(kind)
    specs = {**c["coordinates"], **c["variables"]}
    out = []
    present = set()
    for name in ds.variables:
        s = specs.get(name)
        if s is None:
            out.append(f"{name!r} is not in the contract")
            continue
        if name in c["variables"]:
            present.update(_groups(s))  # a coordinate shared by groups does not make them present
        v = ds[name]
        if list(v.dims) != list(s["dims"]):
            out.append(f"{name!r} has dims {list(v.dims)}, the contract says {s['dims']}")
        for key in ("units", "long_name"):
            if v.attrs.get(key) != s[key]:
                out.append(f"{name!r} has {key} {v.attrs.get(key)!r}, the contract says {s[key]!r}")
    for name, s in specs.items():
        # a coordinate shared by several groups is required by each of them
        if name not in ds.variables and any(g in present for g in _groups(s)):
            out.append(f"{name!r} is missing (group {s['group']} is present)")
    for group, attrs in c.get("attributes", {}).items():
        if group in present:
            out += [f"attribute {a!r} is missing (group {group})" for a in attrs if a not in ds.attrs]
    return out


def require(ds: xr.Dataset, kind: str = "run", what: str = "dataset") -> xr.Dataset:
    """ds, or ValueError naming every departure from the contract."""
    found = problems(ds, kind)
    if found:
        raise ValueError(f"{what} does not keep to the dataset contract ({CONTRACT.name}): " + "; ".join(found))
    return ds
