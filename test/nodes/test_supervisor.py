"""nodes.supervisor: restart with backoff, the restart limit, stopping (real processes, no ROS)."""
import sys
import time

from deploy_planner.nodes.supervisor import FAILED, RUNNING, Child, RestartPolicy, Supervisor

SLEEPER = [sys.executable, "-c", "import time; time.sleep(60)"]
CRASHER = [sys.executable, "-c", "raise SystemExit(3)"]


def _poll_until(sup, done, timeout_s=20.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        sup.poll()
        if done():
            return True
        time.sleep(0.02)
    return False


def test_backoff_doubles_and_is_capped():
    p = RestartPolicy(delay_s=0.5, max_delay_s=3.0)
    assert [p.delay(n) for n in (1, 2, 3, 4, 5)] == [0.5, 1.0, 2.0, 3.0, 3.0]


def test_a_killed_child_is_restarted_and_the_others_keep_running():
    events = []
    sup = Supervisor([Child("a", SLEEPER, RestartPolicy(delay_s=0.1)), Child("b", SLEEPER)],
                     on_event=events.append)
    sup.start()
    try:
        a, b = sup.by_label("a"), sup.by_label("b")
        first, b_pid = a.pid, b.pid
        a.process.kill()
        assert _poll_until(sup, lambda: a.state == RUNNING and a.pid != first)
        assert a.restarts == 1 and a.last_exit == -9
        assert b.pid == b_pid and b.process.poll() is None
        assert any("a exited with -9 (signal 9); restarting in 0.1 s" in e for e in events)
        assert any(e.startswith("restarted a (restart 1, pid ") for e in events)
    finally:
        codes = sup.stop(grace_s=5.0)
    assert set(codes) == {"a", "b"} and all(c is not None for c in codes.values())


def test_restart_limit_leaves_a_crashing_child_stopped():
    events = []
    sup = Supervisor([Child("crash", CRASHER, RestartPolicy(delay_s=0.01, max_restarts=2, window_s=60.0)),
                      Child("ok", SLEEPER)], on_event=events.append)
    sup.start()
    try:
        crash = sup.by_label("crash")
        assert _poll_until(sup, lambda: crash.state == FAILED)
        assert crash.restarts == 2 and crash.last_exit == 3
        assert "restart limit reached" in events[-1]
        assert sup.by_label("ok").process.poll() is None
        report = {r["label"]: r for r in sup.report()}
        assert report["crash"]["state"] == "failed" and report["ok"]["state"] == "running"
    finally:
        sup.stop(grace_s=5.0)


def test_stop_kills_a_child_that_ignores_sigterm():
    stubborn = [sys.executable, "-c",
                "import signal, time; signal.signal(signal.SIGTERM, signal.SIG_IGN); print('up', flush=True); "
                "time.sleep(60)"]
    import subprocess
    sup = Supervisor([Child("stubborn", stubborn)], on_event=lambda e: None,
                     popen_kwargs={"stdout": subprocess.PIPE})
    sup.start()
    sup.by_label("stubborn").process.stdout.readline()  # its handler is installed
    t0 = time.monotonic()
    codes = sup.stop(grace_s=0.5)
    assert codes["stubborn"] == -9 and time.monotonic() - t0 < 5.0


def test_stop_goes_stage_by_stage():
    """The recorder (stage 2) is signalled only after the planner (stage 0) has exited."""
    import subprocess
    slow = [sys.executable, "-c", "import signal, sys, time\n"
            "def bye(*a):\n    time.sleep(0.5); print('bye', time.monotonic(), flush=True); sys.exit(0)\n"
            "signal.signal(signal.SIGTERM, bye); print('up', flush=True); time.sleep(60)"]
    sup = Supervisor([Child("recorder", slow, stop_stage=2), Child("planner", slow, stop_stage=0)],
                     on_event=lambda e: None, popen_kwargs={"stdout": subprocess.PIPE, "text": True})
    sup.start()
    for c in sup.children:
        assert c.process.stdout.readline().strip() == "up"
    codes = sup.stop(grace_s=5.0)
    assert codes == {"recorder": 0, "planner": 0}
    t = {c.label: float(c.process.stdout.readline().split()[1]) for c in sup.children}
    assert t["planner"] < t["recorder"] - 0.4  # the recorder's 0.5 s handler started after the planner ended
