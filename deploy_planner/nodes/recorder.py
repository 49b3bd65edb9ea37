"""Recorder node: every /deploy/* topic into one bag per session, ``<bag_dir>/<UTC stamp>_<id>.mcap``.

One bag per recorder session (process): ``<id>`` is the id of the first manifest
whose top-level ``id`` can be read (rejected manifests included: the bag is
named, never split, by its inputs), or ``session`` when none arrives within
``open_after_s`` (messages before that are held in memory). An explicit
``bag_path`` is opened at start. A session with several runs keeps them all;
their run ids tell them apart (``deploy-ops replan --run``).

Splitting (``max_bag_size_mb``, ``max_bag_duration_s``; 0, the default: never): the session
is then written as ``<stem>_0.mcap``, ``<stem>_1.mcap``, ... (rosbag2's naming). A file is
finalised and the next begun at the first message after it reached either limit (its size
counts complete chunks; its duration the receive times since its first message); every new
file starts with the last message of each latched topic again, with its original times, so
each file stands alone for replay and replan. Each file's ``custom_data`` holds the loss
counts up to its end and its ``split_index``.

Messages are recorded as they came (serialised CDR, never parsed: a hostile
payload is stored byte for byte and cannot stop the recorder; only a
manifest's id is read: the first field of its CDR bytes). The
executor does not take them: a thread waits on all the subscriptions
at once and only hands each message to a queue; a second thread writes the
queue to the bag (the rosbag2 recorder's design). The subscriptions are
reliable and KEEP_ALL (latched topics transient local, so the last message
published before the recorder matched is recorded too): the recorder's own
history never drops a message it has received.

"Every message" means every message published on a recorded topic from the
moment the recorder's reader is matched with its writer (volatile topics do
not keep earlier ones). Loss that DDS still allows (a writer's KEEP_LAST
history overwriting a sample before the recorder acknowledged it) is counted,
never silent: per writer GID from gaps in the publication sequence numbers,
and from the middleware's message-lost event; both, per topic, go to
/diagnostics (level WARN once any is lost) and into the bag's rosbag2
``custom_data`` (``messages_lost``, ``messages_lost_by_topic``,
``sequence_gaps_by_topic``, ``dds_messages_lost_by_topic``; docs/wire_formats.md,
"Recordings"). ``messages_before_match_by_topic`` counts what writers published
before their first message reached the recorder; ``matched_writers`` on
/diagnostics (per topic, the recorder's side of the match) tells a publisher when
its messages will be recorded.

Each message is written with its DDS reception time as log time and its source
time as publish time. The writer flushes the open chunk every ``flush_period_s``
so that a killed recorder loses at most that much (docs/wire_formats.md, "Killed
recorder"); a message on a console topic (manifest, constraints, select, cancel) is flushed as
soon as it is written.
"""
from __future__ import annotations

import collections
import contextlib
import json
import queue
import struct
import threading
import time
from pathlib import Path
from typing import Dict, List, Optional, Tuple

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.event_handler import QoSSubscriptionEventType

from msg_adapters import topics as T

from ..recording import BagWriter, bag_path
from ..recording.writer import COMPRESSIONS
from ._common import declare, publish_diagnostics, run
from .direct import NeverScheduled

#: Most messages / bytes held in memory before the bag is open (beyond: dropped and counted).
PENDING_LIMIT = 100_000
PENDING_BYTES = 256 * 1024 * 1024
#: Characters of a manifest searched for its top-level id.
ID_WINDOW = 64 * 1024
#: Longest single wait of the reading thread [s] (it re-checks that it should run).
MAX_WAIT_S = 0.5


#: Topics a console publishes once (and no node re-sends): each message is flushed to the file
#: as soon as it is written, so a killed recorder loses none it had received (the soak lost a
#: select and a cancel inside the flush period).
CONSOLE_TOPICS = frozenset(t.name for t in (T.MANIFEST, T.CONSTRAINTS, T.SELECT, T.CANCEL))


