"""Network exposure of a LOCALHOST deployment: every socket of every process of the node set
(``deploy-ops up`` as a user starts it) and of a console verb (``deploy-ops watch``) is bound to
the loopback interface, and a planning run still flows through them (docs/operations.md,
"Network exposure")."""
import os
import signal
import socket
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from msg_adapters import topics as T

from .helpers import scenario, texts

ROOT = Path(__file__).resolve().parents[2]
LOOPBACK = {"127.0.0.1", "::1", "::ffff:127.0.0.1"}
UNBOUND = {"0.0.0.0", "::"}


def _address(hexaddr):
    """(ip, port) of a /proc/net/{udp,tcp}[6] address field."""
    ip, port = hexaddr.split(":")
    raw = bytes.fromhex(ip)
    if len(raw) == 4:
        return socket.inet_ntop(socket.AF_INET, raw[::-1]), int(port, 16)
    return socket.inet_ntop(socket.AF_INET6, struct.pack(">4I", *struct.unpack("<4I", raw))), int(port, 16)


def inet_sockets(pid):
    """(protocol, local (ip, port), remote (ip, port)) of every IP socket the process holds."""
    inodes = set()
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(int(target[8:-1]))
    out = []
    for proto in ("udp", "udp6", "tcp", "tcp6", "raw", "raw6", "udplite", "udplite6"):
        try:
            with open(f"/proc/{pid}/net/{proto}") as fh:
                rows = fh.read().splitlines()[1:]
        except OSError:
            continue
        for row in rows:
            f = row.split()
            if int(f[9]) in inodes:
                out.append((proto, _address(f[1]), _address(f[2])))
    return out


def descendants(pid):
    """``pid`` and every process below it."""
    children = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as fh:
                    ppid = int(fh.read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(entry))
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        todo.extend(children.get(p, []))
    return out


def exposed(pids):
    """{pid: sockets} of the processes holding an IP socket not bound to loopback, or connected
    elsewhere than loopback."""
    bad = {}
    for pid in pids:
        wrong = [s for s in inet_sockets(pid)
                 if s[1][0] not in LOOPBACK or s[2][0] not in LOOPBACK | UNBOUND]
        if wrong:
            bad[pid] = wrong
    return bad


def _user_env(ros_env, tmp_path):
    """What a user's shell holds: LOCALHOST, a domain, no Fast DDS profile of their own (the test
    process's own choice of profile is not passed on)."""
    env = dict(ros_env, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    for name in ("FASTDDS_DEFAULT_PROFILES_FILE", "FASTRTPS_DEFAULT_PROFILES_FILE",
                 "DEPLOY_PLANNER_DISCOVERY_RANGE"):
        env.pop(name, None)
    return env


def _deploy_ops():
    script = Path(sys.executable).with_name("deploy-ops")
    return [str(script)] if script.exists() else [sys.executable, "-m", "deploy_planner.cli"]


def _stop(proc):
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)


def test_exposed_reports_a_socket_on_every_interface_not_loopback():
    """The check itself: a socket of this process bound to 0.0.0.0 is reported, one on 127.0.0.1 not."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as lo, \
            socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as anywhere:
        lo.bind(("127.0.0.1", 0))
        anywhere.bind(("0.0.0.0", 0))
        found = exposed([os.getpid()]).get(os.getpid(), [])
        assert ("udp", ("0.0.0.0", anywhere.getsockname()[1]), ("0.0.0.0", 0)) in found
        assert not [f for f in found if f[1] == lo.getsockname()]


@pytest.mark.timeout(150)
def test_localhost_node_set_and_console_bind_only_loopback(ros_env, probe, tmp_path):
    env = _user_env(ros_env, tmp_path)
    logs = tmp_path / "logs"
    logs.mkdir()
    up = subprocess.Popen(_deploy_ops() + ["up", "--evaluators", "1", "--bag-dir", str(tmp_path / "bags")],
                          env=env, cwd=str(ROOT), stdout=open(logs / "up.log", "wb"),  # noqa: SIM115
                          stderr=subprocess.STDOUT, start_new_session=True)
    watch = None
    try:
        probe.wait_readers(T.MANIFEST, ["planner", "scheduler", "evaluator_1", "recorder"], 90)
        probe.wait_writers(T.EVAL_RESULT, ["evaluator_1"], 30)
        watch = subprocess.Popen(_deploy_ops() + ["watch", "--no-bar", "--timeout", "90"], env=env,
                                 cwd=str(ROOT), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 text=True, start_new_session=True)
        probe.wait_readers(T.TIMELINE, ["deploy_ops_watch"], 60)

        tree = descendants(up.pid)
        names = {open(f"/proc/{p}/cmdline").read().replace("\0", " ") for p in tree}
        assert len(tree) >= 5, names  # deploy-ops up, planner, evaluator, scheduler, recorder
        consoles = descendants(watch.pid)
        for pid in tree + consoles:  # every one of them talks DDS, so the check is not vacuous
            assert any(s[0] == "udp" for s in inet_sockets(pid)), (pid, names)
        assert exposed(tree + consoles) == {}

        manifest, constraints = scenario(6, 3)
        m, c = texts(manifest, constraints)
        probe.publish(T.CONSTRAINTS, c)
        probe.publish(T.MANIFEST, m)
        out, _ = watch.communicate(timeout=100)
        assert watch.returncode == 0, out
        assert f"(manifest {manifest.id}, plan" in out and "release" in out
        probe.spin_until(lambda: probe.got[T.TIMELINE.name], 30, "the timeline at the probe")
        assert exposed(descendants(up.pid)) == {}  # after a run: no socket opened since on another address
    finally:
        if watch is not None:
            _stop(watch)
        _stop(up)
    assert up.returncode == 0, (logs / "up.log").read_text(errors="replace")[-3000:]


def test_probe_process_binds_only_loopback(probe):
    """The test process's own participant (the package profile through use_dds_profile)."""
    if _ours_overridden():
        pytest.skip("FASTDDS_DEFAULT_PROFILES_FILE names a profile of the user's own")
    probe.spin_for(0.5)
    mine = [s for s in inet_sockets(os.getpid()) if s[0].startswith("udp")]
    assert mine and all(s[1][0] in LOOPBACK for s in mine), mine


def _ours_overridden():
    from deploy_planner.nodes import dds

    chosen = os.environ.get("FASTDDS_DEFAULT_PROFILES_FILE") or os.environ.get("FASTRTPS_DEFAULT_PROFILES_FILE")
    return bool(chosen) and Path(chosen).resolve() not in (dds.LOOPBACK_PROFILE, dds.TIMING_PROFILE)
