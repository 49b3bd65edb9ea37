"""Route model: brute force over all orders against an independent leg-by-leg evaluation,
block-wise evaluation, leg-type choice, slots, LTAN targets, constraints, consistency."""
import itertools
import math

import numpy as np
import pytest

from deploy_planner.astro.constants import DAY, DEG
from deploy_planner.model import Constraints, Manifest, Orbit, Satellite, Vehicle
from deploy_planner.routing import legs as L
from deploy_planner.routing.consistency import assert_consistent, check_plan
from deploy_planner.routing.problem import DeploymentProblem, build_plans, raw_records
from deploy_planner.routing.route import REC, RouteModel
from deploy_planner.transfers import impulsive

EPOCH = "2025-01-01T00:00:00Z"


def leo_manifest(n=4, propulsion="impulsive", disposal=False, raans=(10.0, 40.0, 300.0, 200.0, 90.0)):
    sats = [Satellite(id=f"s{k}", mass=5.0 + 3 * k,
                      orbit=Orbit(a=1.06 + 0.01 * k, e=0.0, i=66.0, raan=raans[k]))
            for k in range(n)]
    v = (Vehicle(dry_mass=50.0, propellant=1500.0, isp=320.0) if propulsion == "impulsive"
         else Vehicle(dry_mass=50.0, propellant=40.0, isp=3500.0, thrust=0.5, propulsion="low_thrust"))
    return Manifest(id="t", vehicle=v, start_orbit=Orbit(a=1.05, e=0.0, i=66.0, raan=0.0),
                    start_epoch=EPOCH, satellites=sats,
                    disposal_orbit=Orbit(a=1.04, e=0.0, i=66.0, raan=5.0) if disposal else None)


FIXED = {"a_d": [1.2, 1.2], "i_d": [66.0, 66.0], "tof1": [0.45, 0.45], "tof2": [0.55, 0.55]}


def constraints(legs=FIXED, **kw):
    return Constraints(optimiser={"leg_variables": legs, **kw.pop("opt", {})}, **kw)


def reference_route(manifest, order, a_d, i_d, tof1, tof2):
    """Independent evaluation through the LegBatch API (transfers.impulsive.j2_drift), leg by leg."""
    body = manifest.central_body
    jd0 = manifest.start_jd
    kep = manifest.start_orbit.to_kep(body)
    m, t, prop = manifest.initial_mass, 0.0, 0.0
    need = 0.0  # propellant of the legs not flown (docs/routing.md "Propellant shortfall")
    for j in order:
        sat = manifest.satellites[j]
        k2 = sat.orbit.to_kep(body)
        t1 = tof1 * max(L.period(body.mu, kep[0]), L.period(body.mu, a_d))
        t2 = tof2 * max(L.period(body.mu, a_d), L.period(body.mu, k2[0]))
        lb = impulsive.j2_drift(body, kep, k2, t, a_d, i_d, t1, t2, m, manifest.vehicle.isp, jd0 + t / DAY)
        assert lb.feasible.all()
        if need > 0.0 or lb.propellant[0] > manifest.vehicle.propellant - prop:
            need += lb.propellant[0]  # not flown: the mass stays, nothing is released
        else:
            prop += lb.propellant[0]
            m = lb.mass_after[0] - sat.mass
        t += lb.duration[0]
        kep = lb.arrival_kep[0]
    return prop + need, t / DAY, m


def test_brute_force_all_orders_matches_leg_by_leg_reference():
    man = leo_manifest(4)
    model = RouteModel(man, constraints())
    assert model.k == 0
    orders = np.array(list(itertools.permutations(range(4))))
    S, _ = model.advance(model.initial_state(), orders, np.zeros((24, 0)))
    T = model.totals(S)
    for row, order in enumerate(orders):
        p, d, m = reference_route(man, order, 1.2 * 6378.137, 66.0 * DEG, 0.45, 0.55)
        assert T[row, 0] == pytest.approx(p, rel=1e-10)
        assert T[row, 1] == pytest.approx(d, rel=1e-10)
        assert S[row, model.layout.MASS] == pytest.approx(m, rel=1e-12)
    # orders matter: the 24 totals are not all alike; some orders need more than is loaded
    assert np.ptp(T[:, 0]) > 1.0 and np.ptp(T[:, 1]) > 1.0
    assert 0 < (S[:, model.layout.STOP] > 0).sum() < 24
    assert_consistent(build_plans(model, orders, np.zeros((24, 0))), man)


