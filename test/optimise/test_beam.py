"""Beam search over release orders (optimise/beam.py) against brute force, on synthetic and
real (DeploymentProblem) routes: optimum orders, consistency, cancel, seeds, budget."""
import itertools
from dataclasses import replace

import numpy as np
import pytest

from deploy_planner.model import Constraints, Manifest, Orbit, Satellite, Vehicle
from deploy_planner.optimise import BeamSettings, MopsoSettings, beam_evaluation_bound, beam_search
from deploy_planner.optimise.beam import grouped_non_dominated
from deploy_planner.routing.pareto import non_dominated, non_dominated_mask
from deploy_planner.routing.problem import DeploymentProblem

from .conftest import Truth
from .synthetic import SyntheticRoute

SMALL = BeamSettings(width=8, leg_samples=8, refine_rounds=1, refine_samples=4, polish_orders=2,
                     polish=MopsoSettings(n_particles=6, n_generations=3, repository_size=20))


def is_permutation(orders, n):
    return orders.shape[1] == n and (np.sort(orders, axis=1) == np.arange(n)).all()


def fresh_F(problem, res):
    return problem.evaluate_partial(problem.initial_state(), res.orders, res.leg_vars)[0]


def leo_problem(legs, n_release=None, n=4):
    """Four LEO satellites of equal mass, impulsive vehicle (as in test/routing/test_route.py)."""
    raans = (10.0, 40.0, 300.0, 200.0)
    sats = [Satellite(id=f"s{q}", mass=5.0, orbit=Orbit(a=1.06 + 0.01 * q, e=0.0, i=66.0, raan=raans[q]))
            for q in range(n)]
    man = Manifest(id="beam", vehicle=Vehicle(dry_mass=50.0, propellant=1500.0, isp=320.0),
                   start_orbit=Orbit(a=1.05, e=0.0, i=66.0, raan=0.0),
                   start_epoch="2025-01-01T00:00:00Z", satellites=sats)
    opt = {"leg_variables": legs}
    if n_release is not None:
        opt["n_release"] = n_release
    return DeploymentProblem.from_manifest(man, Constraints(optimiser=opt))


FIXED = {"a_d": [1.2, 1.2], "i_d": [66.0, 66.0], "tof1": [0.45, 0.45], "tof2": [0.55, 0.55]}
FREE = {"a_d": [1.08, 1.3], "i_d": [66.0, 66.0], "tof1": [0.45, 0.7], "tof2": [0.45, 0.7]}


def test_settings_are_checked():
    for bad in ({"width": 0}, {"leg_samples": 0}, {"refine_rounds": -1}, {"refine_sigma": 0.0},
                {"refine_shrink": 1.5}, {"polish_orders": -1}, {"selection_pressure": -1.0},
                {"width": 2.5}, {"children_per_leg": True}, {"polish": {"n_particles": 3}}):
        with pytest.raises(ValueError):
            BeamSettings(**bad)


def test_grouped_non_dominated_equals_per_group_filtering():
    rng = np.random.default_rng(0)
    for _ in range(200):
        n = int(rng.integers(1, 60))
        group = rng.integers(0, int(rng.integers(1, 8)), n) * 3 - 2
        F = np.round(rng.random((n, 2)) * 4) / 4          # ties and duplicates
        F[rng.random(n) < 0.1] = np.inf
        F[rng.random(n) < 0.05, 0] = np.nan
        rows, starts = grouped_non_dominated(group, F)
        for q, label in enumerate(np.unique(group)):
            idx = np.flatnonzero(group == label)
            mine = rows[starts[q]:starts[q + 1]]
            assert set(mine.tolist()) == set(idx[non_dominated_mask(F[idx])].tolist())
            assert (np.diff(F[mine, 0]) >= 0).all()


def test_finds_the_brute_force_extremes_of_a_synthetic_problem(truth5):
    res = beam_search(truth5.problem, BeamSettings(), seed=0, ref_point=truth5.ref)
    for c in (0, 1):   # least propellant and shortest duration of all 6 x 3**5 routes
        t = np.argmin(truth5.F[:, c])
        r = np.argmin(res.F[:, c])
        assert res.F[r, c] == pytest.approx(truth5.F[t, c], rel=1e-12)
        assert res.orders[r].tolist() == truth5.orders[t].tolist()
    assert truth5.ratio(res.F) > 0.98        # measured 0.998
    assert is_permutation(res.orders, 5)
    np.testing.assert_allclose(fresh_F(truth5.problem, res), res.F, rtol=1e-12)
    assert [h.stage for h in res.history[:2]] == ["beam level 1/5"] * 2
    assert res.history[-1].stage == "polish" and "polish" in res.extra["source"]
    assert [lv["level"] for lv in res.extra["levels"]] == [1, 2, 3, 4, 5]


