"""What a bag holds, the way ``ros2 bag info`` tells it, for finalised and truncated bags.

:func:`bag_info` reads a finalised bag through its summary (counts, times, QoS, the rosbag2
metadata record). A bag whose writer died has no summary: it is scanned record by record
(:func:`~deploy_planner.recording.reader.scan`) and reported as not finalised, with what a
:func:`reindex` would keep.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Union

from ._cdr import TYPE_NAME
from .reader import BagError, BagReader, recover, scan


@dataclass
class TopicInfo:
    """One topic of a bag: name, message type, message count, its first offered QoS profile."""

    name: str
    type: str
    count: int
    qos: Optional[dict]


@dataclass
class BagInfo:
    """A bag's summary. Times are receive stamps [ns since the Unix epoch]; ``finalised``
    False for a bag without summary (its figures are those of the complete chunks, and
    ``stopped`` says where the scan ended)."""

    path: Path
    size_bytes: int
    finalised: bool
    profile: str = ""
    library: str = ""
    start_ns: Optional[int] = None
    end_ns: Optional[int] = None
    message_count: int = 0
    topics: List[TopicInfo] = field(default_factory=list)
    custom_data: Dict[str, str] = field(default_factory=dict)
    compression: str = ""
    chunks: int = 0
    stopped: str = ""

    @property
    def duration_s(self) -> float:
        if self.start_ns is None or self.end_ns is None:
            return 0.0
        return (self.end_ns - self.start_ns) / 1e9


def bag_info(path: Union[str, Path]) -> BagInfo:
    """Summary of the bag at ``path`` (finalised or not). Raises BagError when the file is
    not an MCAP file at all, FileNotFoundError when it does not exist."""
    path = Path(path)
    size = os.path.getsize(path)
    try:
        reader = BagReader(path)
    except BagError:
        return _truncated_info(path, size)
    with reader:
        s = reader.summary
        stats = s.statistics
        schemas, qos = s.schemas, reader.topics
        topics = [TopicInfo(c.topic, schemas[c.schema_id].name if c.schema_id in schemas else "",
                            stats.channel_message_counts.get(cid, 0) if stats else 0, qos.get(c.topic))
                  for cid, c in sorted(s.channels.items())]
        meta = reader.metadata() or {}
        comps = {ci.compression for ci in s.chunk_indexes}
        return BagInfo(path, size, True, reader.header.profile, reader.header.library,
                       stats.message_start_time if stats and stats.message_count else None,
                       stats.message_end_time if stats and stats.message_count else None,
                       stats.message_count if stats else 0, topics,
                       dict(meta.get("custom_data") or {}), ",".join(sorted(c or "none" for c in comps)),
                       len(s.chunk_indexes))


def _truncated_info(path: Path, size: int) -> BagInfo:
    found = scan(path)
    if not found.topics and not found.messages and found.valid_bytes == 0:
        raise BagError(f"{path}: not an MCAP file ({found.stopped or 'no records'})")
    counts: Dict[str, int] = {}
    for m in found.messages:
        counts[m.topic] = counts.get(m.topic, 0) + 1
    stamps = [m.stamp_ns for m in found.messages]
    topics = [TopicInfo(t, found.types[t].name if t in found.types else TYPE_NAME, counts.get(t, 0), q)
              for t, q in found.topics.items()]
    return BagInfo(path, size, False, start_ns=min(stamps) if stamps else None,
                   end_ns=max(stamps) if stamps else None, message_count=len(found.messages),
                   topics=topics, custom_data=dict((found.metadata or {}).get("custom_data") or {}),
                   stopped=found.stopped or "no summary")


@dataclass
class ReindexResult:
    """What :func:`reindex` did: the finalised bag written, the original kept (or None when
    written elsewhere), the messages kept, and why the scan of the original ended."""

    output: Path
    original: Optional[Path]
    messages: int
    stopped: str


def reindex(path: Union[str, Path], output: Union[str, Path, None] = None) -> ReindexResult:
    """Rebuild summary, indexes and rosbag2 metadata of a bag whose writer died.

    Every message of every complete chunk is kept, byte for byte, with its topic's QoS.
    Without ``output`` the bag is rebuilt in place and the original moved to
    ``<path>.orig`` (nothing is lost); with it, the original is left as it is. Raises
    FileExistsError when the target or the ``.orig`` file exists, BagError when ``path`` is
    already finalised (nothing to do) or not a bag.
    """
    src = Path(path)
    try:
        BagReader(src).close()
    except BagError:
        pass
    else:
        raise BagError(f"{src}: already finalised (it has a summary); nothing to reindex")
    if output is not None:
        dst = Path(output)
        if dst.exists():
            raise FileExistsError(f"{dst} exists")
        found = recover(src, dst)
        return ReindexResult(dst, None, len(found.messages), found.stopped)
    orig = src.with_name(src.name + ".orig")
    tmp = src.with_name(src.name + ".reindex")
    for p in (orig, tmp):
        if p.exists():
            raise FileExistsError(f"{p} exists (a previous reindex?); move it away first")
    found = recover(src, tmp)
    os.replace(src, orig)
    os.replace(tmp, src)
    return ReindexResult(src, orig, len(found.messages), found.stopped)
