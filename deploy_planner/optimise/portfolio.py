"""A portfolio of the route optimisers sharing one archive within one budget (``algorithm: auto``).

The run is a sequence of *phases*, each an optimiser of this package given a slice of the
budget (:class:`~.budget.Budget`: wall seconds and/or evaluations):

1. a deterministic :func:`~.beam.beam_search` (``first_share`` of the budget), made narrower by
   :func:`fit_beam` when its evaluation bound would not fit in its slice at the leg rate that
   one probe batch of random routes measures;
2. then, in turn until the budget is spent: :func:`~.mopso.mopso` over the whole order rank and
   leg variables, warm-started from the archive; a wide beam (:func:`wide_beam`, deterministic
   and stochastic on alternate turns) whose width doubles after a turn that took less than 0.4
   of its slice and halves after one its slice cut short (none any more once the narrowest was
   cut: evaluations too dear for it, e.g. low-thrust legs in a 10 s budget); :func:`~.paco.paco`; the :func:`~.branch_and_bound.branch_and_bound`
   hybrid (each ``share`` of the budget; an optimiser that ends before its slice hands over
   early; ``optimisers`` names the ones taking part), until only ``final_share`` of the budget
   is left;
3. :func:`~.local_search.local_search` of the archive with all that is left (when it converges
   with more than a turn and the reserve left, the turns go on and a new local search follows).

With a wall budget, the random routes of the probe that measures the leg rate enter the archive
first (``"probe"``), so that progress carries a front from the first beam's first level on.

Progress reports carry the hypervolume of the archive (as of the last phase's end) at one
reference point per run, fixed from the archive after the first beam, so it never decreases
(NaN during the first beam).

Every phase's front enters the archive, which keeps the non-dominated routes with the name of
the phase that found each (``extra["found_by"]``: ``"beam"``, ``"mopso"``, ``"beam-wide"``, ``"beam-stochastic"``,
``"paco"``, ``"hybrid"``, ``"polish"`` for the beam's polished legs, ``"local"``, ``"probe"``). Progress is reported with
the cumulative evaluation count, the stage ``"auto/<phase>"`` and ``front`` the merged archive,
so a :class:`~.budget.BudgetGuard` around ``callback`` bounds the whole run; a False from the
callback ends the run with the archive so far.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Callable, List, Optional, Tuple

import numpy as np

from deploy_planner.routing.pareto import hypervolume_2d

from ._common import (Callback, Progress, RouteResult, as_rng, child_rng, default_ref_point,
                      distinct_front)
from .beam import BeamSettings, _n_release, beam_search
from .branch_and_bound import BranchAndBoundSettings, branch_and_bound
from .budget import Budget, BudgetGuard
from .encoding import BlockEncoding
from .local_search import LocalSearchSettings, local_search
from .mopso import MopsoSettings, mopso
from .paco import PacoSettings, paco
from .problem import RouteProblem, leg_count

#: The optimisers a portfolio may take turns with after its first beam.
TURNS = ("mopso", "beam-stochastic", "paco", "hybrid")


def _long_mopso() -> MopsoSettings:
    return MopsoSettings(n_particles=40, n_generations=100_000, repository_size=100)


def _long_paco() -> PacoSettings:
    return PacoSettings(n_ants=10, n_generations=100_000)


def _wide_default() -> BeamSettings:
    """The first wide beam (tuned on GTOC5 case 2: 19.1 km/s in about 4 s at width 128,
    against 20.9 with the first beam's settings; docs/optimisers.md)."""
    return BeamSettings(width=64, leg_samples=96, refine_rounds=3, refine_samples=32, children_per_leg=2,
                        polish_orders=8, polish=MopsoSettings(n_particles=30, n_generations=40,
                                                              repository_size=40))


@dataclass(frozen=True)
class PortfolioSettings:
    """Settings of :func:`portfolio`.

    Attributes:
        beam: the first (deterministic) beam.
        wide: the first wide beam of the later turns (its width doubles or halves from turn
            to turn, see the module docstring).
        mopso, paco, hybrid: the settings of those turns (their generation counts are upper
            bounds: a turn ends with its slice of the budget).
        local: the local search of the last phase.
        first_share: fraction of the budget for the first beam (0, 1].
        share: fraction of the budget for each later turn (0, 1].
        final_share: fraction of the budget kept for the last phase, the local search of the
            archive [0, 1) (0: none).
        max_width_factor: largest multiple of ``wide.width`` a wide turn uses (>= 1).
        optimisers: the turns taken, in this order (a subset of :data:`TURNS`).
    """

    beam: BeamSettings = field(default_factory=BeamSettings)
    wide: BeamSettings = field(default_factory=_wide_default)
    mopso: MopsoSettings = field(default_factory=_long_mopso)
    paco: PacoSettings = field(default_factory=_long_paco)
    hybrid: BranchAndBoundSettings = field(default_factory=BranchAndBoundSettings)
    local: LocalSearchSettings = field(default_factory=LocalSearchSettings)
    first_share: float = 0.4
    share: float = 0.15
    final_share: float = 0.15
    max_width_factor: int = 8
    optimisers: Tuple[str, ...] = TURNS

    def __post_init__(self):
        if not (0.0 < self.first_share <= 1.0 and 0.0 < self.share <= 1.0):
            raise ValueError("first_share and share must be in (0, 1]")
        if not (0.0 <= self.final_share < 1.0 and self.first_share + self.final_share <= 1.0):
            raise ValueError("final_share must be in [0, 1) and first_share + final_share <= 1")
        if self.max_width_factor < 1:
            raise ValueError("max_width_factor must be >= 1")
        unknown = [o for o in self.optimisers if o not in TURNS]
        if unknown:
            raise ValueError(f"unknown portfolio optimisers {unknown}; known: {', '.join(TURNS)}")


class _Archive:
    """Non-dominated complete routes (orders, leg variables, F) with who found each."""

    def __init__(self, n: int, k: int):
        self.orders = np.zeros((0, n), np.int64)
        self.legs = np.zeros((0, n * k))
        self.F = np.zeros((0, 2))
        self.found_by: List[str] = []

    def add(self, orders, legs, F, labels) -> None:
        orders = np.asarray(orders, np.int64).reshape(-1, self.orders.shape[1])
        if not orders.shape[0]:
            return
        legs = np.asarray(legs, float).reshape(orders.shape[0], self.legs.shape[1])
        F = np.asarray(F, float).reshape(-1, 2)
        ok = np.isfinite(F).all(axis=1)
        O = np.vstack([self.orders, orders[ok]])
        L = np.vstack([self.legs, legs[ok]])
        G = np.vstack([self.F, F[ok]])
        tags = self.found_by + [t for t, good in zip(labels, ok) if good]
        # the first finder keeps the point; rows stay in arrival order
        keep = np.array(sorted(distinct_front(O, L, G, O.shape[1])), dtype=np.int64)
        self.orders, self.legs, self.F = O[keep], L[keep], G[keep]
        self.found_by = [tags[i] for i in keep]

    def snapshot(self):
        return self.orders.copy(), self.legs.copy(), self.F.copy()


def wide_beam(settings: PortfolioSettings, level: int, stochastic: bool) -> BeamSettings:
    """The beam of a wide turn: ``settings.wide`` with its width times 2**(level - 1), at most
    ``max_width_factor`` times its own."""
    w = settings.wide
    width = w.width * min(2 ** (level - 1), settings.max_width_factor)
    return dataclasses.replace(w, width=width, stochastic=stochastic)


#: Most memory one beam batch's states may take [bytes] (peak 1.03 GB on 48 satellites without it).
MAX_BATCH_BYTES = 256 * 2 ** 20

#: Random complete routes of the first probe that measures the leg rate before the first beam.
PROBE_ROUTES = 32


def _leg_rate(problem, n: int, k: int, rng, state, archive: "_Archive") -> float:
    """Legs evaluated per second, from one batch of PROBE_ROUTES random complete routes (its
    evaluations are counted; its routes enter the archive as ``"probe"``, so that an interim
    front exists from the first beam's first level on)."""
    import time

    from ._common import Variables

    lo, hi = np.asarray(problem.leg_lower, float), np.asarray(problem.leg_upper, float)
    integer = np.asarray(getattr(problem, "leg_integer", np.zeros(k, bool)), bool)
    rate, m = 0.0, PROBE_ROUTES
    for _ in range(2):  # a second, 8 times larger probe when the first was quick (small batches
        orders = np.argsort(rng.random((m, n)), axis=1)  # are overhead: GTOC5 measured 3.6x low)
        legs = Variables(np.tile(lo, n), np.tile(hi, n), np.tile(integer, n)).sample(rng, m) \
            if k else np.zeros((m, 0))
        t0 = time.perf_counter()
        F = problem.evaluate_partial(problem.initial_state(), orders, legs)[0]
        wall = max(time.perf_counter() - t0, 1e-6)
        state["offset"] += m
        archive.add(orders, legs, F, ["probe"] * m)
        rate = max(rate, m * n / wall)
        if wall > 0.05:
            break
        m *= 8
    return rate


def _update_rate(state: dict, phase: dict) -> None:
    """The leg rate measured by a beam phase (its rows are legs, in large batches: a truer
    figure than the small probe's) replaces the estimate when it is higher."""
    if phase["wall_s"] > 0.05 and phase["evaluations"]:
        state["leg_rate"] = max(state.get("leg_rate", 0.0), phase["evaluations"] / phase["wall_s"])


def fit_beam(s: BeamSettings, n: int, n_release: int, max_rows: float) -> BeamSettings:
    """``s`` with its width, leg samples and refinement samples halved in turn until its
    evaluation bound (rows, one leg each) fits ``max_rows``, or at their floors (width 2,
    4 leg samples, 2 refinement samples): a first beam that can end within its slice on
    large cases (48 satellites: about 1.3 million rows at the defaults)."""
    from .beam import beam_evaluation_bound

    turn = 0
    while beam_evaluation_bound(s, n, n_release) > max_rows:
        if s.width <= 2 and s.leg_samples <= 4 and s.refine_samples <= 2:
            break
        if turn % 3 == 0 and s.width > 2:
            s = dataclasses.replace(s, width=max(2, s.width // 2))
        elif turn % 3 == 1 and s.leg_samples > 4:
            s = dataclasses.replace(s, leg_samples=max(4, s.leg_samples // 2))
        elif s.refine_samples > 2:
            s = dataclasses.replace(s, refine_samples=max(2, s.refine_samples // 2))
        turn += 1
    return s


def portfolio(problem: RouteProblem, budget: Budget, settings: PortfolioSettings = PortfolioSettings(),
              seed=0, callback: Optional[Callback] = None) -> RouteResult:
    """Run the portfolio (module docstring) within ``budget`` (which must be limited).

    Returns the archive as a :class:`RouteResult` sorted by F[:, 0]; ``extra["found_by"]``
    per row, ``extra["phases"]`` one record per phase (name, evaluations, wall seconds, why
    it ended, archive size after it).
    """
    if not budget.limited:
        raise ValueError("the portfolio needs a budget (wall_s and/or evaluations)")
    rng = as_rng(seed)
    n, k = int(problem.n_satellites), leg_count(problem)
    archive = _Archive(n, k)
    outer = BudgetGuard(budget, callback)
    history: List[Progress] = []
    phases: list = []
    # wide: the next wide beam's level; reserve: the share of the budget kept for the local search
    # ref, hv: the run's reference point (fixed by the archive after the first beam) and the
    # archive's hypervolume there, which every progress report carries (each phase's own is
    # relative to its own reference point: it would jump from phase to phase)
    state: dict = {"offset": 0, "stop": False, "wide": 1, "reserve": settings.final_share,
                   "ref": None, "hv": math.nan}

    def left() -> Tuple[Optional[float], Optional[int]]:
        """Wall seconds and evaluations left before the reserve (None: no such limit)."""
        r = state["reserve"]
        wall = None if budget.wall_s is None else outer.remaining_s() - r * budget.wall_s
        evals = None if budget.evaluations is None else \
            budget.evaluations - state["offset"] - int(r * budget.evaluations)
        return wall, evals

    def slice_of(share: float) -> Budget:
        left_wall, left_eval = left()
        wall = None if budget.wall_s is None else min(left_wall, share * budget.wall_s)
        evals = None if budget.evaluations is None else max(1, min(left_eval, int(share * budget.evaluations)))
        return Budget(wall_s=max(wall, 1e-3) if wall is not None else None, evaluations=evals)

    def run_phase(name: str, share: float, fn: Callable[[Callback], Tuple[np.ndarray, np.ndarray, np.ndarray, list]]):
        def relay(p: Progress):
            current = p.front

            def merged():
                if current is None or name == "mopso":  # MOPSO's front is over its own variables
                    return archive.snapshot()
                o, lv, F = current()
                tmp = _Archive(n, k)
                tmp.add(*archive.snapshot(), archive.found_by)
                tmp.add(o, lv, F, [name] * len(F))
                return tmp.snapshot()
            q = dataclasses.replace(p, n_evaluations=state["offset"] + p.n_evaluations,
                                    stage=f"auto/{name}:{p.stage}", front=merged,
                                    hypervolume=state["hv"])
            history.append(dataclasses.replace(q, front=None))
            if outer(q) is False:
                state["stop"] = True
                return False
            return True

        guard = BudgetGuard(slice_of(share), relay)
        orders, legs, F, labels, n_eval = fn(guard)
        phase_best = float(np.min(F[:, 0])) if len(F) else math.inf
        archive.add(orders, legs, F, labels)
        if state["ref"] is None and len(archive.found_by):
            state["ref"] = default_ref_point(archive.F)
        if state["ref"] is not None:
            state["hv"] = hypervolume_2d(archive.F, state["ref"])
        state["offset"] += n_eval
        phases.append({"phase": name, "evaluations": int(n_eval), "wall_s": round(guard.elapsed_s(), 3),
                       "ended_by": guard.stopped_by or "done", "archive": len(archive.found_by),
                       "best_f0": phase_best})
        if outer.spent(state["offset"]) is not None and outer.stopped_by is None:
            outer.stopped_by = outer.spent(state["offset"])
            state["stop"] = True

    def beam_phase(s: BeamSettings, label: str):
        def fn(cb):
            res = beam_search(problem, s, seed=child_rng(rng), callback=cb)
            src = res.extra.get("source") or ["beam"] * len(res.F)
            tags = [label if t == "beam" else t for t in src]
            return res.orders, res.leg_vars, res.F, tags, res.n_evaluations
        return fn

    def mopso_fn(cb):
        enc = BlockEncoding(np.arange(n), n, np.asarray(problem.leg_lower), np.asarray(problem.leg_upper),
                            np.asarray(getattr(problem, "leg_integer", np.zeros(k, bool))))

        def evaluate(X):
            o, lv = enc.decode(X)
            return problem.evaluate_partial(problem.initial_state(), o, lv)[0]
        x0 = enc.encode(archive.orders, archive.legs) if len(archive.found_by) else None
        res = mopso(evaluate, enc.variables, settings.mopso, seed=child_rng(rng), callback=cb, x0=x0)
        o, lv = enc.decode(res.X) if res.X.shape[0] else (np.zeros((0, n), np.int64), np.zeros((0, n * k)))
        return o, lv, res.F, ["mopso"] * len(res.F), res.n_evaluations

    def route_fn(fn_opt, s, label):
        def fn(cb):
            res = fn_opt(problem, s, seed=child_rng(rng), callback=cb)
            arch = res.extra.get("archive") if label == "paco" else None
            if arch is not None:
                return arch["orders"], arch["leg_vars"], arch["F"], [label] * len(arch["F"]), res.n_evaluations
            return res.orders, res.leg_vars, res.F, [label] * len(res.F), res.n_evaluations
        return fn

    def local_fn(cb):
        o, lv, F = archive.snapshot()
        res = local_search(problem, o, lv, F, settings.local, seed=child_rng(rng), callback=cb,
                           n_release=_n_release(problem, n))
        return res.orders, res.leg_vars, res.F, ["local"] * len(res.F), res.n_evaluations

    first = settings.beam
    state_bytes = 8 * max(1, np.asarray(problem.initial_state(), dtype=float).size)
    # widest beam whose largest batch (width x N children x samples rows, states about 4 times
    # over in the batch and its copies) stays within MAX_BATCH_BYTES
    wide0 = settings.wide
    per_width = n * max(wide0.leg_samples, wide0.refine_samples)  # rows of one batch per unit width
    memory_cap = max(2, int(MAX_BATCH_BYTES / (4 * state_bytes * per_width)))

    def width_cap() -> int:
        """The memory cap, and (with a wall budget) the width whose one batch lasts at most a
        quarter of a turn's slice at the leg rate measured so far (a budget overshoots by at
        most the batch under way: 96 low-thrust satellites once overshot by 20 s)."""
        if budget.wall_s is None:
            return memory_cap
        per_batch = 0.25 * 2 * settings.share * budget.wall_s * state["leg_rate"]
        return max(2, min(memory_cap, int(per_batch / per_width)))

    rows = math.inf
    if budget.wall_s is not None:
        state["leg_rate"] = _leg_rate(problem, n, k, rng, state, archive)
        rows = state["leg_rate"] * budget.wall_s * settings.first_share
    if budget.evaluations is not None:
        rows = min(rows, settings.first_share * budget.evaluations)
    first = fit_beam(first, n, _n_release(problem, n), rows)
    run_phase("beam", settings.first_share, beam_phase(first, "beam"))
    _update_rate(state, phases[-1])
    turn = 0
    local_now = False  # the turns reached the reserve: local searches until the budget ends
    while not state["stop"]:
        wall_left, evals_left = left()
        if not local_now and ((wall_left is not None and wall_left <= 0.01 * budget.wall_s) or
                              (evals_left is not None and evals_left <= 0) or not settings.optimisers):
            if not settings.final_share or not len(archive.found_by):
                break
            local_now = True
        if local_now:
            state["reserve"] = 0.0  # the local search gets all that is left
            run_phase("local", 1.0, local_fn)
            last = phases[-1]
            if last["ended_by"] != "done" or not last["evaluations"]:
                break
            # it converged: another turn first when more than a turn and a reserve are left,
            # else a new local search (every route's step starts again at its largest)
            wall_left, evals_left = left()
            more = settings.share + settings.final_share
            if settings.optimisers and (wall_left is None or wall_left > more * budget.wall_s) and \
                    (evals_left is None or evals_left > more * budget.evaluations):
                local_now, state["reserve"] = False, settings.final_share
            continue
        name = settings.optimisers[turn % len(settings.optimisers)]
        if name == "mopso":
            fn = mopso_fn
        elif name == "beam-stochastic":
            if not state["wide"]:  # the smallest wide beam did not fit in a slice: none again
                turn += 1
                if all(o == "beam-stochastic" for o in settings.optimisers):
                    break
                continue
            stochastic = (turn // len(settings.optimisers)) % 2 == 1  # deterministic first
            wide = wide_beam(settings, state["wide"], stochastic)
            fn = beam_phase(dataclasses.replace(wide, width=min(wide.width, width_cap())),
                            "beam-stochastic" if stochastic else "beam-wide")
        elif name == "paco":
            fn = route_fn(paco, settings.paco, "paco")
        else:
            fn = route_fn(branch_and_bound, settings.hybrid, "hybrid")
        # a wide beam gets two slices: its quality grows with its width (GTOC5)
        run_phase(name, settings.share * (2 if name == "beam-stochastic" else 1), fn)
        if name == "beam-stochastic":  # size the next wide beam by how this one fared
            last, slice_s = phases[-1], (budget.wall_s or math.inf) * settings.share * 2
            _update_rate(state, last)
            if last["ended_by"] != "done":
                state["wide"] -= 1
            elif last["wall_s"] < 0.4 * slice_s and state["wide"] < 4:
                state["wide"] += 1
        turn += 1
    O, L, F = archive.snapshot()
    order = np.argsort(F[:, 0], kind="stable")
    O, L, F = O[order], L[order], F[order]
    found_by = [archive.found_by[i] for i in order]
    cancelled = outer.stopped_by == "cancelled"
    return RouteResult(np.hstack([O.astype(float), L]), F, history, state["offset"], cancelled, state["ref"],
                       {"found_by": found_by, "phases": phases, "stopped_by": outer.stopped_by},
                       orders=O, leg_vars=L, states=[None] * len(found_by))
