"""replan's reading of a recording: a run's inputs from the console's latched messages, or,
in the bag of a recorder restarted after that console exited, from the planner's
/deploy/eval/problem copy of them."""
import json
from pathlib import Path

import pytest

from deploy_planner.cli.replan import recorded_inputs
from deploy_planner.cli.replay import read_messages
from deploy_planner.recording.reader import BagMessage

BAG = Path(__file__).resolve().parents[2] / "bags" / "seed000_4_4_1_leo6_small_analytical.mcap"
INPUTS = ("/deploy/manifest", "/deploy/constraints")


def test_inputs_come_from_the_eval_problem_when_the_console_messages_are_missing():
    msgs = read_messages(BAG)
    plan, manifest, constraints, seed, timeline = recorded_inputs(msgs)
    without = [m for m in msgs if m.topic not in INPUTS and m.topic != "/deploy/eval/problem"]
    with pytest.raises(ValueError, match="are not in the bag"):
        recorded_inputs(without)
    problem = json.dumps({"schema": "eval_problem@1", "run_id": plan["run_id"], "manifest": manifest,
                          "constraints": constraints})
    junk = BagMessage("/deploy/eval/problem", "{not json", 0, None)
    got = recorded_inputs(without + [junk, BagMessage("/deploy/eval/problem", problem, 1, None)])
    assert got[1:4] == (manifest, constraints, seed) and got[0] == plan


def test_a_wall_bounded_run_is_not_checkable_exactly_and_says_why(tmp_path):
    """A recorded run whose budget is wall time: replan --check exits 3, naming the budget and
    comparing hypervolumes (here against a recorded front of one plan)."""
    import os
    import subprocess
    import sys

    from deploy_planner.nodes._common import make_run_id
    from deploy_planner.recording import BagWriter

    msgs = read_messages(BAG)
    plan, manifest, constraints, seed, _ = recorded_inputs(msgs)
    cons = json.loads(constraints)
    cons["optimiser"] = {**cons.get("optimiser", {}), "budget": {"wall_s": 1.0}}
    cons_text = json.dumps(cons)
    man_id = json.loads(manifest)["id"]
    recorded = dict(plan, run_id=make_run_id(man_id, manifest, cons_text, 1, 0), plans=plan["plans"][:1])
    bag = tmp_path / "wall.mcap"
    with BagWriter(bag) as w:
        for t in ("/deploy/constraints", "/deploy/manifest", "/deploy/plan"):
            w.add_topic(t)
        w.write("/deploy/constraints", cons_text, 1)
        w.write("/deploy/manifest", manifest, 2)
        w.write("/deploy/plan", json.dumps(recorded), 3)
    root = Path(__file__).resolve().parents[2]
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "replan", str(bag), "--check"],
                         capture_output=True, text=True, timeout=120, cwd=str(root),
                         env=dict(os.environ, PYTHONPATH=str(root)))
    assert out.returncode == 3, out.stdout + out.stderr
    assert "bounded by wall time (1 s)" in out.stdout and "hypervolume of the feasible plans" in out.stdout
