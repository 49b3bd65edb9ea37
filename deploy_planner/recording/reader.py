"""Read bags written by :class:`~deploy_planner.recording.writer.BagWriter` (or rosbag2).

:class:`BagReader` reads a finalised file through its summary (log-time order).
A file whose writer was killed has no summary or footer: :func:`read_truncated`
scans it record by record and returns the messages of every complete chunk,
and :func:`recover` writes those into a new, finalised bag.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Iterator, List, NamedTuple, Optional, Union

from mcap.reader import make_reader
from mcap.records import Channel, Chunk, DataEnd, Footer, Message, Metadata, Schema
from mcap.stream_reader import StreamReader, breakup_chunk

from . import _metadata
from ._cdr import TYPE_NAME
from ._decode import MessageDecoder
from .definitions import Definition
from ._qos import parse_qos_profiles


class BagError(RuntimeError):
    """The file is not a readable bag (or not a finalised one, for BagReader)."""


class BagMessage(NamedTuple):
    """One recorded message: topic, the document's JSON text (a typed message is decoded and
    written as its document), receive stamp [ns], the topic's QoS profile, its message type."""

    topic: str
    text: str
    stamp_ns: int
    qos: Optional[dict]
    msg_type: str = TYPE_NAME


def _channel_qos(channel: Channel) -> Optional[dict]:
    profiles = parse_qos_profiles(channel.metadata.get("offered_qos_profiles", ""))
    return profiles[0] if profiles else None


class BagReader:
    """Iterate ``(topic, json_text, stamp_ns, qos)`` over a finalised bag, in log-time order."""

    def __init__(self, path: Union[str, Path]):
        self.path = Path(path)
        self._file = open(self.path, "rb")  # noqa: SIM115 - closed in close()
        try:
            self._reader = make_reader(self._file)
            self.header = self._reader.get_header()
            self.summary = self._reader.get_summary()
        except Exception as exc:
            self._file.close()
            raise BagError(f"{self.path}: not a readable MCAP file ({exc}); "
                           "for a file whose writer died use read_truncated() or recover()") from exc
        if self.summary is None:
            self._file.close()
            raise BagError(f"{self.path}: no summary (unfinalised); use read_truncated() or recover()")
        if self.header.profile != "ros2":
            self._file.close()
            raise BagError(f"{self.path}: MCAP profile {self.header.profile!r}, expected 'ros2'")

    @property
    def topics(self) -> Dict[str, Optional[dict]]:
        """Topic name -> its (first) offered QoS profile."""
        return {c.topic: _channel_qos(c) for c in self.summary.channels.values()}

    @property
    def message_counts(self) -> Dict[str, int]:
        stats = self.summary.statistics
        return {c.topic: stats.channel_message_counts.get(cid, 0)
                for cid, c in self.summary.channels.items()}

    def metadata(self) -> Optional[dict]:
        """The rosbag2 BagMetadata map of the ``rosbag2`` metadata record, if any."""
        for m in self._reader.iter_metadata():
            if m.name == _metadata.RECORD_NAME and _metadata.RECORD_KEY in m.metadata:
                return _metadata.load(m.metadata[_metadata.RECORD_KEY])
        return None

    @property
    def topic_types(self) -> Dict[str, str]:
        """Topic name -> its message type."""
        schemas = self.summary.schemas
        return {c.topic: schemas[c.schema_id].name if c.schema_id in schemas else TYPE_NAME
                for c in self.summary.channels.values()}

    def __iter__(self) -> Iterator[BagMessage]:
        qos = {}
        decode = MessageDecoder()
        for schema, channel, message in self._reader.iter_messages(log_time_order=True):
            if channel.id not in qos:
                qos[channel.id] = _channel_qos(channel)
            name = schema.name if schema is not None else TYPE_NAME
            yield BagMessage(channel.topic, decode(name, schema.data if schema else b"", message.data,
                                                   schema.encoding if schema else ""),
                             message.log_time, qos[channel.id], name)

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> "BagReader":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


