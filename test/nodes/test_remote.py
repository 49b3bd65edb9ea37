"""The remote-evaluation adapter without ROS: rows through JSON give the same plans as
in-process evaluation, for every optimiser; the dispatcher re-sends and falls back."""
import json
import threading

import numpy as np
import pytest

from deploy_planner.nodes import remote
from deploy_planner.planning import load_scenario, plan
from deploy_planner.routing.problem import DeploymentProblem

SCENARIO = "scenarios/seed000_4_4_1_leo6.yaml"


def _small(constraints, algorithm):
    opt = dict(constraints.optimiser)
    opt["algorithm"] = algorithm
    opt["mopso"] = {"n_particles": 8, "n_generations": 4}
    opt["hybrid"] = {"r": 3, "n_particles": [6, 6], "n_generations": [2, 2], "max_branches": 2}
    opt["paco"] = {"n_ants": 3, "n_generations": 2, "inner": {"n_particles": 4, "n_generations": 2}}
    from dataclasses import replace
    return replace(constraints, optimiser=opt)


def _through_json(manifest, constraints):
    """A batch function that round-trips rows and costs through JSON and a second problem."""
    other = DeploymentProblem.from_manifest(manifest, constraints)

    def batch(rows):
        wire = json.loads(json.dumps([[float(x) for x in r] for r in rows]))
        costs = json.loads(json.dumps(remote.encode_costs(remote.evaluate_rows(other, np.array(wire)))))
        return remote.decode_costs(costs)
    return batch


@pytest.mark.parametrize("algorithm", ["mopso", "hybrid", "paco"])
def test_remote_rows_give_identical_plans(algorithm):
    manifest, constraints = load_scenario(SCENARIO)
    constraints = _small(constraints, algorithm)
    local, _ = plan(manifest, constraints, seed=3)
    batch = _through_json(manifest, constraints)
    wrapped, _ = plan(manifest, constraints, seed=3,
                      wrap_problem=lambda p: remote.RemoteProblem(p, batch))
    assert len(local) > 0
    assert [(p.order, p.propellant, p.duration) for p in wrapped] == \
        [(p.order, p.propellant, p.duration) for p in local]


def test_state_sentinels_round_trip():
    s = np.array([1.0, np.nan, np.inf, -np.inf, -0.0, 1e-300])
    back = remote.unpack_state(json.loads(json.dumps(remote.pack_state(s).tolist())))
    assert np.array_equal(back, s, equal_nan=True)
    F = remote.decode_costs(remote.encode_costs(np.array([[1.0, 2.0], [np.inf, 1.0], [np.nan, 0]])))
    assert F[0].tolist() == [1.0, 2.0] and np.isinf(F[1:]).all()


def _dispatcher(answering, timeout_s=0.3, fallback=True, evaluators=("a", "b")):
    sent = []

    def local(rows):
        return np.column_stack([rows[:, 0], rows[:, 0] * 2])

    d = None

    def send(rid, rows):
        sent.append(rid)
        who = remote.request_assignee(rid)
        if who in answering or who == "*":
            threading.Timer(0.01, lambda: (d.deliver(rid, remote.encode_costs(local(rows)), who),
                                           d.deliver(rid, remote.encode_costs(local(rows)), who))).start()
    d = remote.Dispatcher(send, lambda: list(evaluators), local, timeout_s=timeout_s, fallback=fallback)
    return d, sent, local


def test_dispatcher_splits_and_ignores_duplicates():
    d, sent, local = _dispatcher({"a", "b"})
    rows = np.arange(10.0).reshape(5, 2)
    assert np.array_equal(d.evaluate("run", rows), local(rows))
    assert sorted(remote.request_assignee(r) for r in sent) == ["a", "b"]
    assert d.stats["duplicates"] == 2 and d.stats["redispatched"] == 0


