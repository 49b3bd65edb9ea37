"""deploy-ops plan: writes a plan@1 plan.json (decodable), the figures, and the Table 4.14-style tables."""
import json

import yaml

from deploy_planner.cli import main
from msg_adapters import decode


def _scenario(tmp_path):
    doc = {
        "manifest": {"schema": "manifest@1", "id": "tiny", "body": "earth", "start_epoch": "2025-01-01T00:00:00Z",
                     "vehicle": {"dry_mass": 50.0, "propellant": 1500.0, "isp": 320.0},
                     "start_orbit": {"a": 1.05, "e": 0.0, "i": 66.0, "raan": 0.0},
                     "satellites": [{"id": f"s{k}", "mass": 5.0, "orbit": {"a": 1.06 + 0.01 * k, "e": 0.0, "i": 66.0,
                                                                            "raan": r}}
                                    for k, r in enumerate((10.0, 40.0, 300.0))]},
        "constraints": {"schema": "constraints@1", "max_mission_days": 5000.0,
                        "optimiser": {"algorithm": "mopso", "mopso": {"n_particles": 8, "n_generations": 3},
                                      "leg_variables": {"a_d": [1.1, 1.3], "i_d": [66.0, 66.0],
                                                        "tof1": [0.45, 0.6], "tof2": [0.45, 0.6]}}},
    }
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_plan_verb_writes_outputs(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["plan", str(_scenario(tmp_path)), "--seed", "3", "--out", str(out)]) == 0
    text = (out / "plan.json").read_text()
    doc = json.loads(text)
    assert doc["schema"] == "plan@1" and doc["manifest_id"] == "tiny" and doc["plans"]
    ps = decode(text)
    assert len(ps.plans) == len(doc["plans"])
    rel = doc["plans"][0]["releases"][0]
    assert {"a_d", "i_d", "prop_1", "prop_2"} <= set(rel["leg"]["variables"])
    assert {"transfer_1", "drift_wait", "transfer_2"} <= set(rel["leg"]["durations"])
    assert (out / "front.png").stat().st_size > 1000 and (out / "timeline.png").stat().st_size > 1000
    captured = capsys.readouterr()
    assert "fastest:" in captured.out and "cheapest:" in captured.out and "TOF_1 [d]" in captured.out
    assert "gen" in captured.err


def test_plan_verb_rejects_bad_scenario(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("manifest: {schema: manifest@1, id: x}\n")
    assert main(["plan", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "error" in capsys.readouterr().err


def test_plan_verb_fidelity_option_reaches_the_route_model(tmp_path, capsys):
    """--fidelity analytical on a low-thrust scenario: legs without revolution counts;
    the default (shape-based) reports them."""
    doc = yaml.safe_load(_scenario(tmp_path).read_text())
    doc["manifest"]["vehicle"] = {"dry_mass": 50.0, "propellant": 20.0, "isp": 3500.0, "thrust": 0.5,
                                  "propulsion": "low_thrust"}
    doc["constraints"]["optimiser"]["leg_variables"] = {"a_d": [1.1, 1.3], "i_d": [66.0, 66.0]}
    doc["constraints"]["optimiser"]["mopso"] = {"n_particles": 4, "n_generations": 1}
    path = tmp_path / "lt.yaml"
    path.write_text(yaml.safe_dump(doc))
    for fid, has_rev in (("analytical", False), (None, True)):
        out = tmp_path / f"o_{fid}"
        argv = ["plan", str(path), "--out", str(out), "--quiet", "--workers", "2"]
        assert main(argv + (["--fidelity", fid] if fid else [])) == 0
        legs = [r["leg"] for p in json.loads((out / "plan.json").read_text())["plans"] for r in p["releases"]]
        assert all(("n_rev_1" in lg["variables"]) == has_rev for lg in legs)
        assert all(lg["kind"] == "low_thrust_j2_drift" for lg in legs)
    assert "rev 1 / 2" in capsys.readouterr().out
