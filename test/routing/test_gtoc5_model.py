"""The GTOC5 rendezvous route model (seed 000 §3.4, scenarios/seed000_3_4_gtoc5_*.yaml):
the route's delta-v against an independent two-body computation from Table 3.5's elements,
the launcher's free v-infinity, hyperbolic arcs, the single delta-v objective, multi-revolution
Lambert arcs, and the decision variables of a rendezvous route."""
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from deploy_planner.astro.constants import AU, MU_SUN
from deploy_planner.astro.lambert import solve_all
from deploy_planner.model import ModelError
from deploy_planner.planning import load_scenario
from deploy_planner.routing import legs as L
from deploy_planner.routing.route import REC, RouteModel
from deploy_planner.transfers import leg as _leg

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"

#: seed 000 Table 3.5 as printed: epoch [MJD], a [AU], e, i, raan, argp, M [deg]
#: (ID 0 Earth at MJD 54000, IDs 1-8 at JD 2456600.5 = MJD 56600)
TABLE_3_5 = np.array([
    [54000, 0.9999880, 0.0167168, 0.00089, 287.61578, 175.40648, 257.60684],
    [56600, 1.0377497, 0.0740190, 1.27980, 196.84658, 111.32136, 220.55456],
    [56600, 1.0537339, 0.0604714, 0.23523, 216.10320, 134.34440, 242.72351],
    [56600, 1.0099643, 0.0830940, 1.43929, 43.48569, 273.55713, 57.93400],
    [56600, 0.9593424, 0.1448353, 0.72205, 36.86737, 316.29050, 146.08995],
])
T0_MJD = 57023.0  # the scenarios' start epoch, Table 3.4's lower bound of t_0


def _state(k, mjd):
    """Heliocentric state [km, km/s] of Table 3.5's body k at mjd: plain numpy two-body motion."""
    ep, a, e, i, raan, argp, m0 = TABLE_3_5[k]
    a *= AU
    i, raan, argp = np.radians([i, raan, argp])
    M = math.radians(m0) + math.sqrt(MU_SUN / a ** 3) * (mjd - ep) * 86400.0
    E = M
    for _ in range(50):
        E -= (E - e * math.sin(E) - M) / (1.0 - e * math.cos(E))
    x, y = a * (math.cos(E) - e), a * math.sqrt(1 - e * e) * math.sin(E)
    edot = math.sqrt(MU_SUN / a ** 3) / (1.0 - e * math.cos(E))
    vx, vy = -a * math.sin(E) * edot, a * math.sqrt(1 - e * e) * math.cos(E) * edot
    cO, sO, cw, sw, ci, si = (math.cos(raan), math.sin(raan), math.cos(argp), math.sin(argp),
                              math.cos(i), math.sin(i))
    R = np.array([[cO * cw - sO * sw * ci, -cO * sw - sO * cw * ci],
                  [sO * cw + cO * sw * ci, -sO * sw + cO * cw * ci],
                  [sw * si, cw * si]])
    return np.concatenate([R @ [x, y], R @ [vx, vy]])


def _reference(order, launch, tofs, coasts, max_revs=0):
    """Per-leg (departure, arrival) impulses [km/s] by hand: prograde Lambert, the cheapest
    arc of at most max_revs revolutions."""
    t = T0_MJD + launch
    body, out = 0, []
    for q, tgt in enumerate(order):
        if q:
            t += coasts[q]
        s1, s2 = _state(body, t), _state(tgt, t + tofs[q])
        arcs = [(np.linalg.norm(v1 - s1[3:]), np.linalg.norm(s2[3:] - v2))
                for _, _, v1, v2 in solve_all(MU_SUN, s1[:3], s2[:3], tofs[q] * 86400.0, max_revs)]
        out.append(min(arcs, key=sum))
        t += tofs[q]
        body = tgt
    return np.array(out)


def _model(case="case1", propellant=None, **opt):
    """The scenario's route model; ``propellant`` [kg] replaces the vehicle's load (routes
    beyond its delta-v capacity stop for lack of propellant, docs/routing.md)."""
    man, cons = load_scenario(SCENARIOS / f"seed000_3_4_gtoc5_{case}.yaml")
    if propellant is not None:
        man = dataclasses.replace(man, vehicle=dataclasses.replace(man.vehicle, propellant=propellant))
    cons = dataclasses.replace(cons, optimiser={**cons.optimiser, **opt})
    return RouteModel(man, cons)


