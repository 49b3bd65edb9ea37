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

import math
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, List, Optional, Tuple

import numpy as np

from .astro.epochs import iso_to_jd
from .model import Constraints, Manifest, ModelError, Plan
from .optimise import (BranchAndBoundSettings, MopsoSettings, PacoSettings, Progress,
                       branch_and_bound, mopso, paco)
from .optimise.beam import BeamSettings, beam_evaluation_bound, beam_search
from .optimise.budget import Budget, BudgetGuard
from .optimise.portfolio import TURNS, PortfolioSettings, portfolio
from .optimise.encoding import BlockEncoding
from .routing import legs as _legs
from .routing.problem import DeploymentProblem, build_plans_and_states
from .routing.route import LEG_VARIABLES, OBJECTIVES, RouteModel, RouteSettings
from .transfers.phasing import MODELS as PHASING_MODELS

ALGORITHMS = ("auto", "mopso", "hybrid", "paco", "beam")
#: The algorithm of a constraints document that names none.
DEFAULT_ALGORITHM = "auto"

# -- limits (docs/optimisers.md "Budgets", docs/wire_formats.md constraints@1) ----------------
#: Most particles of one MOPSO swarm (also per branch-and-bound level and P-ACO inner swarm).
MAX_PARTICLES = 10_000
#: Most generations of one MOPSO swarm or of the P-ACO outer loop.
MAX_GENERATIONS = 100_000
#: Most P-ACO ants per generation.
MAX_ANTS = 10_000
#: Largest MOPSO repository, and most hypercube divisions per objective.
MAX_REPOSITORY = 10_000
MAX_N_DIV = 1_000
#: Largest branch-and-bound ``max_branches``.
MAX_BRANCHES = 10_000
#: Most route evaluations one run may make (an upper bound computed before it starts).
MAX_EVALUATIONS = 1_000_000
#: Longest wall-time budget of one run (optimiser.budget.wall_s): one day.
MAX_WALL_S = 86_400.0
#: Most complete Lambert revolutions tried per impulsive leg (each adds two solves).
MAX_LAMBERT_REVS = 20
#: Most threads for a population's shape-based legs.
MAX_WORKERS = 256
#: Longest leg variable in days (coast, launch, times of flight in days): 100 years.
MAX_LEG_DAYS = 36525.0
#: Start epochs accepted: from EPOCH_MIN (included) to EPOCH_MAX (excluded), UTC. The Sun,
#: sidereal-time and eclipse models are series about J2000 meant for epochs near it.
EPOCH_MIN = "1900-01-01T00:00:00Z"
EPOCH_MAX = "2200-01-01T00:00:00Z"
#: Latest epoch a plan may reach (a route ending later cannot be dated and is dropped).
_LAST_JD = iso_to_jd("9999-12-30T00:00:00Z")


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
    #: routes of the front dropped because their mission would end after year 9999 (undatable)
    n_undatable: int = 0
    #: the run's budget (optimiser.budget: wall_s [s], evaluations), {} when unlimited
    budget: dict = field(default_factory=dict)
    #: why the run stopped before its settings' end: "wall_s" or "evaluations" (budget spent),
    #: "cancelled" (the progress callback said stop), None (ran to the end of its settings)
    stopped_by: Optional[str] = None


def load_scenario(path) -> Tuple[Manifest, Constraints]:
    """(Manifest, Constraints) of a scenario YAML (module docstring), via msg_adapters."""
    from msg_adapters import decode_tree, parse_yaml

    from msg_adapters import DecodeError
    from msg_adapters.errors import format_path

    tree = parse_yaml(Path(path).read_text(encoding="utf-8"))
    if not isinstance(tree, dict) or "manifest" not in tree:
        raise ValueError(f"{path}: a scenario needs a 'manifest' (and optionally 'constraints') mapping")
    extra = sorted(str(k) for k in tree if k not in ("manifest", "constraints"))
    if extra:
        raise DecodeError(format_path([extra[0]]), "unknown field of a scenario; known: constraints, manifest")
    manifest = decode_tree(tree["manifest"], "manifest")
    cdoc = tree.get("constraints") or {"schema": "constraints@1"}
    constraints = decode_tree(cdoc, "constraints")
    return manifest, constraints


#: Optimiser keys that choose and tune the search (not the route model): dropped in
#: operational mode.
SEARCH_KEYS = ("algorithm", "mopso", "hybrid", "paco", "beam", "auto", "budget")


