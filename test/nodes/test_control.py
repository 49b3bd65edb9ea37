"""Control at the level a user meets it: node processes, and the ``deploy-ops`` verbs run as
commands (select, publish, watch, cancel) against them.

Each selection gets its own answer (also two at once), a selection past the front fails with
the scheduler's reason; ``watch`` after ``publish`` shows the new run, never the previous
timeline; new constraints start no run; ``cancel`` aborts a running run with a huge budget (the
next manifest is planned), a queued one, or all, each ending in exactly one ``aborted``, and the
recorder records the cancels; a request that reaches no answering node fails and says so.
"""
import json
import os
import re
import signal
import subprocess
import sys
from collections import Counter

import pytest

import msg_adapters
from deploy_planner.nodes._common import digest
from msg_adapters import topics as T

from .conftest import ROOT
from .helpers import scenario, texts

NODES = ("planner", "evaluator_1", "scheduler")


def _start(nodes, probe, bag=None):
    nodes.start("planner", params={"evaluator_wait_s": 10.0})
    nodes.start("evaluator", name="evaluator_1")
    nodes.start("scheduler")
    if bag is not None:
        nodes.start("recorder", params={"bag_path": str(bag), "flush_period_s": 0.2})
    probe.wait_readers(T.MANIFEST, list(NODES) + (["recorder"] if bag else []), 60)
    probe.wait_readers(T.CANCEL, ["planner"] + (["recorder"] if bag else []), 30)
    probe.wait_writers(T.EVAL_RESULT, ["evaluator_1"], 30)


def _ops(env, *args, timeout=120):
    return subprocess.run([sys.executable, "-m", "deploy_planner.cli", *args], env=env, cwd=str(ROOT),
                          capture_output=True, text=True, timeout=timeout)