def _legvars(model, launch, tofs, coasts):
    X = np.zeros((len(tofs), model.k))
    X[:, model.free.index("tof1")] = tofs
    X[:, model.free.index("coast")] = coasts
    X[:, model.free.index("launch")] = launch
    return X.reshape(1, -1)


ROUTE = dict(order=[3, 1, 4, 2], launch=800.0, tofs=[300.0, 250.0, 400.0, 200.0],
             coasts=[0.0, 60.0, 100.0, 30.0])


def _run(model, order, launch, tofs, coasts):
    X = _legvars(model, launch, tofs, coasts)
    S, rec = model.advance(model.initial_state(), np.array([[o - 1 for o in order]]), X, record=True)
    return S[0], rec[0]


def test_rendezvous_route_has_only_the_seeds_variables():
    """Table 3.4's variables only: TOF, t_exp (coast) and t_0 (launch) per leg; the J2-drift
    orbit (a_d, i_d) has no meaning in a rendezvous route and is not searched."""
    m = _model()
    assert m.free == ["tof1", "coast", "launch"]
    assert m.bounds["tof1"] == (1.0, 730.0) and m.bounds["coast"] == (7.0, 365.0)
    assert m.bounds["launch"] == (0.0, 4018.0)


def test_route_delta_v_matches_hand_computation_from_table_3_5():
    """Earth departure counted (launch_vinf_kms 0): every leg's delta-v equals the by-hand
    two-body + Lambert value from Table 3.5's elements at their own epochs (the scenario holds
    them propagated to MJD 57023, rounded to 1e-6 deg)."""
    m = _model(launch_vinf_kms=0.0)
    S, rec = _run(m, **ROUTE)
    ref = _reference(**ROUTE)
    assert S[m.layout.STATUS] == 0
    np.testing.assert_allclose(rec[:, REC["dv_1"]], ref.sum(axis=1), atol=2e-5)
    assert S[m.layout.DV] == pytest.approx(43.4246, abs=1e-3)  # the same route through pykep 3.0.1


def test_launcher_vinf_is_free_on_the_first_departure_only():
    """launch_vinf_kms v: the first departure impulse counts as max(0, |dv| - v); the arrivals
    and later departures are unchanged."""
    ref = _reference(**ROUTE)
    for v in (0.0, 2.0, 5.0, 50.0):
        m = _model(launch_vinf_kms=v)
        S, rec = _run(m, **ROUTE)
        want = ref.sum(axis=1)
        want[0] = max(0.0, ref[0, 0] - v) + ref[0, 1]
        np.testing.assert_allclose(rec[:, REC["dv_1"]], want, atol=2e-5)
        assert S[m.layout.DV] == pytest.approx(want.sum(), abs=1e-4)
    with pytest.raises(ModelError):
        _model(launch_vinf_kms=-1.0)


def test_seed_beating_case1_route_exists():
    """A case-1 route below the seed's best (6.068 km/s): 5.94 km/s with the GTOC5 launcher,
    7.31 km/s when the Earth departure is paid (the least found for that reading is 7.10,
    above all three bests of Table 3.7: docs/routing_validation.md). Found by differential
    evolution over the continuous variables of order [2, 4, 1, 3]."""
    route = dict(order=[2, 4, 1, 3], launch=2117.2, tofs=[336.5, 287.5, 325.6, 194.6],
                 coasts=[0.0, 266.1, 57.8, 96.9])
    m = _model()
    S, _ = _run(m, **route)
    assert S[m.layout.DV] == pytest.approx(5.9406, abs=2e-3)
    S0, _ = _run(_model(launch_vinf_kms=0.0), **route)
    assert S0[m.layout.DV] == pytest.approx(7.3122, abs=2e-3)


