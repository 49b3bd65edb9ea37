"""Pareto local search around a front of complete routes (the portfolio's last phase)."""
import numpy as np
import pytest

from deploy_planner.optimise.local_search import LocalSearchSettings, local_search
from deploy_planner.routing.pareto import hypervolume_2d, non_dominated

from .conftest import Truth
from .synthetic import SyntheticRoute


def _start(problem, orders, value):
    """The routes ``orders`` with every leg variable at ``value``, and their objectives."""
    legs = np.full((len(orders), problem.n_satellites), float(value))
    return legs, problem.evaluate_partial(problem.initial_state(), orders, legs)[0]


def _weakly_dominated_by(F_in, F_out):
    return all(((F_out <= f + 1e-12).all(axis=1)).any() for f in F_in)


@pytest.fixture(scope="module")
def continuous5():
    return SyntheticRoute(5, seed=1)


def test_refines_the_legs_beyond_the_brute_force_grid(continuous5):
    """From the brute-force front's orders with every leg at mid-range (HV 0.60 of the 3-point
    grid front), the search passes the grid front (continuous legs can beat a grid)."""
    p = continuous5
    truth = Truth(p)
    legs, F = _start(p, truth.orders, 0.5)
    assert truth.ratio(F[non_dominated(F)]) < 0.7
    res = local_search(p, truth.orders, legs, F, LocalSearchSettings(max_rounds=150), seed=0)
    assert truth.ratio(res.F) > 1.02  # (a capped archive may drop a crowded input point)
    np.testing.assert_allclose(p.evaluate_partial(p.initial_state(), res.orders, res.leg_vars)[0], res.F)
    assert len(non_dominated(res.F)) == len(res.F) and (np.diff(res.F[:, 0]) >= 0).all()
    assert len(res.F) <= LocalSearchSettings().capacity
    assert res.extra["ended_by"] == "max_rounds" and res.extra["rounds"] == 150
    assert set(res.extra["source"]) <= {"input", "local"} and "local" in res.extra["source"]
    s = LocalSearchSettings()
    assert res.n_evaluations % s.neighbours == 0
    assert 150 * s.neighbours <= res.n_evaluations <= 150 * s.neighbours * s.max_routes


def test_integer_legs_move_and_the_search_converges_on_the_exact_front():
    """Integer legs (3 levels) move by whole units: from every leg at level 1 the search
    reaches the brute-force front of the same orders exactly, then converges."""
    p = SyntheticRoute(5, seed=1, levels=3)
    truth = Truth(p)
    legs, F = _start(p, truth.orders, 1.0)
    assert truth.ratio(F[non_dominated(F)]) < 0.7
    res = local_search(p, truth.orders, legs, F, LocalSearchSettings(), seed=0)
    assert res.extra["ended_by"] == "converged"
    assert set(np.unique(res.leg_vars)) <= {0.0, 1.0, 2.0}
    assert truth.ratio(res.F) == pytest.approx(1.0, abs=1e-12)


def test_order_moves_fix_a_wrong_order(continuous5):
    """From the front's orders each with its third and fourth satellites swapped, the neighbouring
    swaps find orders of the front again, and a better front than leg moves alone."""
    p = continuous5
    truth = Truth(p)
    best = {tuple(o) for o in truth.orders}
    orders = np.unique(truth.orders[:, [0, 1, 3, 2, 4]], axis=0)
    orders = orders[[tuple(o) not in best for o in orders]]
    assert len(orders)
    legs, F = _start(p, orders, 0.5)
    no_moves = local_search(p, orders, legs, F, LocalSearchSettings(max_rounds=60, order_moves=0.0), seed=1)
    moves = local_search(p, orders, legs, F, LocalSearchSettings(max_rounds=60, order_moves=0.5), seed=1)
    assert {tuple(o) for o in no_moves.orders} <= {tuple(o) for o in orders}
    assert {tuple(o) for o in moves.orders} & best
    assert truth.ratio(moves.F) > truth.ratio(no_moves.F)


def test_a_false_callback_ends_the_search_with_its_archive(continuous5):
    p = continuous5
    truth = Truth(p)
    legs, F = _start(p, truth.orders[:4], 0.5)
    seen = []

    def cb(prog):
        seen.append(prog)
        return prog.generation < 3
    res = local_search(p, truth.orders[:4], legs, F, seed=0, callback=cb)
    assert res.cancelled and res.extra["ended_by"] == "callback" and res.extra["rounds"] == 3
    assert [q.generation for q in seen] == [1, 2, 3] and all(q.stage == "local" for q in seen)
    o, lv, G = seen[-1].front()
    np.testing.assert_array_equal(G, res.F)
    assert _weakly_dominated_by(F[non_dominated(F)], res.F)


def test_n_release_routes_are_keyed_by_their_released_satellites():
    """With 3 of 5 released, routes that differ only after the third satellite are one route,
    and swaps may bring an unreleased satellite in."""
    p = SyntheticRoute(5, seed=4)

    class ThreeOfFive:
        n_satellites, leg_lower, leg_upper, leg_integer = 5, p.leg_lower, p.leg_upper, p.leg_integer
        initial_state = p.initial_state

        def evaluate_partial(self, state, orders, legs):
            return p.evaluate_partial(state, np.asarray(orders)[:, :3], np.asarray(legs)[:, :3])

    prob = ThreeOfFive()
    orders = np.array([[0, 1, 2, 3, 4], [0, 1, 2, 4, 3]])
    legs = np.full((2, 5), 0.5)
    F = prob.evaluate_partial(prob.initial_state(), orders, legs)[0]
    res = local_search(prob, orders, legs, F, LocalSearchSettings(max_rounds=40, order_moves=0.5),
                       seed=2, n_release=3)
    keys = [(tuple(o[:3]), tuple(lv)) for o, lv in zip(res.orders, res.leg_vars)]
    assert len(keys) == len(set(keys))
    assert any(3 in o[:3] or 4 in o[:3] for o in res.orders)


def test_settings_are_checked():
    for bad in ({"neighbours": 0}, {"max_routes": 1}, {"capacity": 1}, {"step": 0.0}, {"step": 1.5},
                {"min_step": 0.0}, {"shrink": 1.0}, {"order_moves": -0.1}, {"max_rounds": 0}):
        with pytest.raises(ValueError):
            LocalSearchSettings(**bad)
