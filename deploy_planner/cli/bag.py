"""Inspect and repair recordings.

``deploy-ops bag info BAG``: size, duration, start and end, message count, and per topic its
type, count and offered QoS (as ``ros2 bag info``); a bag whose recorder was killed is
reported as not finalised (exit status 1) with what its complete chunks hold.

``deploy-ops bag reindex BAG [--output OUT]``: rebuild the summary, indexes and rosbag2
metadata of a bag whose recorder was killed, keeping every message of its complete chunks.
In place by default, the original kept as ``BAG.orig``.
"""
import datetime as _dt
import sys

HELP = "show what a bag holds (info) or finalise a killed recorder's bag (reindex)"


def add_arguments(parser):
    sub = parser.add_subparsers(dest="bag_verb", metavar="{info,reindex}")
    sub.required = True
    info = sub.add_parser("info", help="topics, types, counts, duration, QoS of a bag")
    info.add_argument("bag", help="MCAP bag")
    rx = sub.add_parser("reindex", help="finalise a bag whose recorder was killed")
    rx.add_argument("bag", help="MCAP bag without summary")
    rx.add_argument("--output", "-o", help="write the finalised bag here (default: in place, "
                                           "the original kept as BAG.orig)")


def _time(ns):
    if ns is None:
        return "-"
    t = _dt.datetime.fromtimestamp(ns / 1e9, tz=_dt.timezone.utc)
    return f"{t.isoformat(timespec='milliseconds').replace('+00:00', 'Z')} ({ns / 1e9:.3f})"


def _qos_words(q):
    if not q:
        return "-"
    hist = q.get("history", "")
    depth = q.get("depth")
    words = [str(q.get("reliability", "?")), str(q.get("durability", "?"))]
    words.append(f"{hist} {depth}" if depth is not None else str(hist))
    return ", ".join(w for w in words if w)


def _size(n):
    for unit in ("B", "KiB", "MiB", "GiB"):
        if n < 1024 or unit == "GiB":
            return f"{n:.1f} {unit}" if unit != "B" else f"{n} B"
        n /= 1024.0


def print_info(info, out=sys.stdout) -> None:
    """The ``bag info`` text of a :class:`~deploy_planner.recording.info.BagInfo`."""
    w = lambda k, v: print(f"{k + ':':<18}{v}", file=out)  # noqa: E731
    w("Files", str(info.path))
    w("Bag size", _size(info.size_bytes))
    w("Status", "finalised" if info.finalised else
      f"NOT FINALISED ({info.stopped}); figures are those of its complete chunks; "
      "run 'deploy-ops bag reindex'")
    if info.finalised:
        w("Storage", f"mcap, profile {info.profile}, {info.chunks} chunks ({info.compression})")
        w("Writer", info.library)
    w("Duration", f"{info.duration_s:.3f} s")
    w("Start", _time(info.start_ns))
    w("End", _time(info.end_ns))
    w("Messages", str(info.message_count))
    for i, t in enumerate(info.topics):
        label = "Topic information" if i == 0 else ""
        print(f"{label + (':' if label else ''):<18}Topic: {t.name} | Type: {t.type} | Count: {t.count} | "
              f"QoS: {_qos_words(t.qos)}", file=out)
    for k, v in sorted(info.custom_data.items()):
        w(f"custom_data {k}", v)


def main(args) -> int:
    from ..recording.info import bag_info, reindex
    from ..recording.reader import BagError

    try:
        if args.bag_verb == "info":
            info = bag_info(args.bag)
            print_info(info)
            return 0 if info.finalised else 1
        res = reindex(args.bag, args.output)
    except BagError as exc:
        print(f"deploy-ops bag {args.bag_verb}: error: {exc}", file=sys.stderr)
        return 2
    kept = f"; the original is {res.original}" if res.original else ""
    why = f" (the scan of the original ended: {res.stopped})" if res.stopped else ""
    print(f"wrote {res.output}: {res.messages} messages{why}{kept}")
    return 0
