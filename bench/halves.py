"""Child process of bench/bench_nodes.py's compute ceiling (no ROS).

``python bench/halves.py START STOP REPEATS``: builds the §4.4.1 problem (one thread per
evaluation) and a fixed batch of 20 candidates (seed 0), evaluates rows START:STOP once to
warm up, prints ``ready``, waits for a line on stdin, evaluates the same rows REPEATS times
with ``remote.evaluate_rows`` (what an evaluator node runs per request) and prints the wall
time [s] of those REPEATS evaluations.
"""
from __future__ import annotations

import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)


def batch(rows: int = 20, seed: int = 0):
    """(problem, rows (rows, width)): a batch of the bench scenario as the planner packs it."""
    import numpy as np

    import bench_nodes
    from deploy_planner.nodes import remote
    from deploy_planner.routing.problem import DeploymentProblem

    problem = DeploymentProblem.from_manifest(*bench_nodes._inputs("shape_based", 1, "halves"))
    rng = np.random.default_rng(seed)
    n, k = problem.n_satellites, problem.model.k
    lo, hi = np.tile(problem.leg_lower, n), np.tile(problem.leg_upper, n)
    packed = remote.pack_rows(problem.initial_state(), np.array([rng.permutation(n) for _ in range(rows)]),
                              lo + (hi - lo) * rng.random((rows, n * k)))
    return problem, packed


def main() -> int:
    from deploy_planner.nodes import remote

    start, stop, repeats = (int(a) for a in sys.argv[1:4])
    problem, rows = batch()
    part = rows[start:stop]
    remote.evaluate_rows(problem, part)
    print("ready", flush=True)
    sys.stdin.readline()
    t0 = time.perf_counter()
    for _ in range(repeats):
        remote.evaluate_rows(problem, part)
    print(f"{time.perf_counter() - t0:.6f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
