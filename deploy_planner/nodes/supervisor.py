"""Supervision of the node-set processes (used by ``deploy-ops up``; no rclpy here).

Each child is a :class:`Child`: a label, its command line and a :class:`RestartPolicy`.
:class:`Supervisor` starts them, polls them, and restarts one that exits, the way
ROS 2 launch's ``respawn=True, respawn_delay=...`` does, with two additions that
an unattended node set needs:

- **backoff**: the n-th consecutive restart waits ``min(delay_s * 2**(n-1), max_delay_s)``
  seconds; a child that stayed up for ``stable_s`` seconds has its count reset;
- **a limit**: more than ``max_restarts`` restarts within ``window_s`` seconds and the
  child is left stopped (state ``failed``); the other children keep running.

A child that exits 0 by itself (a clean stop it chose) is restarted too unless its
policy says ``restart_on_success=False``. Children run with ``DEPLOY_PLANNER_SUPERVISED=1``:
:func:`deploy_planner.nodes._common.die_with_parent` then makes them stop when the
supervisor dies, so a SIGKILLed supervisor leaves no node behind. Every change is reported to ``on_event``
(one line of text) and the whole state is available as :meth:`Supervisor.report`
(the ``up`` verb publishes it on /diagnostics). Stopping sends SIGTERM to every child
and SIGKILL to those still running after a grace period, stage by stage.
"""
from __future__ import annotations

import collections
import os
import signal
import subprocess
import time
from dataclasses import dataclass, field
from typing import Callable, Deque, Dict, List, Optional, Sequence

RUNNING, WAITING, FAILED, STOPPED = "running", "restarting", "failed", "stopped"


@dataclass(frozen=True)
class RestartPolicy:
    """When and how often a child that exited is started again (times in seconds)."""

    respawn: bool = True
    delay_s: float = 1.0
    max_delay_s: float = 30.0
    max_restarts: int = 5
    window_s: float = 60.0
    stable_s: float = 30.0
    restart_on_success: bool = True

    def delay(self, consecutive: int) -> float:
        """Seconds to wait before the ``consecutive``-th restart in a row (1, 2, ...)."""
        return min(self.delay_s * 2.0 ** max(0, consecutive - 1), self.max_delay_s)


@dataclass
class Child:
    """One supervised process and its bookkeeping."""

    label: str
    argv: Sequence[str]
    policy: RestartPolicy = field(default_factory=RestartPolicy)
    env: Optional[Dict[str, str]] = None
    stdout: Optional[object] = None
    stop_stage: int = 0
    process: Optional[subprocess.Popen] = None
    state: str = STOPPED
    started_at: float = 0.0
    restart_at: float = 0.0
    restarts: int = 0
    consecutive: int = 0
    last_exit: Optional[int] = None
    recent: Deque[float] = field(default_factory=collections.deque)

    @property
    def pid(self) -> Optional[int]:
        return None if self.process is None else self.process.pid


