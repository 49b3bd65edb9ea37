"""End to end with real node processes: manifest -> front -> timeline, recorded and replanned;
two evaluators share a run; a killed evaluator does not stop the run."""
import json
import subprocess
import sys
from collections import Counter

import pytest

from msg_adapters import topics as T
from msg_adapters import typed

from .helpers import local_front, scenario, texts, wait_warm

ALL = ("planner", "evaluator_1", "scheduler", "recorder")


def _start(nodes, probe, evaluators=1, planner_params=None, recorder_path=None):
    nodes.start("planner", params={"evaluator_wait_s": 10.0, **(planner_params or {})})
    names = [f"evaluator_{k + 1}" for k in range(evaluators)]
    for name in names:
        nodes.start("evaluator", name=name)
    nodes.start("scheduler")
    if recorder_path is not None:
        nodes.start("recorder", params={"bag_path": str(recorder_path), "flush_period_s": 0.2})
    readers = ["planner", "scheduler", *names] + (["recorder"] if recorder_path else [])
    probe.wait_readers(T.MANIFEST, readers, 60)
    probe.wait_writers(T.EVAL_RESULT, names, 30)
    wait_warm(probe, names, 120)  # a short eval_timeout_s re-dispatched the first batch of a warming evaluator
    if recorder_path is not None:  # the planner's first status once preceded the recorder's match
        from .test_recorder import RecorderDiagnostics
        probe.wait_writers(T.STATUS, ["planner"], 30)
        RecorderDiagnostics(probe).wait_matched(list(T.TOPICS.values()), with_probe=False)
    return names


def _publish(probe, manifest, constraints):
    m, c = texts(manifest, constraints)
    probe.publish(T.CONSTRAINTS, c)
    probe.publish(T.MANIFEST, m)


def _finished(probe, n=1):
    return sum(d["state"] == "finished" for d in probe.docs(T.STATUS.name)) >= n


def _planned(probe):
    """A finished status and the plan: the probe's executor takes topics in its own order, and the
    planner sends its status after at most 2 s of waiting for the plan's acknowledgement."""
    return _finished(probe) and bool(probe.got[T.PLAN.name])


def _run_seen(probe):
    """What the probe holds of the run (for a timeout's message)."""
    return (f"statuses {Counter(d['state'] for d in probe.docs(T.STATUS.name))}, "
            f"{len(probe.got[T.PLAN.name])} plans")


@pytest.mark.timeout(120)
def test_end_to_end_recorded_and_replanned(nodes, probe, tmp_path):
    bag = tmp_path / "run.mcap"
    _start(nodes, probe, recorder_path=bag)
    manifest, constraints = scenario(12, 10)
    _publish(probe, manifest, constraints)
    probe.spin_until(lambda: probe.got[T.TIMELINE.name] and _finished(probe), 60, "plan and timeline")
    plan_doc = probe.docs(T.PLAN.name)[-1]
    assert plan_doc["manifest_id"] == manifest.id
    assert plan_doc["plans"] == local_front(manifest, constraints)  # remote == in-process, exactly
    tl = probe.docs(T.TIMELINE.name)[-1]
    assert tl["run_id"] == plan_doc["run_id"] and tl["events"]
    assert probe.docs(T.EVAL_RESULT.name), "the evaluator node did the evaluations"
    assert not probe.got[T.ERRORS.name]

    # explicit selection
    n = len(probe.got[T.TIMELINE.name])
    probe.publish(T.SELECT, json.dumps({"schema": "select@1", "run_id": plan_doc["run_id"], "plan_index": 0}))
    probe.spin_until(lambda: len(probe.got[T.TIMELINE.name]) > n, 20, "timeline of the selection")
    assert probe.docs(T.TIMELINE.name)[-1]["plan_index"] == 0
    probe.spin_for(0.5)
    assert nodes.stop("recorder") == 0

    # the bag holds every message published, read back with rosbags
    from rosbags.highlevel import AnyReader

    from deploy_planner.recording import export_rosbag2_dir
    d = export_rosbag2_dir(bag, tmp_path / "bagdir")
    recorded = Counter()
    texts_by_topic = {}
    with AnyReader([d]) as reader:
        for conn, _, raw in reader.messages():
            text = typed.document_text(reader.deserialize(raw, conn.msgtype), typed.DOCUMENT_OF[conn.msgtype])
            recorded[conn.topic] += 1
            texts_by_topic.setdefault(conn.topic, []).append(text)
    for topic, seen in probe.got.items():
        assert Counter(texts_by_topic.get(topic, [])) == Counter(seen), topic

    # replanning the recording with the recorded seed gives the recorded front exactly
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "replan", str(bag), "--check"],
                         capture_output=True, text=True, timeout=60, env=nodes.env)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "identical" in out.stdout
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "replan", str(bag),
                          "--from-release", "2"], capture_output=True, text=True, timeout=60, env=nodes.env)
    assert out.returncode == 0, out.stdout + out.stderr


@pytest.mark.timeout(120)
def test_two_evaluators_share_a_run(nodes, probe):
    names = _start(nodes, probe, evaluators=2)
    manifest, constraints = scenario(16, 8)
    _publish(probe, manifest, constraints)
    probe.spin_until(lambda: _planned(probe), 60, "the run")
    results = probe.docs(T.EVAL_RESULT.name)
    by = Counter(r["evaluator"] for r in results)
    assert set(by) == set(names) and min(by.values()) >= 5, by
    ids = Counter(r["request_id"] for r in results)
    assert max(ids.values()) == 1, "each request answered exactly once"
    requests = {r["request_id"] for r in probe.docs(T.EVAL_REQUEST.name)}
    assert set(ids) == requests
    assert probe.docs(T.PLAN.name)[-1]["plans"] == local_front(manifest, constraints)


@pytest.mark.timeout(150)
def test_killed_evaluator_run_completes(nodes, probe):
    _start(nodes, probe, evaluators=2, planner_params={"eval_timeout_s": 1.0})
    manifest, constraints = scenario(20, 60)
    _publish(probe, manifest, constraints)
    probe.spin_until(lambda: sum(r["evaluator"] == "evaluator_2" for r in probe.docs(T.EVAL_RESULT.name)) >= 3,
                     60, "evaluator_2 answering")
    nodes.kill("evaluator_2")
    try:
        probe.spin_until(lambda: _planned(probe), 90, "the run to finish without evaluator_2")
    except AssertionError as exc:
        raise AssertionError(f"{exc}; {_run_seen(probe)}; planner log:\n{nodes.log('planner')}") from None
    assert probe.docs(T.PLAN.name)[-1]["plans"] == local_front(manifest, constraints)
    assert "re-sent to evaluator_1" in nodes.log("planner")
