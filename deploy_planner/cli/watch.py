"""Follow a planning run: a progress bar from /deploy/status, then the timeline as a table.

``deploy-ops watch [--timeout S]`` waits for the next timeline of the run being
planned (or, if none is running, the latched one) and prints its events.
Rejections on /deploy/errors are printed as they come.
"""
import json
import sys
import time

HELP = "progress of the planning run, then its timeline"


def add_arguments(parser):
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


def main(args) -> int:
    from msg_adapters import topics as T

    from ._ros import session

    state = {"run": None, "timeline": None, "printed_errors": 0}
    with session("deploy_ops_watch") as s:
        got = {"status": [], "timeline": [], "errors": []}
        s.subscribe(T.STATUS, got["status"].append)
        s.subscribe(T.TIMELINE, got["timeline"].append)
        s.subscribe(T.ERRORS, got["errors"].append)
        deadline = time.monotonic() + args.timeout
        finished = set()
        while time.monotonic() < deadline:
            s.spin_until(lambda: False, 0.1)
            for text in got["errors"][state["printed_errors"]:]:
                e = json.loads(text)
                print(f"\nrejected on {e['topic']}: {e['path']}: {e['reason']}", file=sys.stderr)
            state["printed_errors"] = len(got["errors"])
            for text in got["status"]:
                st = json.loads(text)
                if st.get("node", "planner") and st["state"] in ("running", "finished", "aborted"):
                    state["run"] = st["run_id"]
                    if st["state"] != "running":
                        finished.add(st["run_id"])
                    if not args.no_bar:
                        sys.stderr.write("\r" + bar(st))
                        sys.stderr.flush()
            got["status"].clear()
            for text in got["timeline"]:
                tl = json.loads(text)
                if state["run"] is None or tl["run_id"] == state["run"]:
                    state["timeline"] = tl
            if state["timeline"] is not None:
                break
    if not args.no_bar:
        sys.stderr.write("\n")
    if state["timeline"] is None:
        print("deploy-ops watch: no timeline within the timeout", file=sys.stderr)
        return 1
    print(timeline_table(state["timeline"]))
    return 0
