"""Republish a recording's inputs into a live node set.

``deploy-ops replay BAG [--rate R]``: the messages of /deploy/constraints,
/deploy/manifest and /deploy/select in the bag (a killed recorder's file is read
up to its last complete chunk) are published again with their recorded spacing
divided by ``R`` (``--rate 0``: back to back), each acknowledged by the live
readers before the next. They go out as the topics' typed messages, whatever the bag holds
(typed messages, or the JSON documents of recordings made before the typed interface); a
recorded input that is not a valid document (one the node set rejected when it was recorded)
has no typed message and is skipped, with a line naming it.
"""
import sys
import time

HELP = "republish a recording's inputs (manifest, constraints, select)"
INPUTS = ("/deploy/constraints", "/deploy/manifest", "/deploy/select")


def add_arguments(parser):
    parser.add_argument("bag", help="MCAP bag written by the recorder")
    parser.add_argument("--rate", type=float, default=1.0, help="speed factor (0: no delays)")
    parser.add_argument("--wait", type=float, default=10.0, help="seconds to wait for the planner")
    parser.add_argument("--readers", type=int, default=1,
                        help="nodes that must read the manifest before replaying (planner, scheduler, "
                             "evaluators, recorder: give the node set's size; default 1)")


def read_messages(path):
    """Messages of a bag, finalised or truncated (killed recorder)."""
    from ..recording import BagError, BagReader, read_truncated

    try:
        reader = BagReader(path)
    except BagError:
        return list(read_truncated(path))
    with reader:
        return list(reader)


def main(args) -> int:
    from msg_adapters import topics as T

    from ._ros import session

    msgs = [m for m in read_messages(args.bag) if m.topic in INPUTS]
    if not msgs:
        print(f"deploy-ops replay: {args.bag} holds no input messages", file=sys.stderr)
        return 1
    import msg_adapters

    skipped = 0
    with session("deploy_ops_replay") as s:
        if not s.wait_for_node_set(T.MANIFEST, args.wait, args.readers):
            print(f"deploy-ops replay: fewer than {args.readers} node(s) read {T.MANIFEST.name} "
                  f"after {args.wait:g} s (is the node set running?)", file=sys.stderr)
            return 1
        for name in sorted({m.topic for m in msgs} - {T.MANIFEST.name}):
            if not s.wait_for_matched(T.TOPICS[name], args.wait):
                print(f"deploy-ops replay: the readers of {name} did not all match within "
                      f"{args.wait:g} s", file=sys.stderr)
                return 1
        t_bag, t_wall = msgs[0].stamp_ns, time.monotonic()
        for m in msgs:
            if args.rate > 0:
                delay = (m.stamp_ns - t_bag) / 1e9 / args.rate - (time.monotonic() - t_wall)
                if delay > 0:
                    time.sleep(delay)
            try:
                acked = s.publish(T.TOPICS[m.topic], m.text)
            except msg_adapters.DecodeError as exc:
                skipped += 1
                print(f"deploy-ops replay: skipped a {m.topic} message that is not a valid document "
                      f"({exc.path}: {exc.reason})", file=sys.stderr)
                continue
            if not acked:
                print(f"deploy-ops replay: {m.topic} was not acknowledged by every reader "
                      f"({s.unacknowledged(T.TOPICS[m.topic])})", file=sys.stderr)
                return 1
        s.linger([T.TOPICS[name] for name in sorted({m.topic for m in msgs})], timeout_s=args.wait)
    extra = f" ({skipped} invalid ones skipped)" if skipped else ""
    print(f"replayed {len(msgs) - skipped} input messages from {args.bag}{extra}")
    return 0
