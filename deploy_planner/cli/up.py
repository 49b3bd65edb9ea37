"""Start the node set, one process per node, and keep it running: planner, N evaluators,
scheduler, recorder.

``deploy-ops up [--evaluators N] [--bag-dir DIR] [--no-recorder] [-p NODE:NAME:=VALUE ...]
[--no-respawn] [--respawn-delay S] [--max-restarts K]`` runs until Ctrl-C (or SIGTERM),
then stops the children with SIGTERM (SIGKILL after a grace period): the planner first (a
run in progress ends ``aborted``), then the evaluators and the scheduler, the recorder last. A child that exits is
restarted (like ROS 2 launch's ``respawn``), with exponential backoff from
``--respawn-delay`` and at most ``--max-restarts`` restarts within a minute; past that
it is left stopped and the other nodes keep serving (deploy_planner.nodes.supervisor).
The supervisor's state (per node: state, pid, restarts, last exit code) is published on
/diagnostics once a second by a console node ``deploy_ops_up``, and every restart is
printed. Children inherit ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE. ``--composed``
runs the nodes in one process instead (``deploy_planner.nodes.launch``). Each evaluator
process evaluates its share of a batch on ``--evaluator-workers`` threads (default: the
machine's cores divided among the evaluators, at least 1), so that N evaluators on one
machine do not oversubscribe it.
"""
import os
import signal
import sys
import threading
import time

HELP = "start the node set (planner, evaluators, scheduler, recorder) and keep it running"


def add_arguments(parser):
    parser.add_argument("--evaluators", type=int, default=1, help="evaluator processes (default 1)")
    parser.add_argument("--bag-dir", default="bags", help="recorder bag directory")
    parser.add_argument("--no-recorder", action="store_true")
    parser.add_argument("--composed", action="store_true", help="all nodes in one process")
    parser.add_argument("--evaluator-workers", type=int, default=None, metavar="N",
                        help="threads per evaluator process (default: cores / evaluators, at least 1)")
    parser.add_argument("-p", "--param", action="append", default=[], metavar="NODE:NAME:=VALUE",
                        help="node parameter, e.g. planner:eval_timeout_s:=2.0 (repeatable)")
    parser.add_argument("--no-respawn", action="store_true", help="do not restart a node that exits")
    parser.add_argument("--respawn-delay", type=float, default=1.0, metavar="S",
                        help="seconds before the first restart; doubles per consecutive restart (max 30)")
    parser.add_argument("--max-restarts", type=int, default=5, metavar="K",
                        help="restarts of one node within 60 s before it is left stopped (default 5)")


