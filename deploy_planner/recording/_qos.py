"""``offered_qos_profiles`` text as rosbag2 (metadata version 9, Jazzy/Kilted) writes it.

rosbag2_storage's ``serialize_rclcpp_qos_vector`` emits a YAML sequence of
maps via yaml-cpp (``YAML::Dump``: block style, two-space indent, no final
newline) with keys in this order, policies as lower-case strings and
durations as ``{sec, nsec}``. :func:`dump_qos_profiles` reproduces that text;
:func:`parse_qos_profiles` reads it (and the integer enums of version <= 8).
"""
from __future__ import annotations

from typing import Any, Dict, List

import yaml

KEYS = ("history", "depth", "reliability", "durability", "deadline", "lifespan", "liveliness",
        "liveliness_lease_duration", "avoid_ros_namespace_conventions")
_DURATIONS = ("deadline", "lifespan", "liveliness_lease_duration")

# rmw enums of metadata version <= 8 (integers) -> the version 9 strings.
_V8 = {
    "history": {0: "system_default", 1: "keep_last", 2: "keep_all", 3: "unknown"},
    "reliability": {0: "system_default", 1: "reliable", 2: "best_effort", 3: "unknown",
                    4: "best_available"},
    "durability": {0: "system_default", 1: "transient_local", 2: "volatile", 3: "unknown",
                   4: "best_available"},
    "liveliness": {0: "system_default", 1: "automatic", 3: "manual_by_topic", 4: "unknown",
                   5: "best_available"},
}


def dump_qos_profiles(profiles: List[Dict[str, Any]]) -> str:
    """yaml-cpp style text of a list of QoS profile dicts (see msg_adapters.topics)."""
    lines = []
    for p in profiles:
        missing = [k for k in KEYS if k not in p]
        if missing:
            raise ValueError(f"QoS profile lacks {missing}")
        first = True
        for k in KEYS:
            lead = "- " if first else "  "
            first = False
            v = p[k]
            if k in _DURATIONS:
                lines.append(f"{lead}{k}:")
                lines.append(f"    sec: {int(v['sec'])}")
                lines.append(f"    nsec: {int(v['nsec'])}")
            elif isinstance(v, bool):
                lines.append(f"{lead}{k}: {'true' if v else 'false'}")
            else:
                lines.append(f"{lead}{k}: {v}")
    return "\n".join(lines)


def parse_qos_profiles(text: str) -> List[Dict[str, Any]]:
    """QoS profile dicts of an ``offered_qos_profiles`` text ('' -> [])."""
    if not text:
        return []
    items = yaml.safe_load(text)
    if not isinstance(items, list):
        raise ValueError("offered_qos_profiles is not a YAML sequence")
    out = []
    for item in items:
        p = {k: item[k] for k in KEYS}
        for k, table in _V8.items():
            if isinstance(p[k], int) and not isinstance(p[k], bool):
                p[k] = table.get(p[k], "unknown")
        out.append(p)
    return out