def test_blockwise_equals_whole_route_with_free_variables():
    man = leo_manifest(5)
    legs = {"a_d": [1.08, 1.3], "i_d": [66.0, 66.0], "tof1": [0.45, 0.7], "tof2": [0.45, 0.7]}
    prob = DeploymentProblem.from_manifest(man, constraints(legs))
    rng = np.random.default_rng(3)
    n, k = 40, prob.model.k
    orders = np.array([rng.permutation(5) for _ in range(n)])
    X = prob.leg_lower + rng.random((n, 5, k)) * (prob.leg_upper - prob.leg_lower)
    X = X.reshape(n, 5 * k)
    F_all, S_all = prob.evaluate_partial(prob.initial_state(), orders, X)
    F_blocks = np.empty_like(F_all)
    for row in range(n):  # prefix of 2, then the other 3, from the stored state
        _, s2 = prob.evaluate_partial(prob.initial_state(), orders[row:row + 1, :2], X[row:row + 1, :2 * k])
        F_blocks[row] = prob.evaluate_partial(s2[0], orders[row:row + 1, 2:], X[row:row + 1, 2 * k:])[0][0]
    np.testing.assert_allclose(F_blocks, F_all, rtol=1e-12)
    ok = np.isfinite(F_all).all(axis=1)
    assert ok.sum() > n // 2
    assert_consistent(build_plans(prob.model, orders[ok], X[ok]), man)


def test_leg_type_choice_same_orbit_phasing_raan_j2_otherwise_direct():
    o1 = Orbit(a=1.1, e=0.0, i=97.8, raan=54.0)
    o2 = Orbit(a=1.12, e=0.0, i=98.0, raan=54.0)
    o3 = Orbit(a=1.1, e=0.0, i=97.8, raan=80.0)
    sats = [Satellite("a", 10.0, o1, slot=0.0), Satellite("b", 10.0, o1, slot=120.0),
            Satellite("c", 10.0, o2), Satellite("d", 10.0, o3)]
    man = Manifest(id="k", vehicle=Vehicle(dry_mass=500.0, propellant=3000.0, isp=450.0),
                   start_orbit=o1, start_epoch=EPOCH, satellites=sats)
    model = RouteModel(man, constraints({"a_d": [1.3, 1.3], "i_d": [97.8, 97.8], "tof1": [0.4, 0.4],
                                         "tof2": [0.45, 0.45], "sweep": [150.0, 150.0]}))
    S, rec = raw_records(model, [[0, 1, 2, 3]], np.zeros((1, 0)))
    kinds = [int(x) for x in rec[0, :, REC["kind"]]]
    assert kinds == [L.NONE, L.PHASING, L.DIRECT, L.J2_DRIFT]
    # b released 120 deg (mean argument of latitude) ahead of where a's slot is then
    body = man.central_body
    lat = L.mean_latitude_rows(rec[0, :2, REC["a"]:REC["nu"] + 1].copy())
    from deploy_planner.astro.j2 import secular_rates
    _, wd, md = secular_rates(body.mu, body.radius, body.j2, 1.1 * body.du, 0.0, 97.8 * DEG)
    dt = rec[0, 1, REC["t_release"]] - rec[0, 0, REC["t_release"]]
    sep = math.degrees((lat[1] - lat[0] - (wd + md) * dt) % (2 * math.pi))
    assert sep == pytest.approx(120.0, abs=0.5)
    assert rec[0, 1, REC["n_rev"]] >= 1 and rec[0, 1, REC["prop_phasing"]] > 0
    plans = build_plans(model, [[0, 1, 2, 3]], np.zeros((1, 0)))
    # the 21 km/s J2-drift leg needs more than the 800 kg aboard: laid out, not flown
    assert [r.leg.kind for r in plans[0].releases] == ["none", "phasing", "lambert", "not_flown"]
    assert plans[0].releases[3].leg.variables["propellant_needed"] > 800.0 and not plans[0].feasible
    assert_consistent(plans, man)
    # exploit_j2 off: the RAAN change is flown directly
    model2 = RouteModel(man, constraints({"a_d": [1.3, 1.3], "i_d": [97.8, 97.8], "tof1": [0.4, 0.4],
                                          "tof2": [0.45, 0.45], "sweep": [150.0, 150.0]},
                                         opt={"exploit_j2": False}))
    _, rec2 = raw_records(model2, [[0, 1, 2, 3]], np.zeros((1, 0)))
    assert int(rec2[0, 3, REC["kind"]]) == L.DIRECT


