"""Nested settings (the constraints' ``optimiser`` tree) <-> ``rcl_interfaces/Parameter`` lists.

One parameter per leaf, named by the dotted path of its keys (``mopso.n_particles``). Types:
None -> PARAMETER_NOT_SET, bool, int, float, str, and lists of one of them; a list of numbers
with a None in it (``paco.limits: [null, 500]``) is a double array with NaN for the None. An
empty mapping has no leaf and is left out (it means what its absence means).
"""
from __future__ import annotations

import math
from typing import Any, Dict, List

from .._tree import MAX_DEPTH
from ..errors import DecodeError

#: Most levels of a setting name: the document's nesting limit less the levels above the settings.
MAX_LEVELS = MAX_DEPTH - 2

NOT_SET, BOOL, INTEGER, DOUBLE, STRING = 0, 1, 2, 3, 4
BYTE_ARRAY, BOOL_ARRAY, INTEGER_ARRAY, DOUBLE_ARRAY, STRING_ARRAY = 5, 6, 7, 8, 9


def _leaves(tree: Dict[str, Any], prefix: str = ""):
    for key, value in tree.items():
        name = f"{prefix}{key}"
        if "." in str(key):
            raise ValueError(f"setting key {name!r} holds a '.', which names a level")
        if isinstance(value, dict):
            yield from _leaves(value, name + ".")
        else:
            yield name, value


def to_parameters(tree: Dict[str, Any]) -> List[Any]:
    """Parameters of a nested mapping (ValueError for a value no parameter type holds)."""
    from rcl_interfaces.msg import Parameter, ParameterValue

    out = []
    for name, value in _leaves(tree):
        v = ParameterValue()
        if value is None:
            v.type = NOT_SET
        elif isinstance(value, bool):
            v.type, v.bool_value = BOOL, value
        elif isinstance(value, int):
            v.type, v.integer_value = INTEGER, value
        elif isinstance(value, float):
            v.type, v.double_value = DOUBLE, value
        elif isinstance(value, str):
            v.type, v.string_value = STRING, value
        elif isinstance(value, (list, tuple)):
            kinds = {type(x) for x in value}
            if not value or kinds == {str}:
                v.type, v.string_array_value = STRING_ARRAY, list(value)
            elif kinds == {bool}:
                v.type, v.bool_array_value = BOOL_ARRAY, list(value)
            elif kinds == {int}:
                v.type, v.integer_array_value = INTEGER_ARRAY, list(value)
            elif kinds <= {int, float, type(None)}:
                v.type = DOUBLE_ARRAY
                v.double_array_value = [math.nan if x is None else float(x) for x in value]
            else:
                raise ValueError(f"setting {name!r}: a list of {sorted(k.__name__ for k in kinds)} "
                                 "has no parameter type")
        else:
            raise ValueError(f"setting {name!r}: a {type(value).__name__} has no parameter type")
        out.append(Parameter(name=name, value=v))
    return out


def _value(path: str, v) -> Any:
    t = int(v.type)
    if t == NOT_SET:
        return None
    if t == BOOL:
        return bool(v.bool_value)
    if t == INTEGER:
        return int(v.integer_value)
    if t == DOUBLE:
        return float(v.double_value)
    if t == STRING:
        return str(v.string_value)
    if t == BOOL_ARRAY:
        return [bool(x) for x in v.bool_array_value]
    if t == INTEGER_ARRAY:
        return [int(x) for x in v.integer_array_value]
    if t == DOUBLE_ARRAY:
        return [None if math.isnan(x) else float(x) for x in v.double_array_value]
    if t == STRING_ARRAY:
        return [str(x) for x in v.string_array_value]
    raise DecodeError(f"{path}.value.type", f"parameter type {t} is not used in settings "
                      "(bool, integer, double, string or an array of one of them)")


def from_parameters(path: str, params) -> Dict[str, Any]:
    """The nested mapping of a parameter list (DecodeError at ``path[k]`` for a bad name, a
    repeated one or one that is both a value and a level)."""
    tree: Dict[str, Any] = {}
    for k, p in enumerate(params):
        name = str(p.name)
        keys = name.split(".", MAX_LEVELS)
        if len(keys) > MAX_LEVELS:
            raise DecodeError(f"{path}[{k}].name", f"setting name {name[:64]!r}... has more than "
                              f"{MAX_LEVELS} levels")
        if not all(keys):
            raise DecodeError(f"{path}[{k}].name", f"{name[:64]!r} is not a dotted setting name")
        node = tree
        for depth, key in enumerate(keys[:-1]):
            level = ".".join(keys[:depth + 1])
            if key in node and not isinstance(node[key], dict):
                raise DecodeError(f"{path}[{k}].name", f"{level!r} is set as a value and used as a level")
            node = node.setdefault(key, {})
        if keys[-1] in node:
            what = "a level" if isinstance(node[keys[-1]], dict) else "given twice"
            raise DecodeError(f"{path}[{k}].name", f"setting {name[:64]!r} is {what}")
        node[keys[-1]] = _value(f"{path}[{k}]", p.value)
    return tree
