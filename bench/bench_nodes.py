"""Node set benchmark: the seed 000 §4.4.1 scenario planned in-process, through one
evaluator process and through two (three node sets, each on its own loopback DDS domain).

``python bench/bench_nodes.py`` (or ``run()``) prints, per setting, the planning wall
time of each configuration, the ratios and the goals:

* one evaluator at most 15 % slower than in-process (same threads per evaluation);
* two evaluators at least 1.7x faster than one, on two cores (one thread each).

Settings (the scenario's MOPSO budget, 20 particles x 30 generations, seed 0):

* ``shape_based``: the scenario as written (shape-based low-thrust legs, ~ms per route);
* ``analytical``: the same with ``optimiser.low_thrust.fidelity: analytical`` (~0.1 ms
  per route: the in-process run is too fast for remote evaluation to pay off; this
  setting shows the plumbing cost per round trip).

Thread policies: ``threads=cores`` (in-process and a single evaluator split a batch over
the machine's cores, as by default; two evaluators get cores/2 each, as ``deploy-ops up``
gives them) and ``threads=1`` (every evaluation single-threaded: the setting the
two-evaluator goal is about). Remote wall time is measured at a probe node from the
planner's first ``running`` status to its ``finished`` status; the per-batch round trip
and the evaluators' busy time come from /diagnostics. Node processes are started with
``deploy-ops up``'s command lines, warm their kernels at start, and are stopped by pid.
All node sets are started first; then ``REPEATS`` rounds each run every configuration
once, so that a drift of the machine's speed (on a shared virtual machine, runs of one
configuration minutes apart were seen to differ by 30 %) falls on all of them alike. Each
timed figure is the best of its runs, with their median beside it (the first run of a
node set is reported too).

Before the node sets, the transport floor: the round trip of one batch's messages
(a 20-candidate EvalRequest, a 20-cost EvalResult) between two rclpy processes with nothing
encoded, decoded or evaluated (``bench/echo_node.py``), read as the nodes read the
evaluation topics (deploy_planner.nodes.direct) and, for comparison, through executor
callbacks. Times the number of batches, the first bounds the one-evaluator ratio from
below on this machine whatever the node code does. Then the compute ceiling: one process
evaluating a fixed batch 31 times against two processes evaluating its halves at once
(``bench/halves.py``, no ROS), the two-evaluator speed-up this machine allows before any
plumbing or planner work.
"""
from __future__ import annotations

import dataclasses
import os
import signal
import statistics
import subprocess
import sys
import time
from types import SimpleNamespace

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, ROOT)
os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(ROOT, ".numba_cache"))
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.pop("ROS_STATIC_PEERS", None)

SCENARIO = os.path.join(ROOT, "scenarios", "seed000_4_4_1_leo6.yaml")
REPEATS = 5
GOAL_ONE = 1.15   # one evaluator / in-process, at most
GOAL_TWO = 1.7    # one evaluator / two evaluators, at least
FIDELITIES = ("shape_based", "analytical")


def _inputs(fidelity: str, workers, tag: str):
    from deploy_planner.planning import load_scenario

    m, c = load_scenario(SCENARIO)
    opt = dict(c.optimiser, low_thrust={"fidelity": fidelity})
    if workers is not None:
        opt["workers"] = int(workers)
    return dataclasses.replace(m, id=f"bench_{tag}"), dataclasses.replace(c, optimiser=opt)


def in_process(fidelity: str, workers) -> float:
    """Wall time [s] of one ``plan()`` call (kernels already loaded)."""
    from deploy_planner.planning import plan

    m, c = _inputs(fidelity, workers, "local")
    t0 = time.perf_counter()  # the whole call, as the node set's status-to-status time
    plan(m, c, seed=0)
    return time.perf_counter() - t0


def _start_child(argv, domain_id: int, log_path: str) -> subprocess.Popen:
    """A child process on ``domain_id`` (loopback discovery, this checkout first on the path),
    in its own session (stopped with its children by :func:`_stop_children`)."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               PYTHONPATH=ROOT + os.pathsep + os.environ.get("PYTHONPATH", ""), PYTHONUNBUFFERED="1")
    log = open(log_path, "wb")  # noqa: SIM115
    return subprocess.Popen(argv, env=env, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)


def _stop_children(procs) -> None:
    """SIGINT every process group still running, SIGKILL those not gone after 15 s."""
    for p in procs:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
    for p in procs:
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=5)


def _probe(domain_id: int, name: str):
    """(context, node, executor) of a probe node on ``domain_id`` with the package's DDS profile."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    from deploy_planner.nodes.dds import use_dds_profile

    use_dds_profile()
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    node = rclpy.create_node(name, context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    return ctx, node, ex


def _close_probe(ctx, node, ex) -> None:
    import rclpy

    try:
        ex.shutdown(timeout_sec=1.0)
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)


