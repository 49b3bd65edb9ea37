import json
import subprocess
import sys

import pytest

from deploy_planner.cli import main

DEMO_YAML = "deploy_planner/data/seed000_3_2_j2_drift.yaml"


def test_transfer_prints_every_applicable_strategy(capsys):
    rc = main(["transfer", "--from", "1.1,0.0,67,30", "--to", "1.3,0,67,0", "--mass", "100",
               "--isp", "350", "--samples", "3000", "--seed", "2"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "lambert" in out and "j2_drift" in out
    assert "cheapest" in out and "fastest" in out and "knee" in out


def test_transfer_json_from_yaml_has_fronts(capsys):
    rc = main(["transfer", DEMO_YAML, "--samples", "3000", "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 0
    by_name = {d["strategy"]: d for d in doc}
    assert set(by_name) == {"lambert", "j2_drift"}
    front = by_name["j2_drift"]["front"]
    assert front and all(set(p["durations_days"]) == {"transfer_1", "drift_wait", "transfer_2"}
                         for p in front)
    # a front: sorted by propellant, durations never increase
    props = [p["propellant_kg"] for p in front]
    durs = [sum(p["durations_days"].values()) for p in front]
    assert props == sorted(props) and durs == sorted(durs, reverse=True)


def test_same_orbit_gives_phasing(capsys):
    rc = main(["transfer", "--from", "6.6109,0,0,0,0,0", "--to", "6.6109,0,0,0,0,30",
               "--mass", "1000", "--isp", "3000"])
    out = capsys.readouterr().out
    assert rc == 0 and "phasing[circular_hohmann]" in out
    # seed 000 Table 4.9, 30 deg: 1.8696 d
    assert "1.8696" in out


@pytest.mark.parametrize("argv, message", [
    (["transfer", "--from", "1.1,1.5", "--to", "1.3", "--mass", "1", "--isp", "1"], "from.e"),
    (["transfer", "--from", "1.1", "--to", "1.3", "--isp", "300"], "vehicle.mass"),
    (["transfer", "--from", "1.1", "--to", "1.3", "--mass", "1", "--isp", "300",
      "--body", "vulcan"], "unknown central body"),
])
def test_bad_input_is_a_clear_error(argv, message, capsys):
    assert main(argv) == 2
    assert message in capsys.readouterr().err


def test_console_script_runs():
    out = subprocess.run([sys.executable, "-m", "deploy_planner.cli", "--help"],
                         capture_output=True, text=True, check=True).stdout
    assert "transfer" in out and "demo" in out
