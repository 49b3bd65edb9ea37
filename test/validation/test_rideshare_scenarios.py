"""The rideshare-scale scenarios (issue 14 item 6; docs/scaling.md).

Fast checks (in ``make test``): both scenarios decode, their orbits follow the stated physics
(sun-synchronous inclination from the J2 condition, RAANs from the LTANs at the start epoch, the
Walker pattern), random routes evaluate to finite or failed (+inf) objectives of the right shape,
and the hand routes quoted in the scenario headers are feasible (or not) as stated.

The planning runs at the scenarios' own settings are ``@pytest.mark.validate``: each runs in a
child process, must return a feasible plan within 120 s of wall time and stay under 1 GB of peak
resident memory (the child's ``ru_maxrss``).
"""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from deploy_planner.astro import j2 as J2
from deploy_planner.astro import sun
from deploy_planner.astro.constants import DAY, J2_EARTH, MU_EARTH, R_EARTH
from deploy_planner.astro.epochs import iso_to_jd
from deploy_planner.planning import load_scenario
from deploy_planner.routing.problem import DeploymentProblem, build_plans
from deploy_planner.routing.route import RouteModel

ROOT = Path(__file__).resolve().parents[2]
SSO = ROOT / "scenarios" / "rideshare48_sso_impulsive.yaml"
WALKER = ROOT / "scenarios" / "walker96_low_thrust.yaml"
TROPICAL_YEAR_D = 365.2421897


def _planes(man):
    groups = {}
    for s in man.satellites:
        o = s.orbit
        groups.setdefault((o.a, o.i, o.raan if o.ltan_h is None else o.ltan_h), []).append(s)
    return groups


def _hand_route(model, a_d, hohmann_tof):
    """Satellites in manifest order (planes in order), one a_d for every leg; with
    ``hohmann_tof`` the Lambert legs take the Hohmann time as a fraction of the larger period."""
    legs = np.tile((model.leg_lower + model.leg_upper) / 2.0, model.N)[None, :].copy()
    legs[0, model.free.index("a_d")::model.k] = a_d
    if hohmann_tof:
        a1 = float(model.K[0, 0]) / R_EARTH
        t = 0.5 * ((a1 + a_d) / 2.0 / max(a1, a_d)) ** 1.5
        for name in ("tof1", "tof2"):
            legs[0, model.free.index(name)::model.k] = t
    return build_plans(model, np.arange(model.N)[None, :], legs)[0]


def _random_objectives(path, n_routes, seed):
    man, cons = load_scenario(path)
    problem = DeploymentProblem.from_manifest(man, cons)
    m = problem.model
    rng = np.random.default_rng(seed)
    orders = np.array([rng.permutation(m.N) for _ in range(n_routes)])
    lo, hi = np.tile(m.leg_lower, m.N), np.tile(m.leg_upper, m.N)
    legs = lo + (hi - lo) * rng.random((n_routes, m.N * m.k))
    return m, problem.evaluate(orders, legs)


def test_sso_rideshare_orbits():
    man, cons = load_scenario(SSO)
    assert len(man.satellites) == 48 and man.vehicle.propulsion == "impulsive"
    planes = _planes(man)
    assert len(planes) == 12
    assert sorted({len(v) for v in planes.values()}) == [2, 3, 4, 5, 6]
    a_km = man.satellites[0].orbit.a * R_EARTH
    i_sso = math.degrees(J2.sso_inclination(MU_EARTH, R_EARTH, J2_EARTH, a_km))
    for s in man.satellites:
        assert s.orbit.a == man.satellites[0].orbit.a and s.orbit.e == 0.0
        assert abs(s.orbit.i - i_sso) < 1e-5
    # the planes' nodal rate is the Sun's mean motion: they keep their LTAN
    rate = J2.secular_rates(MU_EARTH, R_EARTH, J2_EARTH, a_km, 0.0, math.radians(i_sso))[0]
    assert math.degrees(rate) * DAY == pytest.approx(360.0 / TROPICAL_YEAR_D, rel=1e-9)
    ltans = sorted(planes)
    steps = np.diff([k[2] for k in ltans])
    assert np.allclose(steps, 1.0 / 6.0, atol=1e-4)  # 10-minute LTAN steps
    # the route model's target RAANs are the LTANs' at the start epoch
    model = RouteModel(man, cons)
    jd0 = iso_to_jd(man.start_epoch)
    for q, s in enumerate(man.satellites):
        want = math.degrees(sun.ltan_to_raan(s.orbit.ltan_h, jd0))
        assert math.degrees(model.K[q, 3]) == pytest.approx(want, abs=1e-9)
    # impulsive J2 drift: i_d fixed at the planes' inclination (docs/routing.md)
    assert "i_d" not in model.free and {"a_d", "tof1", "tof2"} <= set(model.free)


