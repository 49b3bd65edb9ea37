"""YAML front end for the console: the same documents as the JSON, written as YAML.

Loading uses a safe loader with two changes that keep YAML within JSON's data
model: timestamps stay strings (``start_epoch: 2026-01-01T00:00:00Z`` is the
string, not a datetime) and duplicate keys are reported (PyYAML keeps the
last). ``.nan``/``.inf``, non-string keys and other non-JSON values are then
rejected by the same checks as JSON, with their path.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Optional, Union

import yaml

from ._tree import MAX_DOCUMENT_CHARS
from .codec import decode_tree, encode_doc
from .errors import DecodeError


_BASE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml parser when available


class _StrictLoader(_BASE_LOADER):
    """SafeLoader without implicit timestamps, flagging duplicate keys."""


_StrictLoader.yaml_implicit_resolvers = {
    ch: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:timestamp"]
    for ch, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


class _DuplicateKey(Exception):
    def __init__(self, key, mark):
        self.key = key
        self.mark = mark


def _construct_mapping(loader, node, deep=False):
    loader.flatten_mapping(node)
    out = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        try:
            dup = key in out
        except TypeError:  # unhashable key (e.g. a list); let check_tree reject it
            dup = False
        if dup:
            raise _DuplicateKey(key, key_node.start_mark)
        out[key] = loader.construct_object(value_node, deep=True)
    return out


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def parse_yaml(text: str, max_chars: int = MAX_DOCUMENT_CHARS) -> Any:
    """Parse YAML text into a JSON-like tree; DecodeError at ``$`` if it is not YAML."""
    if len(text) > max_chars:
        raise DecodeError("$", f"document of {len(text)} characters exceeds the limit of {max_chars}")
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except _DuplicateKey as exc:
        raise DecodeError("$", f"duplicate key {exc.key!r} at line {exc.mark.line + 1}") from None
    except yaml.YAMLError as exc:
        where = getattr(exc, "problem_mark", None)
        at = f" at line {where.line + 1} column {where.column + 1}" if where else ""
        raise DecodeError("$", f"malformed YAML: {getattr(exc, 'problem', exc)}{at}") from None
    except (RecursionError, TypeError, ValueError) as exc:
        raise DecodeError("$", f"malformed YAML: {exc}") from None


def load_yaml(path: Union[str, Path], expected: Optional[str] = None) -> Any:
    """Decode the YAML document at ``path`` (any schema, or only ``expected``)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise DecodeError("$", f"not UTF-8 text: {exc.reason}") from None
    return decode_tree(parse_yaml(text), expected)


def load_manifest_yaml(path):
    """Manifest from a manifest@1 YAML file."""
    return load_yaml(path, "manifest")


def load_constraints_yaml(path):
    """Constraints from a constraints@1 YAML file."""
    return load_yaml(path, "constraints")


def load_select_yaml(path):
    """Selection from a select@1 YAML file."""
    return load_yaml(path, "select")


def dump_yaml(obj: Any) -> str:
    """YAML text of a domain/wire object, in the same structure as its JSON."""
    # allow_unicode=False: PyYAML would emit U+0085 (NEL) raw, which YAML reads as a line break.
    return yaml.safe_dump(encode_doc(obj), sort_keys=False, allow_unicode=False)


__all__ = ["parse_yaml", "load_yaml", "load_manifest_yaml", "load_constraints_yaml",
           "load_select_yaml", "dump_yaml"]