def test_slot_reached_after_transfer_onto_orbit_with_reference():
    o1 = Orbit(a=1.1, e=0.0, i=97.8, raan=54.0)
    o2 = Orbit(a=1.12, e=0.0, i=98.0, raan=54.0)
    sats = [Satellite("a", 10.0, o1, slot=0.0), Satellite("c", 10.0, o2), Satellite("b", 10.0, o1, slot=240.0)]
    man = Manifest(id="k", vehicle=Vehicle(dry_mass=500.0, propellant=800.0, isp=450.0),
                   start_orbit=o1, start_epoch=EPOCH, satellites=sats)
    model = RouteModel(man, constraints({"a_d": [1.3, 1.3], "i_d": [97.8, 97.8], "tof1": [0.4, 0.4],
                                         "tof2": [0.45, 0.45], "sweep": [150.0, 150.0]}))
    _, rec = raw_records(model, [[0, 1, 2]], np.zeros((1, 0)))
    assert int(rec[0, 2, REC["kind"]]) == L.DIRECT and rec[0, 2, REC["phasing"]] > 0
    assert_consistent(build_plans(model, [[0, 1, 2]], np.zeros((1, 0))), man)


def test_ltan_target_and_disposal_are_consistent():
    man = leo_manifest(3, disposal=True)
    sats = list(man.satellites)
    sats[1] = Satellite("sso", 8.0, Orbit(a=1.1, e=0.0, i=98.0, ltan_h=10.5))
    man = Manifest(id="l", vehicle=man.vehicle, start_orbit=man.start_orbit, start_epoch=EPOCH,
                   satellites=sats, disposal_orbit=man.disposal_orbit)
    legs = {"a_d": [1.05, 1.3], "i_d": [66.0, 98.0], "tof1": [0.3, 0.7], "tof2": [0.3, 0.7]}
    model = RouteModel(man, constraints(legs))
    assert model.K[1, 3] == pytest.approx(Orbit(a=1.1, i=98.0, ltan_h=10.5).raan_at(man.start_jd) * DEG)
    rng = np.random.default_rng(0)
    X = model.leg_lower + rng.random((30, 3, model.k)) * (model.leg_upper - model.leg_lower)
    orders = np.array([rng.permutation(3) for _ in range(30)])
    plans = build_plans(model, orders, X.reshape(30, -1))
    assert all(p.disposal is not None for p in plans)
    good = [p for p in plans if not any("failed" in v for v in p.violations)]
    assert good
    assert_consistent(good, man)


def test_constraints_penalise_and_mark_infeasible():
    man = leo_manifest(4)
    orders = np.array(list(itertools.permutations(range(4))))
    free = RouteModel(man, constraints())
    T = free.totals(free.advance(free.initial_state(), orders, np.zeros((24, 0)))[0])
    limit = float(np.median(T[:, 1]))
    model = RouteModel(man, constraints(max_mission_days=limit, max_release_days={"s2": 1.0},
                                        propellant_budget=float(np.median(T[:, 0]))))
    S, _ = model.advance(model.initial_state(), orders, np.zeros((24, 0)))
    F = model.objectives(S)
    V, names = model.violations(S)
    assert names == ["max_mission_days", "propellant", "max_release_days.s2"]
    assert (F >= model.totals(S) - 1e-12).all()
    viol = (V > 0).any(axis=1)
    assert viol.any() and (~viol).any() or viol.all()
    assert (F[viol] > model.totals(S)[viol]).all()
    plans = build_plans(model, orders, np.zeros((24, 0)))
    assert [not p.feasible for p in plans] == list(viol)
    assert_consistent(plans, man)