def test_walker96_orbits():
    man, cons = load_scenario(WALKER)
    assert len(man.satellites) == 96 and man.vehicle.propulsion == "low_thrust"
    planes = _planes(man)
    assert len(planes) == 8 and all(len(v) == 12 for v in planes.values())
    raans = sorted(k[2] for k in planes)
    assert np.allclose(raans, np.arange(8) * 45.0)
    for p, key in enumerate(sorted(planes, key=lambda k: k[2])):
        sats = planes[key]
        assert [s.slot for s in sats] == [30.0 * j for j in range(12)]
        assert [s.orbit.nu for s in sats] == pytest.approx([(30.0 * j + 3.75 * p) % 360.0 for j in range(12)])
    assert cons.optimiser["start_on_first_orbit"] is True


def test_sso_random_routes_evaluate():
    model, F = _random_objectives(SSO, 12, seed=3)
    assert F.shape == (12, 2)
    assert not np.isnan(F).any() and (F > 0).all()
    assert np.isfinite(F).all()  # impulsive legs within these bounds do not fail


def test_walker_random_routes_evaluate():
    model, F = _random_objectives(WALKER, 3, seed=4)
    assert F.shape == (3, 2)
    # a drift orbit near the targets' a never drifts (NO_RAAN_DRIFT): such rows are +inf
    assert not np.isnan(F).any() and ((F > 0) | np.isposinf(F)).all()


def test_sso_hand_routes_bracket_the_load():
    man, cons = load_scenario(SSO)
    model = RouteModel(man, cons)
    ok = _hand_route(model, 1.0705, True)
    assert ok.feasible, ok.violations
    assert ok.propellant == pytest.approx(597.4, abs=0.1) and ok.duration == pytest.approx(597.1, abs=0.1)
    kinds = [r.leg.kind for r in ok.releases]
    assert kinds.count("j2_drift") == 11 and kinds.count("phasing") == 10
    short = _hand_route(model, 1.0627, True)
    assert not short.feasible and short.violations[0].startswith("propellant")
    slow = _hand_route(model, 1.0744, True)
    assert not slow.feasible and slow.violations[0].startswith("max_mission_days")


def test_walker_hand_route_feasible():
    man, cons = load_scenario(WALKER)
    model = RouteModel(man, cons)
    p = _hand_route(model, 1.25, False)
    assert p.feasible, p.violations
    assert p.propellant == pytest.approx(162.1, abs=0.1) and p.duration == pytest.approx(464.5, abs=0.1)
    kinds = [r.leg.kind for r in p.releases]
    assert kinds.count("phasing") == 88 and len(set(kinds) - {"phasing", "none"}) == 1


_CHILD = """
import json, resource, sys, time
from deploy_planner.planning import load_scenario, operational, plan
man, cons = load_scenario(sys.argv[1])
if sys.argv[3:] == ["operational"]:
    cons = operational(cons)
t0 = time.perf_counter()
plans, info = plan(man, cons, seed=int(sys.argv[2]))
wall = time.perf_counter() - t0
feas = [p for p in plans if p.feasible]
print(json.dumps({"wall_s": wall, "front": len(plans), "feasible": len(feas),
                  "evaluations": info.n_evaluations,
                  "cheapest": [feas[0].propellant, feas[0].duration] if feas else None,
                  "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}))
"""


@pytest.mark.validate
@pytest.mark.parametrize("mode", ["seed", "operational"])
@pytest.mark.parametrize("path", [SSO, WALKER], ids=["rideshare48_sso", "walker96"])
def test_rideshare_plans_feasible_within_budget(path, mode):
    """The scenario's own settings, and the default portfolio at the default budget (110 s
    beyond 40 satellites): a feasible front within 120 s of wall time in under 1 GB."""
    out = subprocess.run([sys.executable, "-c", _CHILD, str(path), "0", mode], cwd=str(ROOT),
                         capture_output=True, text=True, check=True, timeout=600)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    print(json.dumps({"scenario": path.stem, "mode": mode, **res}))
    assert res["feasible"] >= 1
    assert res["wall_s"] <= 120.0
    assert res["peak_rss_mb"] < 1024.0
