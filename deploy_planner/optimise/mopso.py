"""Multi-objective particle swarm optimisation after Coello, Pulido & Lechuga (2004).

Per generation ``t = 1..G`` (seed 001 Algorithm 2)::

    h    = leader drawn from the repository (roulette on hypercube crowding), per particle
    VEL  = w*VEL + c1*r1*(PBEST - POS) + c2*r2*(h - POS)      r1, r2 ~ U(0,1) per component
    POS  = POS + VEL          beyond a bound: POS = bound, VEL = -VEL (Coello 2004)
    POS  = mutation(POS, t)   see below
    POS  = round/clamp integer variables (seed 000 section 2.1.2: the permutation index)
    F    = evaluate(POS)      one batch call for the whole swarm
    REP  = update_repository  insert non-dominated, drop dominated, truncate crowded cubes
    PBEST= update             new position replaces pbest if it dominates it; if neither
                              dominates the other, with probability 1/2

Generation 0 is the random initial swarm (velocities zero), so a run makes
``n_particles * (n_generations + 1)`` evaluations.

Mutation (Coello 2004, "applied to all particles at the start, then the number
of particles affected and the range decrease rapidly over time"): with
``s(t) = (1 - (t-1)/(G*pm))**1.5`` while ``t-1 < G*pm`` (else 0), each particle
is mutated with probability ``s``: one random variable is redrawn uniformly in
``[x - s*(ub-lb), x + s*(ub-lb)]`` clipped to the bounds. ``pm`` is the
mutation rate (default 0.5, as in the paper). The 1.5 exponent follows the
authors' reference implementation as we know it; the paper states only the
decreasing nonlinear schedule.

Failed evaluations (nan/inf in a row) count as dominated by every finite
point: they never enter the repository and never replace a finite personal
best. If the repository is still empty when particles must move, the swarm
is re-sampled uniformly.

:class:`Swarm` is an ask/tell state machine so that several swarms can run in
lockstep (the branch-and-bound levels, the P-ACO ants) and their candidates
can be batched into one evaluation call; :func:`mopso` is the plain driver.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from ._archive import Repository
from ._common import (Callback, Evaluate, Progress, Result, Variables, as_rng,
                      default_ref_point, front_hypervolume, sanitise)


@dataclass(frozen=True)
class MopsoSettings:
    """Swarm parameters; defaults after Coello 2004 (w = 0.4, 30 grid divisions, pm = 0.5).

    ``max_velocity``: optional clamp of each velocity component to this
    fraction of the variable's range (None: no clamp, as in the paper).
    """

    n_particles: int = 20
    n_generations: int = 20
    repository_size: int = 100
    n_div: int = 30
    inertia: float = 0.4
    c1: float = 1.0
    c2: float = 1.0
    mutation_rate: float = 0.5
    max_velocity: Optional[float] = None

    def __post_init__(self):
        if self.n_particles < 1 or self.n_generations < 0 or self.repository_size < 1:
            raise ValueError("need n_particles >= 1, n_generations >= 0, repository_size >= 1")
        if not 0.0 <= self.mutation_rate <= 1.0:
            raise ValueError("mutation_rate must be in [0, 1]")


def dominates(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise Pareto dominance of a over b (minimisation); inf rows dominate nothing finite."""
    return np.all(a <= b, axis=1) & np.any(a < b, axis=1)


