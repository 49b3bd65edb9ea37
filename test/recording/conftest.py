"""The bag of a writer killed with SIGKILL mid-recording, shared by the recording tests."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

T0 = 1_767_225_600_000_000_000
FLUSHED = 500

CHILD = textwrap.dedent(f"""
    import sys, time
    from deploy_planner.recording import BagWriter
    w = BagWriter(sys.argv[1], chunk_size=4096, flush_interval_s=None)
    for name in ("/deploy/status", "/deploy/plan"):
        w.add_topic(name)
    def doc(i):
        return '{{"schema":"status@1","run_id":"r","state":"running","generation":%d,' \\
               '"evaluations":0,"front_size":0}}' % i
    i = 0
    while True:
        topic = "/deploy/plan" if i % 50 == 0 else "/deploy/status"
        w.write(topic, doc(i), {T0} + i * 1000)
        i += 1
        if i == {FLUSHED}:
            w.flush()
            print("flushed", i, flush=True)
        if i > {FLUSHED}:
            time.sleep(0.0005)   # keep recording (chunks close by size) until killed
""")


@pytest.fixture(scope="session")
def killed_bag(tmp_path_factory):
    path = tmp_path_factory.mktemp("killed") / "killed.mcap"
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.Popen([sys.executable, "-c", CHILD, str(path)], stdout=subprocess.PIPE,
                            text=True, env=env)
    try:
        line = proc.stdout.readline()
        assert line.split() == ["flushed", str(FLUSHED)], line
        # let it write a few more size-closed chunks and an open one, then kill it hard
        deadline = 200
        while path.stat().st_size < 2 * 40_000 and deadline:
            time.sleep(0.02)
            deadline -= 1
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    return path


