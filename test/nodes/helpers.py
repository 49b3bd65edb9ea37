"""Scenario documents for the node tests (small optimiser budgets); the node set as a user
starts it (``deploy-ops up``)."""
import json
import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import replace

import msg_adapters
from deploy_planner.planning import load_scenario, plan

SCENARIO = "scenarios/seed000_4_4_1_leo6.yaml"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def scenario(n_particles=20, n_generations=30, manifest_id=None, seed=None):
    """(manifest, constraints) of the demo scenario with the given MOPSO budget."""
    m, c = load_scenario(SCENARIO)
    opt = dict(c.optimiser, mopso={"n_particles": n_particles, "n_generations": n_generations})
    if seed is not None:
        opt["seed"] = seed
    c = replace(c, optimiser=opt)
    if manifest_id:
        m = replace(m, id=manifest_id)
    return m, c


def texts(manifest, constraints):
    """The documents as the nodes see them: the JSON text of their typed messages (what the
    run ids digest; publishing it sends the same messages again)."""
    from msg_adapters import typed

    return tuple(typed.document_text(typed.to_msg(x)) for x in (manifest, constraints))


def local_front(manifest, constraints, seed=0):
    """The plans' JSON of an in-process run (what the node set must reproduce)."""
    plans, _ = plan(manifest, constraints, seed=seed)
    doc = json.loads(msg_adapters.encode(msg_adapters.PlanSet("x", manifest.id, plans, manifest.body)))
    return doc["plans"]


class Up:
    """``deploy-ops up`` as a subprocess, its output (its children's too) in a file."""

    def __init__(self, env, tmp_path, *args):
        self.out_path = tmp_path / "up.log"
        self.out = open(self.out_path, "wb")  # noqa: SIM115 - closed in stop()
        self.proc = subprocess.Popen([sys.executable, "-m", "deploy_planner.cli", "up", *args], env=env,
                                     cwd=ROOT, stdout=self.out, stderr=subprocess.STDOUT, start_new_session=True)

    def log(self) -> str:
        return self.out_path.read_text(errors="replace")

    def pid(self, label: str) -> int:
        """The pid of ``label``'s latest start."""
        found = re.findall(rf"(?:started|restarted) {label} \((?:restart \d+, )?pid (\d+)\)", self.log())
        assert found, f"{label} not started:\n{self.log()}"
        return int(found[-1])

    def wait_log(self, pattern: str, timeout_s: float) -> None:
        deadline = time.monotonic() + timeout_s
        while not re.search(pattern, self.log()):
            assert time.monotonic() < deadline, f"no {pattern!r} in the output:\n{self.log()}"
            time.sleep(0.1)

    def stop(self, sig=signal.SIGINT, timeout_s: float = 40.0) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            try:
                self.proc.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
        self.out.close()
        return self.proc.returncode


def wait_warm(probe, names, timeout_s):
    """Wait until the named nodes report on /diagnostics that their kernels are loaded."""
    from diagnostic_msgs.msg import DiagnosticArray

    warm = set()

    def on_diag(arr):
        for st in arr.status:
            values = {kv.key: kv.value for kv in st.values}
            if st.message == "ready" or float(values.get("warm_up_s", "0")) > 0:
                warm.add(st.name.rsplit("/", 1)[-1])
    sub = probe.node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 50)
    try:
        probe.spin_until(lambda: set(names) <= warm, timeout_s, f"{names} warm")
    finally:
        probe.node.destroy_subscription(sub)