def _ops_start(env, *args):
    return subprocess.Popen([sys.executable, "-m", "deploy_planner.cli", *args], env=env, cwd=str(ROOT),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _scenario_file(tmp_path, name, manifest, constraints):
    """A scenario file (JSON is YAML) as ``deploy-ops publish`` reads it."""
    path = tmp_path / f"{name}.yaml"
    path.write_text(json.dumps({"manifest": json.loads(msg_adapters.encode(manifest)),
                                "constraints": json.loads(msg_adapters.encode(constraints))}))
    return path


def _publish(probe, manifest, constraints):
    m, c = texts(manifest, constraints)
    probe.publish(T.CONSTRAINTS, c)
    probe.publish(T.MANIFEST, m)


def _statuses(probe, run_id=None, prefix=None):
    return [d for d in probe.docs(T.STATUS.name)
            if (run_id is None or d["run_id"] == run_id) and (prefix is None or d["run_id"].startswith(prefix))]


def _terminal(probe):
    """run id -> its terminal states, in order."""
    out = {}
    for d in probe.docs(T.STATUS.name):
        if d["state"] in ("finished", "aborted"):
            out.setdefault(d["run_id"], []).append(d["state"])
    return out


def _run_of(probe, manifest_id, states=("queued", "running")):
    """Run id of the first status of ``manifest_id``'s run (the manifest ids are unique here)."""
    for d in _statuses(probe, prefix=manifest_id + "."):
        if d["state"] in states:
            return d["run_id"]
    return None


def _describe(out):
    return f"rc {out.returncode}\nstdout:\n{out.stdout}\nstderr:\n{out.stderr}"


@pytest.mark.timeout(420)
def test_select_gets_its_own_answer(nodes, probe):
    _start(nodes, probe)
    manifest, constraints = scenario(12, 8)
    _publish(probe, manifest, constraints)
    probe.spin_until(lambda: probe.got[T.TIMELINE.name] and probe.got[T.PLAN.name], 90, "plan and timeline")
    plan = probe.docs(T.PLAN.name)[-1]
    front = len(plan["plans"])
    assert front >= 2, front
    # past the front, between selections in range: non-zero exit with the scheduler's reason
    for choice in (front, 0, front, 1, front, front + 5):
        out = _ops(nodes.env, "select", str(choice))
        if choice < front:
            assert out.returncode == 0, _describe(out)
            assert re.fullmatch(rf"run {re.escape(plan['run_id'])}: plan {choice} scheduled \(\d+ events\)\n",
                                out.stdout), out.stdout
        else:
            assert out.returncode == 1, _describe(out)
            assert f"{choice} is out of range: the front holds {front} plans" in out.stderr, _describe(out)
            assert "scheduled" not in out.stdout
    # an unknown run: the scheduler's reason
    out = _ops(nodes.env, "select", "0", "--run", "no-such-run")
    assert out.returncode == 1 and "unknown run 'no-such-run'" in out.stderr, _describe(out)
    # two selections at once: each console reads the answer to its own request
    for a, b in ((0, 1), (1, 0)):
        pa, pb = _ops_start(nodes.env, "select", str(a)), _ops_start(nodes.env, "select", str(b))
        for p, k in ((pa, a), (pb, b)):
            stdout, stderr = p.communicate(timeout=120)
            assert p.returncode == 0, stdout + stderr
            assert f": plan {k} scheduled" in stdout, stdout
    def rejected():
        return [e for e in probe.docs(T.ERRORS.name) if e["topic"] == T.SELECT.name]

    def answered():
        return [t for t in probe.docs(T.TIMELINE.name) if t.get("request_id")]
    probe.spin_until(lambda: len(rejected()) >= 5 and len(answered()) >= 6, 30, "the answers at the probe")
    probe.spin_for(0.5)
    assert len(rejected()) == 5 and all(e.get("request_id", "").startswith("select-") for e in rejected())
    assert len(answered()) == 6 and len({t["request_id"] for t in answered()}) == 6


@pytest.mark.timeout(420)
def test_watch_after_publish_shows_the_new_run(nodes, probe, tmp_path):
    _start(nodes, probe)
    first = _scenario_file(tmp_path, "first", *scenario(8, 4, manifest_id="first"))
    out = _ops(nodes.env, "publish", str(first), "--readers", "3")
    assert out.returncode == 0, _describe(out)
    run1 = re.search(r": run (\S+) (queued|running)", out.stdout).group(1)
    assert run1.startswith("first.") and f"deploy-ops watch --run {run1}" in out.stdout
    probe.spin_until(lambda: any(t["run_id"] == run1 for t in probe.docs(T.TIMELINE.name)), 90,
                     "the first run's timeline")
    out = _ops(nodes.env, "watch", "--no-bar", "--timeout", "60")  # idle planner: the run that ended last
    assert out.returncode == 0 and f"timeline of run {run1} " in out.stdout, _describe(out)

    manifest, constraints = scenario(20, 150, manifest_id="second")  # still running when watch starts
    second = _scenario_file(tmp_path, "second", manifest, constraints)
    out = _ops(nodes.env, "publish", str(second), "--readers", "3")
    assert out.returncode == 0, _describe(out)
    run2 = re.search(r": run (\S+) (queued|running)", out.stdout).group(1)
    m, c = texts(manifest, constraints)
    assert run2.startswith(f"second.{digest(m)}{digest(c)}.")
    out = _ops(nodes.env, "watch", "--no-bar", "--timeout", "120")
    assert out.returncode == 0, _describe(out)
    assert f"timeline of run {run2} " in out.stdout and run1 not in out.stdout, _describe(out)
    out = _ops(nodes.env, "watch", "--no-bar", "--run", run2, "--timeout", "60")
    assert out.returncode == 0 and f"timeline of run {run2} " in out.stdout, _describe(out)


@pytest.mark.timeout(300)
def test_new_constraints_start_no_run(nodes, probe):
    _start(nodes, probe)
    manifest, constraints = scenario(8, 4, manifest_id="m1")
    _publish(probe, manifest, constraints)
    probe.spin_until(lambda: "finished" in _terminal(probe).get(_run_of(probe, "m1"), []), 90, "m1's run")
    n = len(probe.got[T.STATUS.name])
    _, other = scenario(10, 5)
    probe.publish(T.CONSTRAINTS, msg_adapters.encode(other))  # for the manifests that follow
    later, _ = scenario(manifest_id="m2")
    probe.publish(T.MANIFEST, msg_adapters.encode(later))
    probe.spin_until(lambda: _run_of(probe, "m2") in _terminal(probe), 90, "m2's run")
    after = probe.docs(T.STATUS.name)[n:]
    assert {d["run_id"].split(".")[0] for d in after} == {"m2"}, Counter(d["run_id"] for d in after)
    run2 = _run_of(probe, "m2")
    m_text, c_text = texts(later, other)  # as the planner received them
    assert run2.startswith(f"m2.{digest(m_text)}{digest(c_text)}.")
    assert _terminal(probe)[run2] == ["finished"]
    assert [p["manifest_id"] for p in probe.docs(T.PLAN.name)] == ["m1", "m2"]


def _huge_running_and_small_queued(nodes, probe, bag=None):
    """A run with a budget of hours, running, and a small one queued behind it: their run ids."""
    _start(nodes, probe, bag)
    _publish(probe, *scenario(20, 10000, manifest_id="huge"))
    probe.spin_until(lambda: any(d["state"] == "running" and d["generation"] >= 2
                                 for d in _statuses(probe, prefix="huge.")), 90, "the huge run running")
    _publish(probe, *scenario(8, 4, manifest_id="small"))
    probe.spin_until(lambda: _run_of(probe, "small"), 30, "the small run queued")
    return _run_of(probe, "huge"), _run_of(probe, "small")


@pytest.mark.timeout(300)
def test_cancel_the_running_run_then_the_next_is_planned(nodes, probe):
    huge, small = _huge_running_and_small_queued(nodes, probe)
    out = _ops(nodes.env, "cancel", huge, "--timeout", "60")
    assert out.returncode == 0, _describe(out)
    assert out.stdout.strip() == f"run {huge}: aborted"
    probe.spin_until(lambda: small in _terminal(probe) and probe.got[T.PLAN.name], 90, "the small run")
    probe.spin_for(0.5)
    assert _terminal(probe) == {huge: ["aborted"], small: ["finished"]}
    assert [p["manifest_id"] for p in probe.docs(T.PLAN.name)] == ["small"]
    answer = [d for d in _statuses(probe, huge) if d.get("request_id")]
    assert [d["state"] for d in answer] == ["cancelling", "aborted"]


@pytest.mark.timeout(360)
def test_cancel_a_queued_run_an_unknown_one_and_all(nodes, probe, tmp_path):
    bag = tmp_path / "control.mcap"
    huge, small = _huge_running_and_small_queued(nodes, probe, bag)
    out = _ops(nodes.env, "cancel", small, "--timeout", "60")
    assert out.returncode == 0 and out.stdout.strip() == f"run {small}: aborted", _describe(out)
    probe.spin_until(lambda: small in _terminal(probe), 10, "the small run's status at the probe")
    assert _terminal(probe) == {small: ["aborted"]}, "the running run goes on"

    out = _ops(nodes.env, "cancel", "no-such-run", "--timeout", "60")
    assert out.returncode == 1 and "no running or queued run 'no-such-run'" in out.stderr, _describe(out)
    probe.spin_until(lambda: probe.got[T.ERRORS.name], 10, "the rejection at the probe")
    err = [e for e in probe.docs(T.ERRORS.name) if e["topic"] == T.CANCEL.name]
    assert len(err) == 1 and err[0]["path"] == "$.run_id" and err[0]["request_id"].startswith("cancel-")

    out = _ops(nodes.env, "cancel", "--all", "--timeout", "60")
    assert out.returncode == 0 and out.stdout.strip() == f"run {huge}: aborted", _describe(out)
    out = _ops(nodes.env, "cancel", "--all", "--timeout", "60")
    assert out.returncode == 1 and "no run is running or queued" in out.stderr, _describe(out)
    probe.spin_until(lambda: huge in _terminal(probe), 10, "the huge run's status at the probe")
    probe.spin_for(0.5)
    assert _terminal(probe) == {huge: ["aborted"], small: ["aborted"]}
    assert not probe.got[T.PLAN.name]
    # the recorder records /deploy/cancel (it subscribes to every topic of msg_adapters.topics)
    assert nodes.stop("recorder") == 0
    from deploy_planner.recording import BagReader
    with BagReader(bag) as reader:
        cancels = [m.text for m in reader if m.topic == T.CANCEL.name]
    assert len(cancels) == 4 and Counter(cancels) == Counter(probe.got[T.CANCEL.name])


@pytest.mark.timeout(240)
def test_requests_that_reach_no_answering_node_fail_saying_so(nodes, probe):
    out = _ops(nodes.env, "select", "0", "--timeout", "6")  # no node set at all
    assert out.returncode == 1, _describe(out)
    assert "the selection did not reach the scheduler: no node both reads /deploy/select" in out.stderr
    nodes.start("scheduler")
    probe.wait_readers(T.SELECT, ["scheduler"], 60)
    out = _ops(nodes.env, "select", "knee", "--timeout", "30")  # reaches it: its own reason
    assert out.returncode == 1 and "rejected by scheduler: $.run_id: no plan has been received yet" \
        in out.stderr, _describe(out)
    out = _ops(nodes.env, "cancel", "--all", "--timeout", "6")  # no planner
    assert out.returncode == 1, _describe(out)
    assert "the request did not reach the planner: no node both reads /deploy/cancel" in out.stderr


@pytest.mark.timeout(90)
def test_consoles_wait_for_a_restarting_recorder(up, probe, ros_env, tmp_path):
    """A console that published once and exited while ``up`` restarted a SIGKILLed recorder
    left its message in no bag (6 console messages of the 600 s soak). Now ``cancel`` and
    ``select`` run right after the kill wait for the restarted recorder to match their writers,
    say so, and their requests are in the new bag. With DEPLOY_OPS_WAIT_RECORDER_S=0 (the old
    behaviour) both are missing."""
    bag_dir = tmp_path / "bags"
    u = up("--evaluators", "0", "--bag-dir", str(bag_dir), "--respawn-delay", "6",
           "-p", "recorder:flush_period_s:=0.2")
    probe.wait_readers(T.CANCEL, ["planner", "recorder"], 60)
    probe.wait_readers(T.SELECT, ["scheduler", "recorder"], 60)
    probe.wait_writers(T.ERRORS, ["planner", "scheduler"], 60)
    os.kill(u.pid("recorder"), signal.SIGKILL)
    consoles = [_ops_start(ros_env, "cancel", "no-such-run", "--timeout", "20"),
                _ops_start(ros_env, "select", "0", "--run", "no-such-run", "--timeout", "20")]
    outs = [p.communicate(timeout=60) for p in consoles]
    u.wait_log(r"restarted recorder \(restart 1", 10)
    cancel_err, select_err = outs[0][1], outs[1][1]
    assert consoles[0].returncode == 1 and "no running or queued run 'no-such-run'" in cancel_err, outs[0]
    assert consoles[1].returncode == 1 and "rejected by scheduler" in select_err, outs[1]
    assert u.stop() == 0
    from deploy_planner.recording import read_truncated
    recorded = [(m.topic, json.loads(m.text)) for path in sorted(bag_dir.glob("*.mcap"))
                for m in read_truncated(path) if m.topic in (T.CANCEL.name, T.SELECT.name)]
    for topic, err in ((T.CANCEL.name, cancel_err), (T.SELECT.name, select_err)):
        assert [d["run_id"] for t, d in recorded if t == topic] == ["no-such-run"], (topic, recorded, err)
        assert "waiting up to 30 s for the recorder" in err and "the recorder matched" in err, err