@pytest.mark.parametrize("fidelity", ["analytical", "shape_based"])
def test_low_thrust_route_consistent_and_mass_never_below_dry(fidelity):
    man = leo_manifest(4, propulsion="low_thrust")
    legs = {"a_d": [1.0314, 1.3], "i_d": [66.0, 68.0]}
    model = RouteModel(man, constraints(legs, opt={"low_thrust": {"fidelity": fidelity}}))
    assert model.free == ["a_d", "i_d"]
    rng = np.random.default_rng(1)
    X = model.leg_lower + rng.random((20, 4, 2)) * (model.leg_upper - model.leg_lower)
    orders = np.array([rng.permutation(4) for _ in range(20)])
    plans = build_plans(model, orders, X.reshape(20, -1))
    assert all(r.leg.kind == "low_thrust_j2_drift" for p in plans for r in p.releases)
    assert_consistent(plans, man)
    mdot = man.vehicle.total_thrust / (man.vehicle.isp * 9.80665)
    for p in plans:
        for r in p.releases:
            burn = r.leg.variables["prop_1"] / mdot
            if fidelity == "analytical":  # full thrust all the time: TOF = m_p / mdot
                assert r.leg.durations["transfer_1"] * DAY == pytest.approx(burn, rel=1e-9)
                assert "n_rev_1" not in r.leg.variables
            else:  # shape-based arcs saturate the thrust only at their peak (docs L10)
                assert r.leg.durations["transfer_1"] * DAY > 1.05 * burn
                assert r.leg.variables["n_rev_1"] >= 1 and r.leg.variables["n_rev_2"] >= 1


def test_low_thrust_fidelities_differ_but_agree_in_magnitude():
    """Same routes at both fidelities: different models (not a silent fallback), propellant
    within a factor 1.5 (docs/low_thrust_strategies.md measures -7 %..+4 % per leg)."""
    man = leo_manifest(3, propulsion="low_thrust")
    legs = {"a_d": [1.08, 1.2], "i_d": [66.0, 66.0]}
    rng = np.random.default_rng(4)
    orders = np.array([rng.permutation(3) for _ in range(6)])
    X = (1.08 + 0.12 * rng.random((6, 3, 1))).reshape(6, -1)
    T = {}
    for fid in ("analytical", "shape_based"):
        m = RouteModel(man, constraints(legs, opt={"low_thrust": {"fidelity": fid}}))
        T[fid] = m.totals(m.advance(m.initial_state(), orders, X)[0])
    assert np.all(T["analytical"][:, 0] != T["shape_based"][:, 0])
    ratio = T["shape_based"][:, 0] / T["analytical"][:, 0]
    assert np.all((ratio > 1 / 1.5) & (ratio < 1.5))


def test_low_thrust_settings_validated():
    man = leo_manifest(2, propulsion="low_thrust")
    with pytest.raises(ValueError):
        RouteModel(man, constraints(opt={"low_thrust": {"fidelity": "numerical"}}))
    with pytest.raises(ValueError):
        RouteModel(man, constraints(opt={"low_thrust": {"n_nodes": 3}}))
    with pytest.raises(ValueError):
        RouteModel(man, constraints(opt={"workers": 0}))
    m = RouteModel(man, constraints(opt={"low_thrust": {"fidelity": "analytical"}, "workers": 3}))
    assert m.lt_fidelity == L.LT_ANALYTICAL and m.workers == 3 and m.lt_gl == 0.0
    assert math.isnan(RouteModel(man, constraints()).lt_gl)  # shape-based: GL measured


