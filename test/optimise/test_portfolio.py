"""The portfolio (algorithm auto): one archive over beam, MOPSO, stochastic beams, P-ACO and the
hybrid, within one budget; who found each point; cumulative evaluations; cancel."""
import numpy as np
import pytest

from deploy_planner.optimise import BeamSettings, MopsoSettings, PacoSettings
from deploy_planner.optimise.branch_and_bound import BranchAndBoundSettings
from deploy_planner.optimise.budget import Budget, BudgetGuard
from deploy_planner.optimise.portfolio import PortfolioSettings, portfolio
from deploy_planner.routing.pareto import hypervolume_2d, non_dominated

SMALL = PortfolioSettings(
    beam=BeamSettings(width=6, leg_samples=4, refine_rounds=1, refine_samples=3, polish_orders=1,
                      polish=MopsoSettings(n_particles=4, n_generations=2, repository_size=10)),
    wide=BeamSettings(width=8, leg_samples=6, refine_rounds=1, refine_samples=3, polish_orders=1,
                      polish=MopsoSettings(n_particles=4, n_generations=2, repository_size=10)),
    mopso=MopsoSettings(n_particles=8, n_generations=1000),
    paco=PacoSettings(n_ants=3, n_generations=1000, inner=MopsoSettings(n_particles=4, n_generations=2)),
    hybrid=BranchAndBoundSettings(r=2, n_particles=(6, 4), n_generations=(3, 2)),
    first_share=0.3, share=0.2)


def test_every_turn_runs_and_the_archive_is_the_union_front(truth5):
    p = truth5.problem
    res = portfolio(p, Budget(evaluations=6000), SMALL, seed=4)
    names = [ph["phase"] for ph in res.extra["phases"]]
    assert names[:5] == ["beam", "mopso", "beam-stochastic", "paco", "hybrid"] and names[-1] == "local"
    assert res.n_evaluations == sum(ph["evaluations"] for ph in res.extra["phases"])
    assert 6000 <= res.n_evaluations < 6000 + 2000  # stops at the first batch boundary after
    assert res.F.shape[0] == len(res.extra["found_by"]) and set(res.extra["found_by"]) <= {
        "beam", "polish", "mopso", "beam-wide", "beam-stochastic", "paco", "hybrid", "local", "probe"}
    np.testing.assert_allclose(p.evaluate_partial(p.initial_state(), res.orders, res.leg_vars)[0], res.F)
    assert len(non_dominated(res.F)) == res.F.shape[0] and (np.diff(res.F[:, 0]) >= 0).all()
    assert truth5.ratio(res.F) > 0.97
    assert res.extra["stopped_by"] == "evaluations"


def test_same_seed_same_archive_under_an_evaluation_budget(truth5):
    a = portfolio(truth5.problem, Budget(evaluations=3000), SMALL, seed=9)
    b = portfolio(truth5.problem, Budget(evaluations=3000), SMALL, seed=9)
    np.testing.assert_array_equal(a.F, b.F)
    assert a.extra["found_by"] == b.extra["found_by"]


def test_progress_is_cumulative_and_a_false_callback_ends_the_run(truth5):
    seen = []

    def cb(prog):
        seen.append(prog)
        return prog.n_evaluations < 1500
    res = portfolio(truth5.problem, Budget(evaluations=10 ** 6), SMALL, seed=1, callback=cb)
    counts = [q.n_evaluations for q in seen]
    assert counts == sorted(counts) and res.cancelled and res.F.shape[0] > 0
    assert all(q.stage.startswith("auto/") for q in seen)
    o, lv, F = seen[-1].front()  # the merged archive, as a route front
    assert o.shape[0] == F.shape[0] == lv.shape[0]


def test_the_wall_budget_bounds_the_run(truth6):
    guard = BudgetGuard(Budget(wall_s=1.0))
    res = portfolio(truth6.problem, Budget(wall_s=1.0), SMALL, seed=0)
    assert guard.elapsed_s() < 5.0 and res.F.shape[0] > 0 and res.extra["stopped_by"] == "wall_s"


def test_the_local_search_gets_the_reserve_and_never_loses_a_point(truth6):
    """The last final_share of the budget goes to the local search of the archive; the
    archive after it weakly dominates the one before (its input routes stay in)."""
    import dataclasses

    before = []

    def cb(prog):
        if prog.stage.startswith("auto/local") and not before:
            before.append(prog.front())
    res = portfolio(truth6.problem, Budget(evaluations=8000), SMALL, seed=2, callback=cb)
    local = [ph for ph in res.extra["phases"] if ph["phase"] == "local"]
    assert local and res.extra["phases"][-1]["phase"] == "local"
    assert sum(ph["evaluations"] for ph in local) >= 0.5 * SMALL.final_share * 8000
    assert before and all(((res.F <= f + 1e-12).all(axis=1)).any() for f in before[0][2])
    none = portfolio(truth6.problem, Budget(evaluations=8000), dataclasses.replace(SMALL, final_share=0.0), seed=2)
    assert "local" not in [ph["phase"] for ph in none.extra["phases"]]


def test_settings_are_checked():
    with pytest.raises(ValueError):
        PortfolioSettings(optimisers=("mopso", "simulated_annealing"))
    with pytest.raises(ValueError):
        PortfolioSettings(share=0.0)
    with pytest.raises(ValueError):
        PortfolioSettings(first_share=0.9, final_share=0.2)
    with pytest.raises(ValueError):
        portfolio(None, Budget(), SMALL)


def test_fit_beam_narrows_the_first_beam_to_its_rows():
    from deploy_planner.optimise import beam_evaluation_bound
    from deploy_planner.optimise.portfolio import fit_beam

    s = BeamSettings()
    assert fit_beam(s, 6, 6, 10 ** 9) == s
    big = beam_evaluation_bound(s, 48)
    fitted = fit_beam(s, 48, 48, big / 20)
    assert beam_evaluation_bound(fitted, 48) <= big / 20 < big
    floor = fit_beam(s, 48, 48, 1)
    assert (floor.width, floor.leg_samples, floor.refine_samples) == (2, 4, 2)


def test_progress_hypervolume_is_the_archives_at_one_reference_and_never_decreases(truth6):
    seen = []
    res = portfolio(truth6.problem, Budget(evaluations=6000), SMALL, seed=3, callback=seen.append)
    hv = np.array([q.hypervolume for q in seen])
    first = [q for q in seen if q.stage.startswith("auto/beam:")]
    assert first and all(np.isnan(q.hypervolume) for q in first)
    hv = hv[~np.isnan(hv)]
    assert len(hv) > 10 and (np.diff(hv) >= 0).all()
    assert res.ref_point is not None and hv[-1] <= hypervolume_2d(res.F, res.ref_point) + 1e-9