def test_dispatcher_redispatches_when_an_evaluator_is_silent():
    d, sent, local = _dispatcher({"a"})
    rows = np.arange(12.0).reshape(6, 2)
    assert np.array_equal(d.evaluate("run", rows), local(rows))
    assert d.stats["redispatched"] == 1 and d.live() == ["a"]
    # the suspect gets no new work
    sent.clear()
    d.evaluate("run", rows)
    assert {remote.request_assignee(r) for r in sent} == {"a"}


def test_dispatcher_falls_back_in_process():
    d, sent, local = _dispatcher(set(), timeout_s=0.1)
    rows = np.arange(4.0).reshape(2, 2)
    assert np.array_equal(d.evaluate("run", rows), local(rows))
    assert d.stats["local_rows"] == 2
    d2, sent2, _ = _dispatcher(set(), evaluators=())
    assert np.array_equal(d2.evaluate("run", rows), local(rows)) and not sent2


def test_dispatcher_reuses_the_evaluator_list_within_its_ttl():
    asked = []
    present = ["a"]

    def evaluators():
        asked.append(list(present))
        return list(present)
    d = remote.Dispatcher(lambda rid, rows: d.deliver(rid, remote.encode_costs(rows[:, :2]), "a"),
                          evaluators, lambda rows: rows[:, :2], presence_ttl_s=60.0)
    rows = np.arange(8.0).reshape(4, 2)
    for _ in range(3):
        d.evaluate("run", rows)
    assert len(asked) == 1  # one graph query for three batches
    present.append("b")
    d.evaluate("run", rows)
    assert len(asked) == 1 and d.stats["requests"] == 4  # "b" not seen before the ttl ends
    d.reset()  # a new run asks again
    d.evaluate("run", rows)
    assert len(asked) == 2 and d.stats["requests"] == 6


def test_dispatcher_asks_the_graph_when_no_evaluator_is_cached():
    present = []
    d = remote.Dispatcher(lambda rid, rows: d.deliver(rid, remote.encode_costs(rows[:, :2]), "a"),
                          lambda: list(present), lambda rows: rows[:, :2], presence_ttl_s=60.0)
    rows = np.arange(4.0).reshape(2, 2)
    d.evaluate("run", rows)
    assert d.stats["local_rows"] == 2
    present.append("a")  # an evaluator appears: used at the next batch despite the ttl
    d.evaluate("run", rows)
    assert d.stats["remote_rows"] == 2 and d.stats["requests"] == 1


def test_dispatcher_uses_an_evaluator_restarted_under_the_same_name():
    """A suspect that comes back as a new process (new incarnation, same name) gets work
    again; the dead incarnation's name alone does not keep it suspected."""
    incarnation = {"a": 1, "b": 1}
    answering = {"a"}
    sent = []

    def send(rid, rows):
        sent.append(rid)
        who = remote.request_assignee(rid)
        if who in answering:
            threading.Timer(0.01, lambda: d.deliver(rid, remote.encode_costs(rows[:, :2]), who)).start()
    d = remote.Dispatcher(send, lambda: [(n, incarnation[n]) for n in sorted(incarnation)],
                          lambda rows: rows[:, :2], timeout_s=0.2)
    rows = np.arange(12.0).reshape(6, 2)
    d.evaluate("run", rows)
    assert d.stats["redispatched"] == 1 and d.live(fresh=True) == ["a"]  # b died silently
    incarnation["b"] = 2  # b restarted: same name, new endpoint
    answering.add("b")
    sent.clear()
    assert np.array_equal(d.evaluate("run", rows), rows[:, :2])
    assert {remote.request_assignee(r) for r in sent} == {"a", "b"} and d.stats["redispatched"] == 1


def test_dispatcher_suspicion_expires():
    d, sent, local = _dispatcher({"a"}, timeout_s=0.2)
    d.suspect_ttl_s = 0.3
    rows = np.arange(12.0).reshape(6, 2)
    d.evaluate("run", rows)
    assert d.live() == ["a"]
    import time
    time.sleep(0.35)
    assert d.live(fresh=True) == ["a", "b"]  # given another chance