def test_n_of_n_releases_only_the_first_n_and_skips_the_rest():
    man = leo_manifest(4, disposal=True)
    sats = [Satellite(s.id, 5.0, s.orbit) for s in man.satellites]
    man = Manifest(id="nn", vehicle=man.vehicle, start_orbit=man.start_orbit, start_epoch=EPOCH,
                   satellites=sats, disposal_orbit=man.disposal_orbit)
    full = RouteModel(man, constraints())
    part = RouteModel(man, constraints(opt={"n_release": 2}))
    assert part.m0 == pytest.approx(full.m0 - 10.0)
    order = np.array([[2, 0, 1, 3], [2, 0, 3, 1]])
    S, rec = part.advance(part.initial_state(), order, np.zeros((2, 0)), record=True)
    np.testing.assert_array_equal(S[0], S[1])  # what follows the 2nd release does not matter
    assert [int(k) for k in rec[0, :, REC["kind"]]][2:4] == [L.SKIPPED, L.SKIPPED]
    # a 2-satellite manifest of the chosen pair gives the same totals
    two = Manifest(id="two", vehicle=man.vehicle, start_orbit=man.start_orbit, start_epoch=EPOCH,
                   satellites=[sats[2], sats[0]], disposal_orbit=man.disposal_orbit)
    ref = RouteModel(two, constraints())
    S2, _ = ref.advance(ref.initial_state(), [[0, 1]], np.zeros((1, 0)))
    np.testing.assert_allclose(part.totals(S[:1]), ref.totals(S2), rtol=1e-12)
    # blockwise: the disposal is added once, in the block that completes the n releases
    S_a, _ = part.advance(part.initial_state(), order[:1, :2], np.zeros((1, 0)))
    S_b, _ = part.advance(S_a[0], order[:1, 2:], np.zeros((1, 0)))
    np.testing.assert_allclose(S_b, S[:1], rtol=1e-12)
    plans = build_plans(part, order[:1], np.zeros((1, 0)))
    assert plans[0].order == ["s2", "s0"] and len(plans[0].releases) == 2
    assert plans[0].disposal is not None
    assert_consistent(plans, man)
    unequal = leo_manifest(4)
    with pytest.raises(ValueError):
        RouteModel(unequal, constraints(opt={"n_release": 2}))


def test_consistency_checker_detects_errors():
    man = leo_manifest(3)
    model = RouteModel(man, constraints())
    plan = build_plans(model, [[2, 0, 1]], np.zeros((1, 0)))[0]
    assert check_plan(plan, man) == []
    plan.releases[1].mass_after += 0.01
    assert any("mass after" in m for m in check_plan(plan, man))
    plan.releases[1].mass_after -= 0.01
    plan.releases[2].arrival = Orbit(a=plan.releases[2].arrival.a, e=0.0, i=plan.releases[2].arrival.i,
                                     raan=plan.releases[2].arrival.raan + 0.01)
    assert any("RAAN" in m for m in check_plan(plan, man))
    plan2 = build_plans(model, [[2, 0, 1]], np.zeros((1, 0)))[0]
    plan2.propellant += 1.0
    plan2.duration += 0.01
    msgs = check_plan(plan2, man)
    assert any("propellant" in m for m in msgs) and any("duration" in m for m in msgs)


def test_seed000_table_4_14_route_totals_shape_based():
    """Regression guard (the full comparison is in test/validation): seed 000's §4.4.1 fastest
    route (order [1..6], Table 4.14 a_d, i_d) costs 10.70 kg / 391.648 d in the seed; the
    shape-based route model gives 10.709 kg / 384.82 d (docs/routing_validation.md)."""
    from pathlib import Path

    from deploy_planner.planning import load_scenario
    man, cons = load_scenario(Path(__file__).resolve().parents[2] / "scenarios" / "seed000_4_4_1_leo6.yaml")
    model = RouteModel(man, cons)
    X = np.column_stack([[1.0948, 1.0326, 1.0375, 1.3000, 1.0314, 1.2698],
                         [66.44, 66.60, 66.54, 66.71, 66.37, 67.63]]).reshape(1, -1)
    T = model.totals(model.advance(model.initial_state(), [[0, 1, 2, 3, 4, 5]], X)[0])[0]
    assert T[0] == pytest.approx(10.709, abs=0.01) and T[1] == pytest.approx(384.82, abs=0.1)
