"""The recordings in bags/: replayed into a live node set they give the recorded front and
timeline again; replanned offline (``deploy-ops replan --check``) they give the recorded front.

The test bag uses analytical low-thrust legs (small MOPSO budget, seed 0); the shape-based
ones (bags/*_shape_based.mcap, bags/*_demo.mcap) are samples for the demo and for manual
replay. Re-record a bag after a change of the leg kernels' numerics (docs/operations.md).
"""
import json
import subprocess
import sys

import pytest

from deploy_planner.cli.replay import read_messages
from msg_adapters import topics as T

from .conftest import ROOT
from .helpers import wait_warm

BAG = ROOT / "bags" / "seed000_4_4_1_leo6_small_analytical.mcap"


def _recorded(topic):
    return [json.loads(m.text) for m in read_messages(BAG) if m.topic == topic]


def test_bags_are_small():
    bags = sorted((ROOT / "bags").glob("*.mcap"))
    assert BAG in bags
    for bag in bags:
        assert bag.stat().st_size < 1_000_000, bag


@pytest.mark.timeout(90)
def test_replan_check_reproduces_the_recorded_front(ros_env):
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "replan", str(BAG), "--check"],
                         capture_output=True, text=True, timeout=80, env=ros_env, cwd=str(ROOT))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "front identical to the recorded one" in out.stdout


@pytest.mark.timeout(120)
def test_replay_into_a_live_node_set(nodes, probe):
    """The replayed run reaches every node: same run id, same front, same timeline, and the
    evaluator node (not the planner's fallback) evaluated it. (This once failed in a fresh
    clone with the evaluator missing the replayed constraints: replay waited only 1 s for
    the constraints readers to match; it now waits until every reader is matched.)"""
    nodes.start("planner", params={"evaluator_wait_s": 10.0})
    nodes.start("evaluator", name="evaluator_1")
    nodes.start("scheduler")
    probe.wait_readers(T.MANIFEST, ["planner", "evaluator_1", "scheduler"], 60)
    probe.wait_writers(T.EVAL_RESULT, ["evaluator_1"], 30)
    wait_warm(probe, ["planner", "evaluator_1"], 120)  # not while the kernels load (CPU-bound)
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "replay", str(BAG), "--rate", "0",
                          "--wait", "30", "--readers", "3"], capture_output=True, text=True, timeout=60, env=nodes.env,
                         cwd=str(ROOT))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "replayed 2 input messages" in out.stdout
    recorded_plan = _recorded(T.PLAN.name)[-1]
    recorded_timeline = _recorded(T.TIMELINE.name)[-1]

    def done():
        return any(d["run_id"] == recorded_plan["run_id"] for d in probe.docs(T.TIMELINE.name))
    probe.spin_until(done, 60, "the replayed run's timeline")
    plan = [d for d in probe.docs(T.PLAN.name) if d["run_id"] == recorded_plan["run_id"]][-1]
    # same inputs, same seed: the same front (plan@2 adds who found each plan; plan@1 did not)
    assert [{k: v for k, v in p.items() if k != "found_by"} for p in plan["plans"]] == recorded_plan["plans"]
    timeline = [d for d in probe.docs(T.TIMELINE.name) if d["run_id"] == recorded_plan["run_id"]][-1]
    # recorded as timeline@1; timeline@2 adds only the optional request_id (not set on a new plan)
    assert timeline["schema"] == "timeline@2" and "request_id" not in timeline
    assert dict(timeline, schema=None) == dict(recorded_timeline, schema=None)
    assert probe.docs(T.EVAL_RESULT.name), "evaluated by the evaluator node"
    assert not probe.got[T.ERRORS.name]
