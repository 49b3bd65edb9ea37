"""The node set as a user starts it (``deploy-ops up``): a SIGKILLed node is restarted and used
again while the others keep serving; SIGINT/SIGTERM stop it cleanly at any moment."""
import os
import re
import signal

import pytest

from msg_adapters import topics as T

from .helpers import local_front, scenario, texts

SHUTDOWN_NOISE = ("Traceback", "Exception in thread", "Failed to publish log message", "rejected message")


def _publish(probe, manifest, constraints):
    m, c = texts(manifest, constraints)
    probe.publish(T.CONSTRAINTS, c)
    probe.publish(T.MANIFEST, m)


def _terminal(probe, manifest_id):
    return [d for d in probe.docs(T.STATUS.name)
            if d["run_id"].startswith(manifest_id + ".") and d["state"] in ("finished", "aborted")]


@pytest.mark.timeout(240)
def test_killed_evaluator_is_restarted_and_used_again(up, probe):
    from diagnostic_msgs.msg import DiagnosticArray

    supervisor = {}
    probe.node.create_subscription(DiagnosticArray, "/diagnostics", lambda arr: supervisor.update(
        {st.name: (st.message, {kv.key: kv.value for kv in st.values}) for st in arr.status
         if st.name.startswith("deploy_planner/supervisor/")}), 50)
    u = up("--evaluators", "2", "--no-recorder", "--respawn-delay", "0.5",
           "-p", "planner:eval_timeout_s:=1.0", "-p", "planner:evaluator_wait_s:=10.0")
    probe.wait_readers(T.MANIFEST, ["planner", "scheduler", "evaluator_1", "evaluator_2"], 60)
    probe.wait_writers(T.EVAL_RESULT, ["evaluator_1", "evaluator_2"], 30)
    manifest, constraints = scenario(20, 60, manifest_id="first")
    _publish(probe, manifest, constraints)
    probe.spin_until(lambda: sum(r["evaluator"] == "evaluator_2" for r in probe.docs(T.EVAL_RESULT.name)) >= 3,
                     90, "evaluator_2 answering")
    os.kill(u.pid("evaluator_2"), signal.SIGKILL)
    probe.spin_until(lambda: _terminal(probe, "first"), 120, "the first run to end")
    assert [d["state"] for d in _terminal(probe, "first")] == ["finished"]
    assert probe.docs(T.PLAN.name)[-1]["plans"] == local_front(manifest, constraints)
    u.wait_log(r"evaluator_2 exited with -9 \(signal 9\); restarting", 10)
    u.wait_log(r"restarted evaluator_2 \(restart 1, pid \d+\)", 10)
    u.wait_log(r"\[evaluator_2\]: kernels loaded", 60)  # the new process is warm
    probe.spin_until(lambda: supervisor.get("deploy_planner/supervisor/evaluator_2", ("", {}))[1].get("restarts")
                     == "1", 10, "the restart on /diagnostics")
    state, values = supervisor["deploy_planner/supervisor/evaluator_2"]
    assert state == "running" and values["last_exit"] == "-9" and values["pid"] == str(u.pid("evaluator_2"))
    assert supervisor["deploy_planner/supervisor/evaluator_1"][1]["restarts"] == "0"
    # the restarted evaluator (same name, new process) shares the next run
    n_before = len(probe.docs(T.EVAL_RESULT.name))
    manifest2, constraints2 = scenario(20, 20, manifest_id="second")
    _publish(probe, manifest2, constraints2)
    probe.spin_until(lambda: _terminal(probe, "second"), 120, "the second run to end")
    second = [r for r in probe.docs(T.EVAL_RESULT.name)[n_before:] if r["problem"]["manifest_id"] == "second"]
    assert {r["evaluator"] for r in second} == {"evaluator_1", "evaluator_2"}
    assert u.proc.poll() is None, "up keeps running"
    assert u.stop() == 0
    assert "stopped the node set" in u.log()


@pytest.mark.timeout(180)
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_stop_during_a_run_is_clean(up, probe, tmp_path, sig):
    bags = tmp_path / "bags"
    u = up("--evaluators", "1", "--bag-dir", str(bags))
    probe.wait_readers(T.MANIFEST, ["planner", "scheduler", "evaluator_1", "recorder"], 60)
    probe.wait_writers(T.EVAL_RESULT, ["evaluator_1"], 30)
    manifest, constraints = scenario(20, 2000, manifest_id="long")
    _publish(probe, manifest, constraints)
    probe.spin_until(lambda: sum(d["state"] == "running" and d["generation"] >= 3
                                 for d in probe.docs(T.STATUS.name)), 90, "the run under way")
    u.proc.send_signal(sig)
    probe.spin_until(lambda: _terminal(probe, "long"), 30, "the run's terminal status")
    assert u.stop(sig) == 0
    assert [d["state"] for d in _terminal(probe, "long")] == ["aborted"]
    assert not probe.got[T.ERRORS.name], probe.got[T.ERRORS.name]
    log = u.log()
    for noise in SHUTDOWN_NOISE:
        assert noise not in log, f"{noise!r} in the output:\n{log}"
    codes = re.search(r"stopped the node set \((.*)\)", log).group(1)
    assert codes == "planner 0, evaluator_1 0, scheduler 0, recorder 0", log
    # the bag was closed (summary written): the independent reader opens it
    from deploy_planner.recording import export_rosbag2_dir
    from rosbags.highlevel import AnyReader

    paths = sorted(bags.glob("*.mcap"))
    assert paths, log
    with AnyReader([export_rosbag2_dir(paths[-1], tmp_path / "bagdir")]) as reader:
        assert any(conn.topic == T.MANIFEST.name for conn in reader.connections)
