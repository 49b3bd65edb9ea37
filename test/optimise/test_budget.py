"""Run budgets: the guard stops a run at the first batch after a limit is spent."""
import pytest

from deploy_planner.optimise import Progress
from deploy_planner.optimise.budget import Budget, BudgetGuard


class Clock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


def _p(n):
    return Progress(generation=0, n_evaluations=n, front_size=1, hypervolume=0.0)


def test_wall_budget_stops_after_the_batch_that_spends_it():
    clock = Clock()
    g = BudgetGuard(Budget(wall_s=5.0), clock=clock)
    clock.t += 4.9
    assert g(_p(10)) is True and g.stopped_by is None and g.remaining_s() == pytest.approx(0.1)
    clock.t += 0.1
    assert g(_p(20)) is False and g.stopped_by == "wall_s" and g.remaining_s() == 0.0


def test_evaluation_budget_and_the_first_reason_is_kept():
    clock = Clock()
    g = BudgetGuard(Budget(wall_s=1.0, evaluations=30), clock=clock)
    assert g(_p(29)) is True
    assert g(_p(30)) is False and g.stopped_by == "evaluations"
    clock.t += 2.0
    assert g(_p(31)) is False and g.stopped_by == "evaluations"


def test_the_inner_callback_cancels_and_says_so():
    seen = []
    g = BudgetGuard(Budget(evaluations=100), inner=lambda p: seen.append(p) or len(seen) < 2)
    assert g(_p(1)) is True and g(_p(2)) is False and g.stopped_by == "cancelled"
    assert g.last.n_evaluations == 2 and g.remaining_s() is None


def test_no_budget_never_stops():
    g = BudgetGuard(Budget())
    assert not Budget().limited and all(g(_p(n)) for n in range(0, 10 ** 7, 10 ** 6))


@pytest.mark.parametrize("kw", [{"wall_s": 0.0}, {"wall_s": -1.0}, {"evaluations": 0}])
def test_bad_budgets_raise(kw):
    with pytest.raises(ValueError):
        Budget(**kw)
