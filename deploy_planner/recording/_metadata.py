"""rosbag2 bag metadata (version 9): the ``rosbag2`` MCAP metadata record and metadata.yaml.

rosbag2_storage_mcap stores ``YAML::Dump`` of the BagMetadata under the key
``serialized_metadata`` of a metadata record named ``rosbag2``; the same map,
under ``rosbag2_bagfile_information``, is a bag directory's metadata.yaml.
Field order follows rosbag2_storage's YAML encoder.
"""
from __future__ import annotations

from typing import Any, Dict, Iterable, Optional

import yaml

from ._cdr import MESSAGE_ENCODING, STRING_TYPE_HASH, TYPE_NAME

VERSION = 9
RECORD_NAME = "rosbag2"
RECORD_KEY = "serialized_metadata"


def bag_metadata(file_name: str, topics: Iterable[Dict[str, Any]], start_ns: Optional[int],
                 end_ns: Optional[int], ros_distro: str = "",
                 custom_data: Optional[Dict[str, str]] = None) -> Dict[str, Any]:
    """BagMetadata map of a single-file MCAP bag.

    ``topics``: dicts with ``name``, ``qos`` (list of profile dicts), ``count`` and optionally
    ``type`` and ``type_hash`` (default: std_msgs/msg/String's).
    """
    topics = list(topics)
    count = sum(t["count"] for t in topics)
    start = int(start_ns) if count else 0
    duration = int(end_ns - start_ns) if count else 0
    return {
        "version": VERSION,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": count,
        "topics_with_message_count": [{
            "topic_metadata": {
                "name": t["name"], "type": t.get("type", TYPE_NAME), "serialization_format": MESSAGE_ENCODING,
                "offered_qos_profiles": list(t["qos"]),
                "type_description_hash": t.get("type_hash", STRING_TYPE_HASH),
            },
            "message_count": t["count"],
        } for t in topics],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [file_name],
        "files": [{"path": file_name, "starting_time": {"nanoseconds_since_epoch": start},
                   "duration": {"nanoseconds": duration}, "message_count": count}],
        "custom_data": dict(custom_data or {}),
        "ros_distro": ros_distro,
    }


def dump(meta: Dict[str, Any]) -> str:
    """YAML text of a BagMetadata map (the ``serialized_metadata`` value)."""
    return yaml.safe_dump(meta, sort_keys=False, default_flow_style=False)


def dump_metadata_yaml(meta: Dict[str, Any]) -> str:
    """Text of a bag directory's metadata.yaml."""
    return yaml.safe_dump({"rosbag2_bagfile_information": meta}, sort_keys=False,
                          default_flow_style=False)


def load(text: str) -> Dict[str, Any]:
    meta = yaml.safe_load(text)
    if not isinstance(meta, dict) or "version" not in meta:
        raise ValueError("not a rosbag2 BagMetadata map")
    return meta
