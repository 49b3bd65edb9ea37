"""deploy-ops demo: the node-set demo (processes on a private loopback domain) and the offline
seed 000 §3.2 transfer example (--transfer-example)."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from deploy_planner.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_transfer_example_prints_the_front_and_writes_the_plot(tmp_path, capsys):
    rc = main(["demo", "--transfer-example", "--out", str(tmp_path), "--samples", "4000"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "j2_drift" in out and "lambert" in out
    png = tmp_path / "j2_drift_front.png"
    assert png.exists() and png.stat().st_size > 10000
    with open(png, "rb") as fh:
        assert fh.read(8) == b"\x89PNG\r\n\x1a\n"


@pytest.mark.usefixtures("compiled_node_kernels")
def test_node_set_demo_plans_records_and_stops(tmp_path, domain_id):
    """A small budget through the real node set: timeline printed, plots, bag, clean stop."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id),
               ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               NUMBA_CACHE_DIR=os.environ.get("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache")),
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    env.pop("ROS_STATIC_PEERS", None)
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "demo", "--out", str(tmp_path),
                          "--particles", "8", "--generations", "3", "--fidelity", "analytical",
                          "--timeout", "90"], capture_output=True, text=True, timeout=170, env=env,
                         cwd=str(ROOT))
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert "timeline of run seed000_4_4_1_leo6." in out.stdout and "release" in out.stdout
    for name in ("front.png", "timeline.png", "plan.json"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert "planner 0, evaluator_1 0, evaluator_2 0, scheduler 0, recorder 0" in out.stdout
    bag = tmp_path / "seed000_4_4_1_leo6.mcap"
    from deploy_planner.recording import BagReader
    with BagReader(bag) as reader:
        topics = {m.topic for m in reader}
    assert {"/deploy/manifest", "/deploy/plan", "/deploy/timeline", "/deploy/eval/result"} <= topics


@pytest.mark.validate
def test_first_demo_on_an_empty_kernel_cache(tmp_path, domain_id):
    """The README's first command on a machine that never compiled the kernels: an empty
    NUMBA_CACHE_DIR, the whole demo as make runs it (without the install-time compile). The
    three node processes started at once used to compile the same kernels for ~270 s each and
    the run timed out; now one compiles under the cache's lock and the others wait."""
    cache = tmp_path / "empty_cache"
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               NUMBA_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    env.pop("ROS_STATIC_PEERS", None)
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "demo", "--out", str(tmp_path / "out")],
                         capture_output=True, text=True, timeout=1700, env=env, cwd=str(ROOT))
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert "evaluating in-process" not in (tmp_path / "out" / "logs" / "planner.log").read_text()
    logs = "".join((tmp_path / "out" / "logs" / f"{n}.log").read_text()
                   for n in ("planner", "evaluator_1", "evaluator_2"))
    assert logs.count("waiting for another process that is compiling or loading the kernels") >= 1
    print(out.stdout[-600:])
