"""How long a SIGKILLed node of ``deploy-ops up`` takes to serve again.

``python bench/restart_times.py [--repeats N]`` (ROS_DOMAIN_ID from the environment, else a
free one; loopback) starts ``deploy-ops up --evaluators 1`` with the default restart policy,
then SIGKILLs each node in turn and measures, from the kill:

- ``restarted``: the supervisor's "restarted <node>" line (its respawn delay, 1 s);
- ``serving``: for the planner and the evaluator, their "kernels loaded" log line (warm cache);
  for the scheduler and the recorder, a reader of theirs with a new endpoint GID in the graph.

Each node is killed ``--repeats`` times, 20 s apart (so the backoff starts at 1 s each time).
Prints one line per node with the median and range. Not part of ``make bench``'s goals: the
figures are quoted in docs/operations.md.
"""
from __future__ import annotations

import argparse
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

NODES = ("evaluator_1", "scheduler", "recorder", "planner")
READS = {"scheduler": "/deploy/plan", "recorder": "/deploy/status"}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    from deploy_planner.nodes import dds

    lease = None if os.environ.get("ROS_DOMAIN_ID") else dds.free_domains(1)
    domain = int(os.environ.get("ROS_DOMAIN_ID") or lease.ids[0])
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               PYTHONUNBUFFERED="1")
    os.environ.update(ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    tmp = Path(tempfile.mkdtemp(prefix="restart_times_"))
    log_path = tmp / "up.log"
    log = open(log_path, "wb")  # noqa: SIM115
    up = subprocess.Popen([sys.executable, "-m", "deploy_planner.cli", "up", "--evaluators", "1",
                           "--bag-dir", str(tmp / "bags")], env=env, cwd=str(ROOT), stdout=log,
                          stderr=subprocess.STDOUT, start_new_session=True)
    from deploy_planner.cli._ros import session

    results = {n: {"restarted": [], "serving": []} for n in NODES}
    try:
        with session("deploy_ops_restart_bench") as s:
            def gids(node, topic):
                return {bytes(i.endpoint_gid) for i in s.node.get_subscriptions_info_by_topic(topic)
                        if i.node_name == node}

            def text():
                return log_path.read_text(errors="replace")

            def wait(pred, timeout_s=120.0):
                t_end = time.monotonic() + timeout_s
                while time.monotonic() < t_end:
                    s.executor.spin_once(timeout_sec=0.02)
                    if pred():
                        return True
                return False
            assert wait(lambda: text().count("kernels loaded") >= 2), text()
            assert wait(lambda: all(gids(n, t) for n, t in READS.items())), "scheduler/recorder not seen"
            time.sleep(2.0)
            for _ in range(args.repeats):
                for node in NODES:
                    pid = int(re.findall(rf"(?:started|restarted) {node} \((?:restart \d+, )?pid (\d+)\)", text())[-1])
                    before_log = len(text())
                    old = gids(node, READS[node]) if node in READS else set()
                    t0 = time.monotonic()
                    os.kill(pid, signal.SIGKILL)
                    assert wait(lambda: f"restarted {node}" in text()[before_log:]), text()[before_log:]
                    results[node]["restarted"].append(time.monotonic() - t0)
                    if node in READS:
                        ok = wait(lambda: gids(node, READS[node]) - old)
                    else:
                        ok = wait(lambda: f"[{node}]: kernels loaded" in text()[before_log:])
                    assert ok, text()[before_log:]
                    results[node]["serving"].append(time.monotonic() - t0)
                    time.sleep(20.0)
    finally:
        up.send_signal(signal.SIGTERM)
        up.wait(timeout=60)
        log.close()
    load = os.getloadavg()[0]
    print(f"SIGKILL to serving again, {args.repeats} kills each, deploy-ops up --evaluators 1 "
          f"(load average {load:.1f}):")
    for node, r in results.items():
        def fmt(xs):
            return f"median {statistics.median(xs):.2f} s (range {min(xs):.2f}-{max(xs):.2f})"
        print(f"  {node:12s} restarted {fmt(r['restarted'])}; serving {fmt(r['serving'])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
