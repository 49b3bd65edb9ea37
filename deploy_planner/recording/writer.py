"""MCAP bag writer in the rosbag2 layout, without rosbag2.

Profile ``ros2``; one schema per message type (``ros2msg``: the type's .msg text and its
dependencies, :mod:`.definitions`); channels with message encoding ``cdr`` and the metadata rosbag2_storage_mcap
writes (``offered_qos_profiles``, ``topic_type_hash``); zstd chunks (or lz4, or none); message
indexes, statistics and summary; on close a ``rosbag2`` metadata record.

Crash safety: chunks are written straight to the file (no user-space
buffer) as soon as they are complete, i.e. when they exceed ``chunk_size``
or when ``flush_interval_s`` has passed since the last chunk (checked on
each write; call :meth:`BagWriter.flush` from a timer for idle topics). A
process killed with SIGKILL therefore leaves every complete chunk on disk;
:func:`~deploy_planner.recording.reader.read_truncated` and
:func:`~deploy_planner.recording.reader.recover` read such a file.
"""
from __future__ import annotations

import os
import time
from importlib.metadata import version as _pkg_version
from pathlib import Path
from typing import Dict, Optional, Union

from mcap.writer import CompressionType, Writer

from . import _metadata
from ._cdr import MESSAGE_ENCODING, SCHEMA_ENCODING, TYPE_NAME, serialize_string
from .definitions import Definition, definition
from ._qos import dump_qos_profiles

#: Default chunk size [bytes of uncompressed records]: small, so little is lost on a crash.
CHUNK_SIZE = 64 * 1024
#: Default longest time [s] a written message waits in the open chunk.
FLUSH_INTERVAL_S = 1.0
#: Chunk compressions a bag may use (``compression`` of :class:`BagWriter`, the recorder's
#: parameter of the same name); rosbag2_storage_mcap reads all three.
COMPRESSIONS = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}


class _WriteThrough:
    """File sink without buffering: every write of the MCAP writer reaches the OS at once."""

    def __init__(self, raw):
        self._raw = raw

    def write(self, data) -> int:
        view = memoryview(data)
        while view:
            n = self._raw.write(view)
            view = view[n:]
        return len(data)

    def tell(self) -> int:
        return self._raw.tell()

    def flush(self) -> None:
        pass


def _library() -> str:
    try:
        mcap_version = _pkg_version("mcap")
    except Exception:  # noqa: BLE001 - only a label
        mcap_version = "?"
    from deploy_planner import __version__

    return f"deploy_planner {__version__} recording (mcap-python {mcap_version})"


