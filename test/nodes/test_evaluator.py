"""The evaluator node on its own: the content-filtered request subscription delivers the
requests addressed to it and to any evaluator, and not those addressed to another one."""
import json
from dataclasses import replace

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray

import msg_adapters
from deploy_planner.nodes import remote
from deploy_planner.nodes._common import make_run_id
from deploy_planner.routing.problem import DeploymentProblem
from msg_adapters import topics as T

from .helpers import scenario, texts


def _requests(manifest, constraints, mtext, ctext, who_list):
    problem = DeploymentProblem.from_manifest(manifest, constraints)
    rng = np.random.default_rng(3)
    n, k = problem.n_satellites, problem.model.k
    lo, hi = np.tile(problem.leg_lower, n), np.tile(problem.leg_upper, n)
    rows = remote.pack_rows(problem.initial_state(), np.array([rng.permutation(n) for _ in range(2)]),
                            lo + (hi - lo) * rng.random((2, n * k)))
    run_id = make_run_id(manifest.id, mtext, ctext, 1, 0)
    ref = msg_adapters.ProblemRef(run_id=run_id, manifest_id=manifest.id)
    return [msg_adapters.encode(msg_adapters.EvalRequest(
        request_id=f"{run_id}/{b}.0.0@{who}", problem=ref, candidates=tuple(map(tuple, rows.tolist()))))
        for b, who in enumerate(who_list)]


@pytest.mark.timeout(90)
def test_requests_reach_the_addressed_evaluator_only(nodes, probe):
    nodes.start("evaluator", name="evaluator_1")
    diag = {}
    probe.node.create_subscription(
        DiagnosticArray, "/diagnostics",
        lambda arr: diag.update({s.name: {kv.key: kv.value for kv in s.values} for s in arr.status}), 50)
    probe.wait_readers(T.EVAL_REQUEST, ["evaluator_1"], 60)
    manifest, constraints = scenario(4, 1)
    constraints = replace(constraints, optimiser=dict(constraints.optimiser,
                                                      low_thrust={"fidelity": "analytical"}))
    mtext, ctext = texts(manifest, constraints)
    probe.publish(T.CONSTRAINTS, ctext)
    probe.publish(T.MANIFEST, mtext)
    key = "deploy_planner/evaluator_1"
    probe.spin_until(lambda: diag.get(key, {}).get("prepared") == "1", 60, "the run's problem built")
    assert diag[key]["content_filter"] == "True"
    for text in _requests(manifest, constraints, mtext, ctext,
                          ["evaluator_1", "evaluator_2", "*", "evaluatorX1", "e"]):
        probe.publish(T.EVAL_REQUEST, text)
    probe.spin_until(lambda: len(probe.got[T.EVAL_RESULT.name]) >= 2, 30, "two answers")
    # the diagnostics (1 s timer) may come between two requests' handling: wait for both counts
    probe.spin_until(lambda: diag.get(key, {}).get("answered") == "2"
                     and diag[key].get("skipped") == "2", 10, "the counters")
    probe.spin_for(1.5)  # one more diagnostics period: nothing else answered or skipped
    assert diag[key].get("answered") == "2" and diag[key].get("skipped") == "2", diag[key]
    answered = sorted(d["request_id"].rsplit("@", 1)[1] for d in probe.docs(T.EVAL_RESULT.name))
    assert answered == ["*", "evaluator_1"]
    # evaluatorX1 (LIKE's "_" is a wildcard) and "e" (a one-character name, like "*") pass the
    # filter and are skipped by the node (skipped == 2); evaluator_2's request is not delivered
    assert not probe.got[T.ERRORS.name]
    assert all(json.loads(t)["schema"] == "eval_request@2" for t in probe.got[T.EVAL_REQUEST.name])


def test_the_request_id_ends_within_the_filter_window():
    """The longest run id the planner makes and the longest filtered name still end within the
    bytes of EvalRequest.request_id that Fast DDS matches."""
    from deploy_planner.nodes.evaluator import FILTER_MAX_NAME, FILTER_WINDOW, request_filter

    run_id = make_run_id("m" * 200, "x", "y", 10 ** 9, 2 ** 63 - 1)
    name = "e" * FILTER_MAX_NAME
    assert len(f"{run_id}/{10 ** 9}.99.99@{name}".encode()) <= FILTER_WINDOW
    assert request_filter(name) is not None and request_filter(name + "e") is None