def reader_qos(topic: T.Topic):
    """The recorder's QoS on ``topic``: reliable, KEEP_ALL, the durability the node set's writers
    offer (``Topic.writer_qos``): transient local on the topics whose writers keep a history for
    a late reader, so a restarted recorder receives what was published while it was down."""
    return T.to_rclpy(dict(topic.qos, durability=topic.writer_qos["durability"], history="keep_all", depth=0))


class LossCounter:
    """Messages missing per topic, from each writer's publication sequence numbers.

    ``seen(topic, gid, seq)``: the first message of a writer starts its count; a later jump
    from n to m > n + 1 counts m - n - 1 ``lost``. A writer's numbers start at 1, so a first
    message m > 1 means m - 1 were published before this reader matched it (``before_match``:
    not lost, not recordable on a volatile topic; on a latched one the writer kept only the last).
    """

    def __init__(self):
        self._last: Dict[Tuple[str, bytes], int] = {}
        self.lost: "collections.Counter[str]" = collections.Counter()
        self.before_match: "collections.Counter[str]" = collections.Counter()
        self.writers = 0

    def seen(self, topic: str, gid: Optional[bytes], seq: Optional[int]) -> None:
        if gid is None or seq is None:
            return
        key = (topic, gid)
        last = self._last.get(key)
        if last is None:
            self.writers += 1
            if seq > 1:
                self.before_match[topic] += seq - 1
        elif seq > last + 1:
            self.lost[topic] += seq - last - 1
        if last is None or seq > last:
            self._last[key] = seq

    @property
    def total(self) -> int:
        return sum(self.lost.values())


def cdr_text(data: bytes, limit: int = ID_WINDOW) -> str:
    """The first ``limit`` characters (about) of a CDR std_msgs/String's data, invalid UTF-8 replaced."""
    if len(data) < 8:
        return ""
    (n,) = struct.unpack_from("<I" if data[1:2] == b"\x01" else ">I", data, 4)
    return bytes(data[8:8 + min(max(n - 1, 0), 4 * limit)]).decode("utf-8", "replace")


def typed_manifest_id(data: bytes) -> Optional[str]:
    """The ``id`` of a CDR deploy_planner_msgs/Manifest (its first field, a string: read as
    :func:`cdr_text` reads a String's data), if it is a usable id (1 to 128 characters, no
    control character)."""
    text = cdr_text(data, limit=512)
    if 1 <= len(text) <= 128 and not any(ord(c) < 32 or ord(c) == 127 for c in text) and "\ufffd" not in text:
        return text
    return None