class NodeSet:
    """Planner + N evaluator processes (``deploy-ops up`` command lines), a probe node."""

    def __init__(self, n_evaluators: int, evaluator_workers: int, domain_id: int, logdir: str):
        from deploy_planner.cli import up

        args = SimpleNamespace(evaluators=n_evaluators, bag_dir="", no_recorder=True, composed=False,
                               param=[], evaluator_workers=evaluator_workers)
        self.names = [f"evaluator_{k + 1}" for k in range(n_evaluators)]
        self.procs = []
        for label, argv in up.commands(args):
            if label == "scheduler":
                continue
            if label == "planner":
                argv = argv + (["-p"] if "--ros-args" in argv else ["--ros-args", "-p"]) + \
                    ["evaluator_wait_s:=10.0"]
            self.procs.append(_start_child(argv, domain_id, os.path.join(logdir, f"{label}.log")))
        self._init_probe(domain_id)

    def _init_probe(self, domain_id: int) -> None:
        from diagnostic_msgs.msg import DiagnosticArray

        from msg_adapters import topics as T
        from msg_adapters import typed

        self.T = T
        self.ctx, self.node, self.ex = _probe(domain_id, f"deploy_ops_bench_{domain_id}")
        self.status = []  # (wall-clock receive time, status doc)
        self.diag = {}
        self.node.create_subscription(T.STATUS.msg_class, T.STATUS.name,
                                      lambda m: self.status.append((time.time(), typed.to_tree(m))),
                                      T.to_rclpy(dict(T.STATUS.qos, depth=1000)))
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diag, 50)
        self.pubs = {t.name: self.node.create_publisher(t.msg_class, t.name, T.to_rclpy(t.qos))
                     for t in (T.MANIFEST, T.CONSTRAINTS)}

    def _on_diag(self, arr) -> None:
        stamp = arr.header.stamp.sec + 1e-9 * arr.header.stamp.nanosec  # the publisher's clock
        for st in arr.status:
            self.diag[st.name.rsplit("/", 1)[-1]] = (stamp, st.message,
                                                     {kv.key: kv.value for kv in st.values})

    def spin_until(self, done, timeout_s: float, what: str) -> None:
        deadline = time.monotonic() + timeout_s
        while not done():
            if time.monotonic() > deadline:
                raise RuntimeError(f"timed out after {timeout_s} s waiting for {what}")
            self.ex.spin_once(timeout_sec=0.05)

    def wait_ready(self, timeout_s: float = 120.0) -> None:
        T = self.T
        readers = {"planner", *self.names}
        self.spin_until(lambda: readers <= {i.node_name for i in
                                            self.node.get_subscriptions_info_by_topic(T.MANIFEST.name)},
                        timeout_s, "the node set")
        self.spin_until(lambda: all(self.diag.get(n, (0, ""))[1] == "ready" for n in self.names),
                        timeout_s, "warm evaluators")

    def _publish(self, topic, obj) -> None:
        from rclpy.duration import Duration

        from msg_adapters import typed

        msg = typed.to_msg(obj)
        pub = self.pubs[topic.name]
        pub.publish(msg)
        pub.wait_for_all_acked(Duration(seconds=10.0))

    def _snapshot(self, after: float) -> dict:
        names = ["planner", *self.names]
        self.spin_until(lambda: all(self.diag.get(n, (0,))[0] > after for n in names), 10.0, "diagnostics")
        return {n: self.diag[n][2] for n in names}

    def plan(self, manifest, constraints) -> dict:
        T = self.T
        n_c = len(self.status)
        self._publish(T.CONSTRAINTS, constraints)
        # constraints start no run (docs/operations.md, queue policy); a run still going (there
        # was an implicit re-plan until the control verbs) is let end first, neither timed nor counted
        t_c = time.monotonic()

        def replan_done():
            seen = {}
            for _, d in self.status[n_c:]:
                seen[d["run_id"]] = d["state"]
            if any(v == "running" for v in seen.values()):
                return False
            return bool(seen) or time.monotonic() - t_c > 1.0
        self.spin_until(replan_done, 600, "the re-plan of the previous manifest")
        before = self._snapshot(time.time())
        n0 = len(self.status)
        self._publish(T.MANIFEST, manifest)

        def mine():
            return [(t, d) for t, d in self.status[n0:] if d["run_id"].startswith(manifest.id + ".")]
        self.spin_until(lambda: any(d["state"] in ("finished", "aborted") for _, d in mine()), 600, "the run")
        got = mine()
        end = [t for t, d in got if d["state"] in ("finished", "aborted")][0]
        if got[-1][1]["state"] != "finished":
            raise RuntimeError(f"run {manifest.id} aborted")
        wall = end - got[0][0]
        after = self._snapshot(end)
        p0, p1 = before["planner"], after["planner"]
        batches = int(p1["batches"]) - int(p0["batches"])
        rtt = float(p1["round_trip_s"]) - float(p0["round_trip_s"])
        busy = [float(after[n]["busy_s"]) - float(before[n]["busy_s"]) for n in self.names]
        local_rows = int(p1["local_rows"]) - int(p0["local_rows"])
        return {"wall": wall, "batches": batches, "rtt_ms": 1e3 * rtt / max(1, batches),
                "busy_ms": [1e3 * b / max(1, batches) for b in busy], "local_rows": local_rows}

    def close(self) -> None:
        try:
            _close_probe(self.ctx, self.node, self.ex)
        finally:
            _stop_children(self.procs)


