"""Read-only scene data: a validated scene is frozen so that no value can change after the
checks that admitted it (solver/scene.py: Scene); `thaw` gives plain YAML data back."""
from __future__ import annotations

from collections.abc import Mapping


class Section(Mapping):
    """A read-only mapping of a validated scene (nested mappings are Sections, lists tuples)."""

    __slots__ = ("_data",)

    def __init__(self, data: Mapping):
        object.__setattr__(self, "_data", {k: freeze(v) for k, v in data.items()})

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is read-only: {name!r} cannot be set")

    def __getitem__(self, key):
        return self._data[key]

    def __iter__(self):
        return iter(self._data)

    def __len__(self):
        return len(self._data)

    def __copy__(self):
        return self  # read-only: a copy is the same thing

    def __deepcopy__(self, memo):
        return self

    def __reduce__(self):
        return type(self), (thaw(self),)

    def __repr__(self):
        return f"{type(self).__name__}({self._data!r})"


def freeze(x):
    """x with every mapping a Section and every list a tuple (scalars as they are)."""
    if isinstance(x, Mapping):
        return x if isinstance(x, Section) else Section(x)
    if isinstance(x, (list, tuple)):
        return tuple(freeze(v) for v in x)
    return x


def thaw(x):
    """Plain dicts and lists of (partly) frozen data: a deep copy, free to change."""
    if isinstance(x, Mapping):
        return {k: thaw(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [thaw(v) for v in x]
    return x
