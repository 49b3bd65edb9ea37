"""Mass that cannot go negative (docs/routing.md "Propellant shortfall"): a leg needing more
propellant than is aboard is not flown, nor is any later leg; the penalty measures the
shortfall; every plan, feasible or not, encodes and decodes as plan@1 (issue 14, item 5)."""
import dataclasses
import json
import re
from pathlib import Path

import numpy as np
import pytest

import msg_adapters
from deploy_planner.model import Constraints
from deploy_planner.planning import load_scenario, plan
from deploy_planner.routing.consistency import assert_consistent
from deploy_planner.routing.problem import build_plans, raw_records
from deploy_planner.routing.route import REC, RouteModel
from test.routing.test_route import FIXED, leo_manifest

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
SHORT = re.compile(r"propellant: leg (\d+) needs ([\d.]+) kg, ([\d.e+-]+) aboard: short by ([\d.]+) kg")


def _round_trip(plans, manifest):
    doc = msg_adapters.encode(msg_adapters.PlanSet(run_id="r1", manifest_id=manifest.id, plans=plans,
                                                   body=manifest.body))
    back = msg_adapters.decode(doc, "plan")
    assert len(back.plans) == len(plans)
    return json.loads(doc)


def _physical(plans):
    for p in plans:
        for r in p.releases:
            assert r.mass_after > 0.0 and r.leg.propellant >= 0.0
        assert p.propellant >= 0.0


def test_over_budget_route_stops_at_the_leg_it_cannot_fly():
    """One route of a 500 kg load whose third leg needs more than is left: legs 3-4 are laid
    out (times, orbits) but burn and release nothing; the violation and the penalty are the
    shortfall of leg 3 and the need of leg 4."""
    man = leo_manifest(4)
    man = dataclasses.replace(man, vehicle=dataclasses.replace(man.vehicle, propellant=500.0))
    model = RouteModel(man, Constraints(optimiser={"leg_variables": FIXED}))
    S, rec = raw_records(model, [[0, 1, 2, 3]], np.zeros((1, 0)))
    ly = model.layout
    s, r = S[0], rec[0]
    flown = r[:, REC["not_flown"]] == 0
    assert flown.tolist() == [True, True, False, False] and s[ly.STOP] == 3
    burnt = r[flown, REC["prop_1"]].sum() + r[flown, REC["prop_2"]].sum()
    assert s[ly.PROP] == pytest.approx(burnt, rel=1e-12) and burnt <= 500.0
    assert r[2, REC["prop_needed"]] > 500.0 - burnt  # that is why it stops
    assert s[ly.NEED_STOP] == r[2, REC["prop_needed"]]
    assert s[ly.NEED] == pytest.approx(r[2:, REC["prop_needed"]].sum(), rel=1e-12)
    short = r[2, REC["prop_needed"]] - (500.0 - burnt)
    assert model.shortfall(S)[0] == pytest.approx(short, rel=1e-12)
    # the vehicle keeps its mass after the stop: no burn, no release; never below dry + payload
    m = r[:, REC["mass_after_release"]]
    assert m[2] == m[3] == m[1] and m[1] > 50.0 + 11.0 + 14.0  # dry + satellites still aboard
    # the penalty is that of the propellant needed beyond the load (seed 000 eq. 2.10)
    T = model.totals(S)[0]
    assert T[0] == pytest.approx(burnt + s[ly.NEED], rel=1e-12)
    v = T[0] - 500.0
    assert v > short
    np.testing.assert_allclose(model.objectives(S)[0], T + model.penalty_factor * v * v, rtol=1e-12)
    # the plan: infeasible, says what was short, consistent and decodable
    p = build_plans(model, [[0, 1, 2, 3]], np.zeros((1, 0)))[0]
    assert not p.feasible and [x.leg.kind for x in p.releases][2:] == ["not_flown", "not_flown"]
    g = SHORT.match(p.violations[0])
    assert g and int(g[1]) == 3 and float(g[4]) == pytest.approx(short, abs=0.006)
    assert float(g[3]) == pytest.approx(500.0 - burnt, rel=1e-5)
    assert p.violations[0].endswith(f"; leg 4 not flown either (it needs {r[3, REC['prop_needed']]:.2f} kg more)")
    assert p.propellant == pytest.approx(burnt, rel=1e-12)
    _physical([p])
    assert_consistent([p], man)
    _round_trip([p], man)


def test_disposal_leg_that_cannot_be_flown():
    """With a disposal orbit and 400 kg, enough for both releases, the disposal is not flown."""
    man = leo_manifest(2, disposal=True)
    order = [[0, 1]]
    man2 = dataclasses.replace(man, vehicle=dataclasses.replace(man.vehicle, propellant=400.0))
    m2 = RouteModel(man2, Constraints(optimiser={"leg_variables": FIXED}))
    S2, _ = raw_records(m2, order, np.zeros((1, 0)))
    p = build_plans(m2, order, np.zeros((1, 0)))[0]
    assert S2[0, m2.layout.STOP] == 3 and p.disposal.kind == "not_flown" and p.disposal.propellant == 0.0
    assert [x.leg.kind for x in p.releases] == ["j2_drift"] * 2
    assert p.violations[0].startswith("propellant: the disposal leg needs")
    assert not p.feasible
    _physical([p])
    assert_consistent([p], man2)
    _round_trip([p], man2)


def test_issue14_reported_case_every_plan_decodes():
    """Issue 14 item 5: seed 000 §4.4.1 satellites 1-4, impulsive (Isp 350 s, 60 kg), i_d in
    [66, 67] deg, seed 1. The old code wrote leg propellants 129.84, -4.84, -5, -5 kg and
    masses after release down to -5 kg ("exceeded by 55"), which plan@1 rejects."""
    man, cons = load_scenario(SCENARIOS / "seed000_4_4_1_leo6.yaml")
    v = dataclasses.replace(man.vehicle, isp=350.0, propellant=60.0, propulsion="impulsive", thrust=0.0)
    man = dataclasses.replace(man, vehicle=v, satellites=man.satellites[:4])
    opt = {**cons.optimiser, "leg_variables": {**cons.optimiser["leg_variables"], "i_d": [66.0, 67.0]}}
    cons = dataclasses.replace(cons, optimiser=opt)
    plans, _ = plan(man, cons, seed=1)
    assert plans
    _physical(plans)
    model = RouteModel(man, cons)
    for p in plans:
        if p.feasible:
            continue
        g = SHORT.match(p.violations[0])
        assert g, p.violations
        k, need, aboard, short = int(g[1]), float(g[2]), float(g[3]), float(g[4])
        assert short == pytest.approx(need - aboard, abs=0.011) and short > 0
        burnt = sum(r.leg.propellant for r in p.releases[:k - 1])
        assert aboard == pytest.approx(60.0 - burnt, rel=1e-5, abs=1e-9)
        assert p.propellant == pytest.approx(burnt, rel=1e-12)
        assert p.releases[k - 1].leg.kind == "not_flown"
        assert p.releases[k - 1].leg.variables["propellant_needed"] == pytest.approx(need, abs=0.006)
    assert_consistent(plans, man)
    doc = _round_trip(plans, man)
    assert all(r["mass_after"] > 0 for q in doc["plans"] for r in q["releases"])
    assert model.loaded_propellant == 60.0
