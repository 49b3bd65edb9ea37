"""The recordings in bags/ (typed messages) and in bags/json_era/ (the same runs recorded as
JSON documents in std_msgs/String, before the typed interface): replayed into a live node set
they give the recorded front and timeline again; replanned offline (``deploy-ops replan
--check``) they give the recorded front.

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
JSON_BAG = ROOT / "bags" / "json_era" / BAG.name
#: every bag in bags/json_era/ (all are replayed and replanned), and the typed analytical one
JSON_ERA = sorted((ROOT / "bags" / "json_era").glob("*.mcap"))
BAGS = [pytest.param(BAG, id="typed")] + [pytest.param(b, id=f"json_era-{b.stem.rsplit('leo6_', 1)[1]}")
                                          for b in JSON_ERA]
#: and offline every typed bag too
ALL_BAGS = BAGS + [pytest.param(b, id=f"typed-{b.stem.rsplit('leo6_', 1)[1]}")
                   for b in sorted((ROOT / "bags").glob("*.mcap")) if b != BAG]


def _recorded(bag, topic):
    return [json.loads(m.text) for m in read_messages(bag) if m.topic == topic]


def test_bags_are_small_and_of_their_era():
    bags = sorted((ROOT / "bags").glob("*.mcap"))
    old = sorted((ROOT / "bags" / "json_era").glob("*.mcap"))
    assert BAG in bags and JSON_BAG in old and [b.name for b in bags] == [b.name for b in old]
    for bag in bags + old:
        assert bag.stat().st_size < 1_000_000, bag
        types = set(read_types(bag).values())
        assert types == ({T.LEGACY_MSG_TYPE} if bag in old else {t.msg_type for t in T.TOPICS.values()}), (bag, types)


def read_types(bag):
    from deploy_planner.recording import BagReader

    with BagReader(bag) as reader:
        return reader.topic_types


@pytest.mark.timeout(90)
@pytest.mark.parametrize("bag", ALL_BAGS)
def test_replan_check_reproduces_the_recorded_front(ros_env, bag):
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "replan", str(bag), "--check"],
                         capture_output=True, text=True, timeout=80, env=ros_env, cwd=str(ROOT))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "front identical to the recorded one" in out.stdout


@pytest.mark.timeout(120)
@pytest.mark.parametrize("bag", BAGS)
def test_replay_into_a_live_node_set(nodes, probe, bag):
    """The replayed run reaches every node: same front, same timeline, and the evaluator node
    (not the planner's fallback) evaluated it; a typed bag's run has the same run id too (a
    JSON-era bag's run ids digest the JSON texts, the replayed run's the typed messages'). (This once failed in a fresh
    clone with the evaluator missing the replayed constraints: replay waited only 1 s for
    the constraints readers to match; it now waits until every reader is matched.)"""
    nodes.start("planner", params={"evaluator_wait_s": 10.0})
    nodes.start("evaluator", name="evaluator_1")
    nodes.start("scheduler")
    probe.wait_readers(T.MANIFEST, ["planner", "evaluator_1", "scheduler"], 60)
    probe.wait_writers(T.EVAL_RESULT, ["evaluator_1"], 30)
    wait_warm(probe, ["planner", "evaluator_1"], 120)  # not while the kernels load (CPU-bound)
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "replay", str(bag), "--rate", "0",
                          "--wait", "30", "--readers", "3"], capture_output=True, text=True, timeout=60, env=nodes.env,
                         cwd=str(ROOT))
    assert out.returncode == 0, out.stdout + out.stderr
    assert "replayed 2 input messages" in out.stdout
    recorded_plan = _recorded(bag, T.PLAN.name)[-1]
    recorded_timeline = _recorded(bag, T.TIMELINE.name)[-1]
    mid = recorded_plan["manifest_id"]

    def done():
        return any(d["manifest_id"] == mid for d in probe.docs(T.TIMELINE.name))
    probe.spin_until(done, 60, "the replayed run's timeline")
    plan = [d for d in probe.docs(T.PLAN.name) if d["manifest_id"] == mid][-1]
    same_suffix = plan["run_id"].rsplit(".", 1)[1] == recorded_plan["run_id"].rsplit(".", 1)[1]
    assert same_suffix and (plan["run_id"] == recorded_plan["run_id"]) == (bag not in JSON_ERA)
    # same inputs, same seed: the same front (plan@2 adds who found each plan; plan@1 did not)
    def without_found_by(plans):
        return [{k: v for k, v in p.items() if k != "found_by"} for p in plans]
    assert without_found_by(plan["plans"]) == without_found_by(recorded_plan["plans"])
    timeline = [d for d in probe.docs(T.TIMELINE.name) if d["run_id"] == plan["run_id"]][-1]
    # recorded as timeline@1 (json_era); timeline@2 adds only the optional request_id (not set on
    # a new plan)
    assert timeline["schema"] == "timeline@2" and "request_id" not in timeline
    assert dict(timeline, schema=None, run_id=None) == dict(recorded_timeline, schema=None, run_id=None)
    assert probe.docs(T.EVAL_RESULT.name), "evaluated by the evaluator node"
    assert not probe.got[T.ERRORS.name]