PING_SAMPLES = 200


def _request(rows: int = 20):
    """The EvalRequest the planner writes for ``rows`` candidates of the scenario (one
    generation's batch: :func:`halves.batch`)."""
    from msg_adapters import typed
    from msg_adapters.messages import EvalRequest, ProblemRef

    sys.path.insert(0, HERE)
    import halves

    _, packed = halves.batch(rows)
    run_id = "bench_floor.0123456789abcdef.1-s0"
    req = EvalRequest(request_id=f"{run_id}/0.0@evaluator_1", problem=ProblemRef(run_id, "bench_floor"),
                      candidates=tuple(tuple(r) for r in packed.tolist()))
    return typed.to_msg(req)


def transport_floor(domain_id: int, logdir: str, executor: bool = False) -> dict:
    """Round trip of one batch's messages through rclpy and Fast DDS alone: the EvalRequest of 20
    candidates the planner writes, to an echo process (bench/echo_node.py), and an EvalResult of
    20 costs back, published from a worker thread and
    awaited on an event set by the thread of a DirectReader on both sides, as the planner and
    the evaluator do (``executor``: by subscription callbacks of the nodes' executors, as the
    nodes did before deploy_planner.nodes.direct); nothing is encoded, decoded or evaluated.
    Returns median, p10, p90 [ms]."""
    import threading

    from rclpy.serialization import serialize_message

    from deploy_planner.nodes._common import qos
    from deploy_planner.nodes.direct import DirectReader
    from msg_adapters import topics as T

    sys.path.insert(0, HERE)
    import echo_node

    msg = _request()
    argv = [sys.executable, os.path.join(HERE, "echo_node.py")] + (["--executor"] if executor else [])
    log = os.path.join(logdir, "echo_executor.log" if executor else "echo.log")
    proc = _start_child(argv, domain_id, log)
    ctx, node, ex = _probe(domain_id, "bench_ping")
    reader = None
    try:
        got = threading.Event()
        Request, Result = T.EVAL_REQUEST.msg_class, T.EVAL_RESULT.msg_class
        pub = node.create_publisher(Request, echo_node.PING, qos(T.EVAL_REQUEST))
        if executor:
            node.create_subscription(Result, echo_node.PONG, lambda m: got.set(), qos(T.EVAL_RESULT, 1000))
        else:
            reader = DirectReader(node, Result, echo_node.PONG, qos(T.EVAL_RESULT, 1000),
                                  lambda m: got.set(), "bench-pong").start()
        spinner = threading.Thread(target=ex.spin, daemon=True)
        spinner.start()
        deadline = time.monotonic() + 60.0
        while pub.get_subscription_count() < 1 or node.count_publishers(echo_node.PONG) < 1:
            if time.monotonic() > deadline:
                raise RuntimeError("the echo node did not appear within 60 s")
            time.sleep(0.05)
        time.sleep(1.0)
        times = []
        for _ in range(PING_SAMPLES + 20):  # the first 20 are discarded (discovery settling)
            got.clear()
            t0 = time.perf_counter()
            pub.publish(msg)
            if not got.wait(5.0):
                raise RuntimeError("no answer from the echo node within 5 s")
            times.append(time.perf_counter() - t0)
            time.sleep(0.01)  # the evaluator computes between batches
        times = sorted(times[20:])

        def quantile_ms(f: float) -> float:
            return 1e3 * times[int(f * (len(times) - 1))]
        return {"median_ms": quantile_ms(0.5), "p10_ms": quantile_ms(0.1), "p90_ms": quantile_ms(0.9),
                "request_bytes": len(serialize_message(msg))}
    finally:
        try:
            if reader is not None:
                reader.close()
            _close_probe(ctx, node, ex)
        finally:
            _stop_children([proc])


