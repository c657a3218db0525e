"""A few hundred generated bad scenes thrown at `check`: each is a shipped scene with one leaf made
invalid in a way no schema range can accept (NaN, an unknown key, a value of the wrong type, an
integer given with a fraction, a string outside an enum), and each must be refused with exit code
2 and a message that names the key."""
import contextlib
import io

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver.cli import main
from solver.config.schema import load_schema
from solver.scene import load_scene

SCENES = ("couette", "sphere_settling", "sphere_wall_shear")


def _leaves(node, schema, path=()):
    """(path, value, schema) of every scalar leaf of a filled scene, lists element by element."""
    if isinstance(node, dict):
        props = schema.get("properties", {})
        for k, v in node.items():
            yield from _leaves(v, props.get(k, {}), path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, schema.get("items", {}), path + (i,))
    else:
        yield path, node, schema


def _set(scene, path, value):
    node = scene
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


def _bad_value(value, schema, choice):
    """A value the leaf's schema cannot accept, and the text the refusal must contain."""
    if "enum" in schema:
        return "no-such-option", None
    kind = schema.get("type")
    if kind == "boolean" or isinstance(value, bool):
        return [1, 2], None
    if kind == "integer":
        return (float("nan"), 2.5, "seven")[choice % 3], None
    if kind == "number" or isinstance(value, float):
        return (float("nan"), "fast", [1.0])[choice % 3], None
    return {"nested": 1}, None


@st.composite
def bad_scenes(draw):
    name = draw(st.sampled_from(SCENES))
    scene = load_scene(name).as_dict()  # a loaded scene is read-only: break a copy
    schema = load_schema()
    leaves = [lf for lf in _leaves(scene, schema) if lf[0][0] not in ("name", "description")]
    path, value, sub = draw(st.sampled_from(leaves))
    if draw(st.booleans()) and isinstance(value, (int, float)) and not isinstance(value, bool):
        bad, _ = _bad_value(value, sub, draw(st.integers(0, 2)))
        _set(scene, path, bad)
        key = ".".join(map(str, path))
    elif len(path) > 1 and not isinstance(path[-1], int):
        section = ".".join(map(str, path[:-1]))
        node = scene
        for p in path[:-1]:
            node = node[p]
        if not isinstance(node, dict):
            bad, _ = _bad_value(value, sub, 0)
            _set(scene, path, bad)
            key = ".".join(map(str, path))
        else:
            node["zz_unknown"] = 1
            key = f"{section}.zz_unknown"
    else:
        bad, _ = _bad_value(value, sub, draw(st.integers(0, 2)))
        _set(scene, path, bad)
        key = ".".join(map(str, path))
    return scene, key


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(bad_scenes())
def test_every_generated_bad_scene_is_refused_by_its_key(tmp_path_factory, case):
    scene, key = case
    path = tmp_path_factory.mktemp("fuzz") / "s.yaml"
    path.write_text(yaml.safe_dump(scene, sort_keys=False))
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(["check", str(path)])
    assert code == 2, (key, err.getvalue())
    assert key in err.getvalue(), (key, err.getvalue())
