"""P-ACO outer loop (seed 001 Algorithm 1, eq. 10) with MOPSO inner loop and eqs. 12-15."""
import numpy as np
import pytest

from deploy_planner.optimise import MopsoSettings, PacoSettings, paco, select_tour_point
from deploy_planner.optimise.paco import Pheromone, construct_tour
from deploy_planner.routing.pareto import hypervolume_2d, non_dominated_mask

from .synthetic import SyntheticRoute

SMALL = PacoSettings(n_ants=6, n_generations=4, inner=MopsoSettings(n_particles=8, n_generations=6))


def literal_A(F, limits):
    m = (limits[0] - F[:, 0]) / limits[0]          # eq. 12
    t = (limits[1] - F[:, 1]) / limits[1]
    s = m + t                                       # eq. 13
    wM, wT = 1 - m / s, 1 - t / s                   # eq. 14
    return wM * m + wT * t                          # eq. 15


def test_eqs_12_to_15_pick_the_balanced_margin():
    F = np.array([[50.0, 5.0], [10.0, 9.0], [80.0, 2.0]])
    lim = (100.0, 10.0)
    np.testing.assert_allclose(literal_A(F, lim), [0.5, 0.18, 0.32])
    assert select_tour_point(F, lim) == 0
    rng = np.random.default_rng(0)
    G = rng.uniform(0, 1, (200, 2)) * np.array(lim)
    assert select_tour_point(G, lim) == int(np.argmax(literal_A(G, lim)))
    m, t = 1 - G[:, 0] / lim[0], 1 - G[:, 1] / lim[1]
    np.testing.assert_allclose(literal_A(G, lim), 2 * m * t / (m + t))   # harmonic mean


def test_violating_points_rank_below_feasible_ones():
    lim = (100.0, 10.0)
    F = np.array([[150.0, 6.0],     # m = -0.5, t = 0.4: literal A = +4 (a flaw of the formula)
                  [95.0, 9.5]])     # feasible, small margins
    assert literal_A(F, lim)[0] == pytest.approx(4.0)
    assert select_tour_point(F, lim) == 1
    bad = np.array([[150.0, 11.0], [120.0, 10.5], [np.nan, 1.0]])
    assert select_tour_point(bad, lim) == 1          # least total violation
    assert select_tour_point(np.array([[1.0, 3.0], [2.0, 1.0], [3.0, 0.5]])) == 1  # default limits


def test_pheromone_rebuilt_from_fifo_queues():
    ph = Pheromone(3, k=2, tau_min=None, tau_max=1.0)
    assert ph.tau_min == pytest.approx(1 / 3)
    np.testing.assert_allclose(ph.matrix(), 1 / 3)
    ph.rebuild([[0, 1, 2], [2, 1, 0], [0, 2, 1]])
    d = (1 - 1 / 3) / 2
    tau = ph.matrix()
    np.testing.assert_allclose(tau[0], 1 / 3 + d * np.array([1, 0, 1]))   # start: 0, 2, 0 -> FIFO keeps 2, 0
    np.testing.assert_allclose(tau[1], 1 / 3 + d * np.array([0, 1, 1]))   # from 0: ->1, ->2
    np.testing.assert_allclose(tau[3], 1 / 3 + d * np.array([0, 2, 0]))   # from 2: ->1 twice
    ph.rebuild([])
    np.testing.assert_allclose(ph.matrix(), 1 / 3)


def test_tour_construction_follows_eq_10():
    rng = np.random.default_rng(0)
    n = 4
    tau = np.full((n + 1, n), 0.25)
    eta = np.full((n + 1, n), 1.0)
    for a, b in [(0, 2), (3, 0), (1, 3), (4, 1)]:     # chain: start -> 2 -> 0 -> 3 -> 1
        eta[a, b] = 50.0
    tours = np.array([construct_tour(rng, tau, eta, 1.0, 2.0) for _ in range(300)])
    assert (np.sort(tours, axis=1) == np.arange(n)).all()
    assert np.mean((tours == [2, 0, 3, 1]).all(axis=1)) > 0.95
    flat = np.array([construct_tour(rng, tau, np.ones_like(eta), 1.0, 1.0) for _ in range(2400)])
    counts = np.unique([tuple(t) for t in flat], axis=0, return_counts=True)[1]
    assert counts.size == 24 and counts.min() > 60            # uniform: 100 each
    assert (np.array([construct_tour(rng, tau, eta, 1, 2, start_node=1) for _ in range(20)])[:, 0]
            == 1).all()


