"""deploy-ops plan: writes a plan@2 plan.json (decodable), the figures, and the Table 4.14-style tables."""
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
    assert doc["schema"] == "plan@2" and doc["final"] is True and doc["manifest_id"] == "tiny" and doc["plans"]
    ps = decode(text)
    assert len(ps.plans) == len(doc["plans"])
    rel = doc["plans"][0]["releases"][0]
    assert {"a_d", "i_d", "prop_1", "prop_2"} <= set(rel["leg"]["variables"])
    assert {"transfer_1", "drift_wait", "transfer_2"} <= set(rel["leg"]["durations"])
    assert (out / "front.png").stat().st_size > 1000 and (out / "timeline.png").stat().st_size > 1000
    from PIL import Image

    for name in ("front.png", "timeline.png"):
        with Image.open(out / name) as im:
            assert im.text["Title"].startswith("tiny, run tiny-seed3: ")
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


def _front():
    """Three feasible plans (propellant, duration): cheapest #0, knee #1, fastest #2; one infeasible."""
    from deploy_planner.astro.epochs import iso_to_jd, jd_to_iso
    from deploy_planner.model import Leg, Orbit, Plan, Release

    plans = []
    for k, (prop, wait) in enumerate(((10.0, 98.0), (11.0, 18.0), (20.0, 8.0), (30.0, 50.0))):
        jd, releases = iso_to_jd("2025-01-01T00:00:00Z"), []
        for sid in ("s0", "s1"):
            leg = Leg("j2_drift", prop / 2, {"transfer_1": 0.5, "drift_wait": wait / 2, "transfer_2": 0.5}, [0.1, 0.1])
            jd += leg.duration
            releases.append(Release(sid, leg, jd_to_iso(jd), Orbit(a=1.1), 50.0))
        plans.append(Plan(order=["s0", "s1"], releases=releases, propellant=prop, duration=wait + 2.0,
                          feasible=k < 3))
    return plans


def _capture(monkeypatch):
    from deploy_planner import plots

    figs, save = {}, plots.save

    def keep(fig, path, **kw):
        figs[path.name] = fig
        return save(fig, path, **kw)
    monkeypatch.setattr(plots, "save", keep)
    return figs


def _panel_plans(fig, plans):
    """Indices of the plans drawn in the timeline's panels, read from their release markers."""
    import matplotlib.dates as mdates

    from deploy_planner.plots import utc_datetime
    from deploy_planner.astro.epochs import iso_to_jd

    out = []
    for r in range(len(fig.axes)):
        xs = sorted(a.get_xdata()[0] for a in fig.findobj() if a.get_gid() == f"release:{r}")
        out.append([k for k, p in enumerate(plans)
                    if [round(float(mdates.date2num(utc_datetime(iso_to_jd(rel.epoch)))), 6) for rel in p.releases]
                    == [round(x, 6) for x in xs]])
    return out


def test_figures_draw_the_scheduled_plan_default_the_knee(tmp_path, monkeypatch):
    """timeline.png: the scheduled plan first (default: the knee, the scheduler's default policy),
    then cheapest and fastest; front.png rings it; both titled with the manifest and run ids."""
    from PIL import Image

    from deploy_planner.cli.plan import write_outputs
    from deploy_planner.planning import load_scenario

    manifest, _ = load_scenario(_scenario(tmp_path))
    plans = _front()
    figs = _capture(monkeypatch)
    for selected, want, head in ((None, [[1], [0], [2]], "scheduled (knee): plan #1"),
                                 (2, [[2], [0]], "scheduled (fastest): plan #2"),
                                 (3, [[3], [0], [2]], "scheduled: plan #3")):
        out = tmp_path / f"o{selected}"
        write_outputs(out, manifest, plans, None, "tiny.run7", selected=selected)
        tl, front = figs["timeline.png"], figs["front.png"]
        assert _panel_plans(tl, plans) == want
        assert tl.axes[0].get_title(loc="left").startswith(head)
        k = want[0][0]
        assert tl.get_suptitle() == f"tiny, run tiny.run7: timeline of plan #{k} (scheduled)"
        (ring,) = [a for a in front.findobj() if a.get_gid() == "pick:selected"]
        assert (ring.get_xdata()[0], ring.get_ydata()[0]) == (plans[k].duration, plans[k].propellant)
        marks = {a.get_gid(): (a.get_xdata()[0], a.get_ydata()[0]) for a in front.findobj()
                 if str(a.get_gid()).startswith("pick:")}
        assert marks["pick:cheapest"] == (100.0, 10.0) and marks["pick:fastest"] == (10.0, 20.0)
        assert marks["pick:knee"] == (20.0, 11.0)
        with Image.open(out / "timeline.png") as im:
            assert "run tiny.run7" in im.text["Title"]
    try:
        write_outputs(tmp_path / "bad", manifest, plans, None, "r", selected=4)
    except ValueError as e:
        assert "selected" in str(e)
    else:
        raise AssertionError("selected=4 outside a front of 4 plans was accepted")


def test_long_release_orders_are_shortened_in_panel_titles():
    from deploy_planner.cli.plan import _order_text

    assert _order_text(["1", "2", "3"]) == "1-2-3"
    order = [f"{p}.{k}" for p in range(1, 9) for k in range(1, 6)]
    text = _order_text(order)
    assert len(text) <= 48 and text.startswith("1.1-1.2-") and text.endswith("-8.5 (40 releases)")


def test_operational_mode_runs_the_portfolio_within_the_budget(tmp_path, capsys):
    """--budget: the default portfolio (auto) instead of the scenario's seed settings."""
    out = tmp_path / "op"
    assert main(["plan", "scenarios/seed000_4_4_1_leo6.yaml", "--budget", "2", "--quiet", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "seed000_4_4_1_leo6: auto," in text and "the run ended with its budget (wall_s" in text
    doc = json.loads((out / "plan.json").read_text())
    assert doc["plans"] and all(p.get("found_by") for p in doc["plans"])
