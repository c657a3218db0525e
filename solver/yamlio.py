"""Reading and writing YAML the way every config file of the project is read (a bottom module:
the config readers and the dataset contract both use it)."""
from __future__ import annotations

import re

import yaml


# libyaml's parser where PyYAML was built with it (the wheels are): the same documents, the same
# resolver and constructor (they are Python either way), about ten times faster to parse, which
# is most of the time a scene takes to build from the config files
_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_Base):
    """YAML loader that reads 1e-5 as a number (YAML 1.2), where PyYAML's 1.1 rules need 1.0e-5,
    and refuses a key given twice in one mapping (PyYAML keeps the last silently)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in seen:
                raise yaml.constructor.ConstructorError(None, None, f"duplicate key {key!r}", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                |\.[0-9_]+(?:[eE][-+][0-9]+)?
                |[-+]?\.(?:inf|Inf|INF)
                |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))

YAMLError = yaml.YAMLError


def read_yaml(text_or_stream):
    return yaml.load(text_or_stream, Loader=_Loader)


def read_yaml_file(path):
    with open(path) as fh:
        return read_yaml(fh)


def dump_yaml(data: dict) -> str:
    """Block-style YAML in the order of the keys (how scenes are stored in datasets)."""
    return yaml.safe_dump(data, sort_keys=False)
