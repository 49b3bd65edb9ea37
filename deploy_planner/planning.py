"""Planning runs: manifest + constraints -> Pareto front of :class:`~deploy_planner.model.Plan`.

:func:`plan` builds the route problem (:mod:`deploy_planner.routing.problem`),
picks the optimiser named in ``constraints.optimiser["algorithm"]``
(``mopso``: one MOPSO over the full order rank and all leg variables, seed 000
§2.1.2; ``hybrid``: seed 000 Algorithm 1; ``paco``: seed 001), runs it with a
progress callback and returns the front's plans with a run summary.

Scenario files (``scenarios/*.yaml``) hold the two wire documents side by side::

    manifest:    {schema: manifest@1, ...}       # msg_adapters manifest@1
    constraints: {schema: constraints@1, ...}    # msg_adapters constraints@1

and are decoded with :mod:`msg_adapters` (the same validation as on the wire).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, List, Optional, Tuple

import numpy as np

from .model import Constraints, Manifest, ModelError, Plan
from .optimise import (BranchAndBoundSettings, MopsoSettings, PacoSettings, Progress,
                       branch_and_bound, mopso, paco)
from .optimise.encoding import BlockEncoding
from .routing.problem import DeploymentProblem, build_plans_and_states
from .routing.route import RouteModel

ALGORITHMS = ("mopso", "hybrid", "paco")


@dataclass
class RunInfo:
    """Summary of a planning run."""

    algorithm: str
    seed: int
    n_evaluations: int
    wall_time_s: float
    cancelled: bool
    history: list = field(default_factory=list)
    leg_variables: list = field(default_factory=list)
    settings: dict = field(default_factory=dict)
    total_dv: list = field(default_factory=list)
    #: leg-model calls during the optimisation (RouteModel.counters; "lambert" = Lambert solves)
    counters: dict = field(default_factory=dict)


def load_scenario(path) -> Tuple[Manifest, Constraints]:
    """(Manifest, Constraints) of a scenario YAML (module docstring), via msg_adapters."""
    from msg_adapters import decode_tree, parse_yaml

    tree = parse_yaml(Path(path).read_text(encoding="utf-8"))
    if not isinstance(tree, dict) or "manifest" not in tree:
        raise ValueError(f"{path}: a scenario needs a 'manifest' (and optionally 'constraints') mapping")
    manifest = decode_tree(tree["manifest"], "manifest")
    cdoc = tree.get("constraints") or {"schema": "constraints@1"}
    constraints = decode_tree(cdoc, "constraints")
    return manifest, constraints


def _mopso_settings(d: dict, default: MopsoSettings = MopsoSettings()) -> MopsoSettings:
    keys = ("n_particles", "n_generations", "repository_size", "n_div", "inertia", "c1", "c2",
            "mutation_rate", "max_velocity")
    kw = {k: d[k] for k in keys if k in d}
    for k in ("n_particles", "n_generations", "repository_size", "n_div"):
        if k in kw:
            kw[k] = int(kw[k])
    return MopsoSettings(**{**default.__dict__, **kw})


def optimiser_settings(opt: dict):
    """(algorithm, settings object) from the free-form optimiser dict."""
    algo = str(opt.get("algorithm", "hybrid"))
    if algo not in ALGORITHMS:
        raise ModelError("optimiser.algorithm", f"must be one of {ALGORITHMS}, got {algo!r}")
    if algo == "mopso":
        return algo, _mopso_settings(dict(opt.get("mopso", {})))
    if algo == "hybrid":
        h = dict(opt.get("hybrid", {}))
        base = BranchAndBoundSettings()
        return algo, BranchAndBoundSettings(
            r=int(h.get("r", base.r)),
            n_particles=tuple(int(x) for x in h.get("n_particles", base.n_particles)),
            n_generations=tuple(int(x) for x in h.get("n_generations", base.n_generations)),
            r_perc=float(h.get("r_perc", base.r_perc)),
            max_branches=h.get("max_branches", base.max_branches),
            mopso=_mopso_settings(h.get("mopso", {})))
    p = dict(opt.get("paco", {}))
    base = PacoSettings()
    limits = tuple(p.get("limits", (None, None)))
    return algo, PacoSettings(
        n_ants=int(p.get("n_ants", base.n_ants)), n_generations=int(p.get("n_generations", base.n_generations)),
        k=int(p.get("k", base.k)), alpha=float(p.get("alpha", base.alpha)), beta=float(p.get("beta", base.beta)),
        inner=_mopso_settings(p.get("inner", {}), base.inner), limits=limits,
        start_node=p.get("start_node"), warm_start=bool(p.get("warm_start", True)))


ProgressCallback = Callable[[Progress], Optional[bool]]


def plan(manifest: Manifest, constraints: Optional[Constraints] = None, seed: int = 0,
         progress: Optional[ProgressCallback] = None,
         wrap_problem: Optional[Callable] = None) -> Tuple[List[Plan], RunInfo]:
    """Optimise the release order and legs; return the front's plans (by propellant) and run info.

    ``progress(Progress)`` is called after every generation; returning False cancels
    the run (the front found so far is returned, ``RunInfo.cancelled`` set).
    ``wrap_problem(DeploymentProblem) -> problem`` (optional) replaces the problem the
    optimiser evaluates through (``evaluate`` / ``evaluate_partial``), e.g. by one that
    sends the batches to remote evaluators (deploy_planner.nodes.remote); it must return
    the same objectives.
    """
    constraints = constraints or Constraints()
    model = RouteModel(manifest, constraints)
    problem = DeploymentProblem(model)
    if wrap_problem is not None:
        problem = wrap_problem(problem)
    algo, settings = optimiser_settings(constraints.optimiser)
    t0 = time.perf_counter()
    if algo == "mopso":
        enc = BlockEncoding(np.arange(model.N), model.N, model.leg_lower, model.leg_upper,
                            model.leg_integer)

        def evaluate(X):
            orders, legs = enc.decode(X)
            return problem.evaluate(orders, legs)

        res = mopso(evaluate, enc.variables, settings, seed=seed, callback=progress)
        orders, legs = enc.decode(res.X) if res.X.shape[0] else (np.zeros((0, model.N), int),
                                                                  np.zeros((0, model.N * model.k)))
        history, n_eval, cancelled = res.history, res.n_evaluations, res.cancelled
    else:
        fn = branch_and_bound if algo == "hybrid" else paco
        if algo == "paco":
            lim = list(settings.limits)
            if lim[0] is None and np.isfinite(model.prop_limit):
                lim[0] = float(model.prop_limit)
            if lim[1] is None and np.isfinite(model.max_days):
                lim[1] = float(model.max_days)
            from dataclasses import replace
            settings = replace(settings, limits=tuple(lim))
        res = fn(problem, settings, seed=seed, callback=progress)
        if algo == "paco" and res.extra.get("archive") is not None:
            arch = res.extra["archive"]
            orders, legs = _archive_rows(arch, res)
        else:
            orders, legs = res.orders, res.leg_vars
        history, n_eval, cancelled = res.history, res.n_evaluations, res.cancelled
    wall = time.perf_counter() - t0
    counters = dict(model.counters)
    orders, legs = _unique_routes(model, orders, legs)
    plans, S = build_plans_and_states(model, orders, legs) if len(orders) else ([], None)
    idx = sorted(range(len(plans)), key=lambda q: (plans[q].propellant, plans[q].duration))
    plans = [plans[q] for q in idx]
    S = S[idx] if plans else None
    info = RunInfo(algorithm=algo, seed=int(seed), n_evaluations=int(n_eval), wall_time_s=wall,
                   cancelled=bool(cancelled), history=list(history), leg_variables=list(model.free),
                   settings=dict(constraints.optimiser),
                   total_dv=[float(x) for x in S[:, model.layout.DV]] if plans else [],
                   counters=counters)
    return plans, info


def _unique_routes(model: RouteModel, orders, legs):
    """Drop repeated routes: same released satellites in the same order with the same leg
    variables (with n of N, orders that differ only after the n-th satellite are one route)."""
    orders = np.asarray(orders, dtype=np.int64).reshape(-1, model.N)
    legs = np.asarray(legs, dtype=float).reshape(orders.shape[0], -1)
    n, k = model.n_release, model.k
    seen, keep = set(), []
    for q in range(orders.shape[0]):
        key = (tuple(orders[q, :n]), tuple(np.round(legs[q, :n * k], 12)))
        if key not in seen:
            seen.add(key)
            keep.append(q)
    return orders[keep], legs[keep]


def _archive_rows(arch, res):
    """Orders and leg variables of P-ACO's archive (the better front to publish)."""
    if isinstance(arch, dict):
        return np.asarray(arch["orders"]), np.asarray(arch["leg_vars"])
    orders, legs = arch[0], arch[1]
    return np.asarray(orders), np.asarray(legs)


__all__ = ["ALGORITHMS", "RunInfo", "load_scenario", "optimiser_settings", "plan"]
