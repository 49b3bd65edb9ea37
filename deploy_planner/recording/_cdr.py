"""CDR (XCDR1, as rmw_fastrtps writes it) of ``std_msgs/msg/String``, and its schema text.

A serialised String is the 4-byte encapsulation header (``00 01`` = CDR
little endian, two option bytes), a uint32 length counting the terminating
NUL, the UTF-8 bytes and the NUL; there is no trailing padding (checked
against ``rclpy.serialization.serialize_message``).
"""
from __future__ import annotations

import struct

TYPE_NAME = "std_msgs/msg/String"
SCHEMA_ENCODING = "ros2msg"
MESSAGE_ENCODING = "cdr"

#: std_msgs/msg/String.msg verbatim, as rosbag2's message definition cache stores it.
STRING_MSG = (
    "# This was originally provided as an example message.\n"
    "# It is deprecated as of Foxy\n"
    "# It is recommended to create your own semantically meaningful message.\n"
    "# However if you would like to continue using this please use the equivalent in example_msgs.\n"
    "\n"
    "string data\n"
)

#: RIHS01 type hash of std_msgs/msg/String (share/std_msgs/msg/String.json).
STRING_TYPE_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"

_LE = b"\x00\x01\x00\x00"
_BE = b"\x00\x00\x00\x00"


def serialize_string(text: str) -> bytes:
    """CDR bytes of ``std_msgs/String(data=text)``; ValueError if text holds a NUL."""
    data = text.encode("utf-8")
    if b"\x00" in data:
        raise ValueError("a ROS string cannot hold NUL characters")
    return _LE + struct.pack("<I", len(data) + 1) + data + b"\x00"


def deserialize_string(buf: bytes) -> str:
    """``data`` of a CDR-serialised std_msgs/String (little or big endian); ValueError if malformed.

    Bytes that are not UTF-8 (a recorder stores what it received as-is) become U+FFFD, as
    rclpy does when it takes such a message."""
    buf = bytes(buf)
    if len(buf) < 8:
        raise ValueError(f"CDR String too short ({len(buf)} bytes)")
    head = buf[:2]
    if head == _LE[:2]:
        (n,) = struct.unpack_from("<I", buf, 4)
    elif head == _BE[:2]:
        (n,) = struct.unpack_from(">I", buf, 4)
    else:
        raise ValueError(f"unsupported CDR encapsulation {head.hex()}")
    if n < 1 or 8 + n > len(buf) or buf[8 + n - 1] != 0:
        raise ValueError("CDR String length field does not match the buffer")
    return buf[8:8 + n - 1].decode("utf-8", "replace")


def message_text(buf: bytes) -> str:
    """:func:`deserialize_string`, or for bytes that are no CDR String (a recorder stores what
    DDS delivered, as-is) the best-effort text of what follows the 8-byte header (U+FFFD for
    bytes that are not UTF-8), so that a bag with such a message still reads."""
    try:
        return deserialize_string(buf)
    except ValueError:
        return bytes(buf)[8:].split(b"\x00", 1)[0].decode("utf-8", "replace")
