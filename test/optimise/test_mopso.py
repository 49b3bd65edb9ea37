"""MOPSO: ZDT1, brute-force routing fronts, reproducibility, cancellation, failures, penalties."""
import numpy as np
import pytest

from deploy_planner.optimise import MopsoSettings, Swarm, Variables, mopso
from deploy_planner.optimise._archive import Repository, grid_cells
from deploy_planner.routing.pareto import non_dominated_mask

from .conftest import ZDT1_HV, zdt1
from .synthetic import SyntheticRoute

ZDT_VARS = Variables(np.zeros(10), np.ones(10))


def test_zdt1_reaches_a_good_hypervolume():
    res = mopso(zdt1, ZDT_VARS, MopsoSettings(n_particles=50, n_generations=100), seed=0,
                ref_point=(1.1, 1.1))
    assert res.n_evaluations == 50 * 101
    assert res.hypervolume / ZDT1_HV >= 0.90          # measured 0.930-0.944 over seeds 0-2
    assert non_dominated_mask(res.F).all()
    assert res.F.shape[0] <= 100
    hv = [h.hypervolume for h in res.history]
    assert hv[-1] > hv[0]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_routing_front_recovered_against_brute_force(truth5, seed):
    enc, evaluate = truth5.problem.evaluator()
    res = mopso(evaluate, enc.variables, MopsoSettings(n_particles=50, n_generations=100),
                seed=seed, ref_point=truth5.ref)
    assert truth5.ratio(res.F) >= 0.95                 # measured 0.991-0.996
    orders, legs = enc.decode(res.X)
    np.testing.assert_allclose(truth5.problem.raw(orders, legs), res.F)


def test_same_seed_identical_result_and_different_seed_differs(truth5):
    enc, evaluate = truth5.problem.evaluator()
    s = MopsoSettings(n_particles=20, n_generations=15)
    a = mopso(evaluate, enc.variables, s, seed=7)
    b = mopso(evaluate, enc.variables, s, seed=7)
    c = mopso(evaluate, enc.variables, s, seed=8)
    np.testing.assert_array_equal(a.X, b.X)
    np.testing.assert_array_equal(a.F, b.F)
    assert a.history == b.history
    assert not (a.F.shape == c.F.shape and np.array_equal(a.F, c.F))


def test_integer_variables_stay_integer_and_in_bounds():
    var = Variables([0, -3, 0.0], [5, 3, 1.0], [True, True, False])
    seen = []

    def evaluate(X):
        seen.append(X.copy())
        return np.c_[X[:, 0] + X[:, 2], (X[:, 1] - 2) ** 2 + 1 - X[:, 2]]
    mopso(evaluate, var, MopsoSettings(n_particles=15, n_generations=20), seed=1)
    X = np.vstack(seen)
    assert np.array_equal(X[:, :2], np.rint(X[:, :2]))
    assert (X >= var.lower).all() and (X <= var.upper).all()
    assert set(np.unique(X[:, 0])) == set(range(6))     # every integer value is reachable


def test_cancellation_and_progress_callback():
    seen = []

    def cb(p):
        seen.append(p)
        return p.generation < 3
    res = mopso(zdt1, ZDT_VARS, MopsoSettings(n_particles=10, n_generations=50), seed=0, callback=cb)
    assert res.cancelled
    assert len(res.history) == 4 and [p.generation for p in seen] == [0, 1, 2, 3]
    assert res.n_evaluations == 40 == seen[-1].n_evaluations
    assert seen[-1].front_size == res.F.shape[0] > 0


