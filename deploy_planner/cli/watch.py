"""Follow a planning run: a progress bar from /deploy/status, then the timeline as a table.

``deploy-ops watch [--run RUN_ID] [--timeout S]`` follows one run and prints the events of
its timeline (exit 0), or says that it was aborted (exit 1):

- ``--run RUN_ID`` (as ``deploy-ops publish`` prints it): that run, queued, running or done
  (a done run is shown if the latched timeline is its own);
- without ``--run``: the run a status shows queued, running or cancelling after watch
  began (the one the last ``publish`` started, when nothing else is queued before it); if
  the planner is idle (its /diagnostics: nothing running or queued), the run that ended
  last (``last_run``). A latched timeline of any other run is never shown.

Rejections on /deploy/errors are printed as they come.
"""
import json
import sys
import time

HELP = "progress of the planning run, then its timeline"


def add_arguments(parser):
    parser.add_argument("--run", default=None, help="the run to follow (default: see above)")
    parser.add_argument("--timeout", type=float, default=600.0, help="give up after S seconds")
    parser.add_argument("--no-bar", action="store_true", help="no progress bar")


def bar(status: dict, width: int = 30) -> str:
    """One progress line of a status@1 document."""
    eta = status.get("eta_s")
    frac = None
    if eta is not None and status["state"] == "running":
        # fraction from the ETA is unknown without the elapsed time; show generations
        frac = None
    if status["state"] == "finished":
        frac = 1.0
    fill = "#" * int(width * (frac or 0.0))
    hv = status.get("hypervolume")
    return (f"[{fill:<{width}}] {status['run_id']} {status['state']:<8} gen {status['generation']:4d} "
            f"evals {status['evaluations']:7d} front {status['front_size']:4d} "
            f"HV {'-' if hv is None else format(hv, '.4g')} ETA {'-' if eta is None else format(eta, '.1f') + ' s'}")


def timeline_table(doc: dict) -> str:
    from ._format import table

    rows = []
    for e in doc["events"]:
        d = e.get("details", {})
        prop = d.get("propellant")
        rows.append([e["kind"], e["start"], e["end"], e.get("satellite_id") or "",
                     "" if prop is None else f"{prop:.3f}"])
    head = f"timeline of run {doc['run_id']} (manifest {doc['manifest_id']}, plan {doc['plan_index']})"
    return head + "\n" + table(["event", "start", "end", "satellite", "propellant [kg]"], rows)


class Follow:
    """Which run to follow and what is known of it, from statuses, timelines and the planner's
    /diagnostics (``planner_idle``: (last run, its state) when nothing runs or is queued)."""

    LIVE = ("queued", "running", "cancelling")

    def __init__(self, run=None):
        self.run, self.state, self.timeline = run, None, None
        self.front_size, self.unschedulable = None, False

    def status(self, st: dict) -> bool:
        """Take one status document; True if it is of the run followed."""
        if self.run is None and st["state"] in self.LIVE:
            self.run = st["run_id"]
        if st["run_id"] != self.run:
            return False
        self.state = st["state"]
        self.front_size = st.get("front_size")
        return True

    def error(self, e: dict) -> None:
        """An error report: the scheduler could not schedule the followed run's plan."""
        if self.run is not None and e.get("topic") == "/deploy/plan" and self.run in e.get("raw", ""):
            self.unschedulable = True

    def planner_idle(self, last_run: str, last_state: str) -> None:
        if self.run is None and last_run:
            self.run = last_run
        if last_run and last_run == self.run and self.state is None:
            self.state = last_state

    def take_timeline(self, tl: dict) -> None:
        if self.run is not None and tl["run_id"] == self.run:
            self.timeline = tl

    def done(self) -> bool:
        """A timeline, an aborted run, or a finished run that will have none (an empty front,
        or a plan the scheduler rejected)."""
        return (self.timeline is not None or self.state == "aborted" or self.unschedulable
                or (self.state == "finished" and self.front_size == 0))


def _planner_diagnostics(arr):
    """(last_run, last_state) of an idle planner's /diagnostics, else None."""
    for st in arr.status:
        if not st.name.startswith("deploy_planner/"):
            continue
        values = {kv.key: kv.value for kv in st.values}
        if "last_run" in values and values.get("run_id") == "" and values.get("queued") == "0":
            return values["last_run"], values.get("last_state", "")
    return None


def main(args) -> int:
    from diagnostic_msgs.msg import DiagnosticArray

    from msg_adapters import topics as T

    from ._ros import session

    follow = Follow(args.run)
    printed_errors = 0
    with session("deploy_ops_watch") as s:
        got = {"status": [], "timeline": [], "errors": [], "idle": []}
        s.subscribe(T.STATUS, got["status"].append)
        s.subscribe(T.TIMELINE, got["timeline"].append)
        s.subscribe(T.ERRORS, got["errors"].append)
        s.node.create_subscription(DiagnosticArray, "/diagnostics",
                                   lambda arr: got["idle"].append(_planner_diagnostics(arr)), 50)
        deadline = time.monotonic() + args.timeout
        while time.monotonic() < deadline and not follow.done():
            s.spin_until(lambda: False, 0.1)
            for text in got["errors"][printed_errors:]:
                e = json.loads(text)
                print(f"\nrejected on {e['topic']}: {e['path']}: {e['reason']}", file=sys.stderr)
                follow.error(e)
            printed_errors = len(got["errors"])
            for text in got["status"]:
                st = json.loads(text)
                if follow.status(st) and not args.no_bar:
                    sys.stderr.write("\r" + bar(st))
                    sys.stderr.flush()
            got["status"].clear()
            if follow.run is None or follow.state is None:  # an idle planner names the last run
                for idle in got["idle"]:
                    if idle is not None:
                        follow.planner_idle(*idle)
            got["idle"].clear()
            for text in got["timeline"]:
                follow.take_timeline(json.loads(text))
            if follow.run is not None:
                got["timeline"].clear()  # those of other runs are never shown
    if not args.no_bar:
        sys.stderr.write("\n")
    if follow.timeline is not None:
        print(timeline_table(follow.timeline))
        return 0
    if follow.state == "aborted":
        print(f"deploy-ops watch: run {follow.run} was aborted", file=sys.stderr)
        return 1
    if follow.unschedulable:
        print(f"deploy-ops watch: run {follow.run}: the scheduler rejected its plan (above)", file=sys.stderr)
        return 1
    if follow.state == "finished" and follow.front_size == 0:
        print(f"deploy-ops watch: run {follow.run} finished with an empty front: no timeline", file=sys.stderr)
        return 1
    what = f"run {follow.run} ({follow.state or 'no status seen'})" if follow.run else "no run"
    print(f"deploy-ops watch: {what}: no timeline within {args.timeout:g} s", file=sys.stderr)
    return 1
