"""Choose which plan of the latest front the scheduler turns into the timeline.

``deploy-ops select fastest|cheapest|knee|N [--run RUN]``: a policy or the index
of a plan in the front (sorted by propellant). Waits for the scheduler's new
timeline (or its rejection on /deploy/errors) and prints a one-line summary.
"""
import json
import sys

HELP = "select a plan of the front (fastest, cheapest, knee or an index)"
POLICY = {"fastest": "min_duration", "cheapest": "min_propellant", "knee": "knee",
          "min_duration": "min_duration", "min_propellant": "min_propellant"}


def add_arguments(parser):
    parser.add_argument("choice", help="fastest | cheapest | knee | plan index")
    parser.add_argument("--run", default=None, help="run id (default: the latest plan's)")
    parser.add_argument("--timeout", type=float, default=10.0)


def selection(choice: str, run_id: str):
    import msg_adapters

    if choice in POLICY:
        return msg_adapters.Selection(run_id=run_id, policy=POLICY[choice])
    try:
        index = int(choice)
    except ValueError:
        raise ValueError(f"choice must be fastest, cheapest, knee or a plan index, got {choice!r}") from None
    if index < 0:
        raise ValueError("plan index must be >= 0")
    return msg_adapters.Selection(run_id=run_id, plan_index=index)


def main(args) -> int:
    import msg_adapters
    from msg_adapters import topics as T

    from ._ros import session

    selection(args.choice, "check")  # argument errors before any ROS traffic
    with session("deploy_ops_select") as s:
        plans, timelines, errors = [], [], []
        s.subscribe(T.PLAN, plans.append)
        if not s.spin_until(lambda: plans, args.timeout) and args.run is None:
            print("deploy-ops select: no plan received", file=sys.stderr)
            return 1
        run_id = args.run or json.loads(plans[-1])["run_id"]
        s.subscribe(T.TIMELINE, timelines.append)
        s.subscribe(T.ERRORS, errors.append)
        s.spin_until(lambda: timelines, 2.0)  # the latched one
        before = len(timelines)
        sel = selection(args.choice, run_id)
        if not s.wait_for_readers(T.SELECT, args.timeout):
            print("deploy-ops select: no scheduler is running", file=sys.stderr)
            return 1
        s.publish(T.SELECT, msg_adapters.encode(sel))
        s.spin_until(lambda: len(timelines) > before or any(
            json.loads(e)["topic"] == T.SELECT.name for e in errors), args.timeout)
    for text in errors:
        e = json.loads(text)
        if e["topic"] == T.SELECT.name:
            print(f"deploy-ops select: rejected: {e['path']}: {e['reason']}", file=sys.stderr)
            return 1
    if len(timelines) <= before:
        print("deploy-ops select: no new timeline within the timeout", file=sys.stderr)
        return 1
    tl = json.loads(timelines[-1])
    print(f"run {tl['run_id']}: plan {tl['plan_index']} scheduled ({len(tl['events'])} events)")
    return 0