def test_nan_and_inf_evaluations_are_failed_candidates():
    rng = np.random.default_rng(0)

    def evaluate(X):
        F = zdt1(X)
        F[X[:, 0] > 0.5] = np.nan                    # a failing region
        F[rng.random(X.shape[0]) < 0.1, 1] = np.inf  # random failures
        return F
    res = mopso(evaluate, Variables(np.zeros(3), np.ones(3)),
                MopsoSettings(n_particles=30, n_generations=40), seed=0, ref_point=(1.1, 1.1))
    assert np.isfinite(res.F).all() and res.F.shape[0] > 5
    assert (res.X[:, 0] <= 0.5).all()
    assert res.extra["n_failed"] == res.history[-1].n_failed > 0
    # optimum for x0 <= 0.5: 0.05 + (2/3) 0.5**1.5 + 0.6 (0.1 + 0.5**0.5) = 0.7697
    assert res.hypervolume > 0.7


def test_all_failed_run_returns_an_empty_front():
    res = mopso(lambda X: np.full((X.shape[0], 2), np.nan), ZDT_VARS,
                MopsoSettings(n_particles=5, n_generations=3), seed=0)
    assert res.F.shape == (0, 2) and res.X.shape == (0, 10)
    assert res.extra["n_failed"] == 20
    assert all(np.isnan(h.hypervolume) for h in res.history)


def test_wrong_shape_from_evaluate_is_an_error():
    with pytest.raises(ValueError):
        mopso(lambda X: np.zeros((X.shape[0], 3)), ZDT_VARS, MopsoSettings(n_particles=4), seed=0)


def test_penalty_drives_the_front_into_the_feasible_region():
    limit = 4.2167                      # about the median duration of the unconstrained front
    free = SyntheticRoute(5, seed=1)
    enc, evaluate = free.evaluator()
    res = mopso(evaluate, enc.variables, MopsoSettings(n_particles=40, n_generations=60), seed=0)
    assert (res.F[:, 1] > 1.2 * limit).any()          # the constraint is active
    cons = SyntheticRoute(5, seed=1, max_duration=limit, penalty_factor=100.0)
    enc, evaluate = cons.evaluator()
    res = mopso(evaluate, enc.variables, MopsoSettings(n_particles=40, n_generations=60), seed=0)
    raw = cons.raw(*enc.decode(res.X))
    assert raw[:, 1].max() <= 1.06 * limit            # measured 1.037-1.051 (exterior penalty)
    assert np.mean(raw[:, 1] <= 1.001 * limit) >= 0.8


def test_repository_truncation_keeps_capacity_and_spread():
    rng = np.random.default_rng(0)
    rep = Repository(1, capacity=20, n_div=10)
    t = np.linspace(0, 1, 200)
    F = np.c_[t, 1 - np.sqrt(t)]
    rep.update(t[:, None], F, rng)
    assert len(rep) == 20
    assert rep.F[:, 0].min() < 0.1 and rep.F[:, 0].max() > 0.9
    cells = grid_cells(rep.F, 10)
    assert np.unique(cells).size >= 8


def test_leader_selection_favours_sparse_cubes():
    rng = np.random.default_rng(0)
    rep = Repository(1, capacity=100, n_div=2)
    F = np.array([[0.0, 1.0]] + [[0.9 + 0.001 * i, 0.1 - 0.001 * i] for i in range(9)])
    rep.update(np.zeros((10, 1)), F, rng)
    picks = rep.select_leaders(rng, 5000)
    lonely = np.flatnonzero(rep.F[:, 0] == 0.0)[0]
    assert np.mean(picks == lonely) > 0.8      # 1/1 vs 9 * 1/81: expected 0.9


def test_swarm_protocol_errors():
    sw = Swarm(ZDT_VARS, MopsoSettings(n_particles=3, n_generations=0), np.random.default_rng(0))
    with pytest.raises(RuntimeError):
        sw.tell(np.zeros((3, 2)))
    X = sw.ask()
    np.testing.assert_array_equal(sw.ask(), X)          # idempotent until told
    sw.tell(zdt1(X))
    assert sw.done
    with pytest.raises(RuntimeError):
        sw.ask()


def test_variables_validation():
    with pytest.raises(ValueError):
        Variables([0.0], [np.inf])
    with pytest.raises(ValueError):
        Variables([0.2], [0.8], [True])
    with pytest.raises(ValueError):
        MopsoSettings(mutation_rate=1.5)
