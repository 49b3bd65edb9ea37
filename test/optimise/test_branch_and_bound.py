"""Branch-and-bound hybrid (seed 000 Algorithm 1) against brute force, bounding eq. 2.8."""
import numpy as np
import pytest

from deploy_planner.optimise import (BlockEncoding, BranchAndBoundSettings, MopsoSettings,
                                     bounding, branch_and_bound)
from deploy_planner.optimise.branch_and_bound import n_iterations
from deploy_planner.routing.pareto import non_dominated

from .conftest import Truth
from .synthetic import SyntheticRoute


def front_set(F):
    return {tuple(np.round(row, 12)) for row in F[non_dominated(F)]}


def test_eq_2_4_iteration_count():
    assert n_iterations(14, 4) == 4 and n_iterations(6, 3) == 2 and n_iterations(5, 5) == 1


def test_bounding_eq_2_8_rectangles():
    F = np.array([[10.0, 10.0],     # front
                  [20.0, 5.0],      # front
                  [10.4, 10.4],     # inside P1's 5 % rectangle
                  [10.6, 10.1],     # outside in f1 for P1 (6 %), and vs P2 f2 ratio > 1
                  [20.5, 5.2],      # inside P2's rectangle
                  [np.nan, 1.0]])
    keep, front, slack = bounding(F, 0.05)
    assert front.tolist() == [True, True, False, False, False, False]
    assert keep.tolist() == [True, True, True, False, True, False]
    np.testing.assert_allclose(slack[[2, 4]], [0.04, 0.04])
    keep0, _, _ = bounding(F, 0.0)
    assert keep0.tolist() == front.tolist()


def test_block_encoding_round_trip_rank_and_digits():
    rng = np.random.default_rng(0)
    for remaining, r, mode in (([0, 3, 5, 7], 2, "rank"), (list(range(30)), 30, "digits")):
        enc = BlockEncoding(remaining, r, [0.0, 1.0], [1.0, 2.0], [False, True])
        assert enc.mode == mode
        X = enc.variables.sample(rng, 50)
        orders, legs = enc.decode(X)
        assert orders.shape == (50, r) and legs.shape == (50, 2 * r)
        assert all(len(set(o)) == r and set(o) <= set(remaining) for o in orders.tolist())
        np.testing.assert_array_equal(enc.encode(orders, legs), X)


def test_r_equals_n_with_ample_budget_equals_brute_force():
    problem = SyntheticRoute(4, seed=3, levels=2)
    truth = Truth(problem)
    s = BranchAndBoundSettings(r=4, n_particles=(60,), n_generations=(120,))
    res = branch_and_bound(problem, s, seed=0, ref_point=truth.ref)
    assert front_set(res.F) == front_set(truth.F)
    assert res.extra["levels"][0]["branches"] == 1


def test_keep_everything_bounding_with_r_2_equals_brute_force():
    problem = SyntheticRoute(4, seed=4, levels=2)
    truth = Truth(problem)
    s = BranchAndBoundSettings(r=2, n_particles=(60, 15), n_generations=(100, 15),
                               r_perc=np.inf, max_branches=None)
    res = branch_and_bound(problem, s, seed=0, ref_point=truth.ref)
    assert res.extra["levels"][0]["survivors"] == 12 * 4      # all 4!/2! x 2**2 prefixes kept
    assert front_set(res.F) == front_set(truth.F)
    np.testing.assert_allclose(problem.raw(res.orders, res.leg_vars), res.F)


def test_table_4_17_budget_and_a_larger_one(truth6):
    table = branch_and_bound(truth6.problem, BranchAndBoundSettings(), seed=0, ref_point=truth6.ref)
    big = branch_and_bound(truth6.problem, BranchAndBoundSettings(n_particles=(20, 10),
                                                                  n_generations=(40, 15)),
                           seed=0, ref_point=truth6.ref)
    assert truth6.ratio(table.F) >= 0.9      # measured 0.929 (seeds 0-3: 0.83-0.98)
    assert truth6.ratio(big.F) >= 0.98       # measured 0.993 (seeds 0-3: 0.972-0.993)
    assert [lv["level"] for lv in big.extra["levels"]] == [1, 2]
    for res in (table, big):
        assert (np.sort(res.orders, axis=1) == np.arange(6)).all()
        np.testing.assert_allclose(truth6.problem.raw(res.orders, res.leg_vars), res.F)
        np.testing.assert_allclose([s[4] for s in res.states], res.F[:, 0])
        assert np.isnan(res.history[0].hypervolume) and res.history[-1].hypervolume > 0