def test_real_problem_with_fixed_legs_gives_the_brute_force_front():
    problem = leo_problem(FIXED)
    assert problem.model.k == 0
    orders = np.array(list(itertools.permutations(range(4))))
    F = problem.evaluate(orders, np.zeros((24, 0)))
    front = orders[non_dominated(F)]
    res = beam_search(problem, BeamSettings(width=32), seed=0)
    assert {tuple(o) for o in res.orders} == {tuple(o) for o in front}
    np.testing.assert_allclose(res.F, F[non_dominated(F)], rtol=1e-12)


def test_real_problem_consistent_and_stacked_equals_per_parent_calls():
    problem = leo_problem(FREE)
    a = beam_search(problem, SMALL, seed=3)
    calls = problem.n_calls
    b = beam_search(problem, replace(SMALL, stack_states=False), seed=3)
    assert problem.n_calls - calls > 2 * calls   # one call per parent instead of one per batch
    np.testing.assert_array_equal(a.orders, b.orders)
    np.testing.assert_allclose(a.F, b.F, rtol=1e-12)
    assert a.n_evaluations == b.n_evaluations <= beam_evaluation_bound(SMALL, 4)
    assert is_permutation(a.orders, 4) and a.leg_vars.shape == (a.F.shape[0], 4 * problem.model.k)
    np.testing.assert_allclose(fresh_F(problem, a), a.F, rtol=1e-12)
    np.testing.assert_allclose(np.array(a.states), problem.model.advance(
        problem.initial_state(), a.orders, a.leg_vars)[0], rtol=1e-12)


def test_n_of_n_runs_n_levels_and_completes_the_orders():
    problem = leo_problem(FREE, n_release=2)
    res = beam_search(problem, SMALL, seed=1)
    assert [lv["level"] for lv in res.extra["levels"]] == [1, 2]
    assert is_permutation(res.orders, 4) and res.F.shape[0] > 0
    np.testing.assert_allclose(fresh_F(problem, res), res.F, rtol=1e-12)
    assert res.n_evaluations <= beam_evaluation_bound(SMALL, 4, n_release=2)


def test_cancel_after_the_first_level_returns_completed_routes():
    problem = SyntheticRoute(6, seed=2, levels=2)
    s = BeamSettings(width=6, leg_samples=4, refine_rounds=1, refine_samples=2)
    res = beam_search(problem, s, seed=0,
                      callback=lambda p: not (p.info.get("level") == 1 and p.info.get("round") == 1))
    assert res.cancelled and res.F.shape[0] > 0
    assert [lv["level"] for lv in res.extra["levels"]] == [1]
    assert res.history[-1].stage == "completion"
    assert is_permutation(res.orders, 6)
    np.testing.assert_allclose(fresh_F(problem, res), res.F, rtol=1e-12)
    assert res.n_evaluations <= beam_evaluation_bound(s, 6)
    late = beam_search(problem, s, seed=0, callback=lambda p: p.stage != "polish")
    assert late.cancelled and late.F.shape[0] > 0 and late.history[-1].stage == "polish"
    assert sum(h.stage == "polish" for h in late.history) == 1


def test_seeds_and_the_stochastic_beam():
    problem = SyntheticRoute(6, seed=2, levels=2)
    det = [beam_search(problem, SMALL, seed=4) for _ in range(2)]
    sto_settings = replace(SMALL, stochastic=True)
    sto = [beam_search(problem, sto_settings, seed=4) for _ in range(2)]
    for x, y in (det, sto):
        np.testing.assert_array_equal(x.X, y.X)
        np.testing.assert_array_equal(x.F, y.F)
        assert repr(x.history) == repr(y.history)
    assert not (det[0].F.shape == sto[0].F.shape and np.array_equal(det[0].F, sto[0].F))
    other = beam_search(problem, SMALL, seed=5)
    assert not (other.F.shape == det[0].F.shape and np.array_equal(other.F, det[0].F))


@pytest.mark.parametrize("n", [3, 6, 8])
def test_evaluation_bound_is_respected(n):
    for s in (SMALL, replace(SMALL, stochastic=True, width=3, refine_rounds=0),
              replace(SMALL, children_per_leg=1, polish_orders=0)):
        res = beam_search(SyntheticRoute(n, seed=n), s, seed=0)
        assert res.n_evaluations <= beam_evaluation_bound(s, n)
        assert res.history[-1].n_evaluations == res.n_evaluations
    with pytest.raises(ValueError):
        beam_evaluation_bound(SMALL, 4, n_release=5)
