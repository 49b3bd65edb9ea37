"""deploy-ops bag info / reindex as a user runs them (a real process)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from deploy_planner.recording import BagReader

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "bags" / "seed000_4_4_1_leo6_demo.mcap"


def _ops(*args):
    return subprocess.run([sys.executable, "-m", "deploy_planner.cli", "bag", *map(str, args)],
                          capture_output=True, text=True, timeout=120, cwd=str(ROOT),
                          env=dict(os.environ, PYTHONPATH=str(ROOT)))


def test_info_then_reindex_of_a_cut_bag(tmp_path):
    out = _ops("info", DEMO)
    assert out.returncode == 0, out.stderr
    with BagReader(DEMO) as bag:
        n = sum(1 for _ in bag)
    assert "Status:           finalised" in out.stdout and f"Messages:         {n}\n" in out.stdout
    assert ("Topic: /deploy/plan | Type: deploy_planner_msgs/msg/PlanSet | Count: 1 | QoS: reliable, "
            "transient_local, keep_last 1") in out.stdout
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(DEMO.read_bytes()[:20000])  # a recorder killed mid-file leaves such a tail
    out = _ops("info", cut)
    assert out.returncode == 1 and "NOT FINALISED" in out.stdout and "bag reindex" in out.stdout
    out = _ops("reindex", cut)
    assert out.returncode == 0, out.stderr
    assert "the original is" in out.stdout and (tmp_path / "cut.mcap.orig").exists()
    out = _ops("info", cut)
    assert out.returncode == 0 and "Status:           finalised" in out.stdout
    out = _ops("reindex", cut)
    assert out.returncode == 2 and "already finalised" in out.stderr


def test_errors_name_the_file(tmp_path):
    shutil.copy(ROOT / "README.md", tmp_path / "r.mcap")
    out = _ops("info", tmp_path / "r.mcap")
    assert out.returncode == 2 and "r.mcap: not an MCAP file" in out.stderr
    out = _ops("info", tmp_path / "none.mcap")
    assert out.returncode == 2 and "No such file" in out.stderr


def test_a_reader_that_goes_away_is_not_an_error():
    """``deploy-ops bag info BAG | head -2``: the closed pipe ends the verb quietly (141, as a
    shell reports SIGPIPE), without 'error: Broken pipe' or a traceback."""
    proc = subprocess.Popen([sys.executable, "-m", "deploy_planner.cli", "bag", "info", str(DEMO)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=str(ROOT),
                            env=dict(os.environ, PYTHONPATH=str(ROOT)))
    proc.stdout.close()  # before the child has written (it is still importing)
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 141 and err == "", err
