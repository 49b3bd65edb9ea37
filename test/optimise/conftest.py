import numpy as np
import pytest

from deploy_planner.routing.pareto import hypervolume_2d, non_dominated

from .synthetic import SyntheticRoute


class Truth:
    """Brute-force front of a synthetic problem and its hypervolume."""

    def __init__(self, problem):
        self.problem = problem
        O, L, F = problem.brute_force()
        idx = non_dominated(F)
        self.orders, self.legs, self.F = O[idx], L[idx], F[idx]
        self.ref = self.F.max(axis=0) * 1.1
        self.hv = hypervolume_2d(self.F, self.ref)

    def ratio(self, F):
        return hypervolume_2d(F, self.ref) / self.hv


@pytest.fixture(scope="session")
def truth5():
    return Truth(SyntheticRoute(5, seed=1, levels=3))


@pytest.fixture(scope="session")
def truth6():
    return Truth(SyntheticRoute(6, seed=2, levels=2))


def zdt1(X):
    f1 = X[:, 0]
    g = 1.0 + 9.0 * X[:, 1:].mean(axis=1)
    return np.c_[f1, g * (1.0 - np.sqrt(f1 / g))]


ZDT1_HV = 1.1 * 1.1 - 1.0 / 3.0     # exact front, reference (1.1, 1.1)
