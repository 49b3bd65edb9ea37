"""Synthetic bi-objective routing problem with exactly enumerable fronts (test helper).

A vehicle on a circle of "planes" visits N targets whose angles drift with
time (like J2 RAAN drift), so the cost of a leg depends on when it starts.
Each leg has one variable x in [0, 1] (optionally discretised into ``levels``
integer values ``l -> x = l/(levels-1)``): fast legs (x -> 1) cost more
propellant, slow ones take longer. Propellant depends on the vehicle mass,
which drops by each released satellite, so the release order matters in
both objectives. State per route: [t, mass, angle, altitude, propellant].
"""
from __future__ import annotations

import itertools

import numpy as np

from deploy_planner.optimise.encoding import BlockEncoding
from deploy_planner.routing.penalties import penalise


class SyntheticRoute:
    def __init__(self, n: int, seed: int = 0, levels: int | None = None,
                 max_duration: float | None = None, penalty_factor: float = 100.0,
                 penalise_both: bool = True):
        rng = np.random.default_rng(seed)
        self.n_satellites = n
        self.theta0 = rng.uniform(0.0, 2 * np.pi, n)
        self.omega = rng.uniform(-0.05, 0.05, n)
        self.alt = rng.uniform(0.0, 1.0, n)
        self.sat_mass = rng.uniform(5.0, 30.0, n)
        self.levels = levels
        if levels is None:
            self.leg_lower, self.leg_upper = np.array([0.0]), np.array([1.0])
            self.leg_integer = np.array([False])
        else:
            self.leg_lower, self.leg_upper = np.array([0.0]), np.array([float(levels - 1)])
            self.leg_integer = np.array([True])
        self.max_duration = max_duration
        self.penalty_factor = penalty_factor
        self.penalise_both = penalise_both
        self.n_calls = 0

    def initial_state(self):
        return np.array([0.0, 300.0, 0.0, 0.5, 0.0])

    def _x(self, v):
        return v if self.levels is None else v / (self.levels - 1)

    def evaluate_partial(self, prefix_state, order_block, leg_vars):
        self.n_calls += 1
        order_block = np.asarray(order_block, dtype=np.int64)
        n, r = order_block.shape
        s = np.tile(np.asarray(prefix_state, float), (n, 1))
        for i in range(r):
            j = order_block[:, i]
            x = self._x(leg_vars[:, i])
            target = self.theta0[j] + self.omega[j] * s[:, 0]
            dth = np.abs(np.angle(np.exp(1j * (target - s[:, 2]))))
            d = np.abs(self.alt[j] - s[:, 3]) + 0.5 * dth
            dt = d * (2.0 - 1.5 * x) + 0.1
            dv = d * (0.2 + x ** 2)
            prop = s[:, 1] * (1.0 - np.exp(-dv / 3.0))
            s[:, 0] += dt
            s[:, 1] -= prop + self.sat_mass[j]
            s[:, 2] = self.theta0[j] + self.omega[j] * s[:, 0]
            s[:, 3] = self.alt[j]
            s[:, 4] += prop
        F = s[:, [4, 0]].copy()
        if self.max_duration is not None:
            cols = [0, 1] if self.penalise_both else [1]
            F, _ = penalise(F, np.repeat(s[:, 0:1], len(cols), axis=1), [self.max_duration] * len(cols),
                            [self.penalty_factor] * len(cols), cols)
        return F, s

    def raw(self, orders, leg_vars):
        """Un-penalised totals (propellant, duration) of complete routes."""
        _, s = SyntheticRoute.evaluate_partial(self, self.initial_state(), orders, leg_vars)
        return s[:, [4, 0]]

    def full_encoding(self) -> BlockEncoding:
        n = self.n_satellites
        return BlockEncoding(np.arange(n), n, self.leg_lower, self.leg_upper, self.leg_integer)

    def evaluator(self):
        """Plain ``evaluate(X)`` over the full-route encoding (rank + N leg variables)."""
        enc = self.full_encoding()

        def evaluate(X):
            orders, legs = enc.decode(X)
            return self.evaluate_partial(self.initial_state(), orders, legs)[0]
        return enc, evaluate

    def brute_force(self, grid=None):
        """All orders x all leg-variable combinations on a grid: (orders, legs, F)."""
        n = self.n_satellites
        if grid is None:
            grid = np.arange(self.levels, dtype=float) if self.levels else np.linspace(0, 1, 3)
        orders = np.array(list(itertools.permutations(range(n))), dtype=np.int64)
        legs = np.array(list(itertools.product(grid, repeat=n)), dtype=float)
        O = np.repeat(orders, legs.shape[0], axis=0)
        L = np.tile(legs, (orders.shape[0], 1))
        F, _ = self.evaluate_partial(self.initial_state(), O, L)
        return O, L, F