def operational(constraints: Constraints, wall_s: Optional[float] = None) -> Constraints:
    """``constraints`` with the search settings replaced by the operator default: the
    portfolio (``auto``) with the default budget, or ``wall_s`` seconds. Scenario files keep
    the seeds' settings (the validation mode, reproducible); this is the mode an operator uses.
    The route model's settings (leg variables, fidelity, objective, ...) are kept."""
    from dataclasses import replace

    opt = {k: v for k, v in constraints.optimiser.items() if k not in SEARCH_KEYS}
    opt["algorithm"] = "auto"
    if wall_s is not None:
        opt["budget"] = {"wall_s": float(wall_s)}
    check_optimiser(opt)
    return replace(constraints, optimiser=opt)


def _mopso_settings(d: dict, default: MopsoSettings = MopsoSettings()) -> MopsoSettings:
    keys = ("n_particles", "n_generations", "repository_size", "n_div", "inertia", "c1", "c2",
            "mutation_rate", "max_velocity")
    kw = {k: d[k] for k in keys if k in d}
    for k in ("n_particles", "n_generations", "repository_size", "n_div"):
        if k in kw:
            kw[k] = int(kw[k])
    return MopsoSettings(**{**default.__dict__, **kw})


def optimiser_settings(opt: dict):
    """(algorithm, settings object) from the optimiser dict (checked by :func:`check_optimiser`).

    Raises ModelError (``document="constraints"``) naming the field of a bad setting.
    """
    check_optimiser(opt)
    algo = str(opt.get("algorithm", DEFAULT_ALGORITHM))
    return algo, _settings(algo, opt)


def _beam_settings(d: dict) -> BeamSettings:
    base = BeamSettings()
    kw = {k: d[k] for k in _BEAM_KEYS if k in d}
    if "polish" in d:
        kw["polish"] = _mopso_settings(d["polish"], base.polish)
    return BeamSettings(**{**{f: getattr(base, f) for f in _BEAM_KEYS + ("polish",)}, **kw})


def _settings(algo: str, opt: dict):
    if algo == "auto":
        a, base = dict(opt.get("auto", {})), PortfolioSettings()
        return PortfolioSettings(
            beam=_beam_settings(dict(opt.get("beam", {}))),
            mopso=_mopso_settings(opt["mopso"], base.mopso) if "mopso" in opt else base.mopso,
            paco=_settings("paco", opt) if "paco" in opt else base.paco,
            hybrid=_settings("hybrid", opt) if "hybrid" in opt else base.hybrid,
            first_share=float(a.get("first_share", base.first_share)), share=float(a.get("share", base.share)),
            final_share=float(a.get("final_share", base.final_share)),
            max_width_factor=int(a.get("max_width_factor", base.max_width_factor)),
            optimisers=tuple(a.get("optimisers", base.optimisers)))
    if algo == "beam":
        return _beam_settings(dict(opt.get("beam", {})))
    if algo == "mopso":
        return _mopso_settings(dict(opt.get("mopso", {})))
    if algo == "hybrid":
        h = dict(opt.get("hybrid", {}))
        base = BranchAndBoundSettings()
        return BranchAndBoundSettings(
            r=int(h.get("r", base.r)),
            n_particles=tuple(int(x) for x in h.get("n_particles", base.n_particles)),
            n_generations=tuple(int(x) for x in h.get("n_generations", base.n_generations)),
            r_perc=float(h.get("r_perc", base.r_perc)),
            max_branches=h.get("max_branches", base.max_branches),
            mopso=_mopso_settings(h.get("mopso", {})))
    p = dict(opt.get("paco", {}))
    base = PacoSettings()
    limits = tuple(p.get("limits", (None, None)))
    return PacoSettings(
        n_ants=int(p.get("n_ants", base.n_ants)), n_generations=int(p.get("n_generations", base.n_generations)),
        k=int(p.get("k", base.k)), alpha=float(p.get("alpha", base.alpha)), beta=float(p.get("beta", base.beta)),
        inner=_mopso_settings(p.get("inner", {}), base.inner), limits=limits,
        start_node=p.get("start_node"), warm_start=bool(p.get("warm_start", True)))


# -- checking the optimiser settings -----------------------------------------------------------
# A rule is a tuple: ("int", lo, hi), ("num", lo, hi, lo_open), ("bool",), ("enum", values),
# ("obj", {key: rule}), ("list", rule, min_items, max_items), ("bounds", lo, hi) (a number or
# [lower, upper]); ("null", rule) also accepts null. Bounds are inclusive unless lo_open.

def _int(lo, hi):
    return ("int", lo, hi)


def _num(lo, hi=math.inf, lo_open=False):
    return ("num", lo, hi, lo_open)