def test_hyperbolic_arcs_are_valid_rendezvous_legs():
    """A 5-day leg needs a hyperbolic heliocentric arc: a valid, expensive leg in a rendezvous
    route (default), a failed leg when allow_hyperbolic is off."""
    route = dict(order=[1, 2, 3, 4], launch=100.0, tofs=[5.0, 300.0, 300.0, 300.0],
                 coasts=[0.0, 30.0, 30.0, 30.0])
    m = _model()
    S, rec = _run(m, **route)
    assert S[m.layout.STATUS] == 0
    # far beyond the 10 t vehicle's ~68 km/s: the route stops at once, its legs laid out as planned
    assert S[m.layout.STOP] == 1 and (rec[:, REC["not_flown"]] == 1).all() and S[m.layout.PROP] == 0.0
    assert m.shortfall(S) > 0
    assert rec[0, REC["dv_1"]] > 20.0
    ref = _reference(**route)
    np.testing.assert_allclose(rec[:, REC["dv_1"]].sum(), ref.sum() - min(5.0, ref[0, 0]), atol=1e-4)
    m = _model(allow_hyperbolic=False)
    S, _ = _run(m, **route)
    assert S[m.layout.STATUS] == _leg.HYPERBOLIC_TRANSFER


def _hyperbola_point(rp, e, f, mu=1.0):
    p = rp * (1.0 + e)
    r = p / (1.0 + e * math.cos(f))
    return np.array([r * math.cos(f), r * math.sin(f), 0.0,
                     -math.sqrt(mu / p) * math.sin(f), math.sqrt(mu / p) * (e + math.cos(f)), 0.0])


@pytest.mark.parametrize("e", [1.2, 3.0])
def test_hyperbolic_arc_periapsis_check(e):
    """The periapsis of a hyperbolic arc is checked only when the arc passes it (inbound at
    departure, outbound at arrival)."""
    rp = 0.5
    a, b, c = _hyperbola_point(rp, e, -0.8), _hyperbola_point(rp, e, 0.7), _hyperbola_point(rp, e, 0.2)
    assert L.hyperbolic_arc_status(1.0, a, a[3:].copy(), b, 0.6) == _leg.PERIGEE_TOO_LOW
    assert L.hyperbolic_arc_status(1.0, a, a[3:].copy(), b, 0.4) == _leg.OK
    # outbound all along (0.2 -> 0.7 rad): the periapsis is behind the arc
    assert L.hyperbolic_arc_status(1.0, c, c[3:].copy(), b, 0.6) == _leg.OK


def test_delta_v_objective():
    """objective delta_v: both objective columns are the route's total delta-v (seed 000 §3.4's
    single objective); the default keeps propellant and duration; not with P-ACO."""
    m = _model()
    S, _ = _run(m, **ROUTE)
    F = m.objectives(S[None, :])
    assert F[0, 0] == F[0, 1] == pytest.approx(S[m.layout.DV])
    m2 = _model(objective="propellant_duration")
    F2 = m2.objectives(S[None, :])
    np.testing.assert_allclose(F2, m2.totals(S[None, :]))
    with pytest.raises(ModelError):
        _model(objective="delta_v", algorithm="paco")
    with pytest.raises(ModelError):
        _model(objective="mass")


def test_multi_revolution_arcs_are_never_worse_and_are_counted():
    """lambert_max_revs 1: each leg flies the cheapest of the zero-revolution arc and both
    one-revolution branches (never dearer; cheaper on a 700-day leg, which flies one
    revolution); every solve is counted (3 per leg)."""
    route = dict(order=[2, 4, 1, 3], launch=1800.0, tofs=[700.0, 700.0, 650.0, 600.0],
                 coasts=[0.0, 60.0, 60.0, 60.0])
    m0, m1 = _model(propellant=1e7), _model(propellant=1e7, lambert_max_revs=1)
    S0, r0 = _run(m0, **route)
    S1, r1 = _run(m1, **route)
    assert S0[m0.layout.STATUS] == 0 and S1[m1.layout.STATUS] == 0
    assert (r1[:, REC["dv_1"]] <= r0[:, REC["dv_1"]] + 1e-12).all()
    assert (r1[:, REC["n_rev_1"]] == 1).any()
    assert S1[m1.layout.DV] < S0[m0.layout.DV] - 0.1
    assert m0.counters["lambert"] == 4 and m1.counters["lambert"] == 12
    # by hand: the cheapest of every Lambert solution with at most one revolution, per leg
    ref = _reference(**route, max_revs=1)
    want = ref.sum(axis=1)
    want[0] = max(0.0, ref[0, 0] - 5.0) + ref[0, 1]
    np.testing.assert_allclose(r1[:, REC["dv_1"]], want, atol=2e-5)