@dataclass
class ScanResult:
    """What a record-by-record scan found.

    ``complete``: the footer was reached. ``stopped``: why the scan ended early
    (a truncated or corrupt record), else "". ``valid_bytes``: offset after the
    last record read in full.
    """

    messages: List[BagMessage] = field(default_factory=list)
    #: the serialised data of each of ``messages`` (as recorded: recover() copies it byte for byte)
    raw: List[bytes] = field(default_factory=list)
    topics: Dict[str, Optional[dict]] = field(default_factory=dict)
    #: topic -> the definition its channel's schema holds (recover() writes it again)
    types: Dict[str, Definition] = field(default_factory=dict)
    metadata: Optional[dict] = None
    complete: bool = False
    stopped: str = ""
    valid_bytes: int = 0


def scan(path: Union[str, Path], texts: bool = True) -> ScanResult:
    """Scan a possibly truncated bag from the start; keep every complete chunk.

    Stops at the first record that cannot be read in full (or whose chunk CRC
    fails): everything before it is returned. Messages come in file order; with
    ``texts=False`` their text is "" (``raw`` holds their bytes: no decoding).
    """
    result = ScanResult()
    channels: Dict[int, Channel] = {}
    qos: Dict[int, Optional[dict]] = {}

    schemas: Dict[int, Schema] = {}
    decode = MessageDecoder()

    def take(rec):
        if isinstance(rec, Schema):
            schemas[rec.id] = rec
            return
        if isinstance(rec, Channel):
            channels[rec.id] = rec
            qos[rec.id] = _channel_qos(rec)
            result.topics.setdefault(rec.topic, qos[rec.id])
            s = schemas.get(rec.schema_id)
            if s is not None:
                result.types.setdefault(rec.topic, Definition(
                    s.name, s.data.decode("utf-8", "replace"), rec.metadata.get("topic_type_hash", "")))
        elif isinstance(rec, Message):
            ch = channels.get(rec.channel_id)
            if ch is None:
                raise BagError(f"message on unknown channel {rec.channel_id}")
            s = schemas.get(ch.schema_id)
            name = s.name if s is not None else TYPE_NAME
            text = decode(name, s.data if s else b"", rec.data, s.encoding if s else "") if texts else ""
            result.messages.append(BagMessage(ch.topic, text,
                                              rec.log_time, qos[rec.channel_id], name))
            result.raw.append(bytes(rec.data))

    with open(path, "rb") as f:
        reader = StreamReader(f, emit_chunks=True, validate_crcs=False)
        records = reader.records
        while True:
            try:
                rec = next(records)
            except StopIteration:
                break
            except Exception as exc:  # noqa: BLE001 - any parse failure ends a truncated tail
                result.stopped = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
                break
            if isinstance(rec, Chunk):
                try:
                    inner = breakup_chunk(rec, validate_crc=True)
                    before = len(result.messages)
                    for r in inner:
                        take(r)
                except Exception as exc:  # noqa: BLE001 - a corrupt chunk ends the scan
                    del result.messages[before:]
                    del result.raw[before:]
                    result.stopped = f"corrupt chunk: {exc}"
                    break
            elif isinstance(rec, Metadata):
                if rec.name == _metadata.RECORD_NAME and _metadata.RECORD_KEY in rec.metadata:
                    result.metadata = _metadata.load(rec.metadata[_metadata.RECORD_KEY])
            elif isinstance(rec, (DataEnd, Footer)):
                result.complete = isinstance(rec, Footer) or result.complete
                if isinstance(rec, DataEnd):
                    # the summary section repeats schemas/channels: nothing new to read
                    result.valid_bytes = f.tell()
                    result.complete = True
                    break
            else:
                take(rec)
            result.valid_bytes = f.tell()
    return result


def read_truncated(path: Union[str, Path]) -> List[BagMessage]:
    """Messages of every complete chunk of a bag whose writer may have died (file order)."""
    return scan(path).messages


def recover(src: Union[str, Path], dst: Union[str, Path], **writer_options) -> ScanResult:
    """Write the readable part of ``src`` into the new finalised bag ``dst``.

    Topics keep their QoS. Returns the scan of ``src`` (``messages`` is what ``dst`` holds).
    """
    from .writer import BagWriter

    found = scan(src)
    custom = (found.metadata or {}).get("custom_data") or {}
    with BagWriter(dst, custom_data=custom, flush_interval_s=None, **writer_options) as out:
        for topic, q in found.topics.items():
            d = found.types.get(topic)
            out.add_topic(topic, q, msg_type=d.name if d else TYPE_NAME, type_definition=d)
        for m, data in zip(found.messages, found.raw):
            out.write_serialized(m.topic, data, m.stamp_ns)
    return found