class RecorderNode(Node):
    """See the module docstring."""

    def __init__(self, name: str = "recorder", **kwargs):
        super().__init__(name, **kwargs)
        self.bag_dir = declare(self, "bag_dir", "bags", "directory of the bags")
        self.explicit = declare(self, "bag_path", "", "bag file (default: <bag_dir>/<stamp>_<id>.mcap)")
        self.flush_period_s = declare(self, "flush_period_s", 0.5, "chunk flush period [s]")
        self.compression = declare(self, "compression", "zstd",
                                   f"chunk compression: {', '.join(COMPRESSIONS)}")
        self.parameter_errors: List[str] = []
        if self.compression not in COMPRESSIONS:  # record anyway: a bad setting loses nothing
            self.parameter_errors.append(f"compression: must be one of {', '.join(COMPRESSIONS)}, "
                                         f"got {self.compression!r}; recording with zstd")
            self.get_logger().error(f"parameter {self.parameter_errors[-1]}")
            self.compression = "zstd"
        self.open_after_s = declare(self, "open_after_s", 5.0,
                                    "open the bag after this long even without a manifest")
        self.max_bag_bytes = self._limit("max_bag_size_mb", "split the bag at this size [MiB] (0: never)",
                                         2 ** 20)
        self.max_bag_ns = self._limit("max_bag_duration_s",
                                      "split the bag after this long [s of receive time] (0: never)", 1e9)
        self.split_index = 0
        self._base_path: Optional[Path] = None
        self._file_start_ns: Optional[int] = None
        self._latched: Dict[str, tuple] = {}  # topic -> its last message, written again in each split
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.path: Optional[Path] = None
        self.n_received = 0
        self.n_written = 0
        self.n_dropped = 0  # held before the bag opened, beyond PENDING_LIMIT/PENDING_BYTES
        self.n_write_errors = 0
        self.loss = LossCounter()
        self.dds_lost: "collections.Counter[str]" = collections.Counter()
        self._writer: Optional[BagWriter] = None
        self._pending: List[tuple] = []
        self._pending_bytes = 0
        self._t0 = time.monotonic()
        self._lock = threading.RLock()  # the writer thread's state, read by diagnostics (re-entered by a split)
        self._queue: "queue.SimpleQueue[Optional[tuple]]" = queue.SimpleQueue()
        self._closed = False
        group = NeverScheduled()
        self._subs = []
        self._lost_events = []
        for topic in T.TOPICS.values():
            sub = self.create_subscription(topic.msg_class, topic.name, _unused, reader_qos(topic), raw=True,
                                           callback_group=group)
            self._subs.append((topic.name, sub))
            with sub.handle:
                self._lost_events.append(
                    (topic.name, _rclpy.EventHandle(sub.handle,
                                                    QoSSubscriptionEventType.RCL_SUBSCRIPTION_MESSAGE_LOST)))
        self._stop = threading.Event()
        self._stop_guard = self.create_guard_condition(lambda: None, callback_group=group)
        self._wait_set = _rclpy.WaitSet(len(self._subs), 1, 0, 0, 0, 0, self.context.handle)
        if self.explicit:
            self._open("")
        self.create_timer(1.0, self._diagnostics)
        self._writing = threading.Thread(target=self._write_loop, name="recorder-writer", daemon=True)
        self._reading = threading.Thread(target=self._read_loop, name="recorder-reader", daemon=True)
        self._writing.start()
        self._reading.start()

    def _limit(self, name: str, description: str, unit: float) -> int:
        """A split limit parameter (>= 0; 0: no limit) in bytes or ns; a bad one is reported
        and taken as 0 (the recorder records anyway)."""
        value = declare(self, name, 0.0, description, dynamic_typing=True)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= 0:
            self.parameter_errors.append(f"{name}: must be a number >= 0, got {value!r}; not splitting")
            self.get_logger().error(f"parameter {self.parameter_errors[-1]}")
            return 0
        return int(value * unit)

    # -- reading thread: take every ready message, hand it to the queue ---------------------
    def _read_loop(self) -> None:
        ws, timeout_ns = self._wait_set, int(MAX_WAIT_S * 1e9)
        while not self._stop.is_set() and self.context.ok():
            try:
                with contextlib.ExitStack() as held:  # held while waited on (see direct.py)
                    held.enter_context(self.context.handle)
                    held.enter_context(self._stop_guard.handle)
                    for _, sub in self._subs:
                        held.enter_context(sub.handle)
                    ws.clear_entities()
                    for _, sub in self._subs:
                        ws.add_subscription(sub.handle)
                    ws.add_guard_condition(self._stop_guard.handle)
                    ws.wait(timeout_ns)
                self._take_all()
            except Exception as exc:  # noqa: BLE001 - the node is going away, or a take failed
                if self._stop.is_set() or not self.context.ok():
                    return
                self.get_logger().error(f"reading failed: {exc!r}")
                self._stop.wait(0.1)

    def _take_all(self) -> None:
        """Take until every subscription is empty (messages of one wake-up, topic by topic)."""
        more = True
        while more and not self._stop.is_set():
            more = False
            for name, sub in self._subs:
                with sub.handle:
                    got = sub.handle.take_message(sub.msg_type, True)
                if got is not None:
                    more = True
                    self._queue.put((name, got[0], got[1]))

    # -- writing thread ------------------------------------------------------------------------
    def _write_loop(self) -> None:
        last_flush = time.monotonic()
        while True:
            try:
                item = self._queue.get(timeout=self.flush_period_s)
            except queue.Empty:
                item = ()
            if item is None:
                return
            with self._lock:
                try:
                    if item:
                        self._record(*item)
                    if time.monotonic() - last_flush >= self.flush_period_s:
                        last_flush = time.monotonic()
                        if self._writer is not None:
                            self._writer.flush()
                        elif self._pending and time.monotonic() - self._t0 > self.open_after_s:
                            self._open("session")
                except Exception as exc:  # noqa: BLE001 - a failed write (disk full) must not stop the node
                    self.n_write_errors += 1
                    self.get_logger().error(f"writing the bag failed: {exc!r}")

    def _record(self, topic: str, data: bytes, info: dict) -> None:
        self.n_received += 1
        gid = info.get("publisher_gid")
        self.loss.seen(topic, gid.get("data") if gid else None, info.get("publication_sequence_number"))
        stamp = info.get("received_timestamp") or time.time_ns()
        item = (topic, data, stamp, info.get("source_timestamp") or stamp)
        if self._writer is not None:
            self._write(item)
            return
        if topic == T.MANIFEST.name:
            mid = typed_manifest_id(data)
            if mid is not None:
                self._pending.append(item)
                self._open(mid)
                return
        if len(self._pending) >= PENDING_LIMIT or self._pending_bytes + len(data) > PENDING_BYTES:
            self.n_dropped += 1
            return
        self._pending.append(item)
        self._pending_bytes += len(data)

    def _write(self, item: tuple) -> None:
        topic, data, stamp, source = item
        if self._split_due(stamp):
            self._split()
        if self._file_start_ns is None:
            self._file_start_ns = stamp
        self._writer.write_serialized(topic, data, stamp, publish_ns=source)
        self.n_written += 1
        if T.TOPICS[topic].latched:
            self._latched[topic] = item
        if topic in CONSOLE_TOPICS:  # rare, sent once by a console that then exits: flushed at once
            self._writer.flush()

    @property
    def splitting(self) -> bool:
        return bool(self.max_bag_bytes or self.max_bag_ns)

    def _split_path(self, k: int) -> Path:
        """File ``k`` of a split session: ``<stem>_<k>.mcap`` (rosbag2's naming); unsplit: the path."""
        base = self._base_path
        return base.with_name(f"{base.stem}_{k}.mcap") if self.splitting else base

    def _split_due(self, stamp: int) -> bool:
        w = self._writer
        if not self.splitting or w.message_count == 0:
            return False
        return bool((self.max_bag_bytes and w.size_bytes >= self.max_bag_bytes) or
                    (self.max_bag_ns and self._file_start_ns is not None and
                     stamp - self._file_start_ns >= self.max_bag_ns))

    def _new_writer(self) -> None:
        self._writer = BagWriter(self.path, flush_interval_s=None, compression=self.compression,
                                 custom_data={"recorder": self.get_fully_qualified_name(),
                                              "split_index": str(self.split_index)})
        for topic in T.TOPICS.values():
            self._writer.add_topic(topic.name, topic.writer_qos, msg_type=topic.msg_type)  # what the writers offer
        self._file_start_ns = None

    def _split(self) -> None:
        """Finalise this file (with the loss counts so far) and go on in the next, which starts
        with the last message of every latched topic again (as rosbag2's recorder does)."""
        self._writer.update_custom_data(self.loss_report())
        self._writer.close()
        self.get_logger().info(f"closed {self.path} (split {self.split_index})")
        self.split_index += 1
        self.path = self._split_path(self.split_index)
        self._new_writer()
        for topic, (_, data, stamp, source) in sorted(self._latched.items()):
            self._writer.write_serialized(topic, data, stamp, publish_ns=source)
        self.get_logger().info(f"recording to {self.path}")

    def _open(self, manifest_id: str) -> None:
        self._base_path = Path(self.explicit) if self.explicit else bag_path(manifest_id, directory=self.bag_dir)
        self.path = self._split_path(0)
        n = 1
        while self.path.exists():  # two sessions in one second
            stem = self._base_path.stem.rsplit('~', 1)[0]
            self._base_path = self._base_path.with_name(f"{stem}~{n}.mcap")
            self.path = self._split_path(0)
            n += 1
        self._new_writer()
        for item in self._pending:
            self._write(item)
        self._pending.clear()
        self._pending_bytes = 0
        self.get_logger().info(f"recording to {self.path}")

    # -- loss reports ----------------------------------------------------------------------
    def _poll_lost_events(self) -> None:
        for name, event in self._lost_events:
            try:
                with event:
                    status = event.take_event()
            except Exception:  # noqa: BLE001 - unsupported, or the node is going away
                continue
            if status is not None:
                self.dds_lost[name] = max(self.dds_lost[name], int(status.total_count))

    def loss_report(self) -> Dict[str, str]:
        """The counts of the bag's ``custom_data`` and of the diagnostics (str -> str)."""
        with self._lock:
            gaps = {k: v for k, v in sorted(self.loss.lost.items()) if v}
            dds = {k: v for k, v in sorted(self.dds_lost.items()) if v}
            before = {k: v for k, v in sorted(self.loss.before_match.items()) if v}
            # both count the same samples, each may miss some: a gap shows only once a later
            # message of that writer arrives; the event only where the middleware sees the loss
            lost = {k: max(gaps.get(k, 0), dds.get(k, 0)) for k in sorted(set(gaps) | set(dds))}
            return {"messages_received": str(self.n_received), "messages_written": str(self.n_written),
                    "messages_lost": str(sum(lost.values()) + self.n_dropped),
                    "messages_lost_by_topic": json.dumps(lost, sort_keys=True),
                    "messages_dropped_before_open": str(self.n_dropped),
                    "sequence_gaps_by_topic": json.dumps(gaps, sort_keys=True),
                    "dds_messages_lost_by_topic": json.dumps(dds, sort_keys=True),
                    "messages_before_match_by_topic": json.dumps(before, sort_keys=True),
                    "write_errors": str(self.n_write_errors)}

    def _diagnostics(self) -> None:
        self._poll_lost_events()
        report = self.loss_report()
        lost = int(report["messages_lost"])
        warn = lost or self.n_write_errors or self.parameter_errors
        st = DiagnosticStatus(level=DiagnosticStatus.WARN if warn else DiagnosticStatus.OK,
                              name=f"deploy_planner/{self.get_name()}", hardware_id="",
                              message=(f"{lost} messages lost" if lost else
                                       "recording; bad parameters: " + "; ".join(self.parameter_errors)
                                       if self.parameter_errors else "recording"))
        matched = {}
        for name, sub in self._subs:
            try:
                matched[name] = sub.get_publisher_count()
            except Exception:  # noqa: BLE001 - the node is going away
                pass
        values = dict(report, queued=str(self._queue.qsize()), writers_seen=str(self.loss.writers),
                      matched_writers=json.dumps(matched, sort_keys=True), bag=str(self.path or ""),
                      compression=self.compression, parameter_errors=json.dumps(self.parameter_errors),
                      split_index=str(self.split_index))
        st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        publish_diagnostics(self, self.pub_diag, st)

    def close(self) -> None:
        """Write every message taken so far, then finalise the bag (summary, rosbag2 metadata
        with the loss counts, footer)."""
        if self._closed:
            return
        self._closed = True
        self._stop.set()
        try:
            self._stop_guard.trigger()
        except Exception:  # noqa: BLE001 - already destroyed
            pass
        self._reading.join(5.0)
        self._queue.put(None)
        self._writing.join(60.0)
        self._poll_lost_events()
        with self._lock:
            if self._writer is None and self._pending:
                self._open("session")
            writer = self._writer
        if writer is not None:
            writer.update_custom_data(self.loss_report())
            with self._lock:
                writer.close()
                self._writer = None
            self.get_logger().info(f"closed {self.path} ({self.n_written} messages)")


def _unused(msg) -> None:
    """Callback of the subscriptions: never called (no executor takes them)."""


def main(args=None) -> int:
    return run(RecorderNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