def _null(rule):
    return ("null", rule)


_BOOL = ("bool",)

_MOPSO = ("obj", {
    "n_particles": _int(1, MAX_PARTICLES),
    "n_generations": _int(0, MAX_GENERATIONS),
    "repository_size": _int(1, MAX_REPOSITORY),
    "n_div": _int(1, MAX_N_DIV),
    "inertia": _num(0.0, 10.0),
    "c1": _num(0.0, 10.0),
    "c2": _num(0.0, 10.0),
    "mutation_rate": _num(0.0, 1.0),
    "max_velocity": _null(_num(0.0, lo_open=True)),
})

_BEAM_KEYS = ("width", "leg_samples", "refine_rounds", "refine_samples", "refine_sigma", "refine_shrink",
              "children_per_leg", "stochastic", "selection_pressure", "archive_size",
              "completion_samples", "polish_orders")
_BEAM = ("obj", {
    "width": _int(1, 10_000), "leg_samples": _int(1, 10_000), "refine_rounds": _int(0, 100),
    "refine_samples": _int(1, 10_000), "refine_sigma": ("num", 0.0, 1.0, True),
    "refine_shrink": ("num", 0.0, 1.0, True), "children_per_leg": _int(1, 1000), "stochastic": ("bool",),
    "selection_pressure": _num(0.0, 100.0), "archive_size": _int(1, MAX_REPOSITORY),
    "completion_samples": _int(1, 10_000), "polish_orders": _int(0, 1000), "polish": _MOPSO,
})
assert set(_BEAM[1]) == set(_BEAM_KEYS) | {"polish"}

_LEG_BOUNDS = {"a_d": ("bounds", 0.0, 1.0e4), "i_d": ("bounds", 0.0, 180.0),
               "tof1": ("bounds", 0.0, MAX_LEG_DAYS), "tof2": ("bounds", 0.0, MAX_LEG_DAYS),
               "sweep": ("bounds", 0.0, 360.0), "coast": ("bounds", 0.0, MAX_LEG_DAYS),
               "launch": ("bounds", 0.0, MAX_LEG_DAYS)}
assert set(_LEG_BOUNDS) == set(LEG_VARIABLES)

#: The optimiser object of constraints@1: every key it may hold, and its rule.
OPTIMISER_RULES = ("obj", {
    "algorithm": ("enum", ALGORITHMS),
    "seed": _int(0, 2 ** 53),
    "budget": _null(("obj", {"wall_s": _null(_num(0.0, MAX_WALL_S, lo_open=True)),
                             "evaluations": _null(_int(1, MAX_EVALUATIONS))})),
    "mopso": _MOPSO,
    "beam": _BEAM,
    "auto": ("obj", {"first_share": ("num", 0.0, 1.0, True), "share": ("num", 0.0, 1.0, True),
                     "final_share": ("num", 0.0, 0.9, False),
                     "max_width_factor": _int(1, 1024),
                     "optimisers": ("list", ("enum", TURNS), 0, len(TURNS))}),
    "hybrid": ("obj", {
        "r": _int(1, 1000),
        "n_particles": ("list", _int(1, MAX_PARTICLES), 1, 1000),
        "n_generations": ("list", _int(0, MAX_GENERATIONS), 1, 1000),
        "r_perc": _num(0.0),
        "max_branches": _null(_int(1, MAX_BRANCHES)),
        "mopso": _MOPSO,
    }),
    "paco": ("obj", {
        "n_ants": _int(1, MAX_ANTS),
        "n_generations": _int(1, MAX_GENERATIONS),
        "k": _int(1, 1000),
        "alpha": _num(0.0, 100.0),
        "beta": _num(0.0, 100.0),
        "inner": _MOPSO,
        "limits": ("list", _null(_num(0.0, lo_open=True)), 2, 2),
        "start_node": _null(_int(0, 999)),
        "warm_start": _BOOL,
    }),
    "leg_variables": ("obj", _LEG_BOUNDS),
    "tof_unit": ("enum", ("period", "day")),
    "exploit_j2": _BOOL,
    "raan_tol_deg": _num(0.0, 180.0),
    "phasing": ("obj", {"f_bound": _null(("num", 0.0, 1.0, True)),
                        "model": _null(("enum", tuple(PHASING_MODELS)))}),
    "r_min_km": _null(_num(0.0, lo_open=True)),
    "same_orbit_tol": _num(0.0, 1.0),
    "start_on_first_orbit": _BOOL,
    "low_thrust": ("obj", {"fidelity": ("enum", tuple(_legs.LT_FIDELITIES)),
                           "n_nodes": _int(8, 10_000),
                           "gravity_loss_pct": _null(_num(0.0, 100.0))}),
    "workers": _int(1, MAX_WORKERS),
    "n_release": _null(_int(1, 1000)),
    "launch_vinf_kms": _num(0.0, 100.0),
    "allow_hyperbolic": _null(_BOOL),
    "objective": ("enum", OBJECTIVES),
    "lambert_max_revs": _int(0, MAX_LAMBERT_REVS),
})

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def field_path(base: str, key) -> str:
    """``base`` with a key (``.name``, or ``["odd key"]``) or an index (``[3]``) appended."""
    import json

    if isinstance(key, int):
        return f"{base}[{key}]"
    if _IDENT.match(key):
        return f"{base}.{key}" if base else key
    return f"{base}[{json.dumps(key)}]"