def compute_ceiling(rounds: int = 3, repeats: int = 31) -> dict:
    """What two evaluators could gain over one on this machine if plumbing and the planner's
    own work cost nothing: one process evaluating a fixed 20-candidate batch of the scenario
    ``repeats`` times (one thread) against two processes evaluating its two halves at the
    same time (bench/halves.py, no ROS). Best of ``rounds`` each; seconds and their ratio, and
    the two causes of a ratio under 2: the slower half run alone (the split: each call has a
    fixed cost) and how much slower the halves run together than alone (contention)."""
    def timed(parts) -> float:
        procs = [subprocess.Popen([sys.executable, os.path.join(HERE, "halves.py"), str(a), str(b),
                                   str(repeats)], cwd=ROOT, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  text=True) for a, b in parts]
        try:
            for p in procs:
                if p.stdout.readline().strip() != "ready":
                    raise RuntimeError("bench/halves.py did not start")
            for p in procs:  # both start together
                p.stdin.write("go\n")
                p.stdin.flush()
            return max(float(p.stdout.readline()) for p in procs)
        finally:
            for p in procs:
                try:
                    p.wait(timeout=60)
                except subprocess.TimeoutExpired:
                    p.kill()
    one, two, alone = [], [], []
    for _ in range(rounds):
        one.append(timed([(0, 20)]))
        two.append(timed([(0, 10), (10, 20)]))
        alone.append(max(timed([(0, 10)]), timed([(10, 20)])))
    return {"one_s": min(one), "two_s": min(two), "ratio": min(one) / min(two), "halves_alone_s": min(alone),
            "split_ratio": min(one) / min(alone), "contention": min(two) / min(alone) - 1.0}