def test_remainder_block_and_branch_cap():
    problem = SyntheticRoute(5, seed=1, levels=3)
    s = BranchAndBoundSettings(r=2, n_particles=(8,), n_generations=(5,), max_branches=6)
    res = branch_and_bound(problem, s, seed=1)
    levels = res.extra["levels"]
    assert [lv["level"] for lv in levels] == [1, 2, 3]
    assert all(lv["survivors"] <= 6 for lv in levels[:-1])
    assert levels[1]["branches"] <= 6
    assert (np.sort(res.orders, axis=1) == np.arange(5)).all()


def test_reproducible():
    problem = SyntheticRoute(5, seed=1, levels=3)
    s = BranchAndBoundSettings(r=3, n_particles=(8, 4), n_generations=(6, 4))
    a = branch_and_bound(problem, s, seed=5)
    b = branch_and_bound(problem, s, seed=5)
    np.testing.assert_array_equal(a.X, b.X)
    np.testing.assert_array_equal(a.F, b.F)
    assert repr(a.history) == repr(b.history) and a.n_evaluations == b.n_evaluations


def test_cancellation_in_first_and_last_level():
    problem = SyntheticRoute(5, seed=1, levels=3)
    s = BranchAndBoundSettings(r=3, n_particles=(8, 4), n_generations=(6, 4))
    early = branch_and_bound(problem, s, seed=0, callback=lambda p: p.generation < 2)
    assert early.cancelled and len(early.history) == 3 and len(early.extra["partial"]) > 0
    # stopped before the last level (a spent budget): the partial routes completed, not nothing
    assert early.F.shape[0] > 0 and (np.sort(early.orders, axis=1) == np.arange(5)).all()
    np.testing.assert_allclose(problem.evaluate_partial(problem.initial_state(), early.orders,
                                                        early.leg_vars)[0], early.F)
    assert early.n_evaluations == early.history[-1].n_evaluations + 8 * len(early.extra["partial"])
    late = branch_and_bound(problem, s, seed=0, callback=lambda p: p.info["level"] < 2)
    assert late.cancelled and late.F.shape[0] > 0
    assert late.history[-1].stage == "level 2/2"


class FailingFirst(SyntheticRoute):
    """Routes that release satellite 0 first fail (nan), a few others return inf."""

    def evaluate_partial(self, prefix_state, order_block, leg_vars):
        F, s = super().evaluate_partial(prefix_state, order_block, leg_vars)
        if prefix_state[0] == 0.0:
            F[order_block[:, 0] == 0] = np.nan
        F[(leg_vars[:, 0] == 2) & (order_block[:, 0] == 3)] = np.inf
        return F, s


def test_failed_evaluations_are_pruned():
    problem = FailingFirst(5, seed=1, levels=3)
    res = branch_and_bound(problem, BranchAndBoundSettings(n_particles=(15, 8),
                                                           n_generations=(20, 8)), seed=0)
    assert res.F.shape[0] > 0 and np.isfinite(res.F).all()
    assert (res.orders[:, 0] != 0).all()
    assert res.extra["n_failed"] > 0


def test_thirty_satellites_run():
    problem = SyntheticRoute(30, seed=0)
    s = BranchAndBoundSettings(r=2, n_particles=(4,), n_generations=(2,), max_branches=3,
                               mopso=MopsoSettings(repository_size=10))
    res = branch_and_bound(problem, s, seed=0)
    assert len(res.extra["levels"]) == 15
    assert res.F.shape[0] >= 1 and (np.sort(res.orders, axis=1) == np.arange(30)).all()
    assert res.leg_vars.shape == (res.F.shape[0], 30)
