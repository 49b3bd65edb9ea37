"""Message definitions as rosbag2 stores them: the ``ros2msg`` text of a type with its
dependencies, and its RIHS01 type hash, read from the installed interface packages.

The definition is the type's .msg file, then, for each message type it uses (depth first, in
order of first use, each once), a line of 80 ``=``, ``MSG: pkg/Type`` and that type's .msg
(the layout of rosbag2's message definition cache, which mcap-ros2-support and rosbags
parse). The files are found under ``<prefix>/share/<pkg>/msg/`` of the ament prefixes
(``AMENT_PREFIX_PATH``, then this interpreter's prefix: the venv, where make installs
deploy_planner_msgs).
"""
from __future__ import annotations

import json
import os
import re
import sys
from functools import lru_cache
from pathlib import Path
from typing import List, NamedTuple, Tuple

from ._cdr import STRING_MSG, STRING_TYPE_HASH, TYPE_NAME

_PRIMITIVES = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
               "int32", "uint32", "int64", "uint64", "string", "wstring"}
_FIELD = re.compile(r"^\s*([A-Za-z][A-Za-z0-9_/]*)(?:<=\d+)?(?:\[[^\]]*\])?\s+[A-Za-z]")


class Definition(NamedTuple):
    """A message type as a bag records it."""

    name: str          # pkg/msg/Type
    text: str          # ros2msg definition with its dependencies
    type_hash: str     # RIHS01_...


class DefinitionError(LookupError):
    pass


def _prefixes() -> List[Path]:
    out = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    out.append(Path(sys.prefix))
    return out


def _split(name: str) -> Tuple[str, str]:
    parts = name.split("/")
    if len(parts) == 3 and parts[1] == "msg":
        return parts[0], parts[2]
    if len(parts) == 2:
        return parts[0], parts[1]
    raise DefinitionError(f"not a message type name: {name!r}")


def _file(pkg: str, typ: str, suffix: str) -> Path:
    for prefix in _prefixes():
        path = prefix / "share" / pkg / "msg" / f"{typ}{suffix}"
        if path.is_file():
            return path
    raise DefinitionError(f"{pkg}/msg/{typ}{suffix} not found under share/ of {', '.join(map(str, _prefixes()))}"
                          + ("; build the interfaces with make" if pkg == "deploy_planner_msgs" else ""))


def _dependencies(pkg: str, text: str) -> List[str]:
    out = []
    for line in text.splitlines():
        line = line.split("#", 1)[0]
        m = _FIELD.match(line)
        if m is None:  # (a constant's type is a primitive: skipped below)
            continue
        typ = m.group(1)
        if typ in _PRIMITIVES:
            continue
        if typ == "Header":
            typ = "std_msgs/Header"
        out.append(typ if "/" in typ else f"{pkg}/{typ}")
    return out


@lru_cache(maxsize=None)
def definition(name: str) -> Definition:
    """The Definition of ``pkg/msg/Type`` (DefinitionError if its files are not installed)."""
    if name == TYPE_NAME:
        return Definition(TYPE_NAME, STRING_MSG, STRING_TYPE_HASH)
    pkg, typ = _split(name)
    main = _file(pkg, typ, ".msg").read_text()
    parts, seen = [main], {f"{pkg}/{typ}"}

    def visit(p, text):
        for dep in _dependencies(p, text):
            if dep in seen:
                continue
            seen.add(dep)
            dpkg, dtyp = _split(dep)
            dtext = _file(dpkg, dtyp, ".msg").read_text()
            parts.append("=" * 80 + f"\nMSG: {dpkg}/{dtyp}\n" + dtext)
            visit(dpkg, dtext)

    visit(pkg, main)
    try:  # (no type descriptions before Jazzy: no hash, as rosbag2 then writes none)
        hashes = json.loads(_file(pkg, typ, ".json").read_text()).get("type_hashes", [])
    except DefinitionError:
        hashes = []
    full = f"{pkg}/msg/{typ}"
    type_hash = next((h["hash_string"] for h in hashes if h.get("type_name") == full), "")
    return Definition(full, "\n".join(p.rstrip("\n") for p in parts) + "\n", type_hash)