def run(domain_id=None) -> dict:
    import tempfile

    cores = os.cpu_count() or 1
    if domain_id is None and os.environ.get("ROS_DOMAIN_ID"):
        domain_id = int(os.environ["ROS_DOMAIN_ID"])
    if domain_id is None:  # four domains no socket on this machine uses, reserved while run() lasts
        from deploy_planner.nodes.dds import free_domains

        lease = free_domains(4, start=os.getpid())
        domains = lease.ids
    else:
        domains = [domain_id + k for k in range(4)]
    print(f"bench_nodes: {os.path.basename(SCENARIO)}, MOPSO 20 x 30, seed 0; {cores} cores, "
          f"ROS_DOMAIN_ID {', '.join(map(str, domains))} (loopback), best of {REPEATS} rounds; load average "
          f"{os.getloadavg()[0]:.2f} at start", flush=True)
    from deploy_planner.nodes._common import warm_up

    warm_up()
    logdir = tempfile.mkdtemp(prefix="bench_nodes_")
    floor = transport_floor(domains[0], logdir)
    via_executor = transport_floor(domains[0], logdir, executor=True)
    print(f"transport floor (rclpy + Fast DDS, no planning code): {floor['request_bytes']}-byte "
          f"EvalRequest and a 20-cost EvalResult between two processes, round trip {floor['median_ms']:.2f} ms "
          f"median (p10 {floor['p10_ms']:.2f}, p90 {floor['p90_ms']:.2f}) of {PING_SAMPLES} with the "
          f"nodes' direct readers; {via_executor['median_ms']:.2f} ms (p10 {via_executor['p10_ms']:.2f}, "
          f"p90 {via_executor['p90_ms']:.2f}) through executor callbacks, "
          f"{via_executor['median_ms'] / floor['median_ms']:.2f}x", flush=True)
    ceiling = compute_ceiling()
    print(f"compute ceiling (no ROS): one process evaluating 31 x 20 candidates {ceiling['one_s']:.3f} s, "
          f"two processes 31 x 10 each at the same time {ceiling['two_s']:.3f} s: {ceiling['ratio']:.2f}x, "
          f"the most two evaluators could gain over one here with free plumbing and planner (the halves "
          f"alone {ceiling['halves_alone_s']:.3f} s: {ceiling['split_ratio']:.2f}x from the split; "
          f"{100 * ceiling['contention']:.0f} % slower together)", flush=True)
    # (evaluators, threads per evaluator, constraints' workers), one node set each, on its own domain
    specs = {("1e", "cores"): (1, cores, None), ("1e", "1"): (1, 1, 1), ("2e", "1"): (2, 1, 1)}
    local = {(fid, w): [] for fid in FIDELITIES for w in (None, 1)}
    nodes = {key: {fid: [] for fid in FIDELITIES} for key in specs}
    sets = {}
    try:
        for q, (key, (n_e, ev_workers, _)) in enumerate(specs.items()):
            sets[key] = NodeSet(n_e, ev_workers, domains[1 + q], logdir)
        for ns in sets.values():
            ns.wait_ready()
        # rounds of every configuration once: the machine's speed drifts by tens of per cent
        # over minutes, so configurations timed far apart would compare the drift
        for k in range(REPEATS):
            for fid in FIDELITIES:
                for w in (None, 1):
                    local[(fid, w)].append(in_process(fid, w))
                for key, ns in sets.items():
                    n_e, ev_workers, w = specs[key]
                    nodes[key][fid].append(ns.plan(*_inputs(fid, w, f"{fid}_{n_e}e{ev_workers}w_{k}")))
    finally:
        for ns in sets.values():
            ns.close()
    results = {"local": local, "nodes": nodes, "floor": floor, "floor_via_executor": via_executor,
               "ceiling": ceiling}
    for fid in FIDELITIES:
        print(f"\n[{fid}]{'  (evaluation dominates)' if fid == 'shape_based' else '  (plumbing dominates)'}")
        rows = [("in-process, threads=cores", local[(fid, None)], None),
                ("in-process, threads=1", local[(fid, 1)], None)]
        for key, label in ((("1e", "cores"), f"1 evaluator, threads={cores}"),
                           (("1e", "1"), "1 evaluator, threads=1"),
                           (("2e", "1"), "2 evaluators, threads=1 each")):
            runs = nodes[key][fid]
            rows.append((label, [r["wall"] for r in runs], runs))
        for label, walls, runs in rows:
            extra = ""
            if runs:
                best = min(runs, key=lambda r: r["wall"])
                extra = (f"  (first run {runs[0]['wall']:.3f} s; {best['batches']} batches, round trip "
                         f"{best['rtt_ms']:.2f} ms/batch, evaluator busy "
                         f"{'/'.join(f'{b:.2f}' for b in best['busy_ms'])} ms/batch"
                         f"{', local rows ' + str(best['local_rows']) if best['local_rows'] else ''})")
            print(f"  {label:<30} {min(walls):8.3f} s  median {statistics.median(walls):.3f} s{extra}")
        t = {label: min(walls) for label, walls, _ in rows}
        one_c = t[f"1 evaluator, threads={cores}"] / t["in-process, threads=cores"]
        one_1 = t["1 evaluator, threads=1"] / t["in-process, threads=1"]
        two = t["1 evaluator, threads=1"] / t["2 evaluators, threads=1 each"]
        print(f"  1 evaluator / in-process: {one_c:.3f} (threads=cores), {one_1:.3f} (threads=1); "
              f"goal <= {GOAL_ONE:.2f}: {'met' if max(one_c, one_1) <= GOAL_ONE else 'NOT met'}")
        ceiling_note = f"; compute ceiling {ceiling['ratio']:.2f}x (evaluation only)"
        print(f"  1 evaluator / 2 evaluators (threads=1): {two:.2f}x; goal >= {GOAL_TWO:.1f}x on two "
              f"cores: {'met' if two >= GOAL_TWO else 'NOT met'}"
              f"{'' if cores >= 2 else ' (this machine has fewer than 2 cores)'}"
              f"{ceiling_note if fid == 'shape_based' else ''}")
        # what the floor alone allows: each batch's round trip added to the in-process time
        runs_1 = nodes[("1e", "1")][fid]
        n_b = min(runs_1, key=lambda r: r["wall"])["batches"]
        add = n_b * floor["median_ms"] / 1e3
        print(f"  transport floor x {n_b} batches = {1e3 * add:.0f} ms: 1 evaluator / in-process could not "
              f"beat {(t['in-process, threads=1'] + add) / t['in-process, threads=1']:.3f} (threads=1) "
              f"even with free encoding, decoding and hand-offs")
        results[fid] = {"one_over_local_cores": one_c, "one_over_local_1": one_1, "two_speedup": two,
                        "floor_ms": floor["median_ms"]}
    print(f"\nload average {os.getloadavg()[0]:.2f} at the end (other processes share these cores)")
    return results


if __name__ == "__main__":
    run()