class Counting(SyntheticRoute):
    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.rows = []

    def evaluate_partial(self, prefix_state, order_block, leg_vars):
        self.rows.append(order_block.shape[0])
        return super().evaluate_partial(prefix_state, order_block, leg_vars)


def test_front_quality_against_brute_force(truth5):
    s = PacoSettings(n_ants=8, n_generations=8, inner=MopsoSettings(n_particles=10, n_generations=15))
    res = paco(truth5.problem, s, seed=0, ref_point=truth5.ref)
    arch = res.extra["archive"]
    assert truth5.ratio(arch["F"]) >= 0.93            # measured 0.976 (seeds 0-2: 0.959-0.990)
    assert truth5.ratio(res.F) >= 0.6                 # one point per tour: measured 0.68
    assert hypervolume_2d(res.F, truth5.ref) <= hypervolume_2d(arch["F"], truth5.ref) + 1e-12
    assert non_dominated_mask(res.F).all()
    np.testing.assert_allclose(truth5.problem.raw(res.orders, res.leg_vars), res.F)
    np.testing.assert_allclose(truth5.problem.raw(arch["orders"], arch["leg_vars"]), arch["F"])
    assert len(res.history) == 8 and res.history[-1].hypervolume > 0


def test_one_batched_call_per_inner_generation():
    problem = Counting(5, seed=1, levels=3)
    res = paco(problem, SMALL, seed=0)
    assert problem.rows == [6 * 8] * (4 * 7)
    assert res.n_evaluations == sum(problem.rows)


def test_reproducible_and_seed_dependent():
    problem = SyntheticRoute(5, seed=1)
    a, b, c = (paco(problem, SMALL, seed=s) for s in (3, 3, 4))
    np.testing.assert_array_equal(a.X, b.X)
    np.testing.assert_array_equal(a.F, b.F)
    np.testing.assert_array_equal(a.extra["pheromone"], b.extra["pheromone"])
    assert repr(a.history) == repr(b.history)
    assert not np.array_equal(a.extra["archive"]["F"], c.extra["archive"]["F"])


def test_cancellation_outer_and_inner():
    problem = SyntheticRoute(5, seed=1)
    outer = paco(problem, SMALL, seed=0, callback=lambda p: not (p.stage == "paco" and p.generation == 1))
    assert outer.cancelled and len(outer.history) == 2 and outer.F.shape[0] > 0
    inner = paco(problem, SMALL, seed=0,
                 callback=lambda p: p.info.get("inner_generation", 0) < 3)
    assert inner.cancelled and len(inner.history) == 1
    assert inner.n_evaluations == 3 * 6 * 8


class FailingStart(SyntheticRoute):
    def evaluate_partial(self, prefix_state, order_block, leg_vars):
        F, s = super().evaluate_partial(prefix_state, order_block, leg_vars)
        F[order_block[:, 0] == 0] = np.nan
        F[order_block[:, 1] == 4, 1] = np.inf
        return F, s


def test_failed_tours_never_enter_the_elite():
    res = paco(FailingStart(5, seed=1), SMALL, seed=0)
    assert res.F.shape[0] > 0 and np.isfinite(res.F).all()
    assert (res.orders[:, 0] != 0).all() and (res.orders[:, 1] != 4).all()
    assert res.extra["n_failed"] > 0
    tau = res.extra["pheromone"]
    assert tau[0, 0] == pytest.approx(1 / 5)               # nobody laid pheromone on start -> 0


class Guided(SyntheticRoute):
    def heuristic(self):
        eta = np.ones((self.n_satellites + 1, self.n_satellites))
        chain = [4, 3, 2, 1, 0]
        prev = 0
        for s in chain:
            eta[prev, s] = 1e3
            prev = s + 1
        return eta


def test_problem_heuristic_and_start_node_are_used():
    s = PacoSettings(n_ants=5, n_generations=2, beta=3.0,
                     inner=MopsoSettings(n_particles=4, n_generations=2))
    res = paco(Guided(5, seed=1), s, seed=0)
    assert all(h.info["distinct_tours"] == 1 for h in res.history)
    assert (res.orders == [4, 3, 2, 1, 0]).all()
    res = paco(SyntheticRoute(5, seed=1), PacoSettings(n_ants=5, n_generations=2, start_node=2,
                                                       inner=MopsoSettings(n_particles=4,
                                                                           n_generations=2)), seed=0)
    assert (res.orders[:, 0] == 2).all()


def test_bad_heuristic_shape_rejected():
    class Bad(SyntheticRoute):
        def heuristic(self):
            return np.ones((5, 5))
    with pytest.raises(ValueError):
        paco(Bad(5), SMALL, seed=0)
