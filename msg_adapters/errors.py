"""The one exception every decoder raises, and JSON-path formatting."""
from __future__ import annotations

import re
from typing import Iterable, Optional, Union

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")

PathPart = Union[str, int]


class DecodeError(ValueError):
    """A wire document was rejected.

    ``path`` is the JSON path of the offending field (``$`` for the whole
    document, e.g. ``$.satellites[3].orbit.e``), ``reason`` says why, and
    ``schema`` is the document's ``schema`` string when it could be read
    (None otherwise).
    """

    def __init__(self, path: str, reason: str, schema: Optional[str] = None):
        super().__init__(f"{path}: {reason}")
        self.path = path
        self.reason = reason
        self.schema = schema


def format_path(parts: Iterable[PathPart], root: str = "$") -> str:
    """JSON path of a sequence of keys and indices: ``["a", 0, "b-c"]`` -> ``$.a[0]["b-c"]``."""
    out = [root]
    for p in parts:
        if isinstance(p, int):
            out.append(f"[{p}]")
        elif _IDENT.match(p):
            out.append(f".{p}")
        else:
            out.append("[" + _quote(p) + "]")
    return "".join(out)


def join_path(base: str, relative: str) -> str:
    """Append a dotted field path of the domain layer (``satellites[0].orbit.a``) to ``base``."""
    if not relative:
        return base
    if relative.startswith("["):
        return base + relative
    return base + "." + relative


def _quote(key: str) -> str:
    import json

    return json.dumps(key)
