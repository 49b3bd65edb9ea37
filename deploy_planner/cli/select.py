"""Choose which plan of the latest front the scheduler turns into the timeline.

``deploy-ops select fastest|cheapest|knee|N [--run RUN] [--timeout S]``: a policy or the
index of a plan in the front (sorted by propellant) of run ``RUN`` (default ``*``: the
scheduler's latest run). The select@2 document carries a request id of its own; the
command publishes it once the scheduler reads /deploy/select and this console's readers of
/deploy/timeline and /deploy/errors are matched with the scheduler's writers, requires the
scheduler's acknowledgement, and then waits for the answer bearing that request id: the
timeline (exit 0, one summary line) or the scheduler's rejection (exit 1, its reason, e.g.
an index past the front or an unknown run). A selection that does not reach the scheduler,
or gets no answer within the timeout, fails with exit 1 and says so.

When the node set has a recorder (``deploy-ops up`` reports one, or the graph shows it), the
command first waits, up to 30 s (``$DEPLOY_OPS_WAIT_RECORDER_S``; 0: not at all) and not
counted in ``--timeout``, until the recorder has matched its writer, saying on stderr what
it waits for: a selection published while the recorder is being restarted would be in no
bag (deploy_planner.cli._wait_recorder).
"""
import json
import sys
import time

HELP = "select a plan of the front (fastest, cheapest, knee or an index)"
POLICY = {"fastest": "min_duration", "cheapest": "min_propellant", "knee": "knee",
          "min_duration": "min_duration", "min_propellant": "min_propellant"}


def add_arguments(parser):
    parser.add_argument("choice", help="fastest | cheapest | knee | plan index")
    parser.add_argument("--run", default="*", help="run id (default *: the scheduler's latest run)")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds for the whole exchange")


def selection(choice: str, run_id: str, request_id=None):
    import msg_adapters

    if choice in POLICY:
        return msg_adapters.Selection(run_id=run_id, policy=POLICY[choice], request_id=request_id)
    try:
        index = int(choice)
    except ValueError:
        raise ValueError(f"choice must be fastest, cheapest, knee or a plan index, got {choice!r}") from None
    if index < 0:
        raise ValueError("plan index must be >= 0")
    return msg_adapters.Selection(run_id=run_id, plan_index=index, request_id=request_id)


def answer(request_id: str, timelines, errors):
    """("timeline", doc) or ("error", doc) bearing ``request_id``, or None."""
    for kind, texts in (("error", errors), ("timeline", timelines)):
        for text in texts:
            doc = json.loads(text)
            if doc.get("request_id") == request_id:
                return kind, doc
    return None


def main(args) -> int:
    import msg_adapters
    from msg_adapters import topics as T

    from ._control import ask, new_request_id, wait_for
    from ._ros import session

    rid = new_request_id("select")
    sel = selection(args.choice, args.run, rid)  # argument errors before any ROS traffic
    deadline = time.monotonic() + args.timeout
    with session("deploy_ops_select") as s:
        timelines, errors = [], []
        answers = [(s.subscribe(T.TIMELINE, timelines.append), T.TIMELINE),
                   (s.subscribe(T.ERRORS, errors.append), T.ERRORS)]
        problem = ask(s, T.SELECT, msg_adapters.encode(sel), answers, deadline)
        if problem is not None:
            print(f"deploy-ops select: the selection did not reach the scheduler: {problem}", file=sys.stderr)
            return 1
        got = wait_for(s, lambda: answer(rid, timelines, errors), deadline + s.recorder_wait_s)
    if got is None:
        print(f"deploy-ops select: the scheduler acknowledged selection {rid} but sent no timeline "
              f"or rejection within {args.timeout:g} s", file=sys.stderr)
        return 1
    kind, doc = got
    if kind == "error":
        print(f"deploy-ops select: rejected by {doc.get('node') or 'the scheduler'}: {doc['path']}: "
              f"{doc['reason']}", file=sys.stderr)
        return 1
    print(f"run {doc['run_id']}: plan {doc['plan_index']} scheduled ({len(doc['events'])} events)")
    return 0