class BagWriter:
    """Write ROS 2 messages (CDR) to one MCAP file.

    ``BagWriter(path)``, then :meth:`add_topic` per topic (its message type: a
    deploy_planner_msgs type, or std_msgs/msg/String for JSON documents), :meth:`write` or
    :meth:`write_serialized` per message, :meth:`close` (or use it as a context manager). The file must
    not exist yet. ``custom_data`` (str -> str) goes into the rosbag2 metadata.
    ``compression``: the chunks' compression, a key of :data:`COMPRESSIONS`.
    """

    def __init__(self, path: Union[str, Path], chunk_size: int = CHUNK_SIZE,
                 flush_interval_s: Optional[float] = FLUSH_INTERVAL_S,
                 custom_data: Optional[Dict[str, str]] = None, ros_distro: Optional[str] = None,
                 compression: str = "zstd"):
        if compression not in COMPRESSIONS:
            raise ValueError(f"compression must be one of {', '.join(COMPRESSIONS)}; got {compression!r}")
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._raw = open(self.path, "xb", buffering=0)  # noqa: SIM115 - closed in close()
        self._writer = Writer(_WriteThrough(self._raw), chunk_size=chunk_size,
                              compression=COMPRESSIONS[compression])
        self._writer.start(profile="ros2", library=_library())
        self._schemas: Dict[str, int] = {}
        self._types: Dict[str, Definition] = {}
        self._channels: Dict[str, int] = {}
        self._qos: Dict[str, dict] = {}
        self._counts: Dict[str, int] = {}
        self._start: Optional[int] = None
        self._end: Optional[int] = None
        self._flush_interval = flush_interval_s
        self._last_flush = time.monotonic()
        self._custom = {str(k): str(v) for k, v in (custom_data or {}).items()}
        self._distro = os.environ.get("ROS_DISTRO", "") if ros_distro is None else ros_distro
        self._closed = False

    # -- topics and messages -------------------------------------------------------------

    def add_topic(self, name: str, qos: Optional[dict] = None, msg_type: str = TYPE_NAME,
                  type_definition: Optional[Definition] = None) -> None:
        """Add a topic; ``qos`` is a profile dict (default: the one of msg_adapters.topics);
        ``msg_type`` its message type (``pkg/msg/Type``), whose definition is read from the
        installed package unless ``type_definition`` gives it (e.g. copied from another bag)."""
        if name in self._channels:
            raise ValueError(f"topic {name!r} already added")
        if qos is None:
            from msg_adapters.topics import TOPICS

            if name not in TOPICS:
                raise KeyError(f"topic {name!r} is not in msg_adapters.topics; give its qos")
            qos = TOPICS[name].qos
        d = type_definition or definition(msg_type)
        if d.name not in self._schemas:
            self._schemas[d.name] = self._writer.register_schema(d.name, SCHEMA_ENCODING, d.text.encode("utf-8"))
        meta = {"offered_qos_profiles": dump_qos_profiles([qos]), "topic_type_hash": d.type_hash}
        self._channels[name] = self._writer.register_channel(name, MESSAGE_ENCODING,
                                                             self._schemas[d.name], meta)
        self._types[name] = d
        self._qos[name] = dict(qos)
        self._counts[name] = 0

    def write(self, topic: str, json_text: str, stamp_ns: int,
              publish_ns: Optional[int] = None) -> None:
        """Record ``json_text`` on ``topic`` at receive time ``stamp_ns`` [ns since the Unix epoch]."""
        if topic not in self._channels:
            raise KeyError(f"topic {topic!r} was not added")
        self.write_serialized(topic, serialize_string(json_text), stamp_ns, publish_ns)

    def write_serialized(self, topic: str, cdr: bytes, stamp_ns: int,
                         publish_ns: Optional[int] = None) -> None:
        """Record a message as received: ``cdr`` is a serialised message of the topic's type
        (e.g. an rclpy ``raw=True`` subscription's bytes), stored as-is, whatever it holds."""
        if self._closed:
            raise ValueError("bag is closed")
        try:
            channel = self._channels[topic]
        except KeyError:
            raise KeyError(f"topic {topic!r} was not added") from None
        stamp_ns = int(stamp_ns)
        if stamp_ns < 0:
            raise ValueError(f"stamp_ns must be >= 0, got {stamp_ns}")
        self._counts[topic] += 1
        self._writer.add_message(channel, log_time=stamp_ns, data=bytes(cdr),
                                 publish_time=stamp_ns if publish_ns is None else int(publish_ns),
                                 sequence=self._counts[topic])
        self._start = stamp_ns if self._start is None else min(self._start, stamp_ns)
        self._end = stamp_ns if self._end is None else max(self._end, stamp_ns)
        if self._flush_interval is not None and time.monotonic() - self._last_flush > self._flush_interval:
            self.flush()

    @property
    def size_bytes(self) -> int:
        """Bytes written to the file so far (complete chunks; the open one is not counted)."""
        return self._raw.tell()

    @property
    def message_count(self) -> int:
        return sum(self._counts.values())

    def update_custom_data(self, data: Dict[str, str]) -> None:
        """Add to (or replace in) the ``custom_data`` of the rosbag2 metadata written at close."""
        self._custom.update({str(k): str(v) for k, v in data.items()})

    def flush(self) -> None:
        """Close the open chunk (if it holds messages) and hand it to the OS."""
        self._writer.flush()
        self._last_flush = time.monotonic()

    def fsync(self) -> None:
        """flush() and force the file to stable storage (survives a power cut, not only a kill)."""
        self.flush()
        os.fsync(self._raw.fileno())

    # -- end -----------------------------------------------------------------------------

    def metadata(self) -> dict:
        """The rosbag2 BagMetadata of what has been written so far."""
        return _metadata.bag_metadata(
            self.path.name,
            ({"name": n, "qos": [self._qos[n]], "count": self._counts[n], "type": self._types[n].name,
              "type_hash": self._types[n].type_hash} for n in self._channels),
            self._start, self._end, ros_distro=self._distro, custom_data=self._custom)

    def close(self) -> None:
        """Write the rosbag2 metadata record, the summary and the footer; close the file."""
        if self._closed:
            return
        self._closed = True
        try:
            self._writer.add_metadata(_metadata.RECORD_NAME,
                                      {_metadata.RECORD_KEY: _metadata.dump(self.metadata())})
            self._writer.finish()
        finally:
            self._raw.close()

    def __enter__(self) -> "BagWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
