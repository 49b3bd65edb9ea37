"""Fixtures of the node tests: real node processes on a private DDS domain (loopback only),
a probe node in the test process, and a hard timeout per test.

Every test gets its own ROS_DOMAIN_ID (test/conftest.py's ``domain_id``: a free domain
reserved for the test; ROS_DOMAIN_ID for all of them when it is set) so that leftovers of
one test never talk to the next; children are started in their own process group and killed (SIGINT, then
SIGKILL) by the fixture's finalizer.
"""
import faulthandler
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TEST_TIMEOUT_S = 90


@pytest.fixture(scope="session", autouse=True)
def _kernels_compiled_before_any_node_starts(compiled_node_kernels):
    """See test/conftest.py: node processes load kernels from the cache, never compile them."""


@pytest.fixture(autouse=True)
def hard_timeout(request):
    """SIGALRM raises in the test after its limit; faulthandler ends the run if that fails."""
    limit = request.node.get_closest_marker("timeout")
    seconds = int(limit.args[0]) if limit else TEST_TIMEOUT_S

    def on_alarm(signum, frame):
        raise TimeoutError(f"test exceeded its {seconds} s limit")
    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(seconds)
    faulthandler.dump_traceback_later(seconds + 30, exit=True)
    try:
        yield
    finally:
        signal.alarm(0)
        faulthandler.cancel_dump_traceback_later()
        signal.signal(signal.SIGALRM, old)


def pytest_configure(config):
    config.addinivalue_line("markers", "timeout(seconds): hard limit of a node test")


@pytest.fixture
def ros_env(domain_id):
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""),
               NUMBA_CACHE_DIR=os.environ.get("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache")),
               PYTHONUNBUFFERED="1")
    env.pop("ROS_STATIC_PEERS", None)
    return env


class NodeProcs:
    """Start node modules as processes; ``stop``/``kill`` them; everything dies at teardown."""

    def __init__(self, env, logdir: Path):
        self.env, self.logdir, self.procs = env, logdir, {}

    def start(self, module, name=None, params=None, args=()):
        name = name or module
        ros = []
        if name != module:
            ros += ["-r", f"__node:={name}"]
        for k, v in (params or {}).items():
            ros += ["-p", f"{k}:={json.dumps(v) if isinstance(v, str) else v}"]
        argv = [sys.executable, "-m", f"deploy_planner.nodes.{module}", *args]
        if ros:
            argv += ["--ros-args", *ros]
        log = open(self.logdir / f"{name}.log", "wb")  # noqa: SIM115 - closed by the process end
        self.procs[name] = subprocess.Popen(argv, env=self.env, cwd=str(ROOT), stdout=log,
                                            stderr=subprocess.STDOUT, start_new_session=True)
        return self.procs[name]

    def log(self, name) -> str:
        return (self.logdir / f"{name}.log").read_text(errors="replace")

    def stop(self, name, timeout=15.0) -> int:
        p = self.procs[name]
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
            try:
                p.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=10)
        return p.returncode

    def kill(self, name) -> None:
        p = self.procs[name]
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=10)

    def stop_all(self):
        for name in list(self.procs):
            try:
                self.stop(name, timeout=5.0)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                pass


@pytest.fixture
def nodes(ros_env, tmp_path):
    procs = NodeProcs(ros_env, tmp_path)
    yield procs
    procs.stop_all()


@pytest.fixture
def probe(domain_id, nodes):
    from .probe import Probe

    p = Probe(domain_id)
    yield p
    p.close()


@pytest.fixture
def up(ros_env, tmp_path):
    """``up(*args)`` starts ``deploy-ops up *args`` (helpers.Up); killed at teardown."""
    started = []

    def start(*args):
        from .helpers import Up

        started.append(Up(ros_env, tmp_path, *args))
        return started[-1]
    yield start
    for u in started:
        u.stop(signal.SIGKILL if u.proc.poll() is None else signal.SIGINT, timeout_s=5.0)
