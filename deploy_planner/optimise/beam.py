"""Multi-objective beam search over release orders, then a joint polish of the leg variables.

Issue 14 item 3; the idea follows the beam variant of P-ACO (Simoes, Izzo,
Haasdijk & Eiben, "Multi-rendezvous spacecraft trajectory optimization with
Beam P-ACO") and the beam stage of JPL's GTOC9 solution (Acta Futura 11),
written here for two objectives and per-leg continuous variables.

A *node* is a partial route: release order so far, its leg variables, the
cumulative objectives F (2,) and the problem's opaque end state. Level ``d``
(``d = 1 .. n_levels``) turns the beam of depth ``d-1`` into one of depth ``d``:

1. **Expansion.** Every node gets one *child* per satellite not yet released.
2. **Per-leg search.** Each child's leg (``k`` variables) is searched from its
   parent's end state: ``leg_samples`` uniform samples, then ``refine_rounds``
   rounds of ``refine_samples`` Gaussian perturbations of the child's
   non-dominated samples (std ``refine_sigma * refine_shrink**round`` of each
   variable's range, clipped, integers rounded). Every round of a level is ONE
   batch over all children: with stacked states (a DeploymentProblem) one
   ``evaluate_partial`` call with one parent state row per row; otherwise one
   call per parent (only the RouteProblem protocol is used).
3. **Candidates.** The non-dominated samples of each child, thinned evenly
   along F[:, 0] to at most ``children_per_leg``.
4. **Dominance where it is meaningful.** Candidates that released the same
   set of satellites and stand on the same orbit (same last satellite) have
   the same remaining problem, so a dominated one (cumulative F) is dropped.
   Candidates of different sets are not compared directly.
5. **Beam.** Deterministic: the first non-dominated fronts of the survivors,
   in turn, until ``width`` are taken; the front that does not fit is cut by
   crowding distance (largest first, the two extremes always). Stochastic:
   the extremes of the first front, then ``width - 2`` survivors drawn without
   replacement with weight ``(rank + 1) ** -selection_pressure * (1 + c) / 2``
   (``c`` the crowding distance normalised to [0, 1], extremes 1), from the
   run's seeded generator.

The last level (``n_levels`` = the problem's ``n_release`` if it has one, else
N) keeps at most ``archive_size`` complete routes, chosen like a beam
(deterministically: fronts in turn, the last cut by crowding). When
``n_release < N`` the routes are completed by the unreleased
satellites in index order (their legs are not flown, so F does not change;
one batch re-evaluates them).

**Polish.** For the final front's distinct orders (at most ``polish_orders``,
evenly spread along F[:, 0]; when the front has fewer, e.g. with one objective
in both columns, the next fronts' orders fill up) one MOPSO :class:`~.mopso.Swarm` per order
optimises all ``N*k`` leg variables jointly on that fixed order, warm-started
from the order's front points; the swarms run in lockstep, one batch per
generation. The result is the non-dominated set of the beam's front and every
swarm's repository; ``extra['source']`` says which found each row.

**Cancel** (callback returns False, checked after every batch): in a level
before the last, the candidates evaluated so far form a beam as usual and each
node is completed with the unreleased satellites in index order and
``completion_samples`` uniform draws of their leg variables (one batch, not
optimised); in the last level or the polish, the archive as it stands.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, List, Optional

import numpy as np

from deploy_planner.routing.pareto import non_dominated, non_dominated_mask

from ._common import (Callback, Progress, RouteResult, Variables, as_rng, child_rng,
                      crowding_distance, default_ref_point, front_hypervolume, sanitise)
from .mopso import MopsoSettings, Swarm
from .problem import RouteProblem, leg_count


def _default_polish() -> MopsoSettings:
    return MopsoSettings(n_particles=16, n_generations=12, repository_size=40)


@dataclass(frozen=True)
class BeamSettings:
    """Parameters of :func:`beam_search` (module docstring for the algorithm).

    Attributes:
        width: beam width W, nodes kept per level (>= 1).
        leg_samples: uniform samples of a child's leg variables (>= 1).
        refine_rounds: rounds of local perturbation after the samples (>= 0).
        refine_samples: perturbed samples per child and round (>= 1).
        refine_sigma: first round's perturbation std as a fraction of each
            variable's range (> 0, <= 1).
        refine_shrink: factor applied to the std at each later round (in (0, 1]).
        children_per_leg: most non-dominated samples a child contributes as
            candidates (>= 1).
        stochastic: stochastic beam (seeded draws favouring rank and spread)
            instead of the deterministic front-and-crowding cut.
        selection_pressure: stochastic beam's rank exponent (>= 0; 0 = uniform in rank).
        archive_size: most complete routes kept after the last level (>= 1).
        completion_samples: leg-variable draws per node when a cancelled run
            completes its partial routes (>= 1).
        polish_orders: most final orders polished (>= 0; 0 = no polish).
        polish: the polish swarm (n_particles, n_generations, ...), one per order.
        stack_states: pass a stack (n, S) of parent states in one
            ``evaluate_partial`` call; None = only for a DeploymentProblem.
    """

    width: int = 24
    leg_samples: int = 24
    refine_rounds: int = 2
    refine_samples: int = 12
    refine_sigma: float = 0.1
    refine_shrink: float = 0.3
    children_per_leg: int = 4
    stochastic: bool = False
    selection_pressure: float = 2.0
    archive_size: int = 100
    completion_samples: int = 8
    polish_orders: int = 4
    polish: MopsoSettings = field(default_factory=_default_polish)
    stack_states: Optional[bool] = None

    def __post_init__(self):
        for name in ("width", "leg_samples", "refine_samples", "children_per_leg", "archive_size",
                     "completion_samples"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
        for name in ("refine_rounds", "polish_orders"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 0:
                raise ValueError(f"{name} must be an integer >= 0, got {v!r}")
        if not 0.0 < self.refine_sigma <= 1.0:
            raise ValueError(f"refine_sigma must be in (0, 1], got {self.refine_sigma!r}")
        if not 0.0 < self.refine_shrink <= 1.0:
            raise ValueError(f"refine_shrink must be in (0, 1], got {self.refine_shrink!r}")
        if not (self.selection_pressure >= 0.0 and math.isfinite(self.selection_pressure)):
            raise ValueError(f"selection_pressure must be finite and >= 0, got {self.selection_pressure!r}")
        if not isinstance(self.polish, MopsoSettings):
            raise ValueError("polish must be MopsoSettings")


def beam_evaluation_bound(settings: BeamSettings, n_satellites: int,
                          n_release: Optional[int] = None) -> int:
    """Most route evaluations (rows) a :func:`beam_search` run makes for N satellites.

    Level d (1-based, d = 1 .. n_release) expands at most P_d nodes (P_1 = 1,
    later W) by N - d + 1 satellites, each with leg_samples + refine_rounds *
    refine_samples rows. Then at most archive_size rows to complete the routes
    when n_release < N or max(W * completion_samples, archive_size) if cancelled
    (the larger is counted), and polish_orders * n_particles * (n_generations + 1).
    ``n_release`` None means N.
    """
    n = int(n_satellites)
    nr = n if n_release is None else int(n_release)
    if not 1 <= nr <= n:
        raise ValueError("need 1 <= n_release <= n_satellites")
    s = settings
    per_child = s.leg_samples + s.refine_rounds * s.refine_samples
    total = 0
    for d in range(1, nr + 1):
        parents = 1 if d == 1 else s.width
        total += parents * (n - d + 1) * per_child
    total += max(s.width * s.completion_samples, s.archive_size)
    if s.polish_orders:
        total += s.polish_orders * s.polish.n_particles * (s.polish.n_generations + 1)
    return int(total)


@dataclass
class _Node:
    order: tuple
    legs: np.ndarray
    F: np.ndarray
    state: Any
    mask: int = 0


def _fronts(F: np.ndarray) -> List[np.ndarray]:
    """Non-dominated sorting of the finite rows: list of index arrays, first front first."""
    rest = np.flatnonzero(np.isfinite(F).all(axis=1))
    fronts = []
    while rest.size:
        mask = non_dominated_mask(F[rest])
        if not mask.any():
            break
        fronts.append(rest[mask])
        rest = rest[~mask]
    return fronts


def _cut(F: np.ndarray, idx: np.ndarray, n: int) -> np.ndarray:
    """The ``n`` rows of front ``idx`` with the largest crowding distance (ties: by F[:, 0])."""
    cd = crowding_distance(F[idx])
    o = np.lexsort((F[idx, 0], -cd))
    return idx[o[:n]]


def _select(F: np.ndarray, width: int, stochastic: bool, pressure: float,
            rng: np.random.Generator) -> np.ndarray:
    """Indices of the beam (at most ``width``) among the finite rows of F."""
    fronts = _fronts(F)
    if not stochastic:
        chosen: list = []
        for fr in fronts:
            room = width - len(chosen)
            if room <= 0:
                break
            chosen.extend((fr if fr.size <= room else _cut(F, fr, room)).tolist())
        return np.array(sorted(chosen), dtype=np.int64)
    idx = np.concatenate(fronts) if fronts else np.zeros(0, np.int64)
    if idx.size <= width:
        return np.sort(idx)
    rank = np.concatenate([np.full(fr.size, r) for r, fr in enumerate(fronts)]).astype(float)
    crowd = np.concatenate([crowding_distance(F[fr]) for fr in fronts])
    finite = np.isfinite(crowd)
    top = crowd[finite].max() if finite.any() else 0.0
    cn = np.where(finite, crowd / top if top > 0 else 0.0, 1.0)
    w = (rank + 1.0) ** -pressure * (1.0 + cn) / 2.0
    f0 = fronts[0]
    elite = np.unique([f0[np.argmin(F[f0, 0])], f0[np.argmin(F[f0, 1])]])[:width]
    pos = np.flatnonzero(~np.isin(idx, elite))
    take = rng.choice(pos, size=width - elite.size, replace=False, p=w[pos] / w[pos].sum())
    return np.sort(np.concatenate([elite, idx[take]]))


def grouped_non_dominated(group: np.ndarray, F: np.ndarray):
    """Non-dominated rows of F (n, 2) within each group (group (n,) integer labels).

    Returns ``(rows, starts)``: the kept row indices sorted by (group, F[:, 0],
    F[:, 1]) and, per distinct group in increasing label order, the offset of its
    first kept row in ``rows`` (length G + 1; a group without a finite row has an
    empty slice). Same rule as :func:`~deploy_planner.routing.pareto.non_dominated_mask`
    (non-finite rows never kept, exact duplicates once), in one pass for all groups:
    F[:, 1] is replaced by its dense rank and offset by ``-group_rank * n_ranks``, so a
    single running minimum restarts at every group.
    """
    group = np.asarray(group, dtype=np.int64)
    labels, gid = np.unique(group, return_inverse=True)
    fin = np.flatnonzero(np.isfinite(F).all(axis=1))
    if fin.size == 0:
        return np.zeros(0, np.int64), np.zeros(labels.size + 1, np.int64)
    o = fin[np.lexsort((F[fin, 1], F[fin, 0], gid[fin]))]
    _, rank = np.unique(F[o, 1], return_inverse=True)
    v = rank.astype(np.int64) - gid[o].astype(np.int64) * (int(rank.max()) + 1)
    before = np.concatenate(([np.iinfo(np.int64).max], np.minimum.accumulate(v)[:-1]))
    rows = o[v < before]
    starts = np.searchsorted(gid[rows], np.arange(labels.size + 1))
    return rows, starts


def _thin(F: np.ndarray, idx: np.ndarray, n: int) -> np.ndarray:
    """At most ``n`` of the rows ``idx`` (one front), evenly spread along F[:, 0]."""
    if idx.size <= n:
        return idx
    o = idx[np.argsort(F[idx, 0], kind="stable")]
    return o[np.unique(np.round(np.linspace(0, o.size - 1, n)).astype(int))]


def _polish_orders(nodes: list, F: np.ndarray, n_orders: int):
    """Distinct orders to polish and, per order, the indices of its nodes.

    The first front's distinct orders (evenly spread along F[:, 0] if more than
    ``n_orders``), then, while fewer, those of the next fronts in turn (each by F[:, 0]).
    """
    seen: dict = {}
    chosen: list = []
    for r, fr in enumerate(_fronts(F)):
        keys: list = []
        for i in fr[np.argsort(F[fr, 0], kind="stable")]:
            o = nodes[i].order
            if o not in seen:
                keys.append(o)
            seen.setdefault(o, []).append(int(i))
        keys = [o for o in keys if o not in chosen]
        room = n_orders - len(chosen)
        if room <= 0:
            break
        if len(keys) > room and r == 0:
            pick = np.unique(np.round(np.linspace(0, len(keys) - 1, room)).astype(int))
            keys = [keys[q] for q in pick]
        chosen.extend(keys[:room])
    return chosen, seen


class _Evaluator:
    """Evaluation of rows that extend different parents, counting rows and failures."""

    def __init__(self, problem: RouteProblem, stack: bool):
        self.problem, self.stack = problem, stack
        self.n_eval = self.n_failed = 0

    def run(self, parents: list, pidx: np.ndarray, block: np.ndarray, legs: np.ndarray):
        """F (n, 2) and end states (list) of rows ``block[i]`` after node ``parents[pidx[i]]``."""
        n = block.shape[0]
        F = np.empty((n, 2))
        states: list = [None] * n
        if n == 0:
            return F, states
        if self.stack:
            S = np.asarray([parents[p].state for p in range(len(parents))], dtype=float)
            prefix = S[pidx[0]] if (pidx == pidx[0]).all() else S[pidx]
            Fi, st = self.problem.evaluate_partial(prefix, block, legs)
            F[:] = sanitise(Fi, n)
            if len(st) != n:
                raise ValueError("evaluate_partial must return one end state per row")
            states = st if isinstance(st, np.ndarray) else [st[i] for i in range(n)]
        else:
            for p in np.unique(pidx):
                rows = np.flatnonzero(pidx == p)
                Fi, st = self.problem.evaluate_partial(parents[p].state, block[rows], legs[rows])
                F[rows] = sanitise(Fi, rows.size)
                if len(st) != rows.size:
                    raise ValueError("evaluate_partial must return one end state per row")
                for q, r in enumerate(rows):
                    states[r] = st[q]
        self.n_eval += n
        self.n_failed += int((~np.isfinite(F).all(axis=1)).sum())
        return F, states


def _join(a, b):
    """Concatenate two state sequences (arrays of state rows, or lists)."""
    if isinstance(a, np.ndarray) and isinstance(b, np.ndarray):
        return np.concatenate([a, b])
    return list(a) + list(b)


def _use_stack(problem, flag: Optional[bool]) -> bool:
    if flag is not None:
        return bool(flag)
    from deploy_planner.routing.problem import DeploymentProblem
    return isinstance(problem, DeploymentProblem)


def _n_release(problem, n: int) -> int:
    """How many satellites a route releases: the problem's (or its model's) n_release, else N."""
    v = getattr(problem, "n_release", None)
    if v is None:
        v = getattr(getattr(problem, "model", None), "n_release", None)
    return n if v is None else int(v)


def beam_search(problem: RouteProblem, settings: BeamSettings = BeamSettings(), seed=0,
                ref_point=None, callback: Optional[Callback] = None) -> RouteResult:
    """Beam search over release orders with per-leg search, then a MOPSO polish.

    Returns the non-dominated complete routes (sorted by F[:, 0]). ``seed``:
    int or Generator; the same seed gives the identical result. ``ref_point``
    (2,): hypervolume reference; if None it is fixed from the first batch of
    complete routes. The history holds one :class:`Progress` per batch, stage
    ``"beam level d/n"`` (hypervolume NaN before the last level) or
    ``"polish"``; ``extra['levels']`` the per-level counts, ``extra['source']``
    ``"beam"`` or ``"polish"`` per returned row.
    """
    s = settings
    rng = as_rng(seed)
    n = int(problem.n_satellites)
    k = leg_count(problem)
    lo, hi = np.asarray(problem.leg_lower, float), np.asarray(problem.leg_upper, float)
    integer = np.asarray(getattr(problem, "leg_integer", np.zeros(k, bool)), bool)
    n_levels = _n_release(problem, n)
    if not 1 <= n_levels <= n:
        raise ValueError("n_release must be in [1, n_satellites]")
    ev = _Evaluator(problem, _use_stack(problem, s.stack_states))
    run = _Run(problem, s, rng, n, k, lo, hi, integer, n_levels, ev, ref_point, callback)
    return run.go()


class _Run:
    """State of one beam_search call (kept small: levels, completion, polish, result)."""

    def __init__(self, problem, s, rng, n, k, lo, hi, integer, n_levels, ev, ref_point, callback):
        self.problem, self.s, self.rng, self.n, self.k = problem, s, rng, n, k
        self.lo, self.hi = lo, hi
        self.leg_var = Variables(lo, hi, integer) if k else None
        self.n_levels, self.ev, self.callback = n_levels, ev, callback
        self.ref = None if ref_point is None else np.asarray(ref_point, dtype=float)
        self.history: List[Progress] = []
        self.levels: list = []
        self.generation = 0
        self.cancelled = False

    # -- progress ---------------------------------------------------------------------------
    def _report(self, stage: str, front: np.ndarray, complete: bool, info: dict) -> None:
        if complete and self.ref is None and front.shape[0]:
            self.ref = default_ref_point(front)
        hv = front_hypervolume(front, self.ref) if complete else float("nan")
        prog = Progress(self.generation, self.ev.n_eval, int(front.shape[0]), hv, self.ev.n_failed,
                        stage, info)
        self.history.append(prog)
        self.generation += 1
        if self.callback is not None and self.callback(prog) is False:
            self.cancelled = True

    # -- driver -----------------------------------------------------------------------------
    def go(self) -> RouteResult:
        beam = [_Node((), np.zeros(0), np.zeros(2), self.problem.initial_state())]
        for d in range(1, self.n_levels + 1):
            last = d == self.n_levels
            cand = self._level(beam, d, last)
            if self.cancelled and not last:
                nodes = [cand[i] for i in self._beam_of(cand)] if cand else beam
                return self._finish(self._complete(nodes, self.s.completion_samples, random=True))
            beam = cand if last else [cand[i] for i in self._beam_of(cand)]
            if not beam:
                return self._finish([])
        F = np.array([b.F for b in beam]).reshape(-1, 2)
        keep = _select(F, self.s.archive_size, False, 0.0, self.rng)
        final = [beam[i] for i in keep]
        if self.n_levels < self.n:
            final = self._complete(final, 1, random=False)
        tags = ["beam"] * len(final)
        if not self.cancelled and self.s.polish_orders and self.k and final:
            final, tags = self._polish(final)
        return self._finish(final, tags)

    def _beam_of(self, cand: list) -> np.ndarray:
        F = np.array([c.F for c in cand]).reshape(-1, 2)
        keep = self._group_prune(cand, F)
        pick = _select(F[keep], self.s.width, self.s.stochastic, self.s.selection_pressure, self.rng)
        return keep[pick]

    @staticmethod
    def _group_prune(cand: list, F: np.ndarray) -> np.ndarray:
        """Indices of candidates not dominated within their (released set, last satellite)."""
        groups: dict = {}
        label = np.array([groups.setdefault((c.mask, c.order[-1]), len(groups)) for c in cand],
                         dtype=np.int64)
        return np.sort(grouped_non_dominated(label, F)[0])

    # -- one level ----------------------------------------------------------------------------
    def _level(self, beam: list, d: int, last: bool) -> list:
        s, k = self.s, self.k
        cp, cs = [], []
        for p, node in enumerate(beam):
            for j in range(self.n):
                if not node.mask >> j & 1:
                    cp.append(p)
                    cs.append(j)
        cp, cs = np.array(cp, dtype=np.int64), np.array(cs, dtype=np.int64)
        C = cp.size
        stage = f"beam level {d}/{self.n_levels}"
        L = s.leg_samples if k else 1
        rchild = np.repeat(np.arange(C), L)
        X = self.leg_var.sample(self.rng, rchild.size) if k else np.zeros((rchild.size, 0))
        F, st = self.ev.run(beam, cp[rchild], cs[rchild][:, None], X)
        level_eval = F.shape[0]
        self._report(stage, F[non_dominated(F)], last, {"level": d, "round": 0, "parents": len(beam),
                                                        "children": C})
        rounds = s.refine_rounds if k else 0
        for r in range(1, rounds + 1):
            if self.cancelled:
                break
            sigma = s.refine_sigma * s.refine_shrink ** (r - 1) * (self.hi - self.lo)
            # every child's non-dominated samples (a child without any: its first samples)
            rows, starts = grouped_non_dominated(rchild, F)
            count = np.diff(starts)
            first = np.arange(C) * L
            pick = np.floor(self.rng.random((C, s.refine_samples)) * np.where(count, count, L)[:, None])
            pick = pick.astype(np.int64)
            base = np.where(count[:, None] > 0, rows[np.minimum(starts[:-1, None] + pick, rows.size - 1)]
                            if rows.size else 0, first[:, None] + pick).reshape(-1)
            Xn = self.leg_var.clip(X[base] + self.rng.normal(size=(base.size, k)) * sigma)
            newc = rchild[base]
            Fn, stn = self.ev.run(beam, cp[newc], cs[newc][:, None], Xn)
            level_eval += Fn.shape[0]
            rchild = np.concatenate([rchild, newc])
            X, F, st = np.vstack([X, Xn]), np.vstack([F, Fn]), _join(st, stn)
            self._report(stage, F[non_dominated(F)], last, {"level": d, "round": r,
                                                            "parents": len(beam), "children": C})
        cand = []
        rows, starts = grouped_non_dominated(rchild, F)
        for c in range(C):
            nd = _thin(F, rows[starts[c]:starts[c + 1]], s.children_per_leg)
            par, j = beam[cp[c]], int(cs[c])
            for i in nd:
                state = st[i].copy() if isinstance(st, np.ndarray) else st[i]  # not a view of the batch
                cand.append(_Node(par.order + (j,), np.concatenate([par.legs, X[i]]), F[i].copy(),
                                  state, par.mask | (1 << j)))
        self.levels.append({"level": d, "parents": len(beam), "children": int(C),
                            "candidates": len(cand), "evaluations": int(level_eval)})
        return cand

    # -- completion of partial routes ---------------------------------------------------------
    def _complete(self, nodes: list, samples: int, random: bool) -> list:
        """Complete every node with the unreleased satellites in index order (one batch)."""
        todo = [p for p, b in enumerate(nodes) if len(b.order) < self.n]
        done = [b for b in nodes if len(b.order) == self.n]
        if not todo:
            return done
        m = self.n - len(nodes[todo[0]].order)  # every node of a beam has the same depth
        reps = samples if (random and self.k) else 1
        pidx = np.repeat(np.array(todo, dtype=np.int64), reps)
        block = np.array([[j for j in range(self.n) if not nodes[p].mask >> j & 1] for p in pidx],
                         dtype=np.int64).reshape(pidx.size, m)
        if not self.k:
            legs = np.zeros((pidx.size, 0))
        elif random:
            legs = Variables(np.tile(self.lo, m), np.tile(self.hi, m),
                             np.tile(self.leg_var.integer, m)).sample(self.rng, pidx.size)
        else:
            mid = self.leg_var.clip((0.5 * (self.lo + self.hi))[None, :])[0]
            legs = np.tile(mid, (pidx.size, m))
        F, st = self.ev.run(nodes, pidx, block, legs)
        out = list(done)
        for i, p in enumerate(pidx):
            if np.isfinite(F[i]).all():
                b = nodes[p]
                out.append(_Node(b.order + tuple(int(x) for x in block[i]),
                                 np.concatenate([b.legs, legs[i]]), F[i].copy(), st[i],
                                 (1 << self.n) - 1))
        front = np.array([b.F for b in out]).reshape(-1, 2)
        self._report("completion", front[non_dominated(front)], True, {"routes": len(out)})
        return out

    # -- polish ---------------------------------------------------------------------------------
    def _polish(self, final: list):
        s, n, k = self.s, self.n, self.k
        F = np.array([b.F for b in final])
        orders, seen = _polish_orders(final, F, s.polish_orders)
        var = Variables(np.tile(self.lo, n), np.tile(self.hi, n), np.tile(self.leg_var.integer, n))
        swarms = [Swarm(var, s.polish, child_rng(self.rng),
                        x0=np.array([final[i].legs for i in seen[o]])) for o in orders]
        state0 = self.problem.initial_state()
        O = np.array(orders, dtype=np.int64)
        root = [_Node((), np.zeros(0), np.zeros(2), state0)]
        while not swarms[0].done and not self.cancelled:
            Xs = [sw.ask() for sw in swarms]
            rows = np.repeat(np.arange(len(orders)), [x.shape[0] for x in Xs])
            Fp, st = self.ev.run(root, np.zeros(rows.size, np.int64), O[rows], np.vstack(Xs))
            start = 0
            for sw, x in zip(swarms, Xs):
                stop = start + x.shape[0]
                sw.tell(Fp[start:stop], payload=st[start:stop])
                start = stop
            allF = np.vstack([F] + [sw.repository.F for sw in swarms])
            self._report("polish", allF[non_dominated(allF)], True,
                         {"orders": len(orders), "generation": swarms[0].generation})
        nodes, tags = list(final), ["beam"] * len(final)
        for o, sw in zip(orders, swarms):
            rep = sw.repository
            for i in range(len(rep)):
                nodes.append(_Node(o, rep.X[i].copy(), rep.F[i].copy(), rep.payload[i], (1 << n) - 1))
                tags.append("polish")
        return nodes, tags

    # -- result ---------------------------------------------------------------------------------
    def _finish(self, nodes: list, tags: Optional[list] = None) -> RouteResult:
        n, k = self.n, self.k
        if tags is None:
            tags = ["beam"] * len(nodes)
        F = np.array([b.F for b in nodes], dtype=float).reshape(-1, 2)
        keep = non_dominated(F)
        nodes = [nodes[i] for i in keep]
        tags = [tags[i] for i in keep]
        m = len(nodes)
        orders = np.array([b.order for b in nodes], dtype=np.int64).reshape(m, n)
        legs = np.array([b.legs for b in nodes], dtype=float).reshape(m, n * k)
        F = F[keep].reshape(m, 2)
        extra = {"n_failed": self.ev.n_failed, "levels": self.levels, "source": tags}
        return RouteResult(np.hstack([orders.astype(float), legs]), F, self.history, self.ev.n_eval,
                           self.cancelled, self.ref, extra, orders=orders, leg_vars=legs,
                           states=[b.state for b in nodes])


__all__ = ["BeamSettings", "beam_search", "beam_evaluation_bound"]
