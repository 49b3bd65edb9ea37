"""Anytime results at the node level: the planner publishes the improving front of a run on
/deploy/plan/interim (final false) at a bounded rate, the final front weakly dominates each of
them, and a select on an interim front is answered and stands when the final front arrives."""
import json
import time
from dataclasses import replace

import pytest

import msg_adapters
from msg_adapters import topics as T

from .helpers import scenario, texts


def _run_docs(probe, topic, run_id):
    return [d for d in probe.docs(topic.name) if d.get("run_id") == run_id]


def _terminal(probe, manifest_id):
    for d in probe.docs(T.STATUS.name):
        if d["state"] in ("finished", "aborted") and d["run_id"].startswith(manifest_id):
            return d
    return None


@pytest.mark.timeout(120)
def test_interim_fronts_then_a_final_one_that_dominates_them(nodes, probe):
    nodes.start("planner", params={"remote_evaluation": False, "interim_period_s": 0.5})
    nodes.start("scheduler")
    probe.wait_readers(T.MANIFEST, ["planner", "scheduler"], 60)
    probe.wait_readers(T.PLAN_INTERIM, ["scheduler"], 60)
    m, c = scenario(20, 100_000, manifest_id="anytime")
    c = replace(c, optimiser=dict(c.optimiser, budget={"wall_s": 4.0}))
    mt, ct = texts(m, c)
    probe.publish(T.CONSTRAINTS, ct)
    probe.publish(T.MANIFEST, mt)
    probe.spin_until(lambda: probe.docs(T.PLAN_INTERIM.name), 60, "an interim front")
    run_id = probe.docs(T.PLAN_INTERIM.name)[0]["run_id"]
    # select from the interim front while the run goes on: answered with its request id
    sel = msg_adapters.Selection(run_id=run_id, plan_index=0, request_id="early-1")
    probe.publish(T.SELECT, msg_adapters.encode(sel))
    probe.spin_until(lambda: any(d.get("request_id") == "early-1" for d in probe.docs(T.TIMELINE.name)),
                     30, "the early select's timeline")
    probe.spin_until(lambda: _terminal(probe, "anytime"), 60, "the run's end")
    probe.spin_until(lambda: _run_docs(probe, T.PLAN, run_id), 30, "the final front")
    probe.spin_for(1.0)
    assert _terminal(probe, "anytime")["state"] == "finished"
    interim = _run_docs(probe, T.PLAN_INTERIM, run_id)
    final = _run_docs(probe, T.PLAN, run_id)
    assert len(final) == 1 and final[0]["final"] is True
    assert all(d["final"] is False and d["plans"] for d in interim)
    # 4 s of run at most one per 0.5 s (plus the first)
    assert 2 <= len(interim) <= 9, len(interim)
    points = [(p["propellant"], p["duration"]) for p in final[0]["plans"]]
    for d in interim:
        for p in d["plans"]:
            assert any(q[0] <= p["propellant"] + 1e-9 and q[1] <= p["duration"] + 1e-9 for q in points)
    # the operator's early choice stands: the final front scheduled nothing by policy
    timelines = _run_docs(probe, T.TIMELINE, run_id)
    assert [t.get("request_id") for t in timelines] == ["early-1"], timelines
    # and the final front can be selected from
    probe.publish(T.SELECT, msg_adapters.encode(msg_adapters.Selection(run_id=run_id, policy="knee",
                                                                       request_id="late-1")))
    probe.spin_until(lambda: any(d.get("request_id") == "late-1" for d in probe.docs(T.TIMELINE.name)),
                     30, "the late select's timeline")


@pytest.mark.timeout(150)
def test_the_default_portfolio_runs_through_the_evaluator_nodes(nodes, probe):
    """algorithm auto (the default) with remote evaluation: every phase's batches go to the
    evaluator, the run ends with its budget and its plans say who found them."""
    nodes.start("planner", params={"evaluator_wait_s": 10.0, "local_fallback": False,
                                   "interim_period_s": 0.0})
    nodes.start("evaluator", name="evaluator_1")
    probe.wait_readers(T.MANIFEST, ["planner", "evaluator_1"], 60)
    probe.wait_writers(T.EVAL_RESULT, ["evaluator_1"], 60)
    m, c = scenario(manifest_id="portfolio")
    opt = {k: v for k, v in c.optimiser.items() if k not in ("algorithm", "mopso")}
    opt.update(budget={"evaluations": 1500}, beam={"width": 4, "leg_samples": 4, "refine_rounds": 1,
                                                     "refine_samples": 2, "polish_orders": 1,
                                                     "polish": {"n_particles": 4, "n_generations": 1}})
    c = replace(c, optimiser=opt)
    mt, ct = texts(m, c)
    probe.publish(T.CONSTRAINTS, ct)
    probe.publish(T.MANIFEST, mt)
    probe.spin_until(lambda: _terminal(probe, "portfolio"), 120, "the run's end")
    assert _terminal(probe, "portfolio")["state"] == "finished"
    probe.spin_until(lambda: any(d["manifest_id"] == "portfolio" for d in probe.docs(T.PLAN.name)), 30, "plan")
    doc = [d for d in probe.docs(T.PLAN.name) if d["manifest_id"] == "portfolio"][-1]
    assert doc["plans"] and {p["found_by"] for p in doc["plans"]} <= {
        "beam", "polish", "mopso", "beam-wide", "beam-stochastic", "paco", "hybrid", "local", "probe"}
    served = [d for d in probe.docs(T.EVAL_RESULT.name) if d.get("evaluator") == "evaluator_1"]
    assert served, "no batch reached the evaluator node"