class Swarm:
    """One MOPSO run as an ask/tell state machine.

    ``ask()`` returns the positions to evaluate this generation (n, d);
    ``tell(F, payload)`` takes their objectives (n, 2) and optional per-row
    payloads (kept with repository members, e.g. end states). ``done`` is True
    after ``n_generations + 1`` tells. With ``keep_all`` every finitely
    evaluated (X, F, payload) is kept in ``evaluated()``.
    """

    def __init__(self, variables: Variables, settings: MopsoSettings, rng: np.random.Generator,
                 x0: Optional[np.ndarray] = None, keep_all: bool = False):
        self.var = variables
        self.s = settings
        self.rng = rng
        self.generation = 0
        self.repository = Repository(variables.dim, settings.repository_size, settings.n_div)
        self.keep_all = keep_all
        self._all_X: list = []
        self._all_F: list = []
        self._all_P: list = []
        n, d = settings.n_particles, variables.dim
        X = variables.sample(rng, n)
        if x0 is not None:
            x0 = np.atleast_2d(np.asarray(x0, dtype=float))[:n]
            X[: x0.shape[0]] = variables.clip(x0.copy())
        self.X = X
        self.V = np.zeros((n, d))
        self.pbest = X.copy()
        self.pbest_F = np.full((n, 2), np.inf)
        self._asked = False

    @property
    def done(self) -> bool:
        return self.generation > self.s.n_generations

    def ask(self) -> np.ndarray:
        if self.done:
            raise RuntimeError("swarm finished")
        if self._asked:
            return self.X.copy()
        if self.generation > 0:
            self._move()
        self._asked = True
        return self.X.copy()

    def tell(self, F, payload=None) -> None:
        if not self._asked:
            raise RuntimeError("tell() without ask()")
        n = self.s.n_particles
        F = sanitise(F, n)
        if payload is None:
            payload = [None] * n
        elif len(payload) != n:
            raise ValueError("one payload per row")
        better = dominates(F, self.pbest_F)
        neither = ~better & ~dominates(self.pbest_F, F)
        take = better | (neither & (self.rng.random(n) < 0.5))
        take |= ~np.isfinite(self.pbest_F).all(axis=1) & np.isfinite(F).all(axis=1)
        self.pbest[take] = self.X[take]
        self.pbest_F[take] = F[take]
        good = np.isfinite(F).all(axis=1)
        self.repository.update(self.X[good], F[good], self.rng, [payload[i] for i in np.flatnonzero(good)])
        if self.keep_all and good.any():
            self._all_X.append(self.X[good].copy())
            self._all_F.append(F[good])
            self._all_P.extend(payload[i] for i in np.flatnonzero(good))
        self.last_F = F
        self.generation += 1
        self._asked = False

    def evaluated(self):
        """All finitely evaluated (X (m, d), F (m, 2), payloads list) so far (needs keep_all)."""
        if not self._all_X:
            return np.zeros((0, self.var.dim)), np.zeros((0, 2)), []
        return np.vstack(self._all_X), np.vstack(self._all_F), list(self._all_P)

    def _move(self) -> None:
        s, rng, var = self.s, self.rng, self.var
        n, d = self.X.shape
        if len(self.repository) == 0:
            self.X = var.sample(rng, n)
            self.V[:] = 0.0
            return
        leaders = self.repository.X[self.repository.select_leaders(rng, n)]
        r1, r2 = rng.random((n, d)), rng.random((n, d))
        V = s.inertia * self.V + s.c1 * r1 * (self.pbest - self.X) + s.c2 * r2 * (leaders - self.X)
        span = var.upper - var.lower
        if s.max_velocity is not None:
            vmax = s.max_velocity * span
            V = np.clip(V, -vmax, vmax)
        X = self.X + V
        out = (X < var.lower) | (X > var.upper)
        V[out] = -V[out]
        X = self._mutate(np.clip(X, var.lower, var.upper))
        self.X = var.clip(X)
        self.V = V

    def _mutate(self, X: np.ndarray) -> np.ndarray:
        s, rng, var = self.s, self.rng, self.var
        t = self.generation
        horizon = s.n_generations * s.mutation_rate
        if horizon <= 0 or (t - 1) >= horizon:
            return X
        shrink = (1.0 - (t - 1) / horizon) ** 1.5
        n, d = X.shape
        hit = np.flatnonzero(rng.random(n) < shrink)
        if hit.size == 0:
            return X
        dims = rng.integers(0, d, size=hit.size)
        width = shrink * (var.upper[dims] - var.lower[dims])
        lo = np.maximum(X[hit, dims] - width, var.lower[dims])
        hi = np.minimum(X[hit, dims] + width, var.upper[dims])
        X[hit, dims] = lo + rng.random(hit.size) * (hi - lo)
        return X


def mopso(evaluate: Evaluate, variables: Variables, settings: MopsoSettings = MopsoSettings(),
          seed=0, ref_point=None, callback: Optional[Callback] = None,
          x0: Optional[np.ndarray] = None) -> Result:
    """Run MOPSO on ``evaluate`` over ``variables``; returns the final repository.

    ``seed``: int (or Generator); the same seed gives the identical result.
    ``ref_point``: hypervolume reference for the history; if None it is fixed
    from the first generation with a finite evaluation
    (:func:`~deploy_planner.optimise._common.default_ref_point`).
    ``callback(progress)`` after every generation; ``False`` cancels.
    ``x0``: optional initial positions (rows replace the first random particles).
    """
    rng = as_rng(seed)
    swarm = Swarm(variables, settings, rng, x0=x0)
    ref = None if ref_point is None else np.asarray(ref_point, dtype=float)
    history: list[Progress] = []
    n_eval = n_failed = 0
    cancelled = False
    while not swarm.done:
        X = swarm.ask()
        F = sanitise(evaluate(X), X.shape[0])
        swarm.tell(F)
        n_eval += X.shape[0]
        n_failed += int((~np.isfinite(F).all(axis=1)).sum())
        if ref is None:
            ref = default_ref_point(F)
        rep = swarm.repository
        prog = Progress(swarm.generation - 1, n_eval, len(rep), front_hypervolume(rep.F, ref),
                        n_failed, "mopso", front=lambda rep=rep: (rep.X.copy(), rep.F.copy()))
        history.append(prog)
        if callback is not None and callback(prog) is False:
            cancelled = True
            break
    rep = swarm.repository
    order = np.argsort(rep.F[:, 0], kind="stable")
    return Result(rep.X[order], rep.F[order], history, n_eval, cancelled, ref,
                  extra={"n_failed": n_failed})
