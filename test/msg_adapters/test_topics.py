"""The topic table: DESIGN.md's QoS, one topic per schema, rclpy profiles."""
import json
import os
import subprocess
import sys

import pytest

from msg_adapters.codec import DOCUMENTS
from msg_adapters.topics import TOPICS, topic_for_schema


def test_one_topic_per_schema_but_plans():
    """plan@2 travels on two topics: the final front and the interim ones (final: false)."""
    schemas = [t.schema for t in TOPICS.values()]
    assert sorted(set(schemas)) == sorted(DOCUMENTS)
    assert [s for s in schemas if schemas.count(s) > 1] == ["plan", "plan"]
    assert topic_for_schema("plan").name == "/deploy/plan"


def test_latched_topics_are_those_of_design():
    """DESIGN.md's four, and the planner's running-run documents (docs/operations.md)."""
    assert {n for n, t in TOPICS.items() if t.latched} == {
        "/deploy/manifest", "/deploy/constraints", "/deploy/plan", "/deploy/timeline", "/deploy/eval/problem",
        "/deploy/plan/interim"}
    assert all(t.qos["reliability"] == "reliable" for t in TOPICS.values())


def test_to_rclpy_in_a_loopback_child(domain_id):
    pytest.importorskip("rclpy")
    code = ("import json; from msg_adapters.topics import TOPICS, to_rclpy\n"
            "print(json.dumps({n: [int(q.durability), int(q.reliability), q.depth] "
            "for n, t in TOPICS.items() for q in [to_rclpy(t.qos)]}))")
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=str(domain_id))
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=120, check=True, cwd=os.path.dirname(os.path.dirname(
                             os.path.dirname(os.path.abspath(__file__)))))
    got = json.loads(out.stdout)
    # rmw enums: durability TRANSIENT_LOCAL=1, VOLATILE=2; reliability RELIABLE=1
    assert got["/deploy/plan"] == [1, 1, 1]
    assert got["/deploy/status"] == [2, 1, 10]