def _fail(path: str, reason: str):
    raise ModelError(path, reason, "constraints")


def _describe(value) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return f"{value!r}"
    if isinstance(value, str):
        return repr(value[:40])
    if isinstance(value, (list, tuple)):
        return "a list"
    return "an object" if isinstance(value, dict) else type(value).__name__


def _is_int(x) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def _is_num(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _range_words(lo, hi, lo_open=False) -> str:
    low = f"> {lo:g}" if lo_open else f">= {lo:g}"
    return low if hi == math.inf else f"{low} and <= {hi:g}"


def _check(path: str, value, rule) -> None:
    kind = rule[0]
    if kind == "null":
        if value is not None:
            _check(path, value, rule[1])
        return
    if kind == "int":
        lo, hi = rule[1], rule[2]
        if not _is_int(value) or not lo <= value <= hi:
            _fail(path, f"must be an integer from {lo} to {hi}, got {_describe(value)}")
    elif kind == "num":
        lo, hi, lo_open = rule[1], rule[2], rule[3]
        ok = _is_num(value) and math.isfinite(value) and (value > lo if lo_open else value >= lo) \
            and value <= hi
        if not ok:
            _fail(path, f"must be a number {_range_words(lo, hi, lo_open)}, got {_describe(value)}")
    elif kind == "bool":
        if not isinstance(value, bool):
            _fail(path, f"must be true or false, got {_describe(value)}")
    elif kind == "enum":
        if not isinstance(value, str) or value not in rule[1]:
            _fail(path, f"must be one of {', '.join(rule[1])}; got {_describe(value)}")
    elif kind == "list":
        item, n_min, n_max = rule[1], rule[2], rule[3]
        count = f"{n_min}" if n_min == n_max else f"{n_min} to {n_max}"
        if not isinstance(value, (list, tuple)):
            _fail(path, f"must be a list of {count} items, got {_describe(value)}")
        if not n_min <= len(value) <= n_max:
            _fail(path, f"must hold {count} items, got {len(value)}")
        for k, v in enumerate(value):
            _check(field_path(path, k), v, item)
    elif kind == "bounds":
        lo, hi = rule[1], rule[2]
        pair = [value, value] if _is_num(value) else value
        if not isinstance(pair, (list, tuple)) or len(pair) != 2:
            _fail(path, f"must be [lower, upper] or one number, got {_describe(value)}")
        for k, v in enumerate(pair):
            if not (_is_num(v) and math.isfinite(v) and lo <= v <= hi):
                where = path if pair is not value else field_path(path, k)
                _fail(where, f"must be a number >= {lo:g} and <= {hi:g}, got {_describe(v)}")
        if pair[0] > pair[1]:
            _fail(path, f"lower bound {pair[0]:g} is above the upper bound {pair[1]:g}")
    elif kind == "obj":
        if not isinstance(value, dict):
            _fail(path, f"must be an object, got {_describe(value)}")
        spec = rule[1]
        for key in value:
            if key not in spec:
                _fail(field_path(path, key), f"unknown field; known: {', '.join(sorted(spec))}")
        for key, sub in spec.items():
            if key in value:
                _check(field_path(path, key), value[key], sub)


def check_optimiser(opt: dict) -> None:
    """Check ``Constraints.optimiser`` without a manifest: every key known, every value of its
    type and within its range (OPTIMISER_RULES), the settings consistent, and the run's
    evaluations within MAX_EVALUATIONS where that does not depend on the manifest.

    Raises ModelError(field, reason, "constraints"); ``field`` is e.g.
    ``optimiser.mopso.n_particles``.
    """
    _check("optimiser", opt, OPTIMISER_RULES)
    algo = opt.get("algorithm", DEFAULT_ALGORITHM)
    try:
        settings = _settings(algo, opt)
        RouteSettings.from_optimiser(opt)
    except ModelError as exc:
        raise ModelError(exc.field, exc.reason, "constraints") from None
    except (TypeError, ValueError) as exc:
        raise ModelError(f"optimiser.{algo}", str(exc), "constraints") from None
    if run_budget(opt).limited:  # the budget bounds the run, whatever its settings would make
        return
    n = evaluation_budget(algo, settings, None)
    if n > MAX_EVALUATIONS:
        _fail(f"optimiser.{algo}", _budget_words(algo, n))


def run_budget(opt: dict) -> Budget:
    """The run's :class:`Budget` from ``optimiser.budget`` (checked by :func:`check_optimiser`)."""
    b = opt.get("budget") or {}
    wall, evals = b.get("wall_s"), b.get("evaluations")
    return Budget(wall_s=None if wall is None else float(wall),
                  evaluations=None if evals is None else int(evals))


def evaluation_budget(algo: str, settings, n_release: Optional[int],
                      n_satellites: Optional[int] = None) -> int:
    """Most route evaluations a run of these settings makes (an upper bound).

    MOPSO: n_particles (n_generations + 1). P-ACO: n_generations n_ants times the inner
    swarm's. Branch-and-bound: per level j, branches B_j times n_particles_j
    (n_generations_j + 1), with B_1 = 1 and B_(j+1) at most max_branches and at most the
    level's evaluations; over ceil(n_release / r) levels, or the first level alone when
    ``n_release`` is None (no manifest yet). Beam search: ``beam_evaluation_bound`` for
    ``n_satellites`` (default ``n_release``; 1 without a manifest). ``auto``: 0, its budget
    bounds it.
    """
    if algo == "mopso":
        return settings.n_particles * (settings.n_generations + 1)
    if algo == "beam":
        if n_release is None:
            return beam_evaluation_bound(settings, 1)
        n_sat = n_release if n_satellites is None else n_satellites
        return beam_evaluation_bound(settings, n_sat, min(n_release, n_sat))
    if algo == "auto":
        return 0  # always bounded by its budget (default_budget when none is given)
    if algo == "paco":
        inner = settings.inner
        return settings.n_generations * settings.n_ants * inner.n_particles * (inner.n_generations + 1)
    levels = 1 if n_release is None else max(1, math.ceil(n_release / settings.r))
    total, branches = 0, 1
    cap = math.inf if settings.max_branches is None else settings.max_branches
    for j in range(levels):
        s = settings.for_iteration(j)
        e = branches * s.n_particles * (s.n_generations + 1)
        total += e
        if total > MAX_EVALUATIONS:
            return total
        branches = min(cap, e)
    return int(total)


def _budget_words(algo: str, n: int) -> str:
    what = {"mopso": "n_particles x (n_generations + 1)",
            "beam": "per level: width x satellites left x (leg_samples + refine_rounds x refine_samples), "
                    "and the polish",
            "paco": "n_generations x n_ants x inner n_particles x (inner n_generations + 1)",
            "hybrid": "per level: branches x n_particles x (n_generations + 1)"}[algo]
    return (f"the run would make up to {n} route evaluations ({what}); the limit is "
            f"{MAX_EVALUATIONS}")


def check_inputs(manifest: Manifest, constraints: Constraints) -> None:
    """Check what a constraints document can only get wrong for a given manifest, and the
    manifest's start epoch (EPOCH_MIN <= start < EPOCH_MAX); :func:`plan` calls it first.

    Raises ModelError whose ``document`` says which document is at fault.
    """
    jd = manifest.start_jd
    if not iso_to_jd(EPOCH_MIN) <= jd < iso_to_jd(EPOCH_MAX):
        raise ModelError("start_epoch", f"must be from {EPOCH_MIN} to before {EPOCH_MAX}, got "
                         f"{manifest.start_epoch}", "manifest")
    opt = constraints.optimiser
    check_optimiser(opt)
    n = len(manifest.satellites)
    body = manifest.central_body
    ad = opt.get("leg_variables", {}).get("a_d")
    if ad is not None:
        lo = float(ad if _is_num(ad) else ad[0])
        if lo * body.du <= body.radius:
            _fail("optimiser.leg_variables.a_d",
                  f"lower bound {lo:g} DU ({lo * body.du:.1f} km) is not above the {body.name}'s "
                  f"surface ({body.radius:.1f} km, {body.radius / body.du:.6g} DU)")
    n_release = opt.get("n_release")
    if n_release is not None and n_release > n:
        _fail("optimiser.n_release", f"must be at most the manifest's {n} satellites, got {n_release}")
    start = opt.get("paco", {}).get("start_node")
    if start is not None and start >= n:
        _fail("optimiser.paco.start_node", f"must be a satellite index from 0 to {n - 1} "
              f"(the manifest has {n} satellites), got {start}")
    ids = {s.id for s in manifest.satellites}
    for sid in constraints.max_release_days:
        if sid not in ids:
            _fail(field_path("max_release_days", sid), "no satellite of the manifest has this id")
    algo = opt.get("algorithm", DEFAULT_ALGORITHM)
    total = evaluation_budget(algo, _settings(algo, opt), n if n_release is None else n_release, n)
    if total > MAX_EVALUATIONS and not run_budget(opt).limited:
        _fail(f"optimiser.{algo}", _budget_words(algo, total) + f" for {n} satellites")


def _document_of(field_name: str) -> str:
    """Which wire document a domain field path of plan()'s inputs belongs to."""
    head = re.split(r"[.\[]", field_name, 1)[0]
    return "constraints" if head in ("optimiser", "max_mission_days", "max_release_days",
                                     "propellant_budget", "penalty_factor") else "manifest"


ProgressCallback = Callable[[Progress], Optional[bool]]


#: Shortest interval between two interim fronts handed to ``plan(on_front=...)`` [s].
FRONT_PERIOD_S = 2.0

FrontCallback = Callable[[List[Plan], Progress], None]


class _InterimFronts:
    """The fronts handed out during a run (``plan(on_front=...)``), at most one per ``period_s``.

    Keeps the non-dominated union of every route it handed out, so that the final front can be
    merged with it: the final front then weakly dominates every interim one (an optimiser's
    archive may drop a point by crowding after it was published).
    """

    def __init__(self, model: RouteModel, on_front: FrontCallback, period_s: float, decode=None):
        self.model, self.on_front, self.period_s, self.decode = model, on_front, period_s, decode
        self.last = -math.inf
        self.orders = np.zeros((0, model.N), np.int64)
        self.legs = np.zeros((0, model.N * model.k))
        self.n_published = 0

    def __call__(self, p: Progress) -> None:
        now = time.monotonic()
        if p.front is None or now - self.last < self.period_s:
            return
        rows = p.front()
        orders, legs = self.decode(rows[0]) if self.decode is not None else rows[:2]
        if not len(orders):
            return
        self.last = now
        counters = dict(self.model.counters)  # they count the optimisation's leg-model calls
        try:
            plans, orders, legs = _front_plans(self.model, np.vstack([self.orders, orders]),
                                               np.vstack([self.legs, legs]))
        finally:
            self.model.counters.clear()
            self.model.counters.update(counters)
        self.orders, self.legs = orders, legs
        self.n_published += 1
        self.on_front(plans, p)


def _front_plans(model: RouteModel, orders, legs):
    """(plans sorted by propellant, orders, legs) of the non-dominated distinct datable routes
    (one evaluation, with records)."""
    from .routing.pareto import non_dominated

    orders, legs = _unique_routes(model, orders, legs)
    orders, legs, _ = _datable_routes(model, orders, legs)
    if not len(orders):
        return [], orders, legs
    plans, S = build_plans_and_states(model, orders, legs)
    keep = non_dominated(model.objectives(S))
    idx = sorted(keep, key=lambda q: (plans[q].propellant, plans[q].duration))
    return [plans[q] for q in idx], orders[idx], legs[idx]


def _front_routes(model: RouteModel, orders, legs):
    """(orders, legs) of the non-dominated distinct datable routes (one evaluation, no plans)."""
    from .routing.pareto import non_dominated

    orders, legs = _unique_routes(model, orders, legs)
    if not len(orders):
        return orders, legs
    S, _ = model.advance(model.initial_state(), orders, legs)
    ok = np.flatnonzero(_datable(model, S))
    keep = ok[non_dominated(model.objectives(S[ok]))]
    return orders[keep], legs[keep]


def plan(manifest: Manifest, constraints: Optional[Constraints] = None, seed: int = 0,
         progress: Optional[ProgressCallback] = None,
         wrap_problem: Optional[Callable] = None, on_front: Optional[FrontCallback] = None,
         front_period_s: float = FRONT_PERIOD_S) -> Tuple[List[Plan], RunInfo]:
    """Optimise the release order and legs; return the front's plans (by propellant) and run info.

    ``progress(Progress)`` is called after every generation; returning False cancels
    the run (the front found so far is returned, ``RunInfo.cancelled`` set). A spent
    ``optimiser.budget`` (wall seconds, evaluations; checked after every batch) also ends the
    run with the front found so far, ``RunInfo.stopped_by`` naming the limit.
    ``wrap_problem(DeploymentProblem) -> problem`` (optional) replaces the problem the
    optimiser evaluates through (``evaluate`` / ``evaluate_partial``), e.g. by one that
    sends the batches to remote evaluators (deploy_planner.nodes.remote); it must return
    the same objectives.
    ``on_front(plans, progress)`` (optional) receives the improving front during the run, at
    most once per ``front_period_s`` and only while the optimiser holds complete routes; the
    returned front then weakly dominates every front handed out (they are merged into it).
    """
    constraints = constraints or Constraints()
    check_inputs(manifest, constraints)
    try:
        model = RouteModel(manifest, constraints)
    except ModelError as exc:
        if exc.document is None:
            exc.document = _document_of(exc.field)
        raise
    problem = DeploymentProblem(model)
    if wrap_problem is not None:
        problem = wrap_problem(problem)
    algo, settings = optimiser_settings(constraints.optimiser)
    budget = run_budget(constraints.optimiser)
    if algo == "auto" and not budget.limited:
        budget = default_budget(model.N)
    t0 = time.perf_counter()
    enc = BlockEncoding(np.arange(model.N), model.N, model.leg_lower, model.leg_upper,
                        model.leg_integer) if algo == "mopso" else None
    fronts = None
    if on_front is not None:
        fronts = _InterimFronts(model, on_front, front_period_s,
                                decode=None if enc is None else enc.decode)
    progress = guard = BudgetGuard(budget, _chain(progress, fronts))
    if algo == "mopso":

        def evaluate(X):
            orders, legs = enc.decode(X)
            return problem.evaluate(orders, legs)

        res = mopso(evaluate, enc.variables, settings, seed=seed, callback=progress)
        orders, legs = enc.decode(res.X) if res.X.shape[0] else (np.zeros((0, model.N), int),
                                                                  np.zeros((0, model.N * model.k)))
        history, n_eval, cancelled = res.history, res.n_evaluations, res.cancelled
        found_by = ["mopso"] * len(orders)
    elif algo == "auto":
        from dataclasses import replace
        single = constraints.optimiser.get("objective") == "delta_v"  # P-ACO needs two objectives
        turns = tuple(t for t in settings.optimisers if t != "paco" or not single)
        settings = replace(settings, paco=_paco_limits(settings.paco, model), optimisers=turns)
        res = portfolio(problem, budget, settings, seed=seed, callback=progress)
        orders, legs, found_by = res.orders, res.leg_vars, res.extra["found_by"]
        history, n_eval, cancelled = res.history, res.n_evaluations, res.cancelled
    else:
        fn = {"hybrid": branch_and_bound, "paco": paco, "beam": beam_search}[algo]
        if algo == "paco":
            settings = _paco_limits(settings, model)
        res = fn(problem, settings, seed=seed, callback=progress)
        if algo == "paco" and res.extra.get("archive") is not None:
            arch = res.extra["archive"]
            orders, legs = _archive_rows(arch, res)
        else:
            orders, legs = res.orders, res.leg_vars
        history, n_eval, cancelled = res.history, res.n_evaluations, res.cancelled
        found_by = list(res.extra.get("source") or [algo] * len(orders)) if algo == "beam" else \
            [algo] * len(orders)
    finders = {_route_key(model, o, lv): f for o, lv, f in zip(np.asarray(orders).reshape(-1, model.N),
                                                             np.asarray(legs, float).reshape(len(found_by), model.N * model.k),
                                                             found_by)}
    counters = dict(model.counters)  # the optimisation's leg-model calls (not the merge's)
    if fronts is not None and fronts.n_published:
        orders = np.asarray(orders, np.int64).reshape(-1, model.N)
        legs = np.asarray(legs, float).reshape(orders.shape[0], model.N * model.k)
        orders, legs = np.vstack([orders, fronts.orders]), np.vstack([legs, fronts.legs])
        orders, legs = _front_routes(model, orders, legs)
    wall = time.perf_counter() - t0
    orders, legs = _unique_routes(model, orders, legs)
    n_undatable = 0
    try:
        plans, S = build_plans_and_states(model, orders, legs) if len(orders) else ([], None)
    except OverflowError:  # a release epoch after year 9999: drop such routes, build the rest
        orders, legs, n_undatable = _datable_routes(model, orders, legs)
        plans, S = build_plans_and_states(model, orders, legs) if len(orders) else ([], None)
    idx = sorted(range(len(plans)), key=lambda q: (plans[q].propellant, plans[q].duration))
    for q, p in enumerate(plans):
        p.found_by = finders.get(_route_key(model, orders[q], legs[q]), algo)
    plans = [plans[q] for q in idx]
    S = S[idx] if plans else None
    stopped_by = (guard.stopped_by or "cancelled") if cancelled else None
    info = RunInfo(algorithm=algo, seed=int(seed), n_evaluations=int(n_eval), wall_time_s=wall,
                   cancelled=stopped_by == "cancelled", history=list(history),
                   leg_variables=list(model.free), budget=budget.as_dict(), stopped_by=stopped_by,
                   settings=dict(constraints.optimiser),
                   total_dv=[float(x) for x in S[:, model.layout.DV]] if plans else [],
                   counters=counters, n_undatable=n_undatable)
    return plans, info


def default_budget(n_satellites: int) -> Budget:
    """The wall budget of a run that sets none (docs/optimisers.md, "Budgets"): 10 s for up to
    6 satellites, 60 s up to 40 (the seed 000 chapter-5 and GTOC5 cases), 110 s beyond (the last
    batch and building the plans add seconds: 48 satellites took 124 s in all at 120 s)."""
    return Budget(wall_s=10.0 if n_satellites <= 6 else 60.0 if n_satellites <= 40 else 110.0)


def _paco_limits(settings: PacoSettings, model: RouteModel) -> PacoSettings:
    """P-ACO's tour-point limits defaulted to the route model's propellant and duration limits."""
    from dataclasses import replace

    lim = list(settings.limits)
    if lim[0] is None and np.isfinite(model.prop_limit):
        lim[0] = float(model.prop_limit)
    if lim[1] is None and np.isfinite(model.max_days):
        lim[1] = float(model.max_days)
    return replace(settings, limits=tuple(lim))


def _route_key(model: RouteModel, order, legs) -> tuple:
    """A route's identity: the satellites it releases, in order, and their leg variables."""
    n, k = model.n_release, model.k
    return tuple(int(x) for x in order[:n]), tuple(np.round(np.asarray(legs, float)[:n * k], 12))


def _chain(progress: Optional[ProgressCallback], fronts: Optional[_InterimFronts]):
    """One progress callback: the caller's (its False cancels), then the interim fronts."""
    if fronts is None:
        return progress

    def call(p: Progress):
        if progress is not None and progress(p) is False:
            return False
        fronts(p)
        return True
    return call


def _unique_routes(model: RouteModel, orders, legs):
    """Drop repeated routes: same released satellites in the same order with the same leg
    variables (with n of N, orders that differ only after the n-th satellite are one route)."""
    orders = np.asarray(orders, dtype=np.int64).reshape(-1, model.N)
    legs = np.asarray(legs, dtype=float).reshape(orders.shape[0], model.N * model.k)
    seen, keep = set(), []
    for q in range(orders.shape[0]):
        key = _route_key(model, orders[q], legs[q])
        if key not in seen:
            seen.add(key)
            keep.append(q)
    return orders[keep], legs[keep]


def _datable_routes(model: RouteModel, orders, legs):
    """(orders, legs, number dropped): the routes whose mission ends by year 9999, when the
    release epochs can still be written (an extreme vehicle or leg variable can make a route
    last millennia; such a route is not a plan)."""
    if not len(orders):
        return orders, legs, 0
    S, _ = model.advance(model.initial_state(), orders, legs)
    keep = _datable(model, S)
    if keep.all():
        return orders, legs, 0
    return orders[keep], legs[keep], int((~keep).sum())


def _datable(model: RouteModel, S: np.ndarray) -> np.ndarray:
    """Mask of the end states whose mission ends by year 9999 (their epochs can be written)."""
    end = model.jd0 + model.totals(S)[:, 1]
    return np.isfinite(end) & (end <= _LAST_JD)


def _archive_rows(arch, res):
    """Orders and leg variables of P-ACO's archive (the better front to publish)."""
    if isinstance(arch, dict):
        return np.asarray(arch["orders"]), np.asarray(arch["leg_vars"])
    orders, legs = arch[0], arch[1]
    return np.asarray(orders), np.asarray(legs)


__all__ = ["ALGORITHMS", "DEFAULT_ALGORITHM", "default_budget", "EPOCH_MAX", "EPOCH_MIN", "MAX_EVALUATIONS", "MAX_WALL_S", "OPTIMISER_RULES",
           "RunInfo", "check_inputs", "check_optimiser", "evaluation_budget", "load_scenario",
           "operational", "optimiser_settings", "plan", "run_budget"]