def evaluator_workers(args) -> int:
    """Threads per evaluator process: ``--evaluator-workers``, else cores / evaluators."""
    n = getattr(args, "evaluator_workers", None)
    if n is not None:
        return max(1, int(n))
    return max(1, (os.cpu_count() or 1) // max(1, args.evaluators))


def commands(args):
    """(label, argv) of each child process."""
    py = [sys.executable, "-m"]
    params = {}
    for item in args.param:
        node, _, rest = item.partition(":")
        if not rest or ":=" not in rest:
            raise ValueError(f"--param {item!r}: expected NODE:NAME:=VALUE")
        params.setdefault(node, []).extend(["-p", rest])

    def ros(node, extra=()):
        p = list(extra) + params.get(node, []) + params.get("evaluator" if node.startswith("evaluator") else "", [])
        return ["--ros-args", *p] if p else []
    if args.composed:
        argv = py + ["deploy_planner.nodes.launch", "--evaluators", str(args.evaluators),
                     "--bag-dir", args.bag_dir] + (["--no-recorder"] if args.no_recorder else [])
        return [("node-set", argv)]
    out = [("planner", py + ["deploy_planner.nodes.planner"] + ros("planner"))]
    for k in range(args.evaluators):
        name = f"evaluator_{k + 1}"
        extra = ["-r", f"__node:={name}", "-p", f"workers:={evaluator_workers(args)}"]
        out.append((name, py + ["deploy_planner.nodes.evaluator"] + ros(name, extra)))
    out.append(("scheduler", py + ["deploy_planner.nodes.scheduler"] + ros("scheduler")))
    if not args.no_recorder:
        out.append(("recorder", py + ["deploy_planner.nodes.recorder"]
                    + ros("recorder", ["-p", f"bag_dir:={args.bag_dir}"])))
    return out


def policy(args):
    """The restart policy of every child, from the arguments."""
    from ..nodes.supervisor import RestartPolicy

    return RestartPolicy(respawn=not args.no_respawn, delay_s=max(0.0, float(args.respawn_delay)),
                         max_restarts=max(0, int(args.max_restarts)))


def supervisor(args, on_event=None, env=None, log_dir=None, popen_kwargs=None):
    """A :class:`~deploy_planner.nodes.supervisor.Supervisor` of the node set's processes
    (not started). ``log_dir``: each child's output appended to ``<label>.log`` there."""
    from ..nodes.supervisor import Child, Supervisor

    children = []
    for label, argv in commands(args):
        out = None
        if log_dir is not None:
            out = open(os.path.join(log_dir, f"{label}.log"), "ab")  # noqa: SIM115 - lives with the child
        stage = {"planner": 0, "recorder": 2}.get(label, 1)  # the recorder last: it records the others
        children.append(Child(label, argv, policy(args), env=env, stdout=out, stop_stage=stage))
    return Supervisor(children, on_event=on_event or (lambda line: print(line, flush=True)),
                      popen_kwargs=popen_kwargs)


class DiagnosticsPublisher:
    """The supervisor's state on /diagnostics, from a console node ``deploy_ops_up``."""

    def __init__(self, sup):
        from diagnostic_msgs.msg import DiagnosticArray

        from ._ros import Session

        self.sup = sup
        self.session = Session("deploy_ops_up")
        self.pub = self.session.node.create_publisher(DiagnosticArray, "/diagnostics", 10)

    def publish(self) -> None:
        from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

        level = {"running": DiagnosticStatus.OK, "restarting": DiagnosticStatus.WARN,
                 "failed": DiagnosticStatus.ERROR, "stopped": DiagnosticStatus.WARN}
        arr = DiagnosticArray()
        arr.header.stamp = self.session.node.get_clock().now().to_msg()
        for row in self.sup.report():
            st = DiagnosticStatus(level=level[row["state"]], name=f"deploy_planner/supervisor/{row['label']}",
                                  message=row["state"], hardware_id="")
            st.values = [KeyValue(key=k, value=str(v)) for k, v in row.items() if k != "label"]
            arr.status.append(st)
        self.pub.publish(arr)

    def spin(self, seconds: float) -> None:
        self.session.executor.spin_once(timeout_sec=seconds)

    def close(self) -> None:
        self.session.close()


def main(args) -> int:
    stopping = threading.Event()

    def on_signal(signum, frame):
        stopping.set()
    old = {s: signal.signal(s, on_signal) for s in (signal.SIGTERM, signal.SIGINT)}
    sup = supervisor(args, popen_kwargs={"start_new_session": True})  # Ctrl-C reaches up alone
    diag = None
    try:
        sup.start()
        try:
            diag = DiagnosticsPublisher(sup)
        except Exception as exc:  # noqa: BLE001 - supervision works without the report
            print(f"deploy-ops up: no /diagnostics report ({exc!r})", file=sys.stderr, flush=True)
        last = 0.0
        while not stopping.is_set():
            sup.poll()
            now = time.monotonic()
            if diag is not None and now - last >= 1.0:
                last = now
                diag.publish()
            if diag is not None:
                diag.spin(0.2)
            else:
                stopping.wait(0.2)
    finally:
        codes = sup.stop()
        if diag is not None:
            diag.close()
        for s, h in old.items():
            signal.signal(s, h)
        print("stopped the node set (" + ", ".join(f"{k} {v}" for k, v in codes.items()) + ")", flush=True)
    return 0
