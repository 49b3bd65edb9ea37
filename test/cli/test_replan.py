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