class Supervisor:
    """Start, watch, restart and stop a set of :class:`Child` processes (module docstring)."""

    def __init__(self, children: Sequence[Child], on_event: Callable[[str], None] = print,
                 popen: Callable[..., subprocess.Popen] = subprocess.Popen,
                 clock: Callable[[], float] = time.monotonic, popen_kwargs: Optional[dict] = None):
        self.children: List[Child] = list(children)
        self.on_event, self.popen, self.clock = on_event, popen, clock
        self.popen_kwargs = dict(popen_kwargs or {})

    def by_label(self, label: str) -> Child:
        return next(c for c in self.children if c.label == label)

    def start(self) -> None:
        """Start every child."""
        for child in self.children:
            self._spawn(child)

    def _spawn(self, child: Child) -> None:
        env = os.environ.copy() if child.env is None else dict(child.env)
        env.update(DEPLOY_PLANNER_SUPERVISED="1", DEPLOY_PLANNER_SUPERVISOR_PID=str(os.getpid()))
        kwargs = dict(self.popen_kwargs)
        if child.stdout is not None:
            kwargs.update(stdout=child.stdout, stderr=subprocess.STDOUT)
        child.process = self.popen(list(child.argv), env=env, **kwargs)
        child.state, child.started_at = RUNNING, self.clock()
        if child.restarts == 0:
            self.on_event(f"started {child.label} (pid {child.process.pid})")
        else:
            self.on_event(f"restarted {child.label} (restart {child.restarts}, pid {child.process.pid})")

    def poll(self) -> None:
        """Notice exits and carry out due restarts; call it a few times a second."""
        now = self.clock()
        for child in self.children:
            if child.state == RUNNING and child.process.poll() is not None:
                self._exited(child, now)
            elif child.state == WAITING and now >= child.restart_at:
                child.restarts += 1
                child.recent.append(now)
                self._spawn(child)

    def _exited(self, child: Child, now: float) -> None:
        code = child.process.returncode
        child.last_exit = code
        p = child.policy
        if now - child.started_at >= p.stable_s:
            child.consecutive = 0
        while child.recent and now - child.recent[0] > p.window_s:
            child.recent.popleft()
        how = f"exited with {code}" + (f" (signal {-code})" if code < 0 else "")
        if not p.respawn or (code == 0 and not p.restart_on_success):
            child.state = STOPPED
            self.on_event(f"{child.label} {how}; not restarted (policy)")
            return
        if len(child.recent) >= p.max_restarts:
            child.state = FAILED
            self.on_event(f"{child.label} {how}; {len(child.recent)} restarts within "
                          f"{p.window_s:g} s: restart limit reached, left stopped")
            return
        child.consecutive += 1
        wait = p.delay(child.consecutive)
        child.state, child.restart_at = WAITING, now + wait
        self.on_event(f"{child.label} {how}; restarting in {wait:g} s")

    def report(self) -> List[dict]:
        """Per child: label, state, pid, restarts, last exit code, uptime [s]."""
        now = self.clock()
        return [{"label": c.label, "state": c.state, "pid": c.pid if c.state == RUNNING else None,
                 "restarts": c.restarts, "last_exit": c.last_exit,
                 "uptime_s": round(now - c.started_at, 1) if c.state == RUNNING else 0.0}
                for c in self.children]

    def stop(self, grace_s: float = 10.0) -> Dict[str, Optional[int]]:
        """Stop the children stage by stage (:attr:`Child.stop_stage`, lowest first: the
        producers before the recorder that records them): SIGTERM to each running child of a
        stage, SIGKILL to those still running after ``grace_s``; returns each exit code.
        SIGTERM, not SIGINT: a Python child that has not installed its handler yet (still
        importing) ends silently on SIGTERM, and with a KeyboardInterrupt traceback on SIGINT."""
        for stage in sorted({c.stop_stage for c in self.children}):
            live = [c for c in self.children if c.stop_stage == stage and c.process is not None
                    and c.process.poll() is None]
            for c in live:
                try:
                    c.process.send_signal(signal.SIGTERM)
                except ProcessLookupError:
                    pass
            deadline = time.monotonic() + grace_s
            for c in live:
                try:
                    c.process.wait(timeout=max(0.1, deadline - time.monotonic()))
                except subprocess.TimeoutExpired:
                    self.on_event(f"{c.label} did not stop within {grace_s:g} s; killed")
                    c.process.kill()
                    try:
                        c.process.wait(timeout=5)
                    except subprocess.TimeoutExpired:
                        self.on_event(f"{c.label} did not end after SIGKILL (pid {c.pid})")
        for c in self.children:
            if c.state in (RUNNING, WAITING):
                c.state = STOPPED
            if c.stdout is not None and hasattr(c.stdout, "close"):
                c.stdout.close()
        return {c.label: (None if c.process is None else c.process.returncode) for c in self.children}
