"""Encode + decode time per message, typed (deploy_planner_msgs) against the JSON documents in
std_msgs/String that the node set carried before, measured in the same run.

``python bench/bench_wire.py`` (also in ``make bench``). Per message, both paths do what a node
pays from an object to bytes on the wire and back to a checked object:

* JSON: ``msg_adapters.encode`` -> ``std_msgs/String`` -> ``serialize_message``, then
  ``deserialize_message`` -> ``msg_adapters.decode`` (every check of the document);
* typed: ``msg_adapters.typed.to_msg`` -> ``serialize_message``, then ``deserialize_message`` ->
  ``msg_adapters.typed.from_msg`` (the same checks: the typed path decodes through the same
  document trees, except the evaluation round trip, which has its own buffer conversions).

Messages: the plan set and the timeline of the demo scenario's front (seed 000 §4.4.1,
MOPSO 20 x 30, seed 0), and one generation's evaluation request and result (20 candidates).
Each figure is the median of ``REPEATS`` timings of ``LOOPS`` round trips; the ratio is JSON
time / typed time (> 1: typed is faster).
"""
from __future__ import annotations

import json
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, ROOT)
sys.path.insert(0, HERE)
os.environ.setdefault("NUMBA_CACHE_DIR", os.path.join(ROOT, ".numba_cache"))

REPEATS = 7


def _samples():
    import numpy as np

    import halves
    import msg_adapters
    from deploy_planner.planning import load_scenario, plan
    from deploy_planner.schedule import timeline
    from msg_adapters import EvalRequest, EvalResult, PlanSet, ProblemRef, TimelineMessage

    manifest, constraints = load_scenario(os.path.join(ROOT, "scenarios", "seed000_4_4_1_leo6.yaml"))
    plans, _ = plan(manifest, constraints, seed=0)
    ps = PlanSet("bench.0123456789abcdef.1-s0", manifest.id, plans, manifest.body)
    tl = TimelineMessage(ps.run_id, manifest.id, timeline(plans[0], manifest.start_epoch, 0))
    _, rows = halves.batch(20)
    ref = ProblemRef(ps.run_id, manifest.id)
    req = EvalRequest(f"{ps.run_id}/0.0@evaluator_1", ref, tuple(map(tuple, rows.tolist())))
    costs = np.random.default_rng(0).random((20, 2)) * [20.0, 3000.0]
    res = EvalResult(req.request_id, ref, tuple(map(tuple, costs.tolist())), evaluator="evaluator_1")
    return {"plan set": ("plan", ps, len(plans)), "timeline": ("timeline", tl, len(tl.timeline.events)),
            "eval request": ("eval_request", req, 20), "eval result": ("eval_result", res, 20)}, msg_adapters


def _time(fn, loops: int) -> float:
    times = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        for _ in range(loops):
            fn()
        times.append((time.perf_counter() - t0) / loops)
    return statistics.median(times)


def main() -> int:
    from rclpy.serialization import deserialize_message, serialize_message
    from std_msgs.msg import String

    from msg_adapters import typed

    samples, A = _samples()
    print(f"bench_wire: encode + serialise + deserialise + decode per message, median of {REPEATS}; "
          f"load average {os.getloadavg()[0]:.2f}")
    print(f"{'message':<14}{'items':>6}{'JSON bytes':>12}{'typed bytes':>12}{'JSON ms':>10}{'typed ms':>10}"
          f"{'JSON/typed':>12}")
    for label, (document, obj, items) in samples.items():
        def via_json():
            data = serialize_message(String(data=A.encode(obj)))
            return A.decode(deserialize_message(data, String).data, expected=document)

        cls = typed.TYPES[document].cls

        def via_typed():
            data = serialize_message(typed.to_msg(obj))
            return typed.from_msg(deserialize_message(data, cls), document)

        # the same object back (a leg's integer variables come back as float64: 27 == 27.0)
        assert json.loads(A.encode(via_typed())) == json.loads(A.encode(via_json())), label
        loops = max(1, int(0.2 / max(1e-6, _time(via_json, 1))))
        t_json, t_typed = _time(via_json, loops), _time(via_typed, loops)
        n_json = len(serialize_message(String(data=A.encode(obj))))
        n_typed = len(serialize_message(typed.to_msg(obj)))
        print(f"{label:<14}{items:>6}{n_json:>12}{n_typed:>12}{1e3 * t_json:>10.3f}{1e3 * t_typed:>10.3f}"
              f"{t_json / t_typed:>11.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
