"""Start the node set, one process per node: planner, N evaluators, scheduler, recorder.

``deploy-ops up [--evaluators N] [--bag-dir DIR] [--no-recorder] [-p NODE:NAME:=VALUE ...]``
runs until Ctrl-C (or SIGTERM), then stops every child with SIGINT (SIGKILL
after a grace period). Children inherit ROS_DOMAIN_ID and
ROS_AUTOMATIC_DISCOVERY_RANGE. ``--composed`` runs them in one process
instead (``deploy_planner.nodes.launch``). Each evaluator process evaluates its share of
a batch on ``--evaluator-workers`` threads (default: the machine's cores divided among the
evaluators, at least 1), so that N evaluators on one machine do not oversubscribe it.
"""
import os
import signal
import subprocess
import sys
import time

HELP = "start the node set (planner, evaluators, scheduler, recorder)"


def add_arguments(parser):
    parser.add_argument("--evaluators", type=int, default=1, help="evaluator processes (default 1)")
    parser.add_argument("--bag-dir", default="bags", help="recorder bag directory")
    parser.add_argument("--no-recorder", action="store_true")
    parser.add_argument("--composed", action="store_true", help="all nodes in one process")
    parser.add_argument("--evaluator-workers", type=int, default=None, metavar="N",
                        help="threads per evaluator process (default: cores / evaluators, at least 1)")
    parser.add_argument("-p", "--param", action="append", default=[], metavar="NODE:NAME:=VALUE",
                        help="node parameter, e.g. planner:eval_timeout_s:=2.0 (repeatable)")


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


def stop(procs, grace_s: float = 10.0) -> None:
    """SIGINT every child, then SIGKILL those still running after ``grace_s``."""
    for _, p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
    deadline = time.monotonic() + grace_s
    for _, p in procs:
        try:
            p.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait(timeout=5)


def main(args) -> int:
    procs = []
    stopping = {"flag": False}

    def on_term(signum, frame):
        stopping["flag"] = True
    old = signal.signal(signal.SIGTERM, on_term)
    old_int = signal.signal(signal.SIGINT, on_term)
    try:
        for label, argv in commands(args):
            procs.append((label, subprocess.Popen(argv, env=os.environ.copy())))
            print(f"started {label} (pid {procs[-1][1].pid})", flush=True)
        while not stopping["flag"]:
            for label, p in procs:
                if p.poll() is not None:
                    print(f"{label} exited with {p.returncode}; stopping", file=sys.stderr, flush=True)
                    stopping["flag"] = True
            time.sleep(0.2)
    finally:
        signal.signal(signal.SIGTERM, old)
        signal.signal(signal.SIGINT, old_int)
        stop(procs)
    return 0
