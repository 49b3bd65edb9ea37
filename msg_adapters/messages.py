"""Wire-level records that have no counterpart in :mod:`deploy_planner.model`.

The planner, evaluators and consoles exchange these besides the domain types;
they are plain frozen dataclasses (value equality) and hold no behaviour
beyond conversions.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Tuple


@dataclass(frozen=True)
class ProblemRef:
    """Which planning problem a batch belongs to: the run and the manifest it plans."""

    run_id: str
    manifest_id: str


@dataclass(frozen=True)
class EvalRequest:
    """A batch of candidate vectors (n x k floats) to evaluate, with a request id.

    ``want_legs`` asks the evaluator for per-candidate leg details as well.
    """

    request_id: str
    problem: ProblemRef
    candidates: Tuple[Tuple[float, ...], ...]
    want_legs: bool = False

    def as_array(self):
        """Candidates as a float64 array (n, k)."""
        import numpy as np

        return np.asarray(self.candidates, dtype=float)


@dataclass(frozen=True)
class EvalResult:
    """Costs (n x 2: propellant [kg], duration [d]) for the request ``request_id``.

    ``legs``: None, or per candidate the tuple of its :class:`~deploy_planner.model.Leg`.
    """

    request_id: str
    problem: ProblemRef
    costs: Tuple[Tuple[float, float], ...]
    legs: Optional[tuple] = None
    evaluator: str = ""

    def costs_array(self):
        import numpy as np

        return np.asarray(self.costs, dtype=float).reshape(-1, 2)


@dataclass
class PlanSet:
    """The Pareto front of one planning run (plan@2): plans for ``manifest_id``,
    around central body ``body`` (for the arrival-orbit checks); ``final`` False for an
    interim front published while the run goes on (/deploy/plan/interim)."""

    run_id: str
    manifest_id: str
    plans: list
    body: str = "earth"
    final: bool = True


@dataclass(frozen=True)
class Selection:
    """Which plan of run ``run_id`` to schedule: an index into the front or a policy.
    ``request_id`` (select@2) is echoed in the timeline or the error@2 that answers it."""

    run_id: str
    plan_index: Optional[int] = None
    policy: Optional[str] = None
    request_id: Optional[str] = None


@dataclass(frozen=True)
class Cancel:
    """Abort run ``run_id`` (running or queued; ``*``: every run); ``request_id`` is echoed
    in the error@2 that rejects it."""

    run_id: str
    request_id: str


@dataclass
class TimelineMessage:
    """A :class:`~deploy_planner.model.Timeline` with the run and manifest it belongs to."""

    run_id: str
    manifest_id: str
    timeline: object
    request_id: Optional[str] = None  # the select@2 it answers (None: scheduled on a new plan)


@dataclass(frozen=True)
class Status:
    """Progress of a planning run (``state``: queued, running, cancelling, finished, aborted;
    idle). ``hypervolume`` and ``eta_s`` [s] are None when unknown; ``request_id``: the
    cancel@1 this status answers (cancelling, aborted, or finished when it came too late)."""

    run_id: str
    state: str
    generation: int
    evaluations: int
    front_size: int
    hypervolume: Optional[float] = None
    eta_s: Optional[float] = None
    node: str = ""
    request_id: Optional[str] = None


@dataclass(frozen=True)
class ErrorReport:
    """A rejected input: the offending message's schema (if readable) and topic, the
    JSON path of the field, the reason, and the raw text (truncated, see ``raw_truncated``)."""

    topic: str
    path: str
    reason: str
    raw: str
    source_schema: Optional[str] = None
    raw_truncated: bool = False
    node: str = ""
    request_id: Optional[str] = None  # that of the rejected select@2 or cancel@1, if readable


@dataclass(frozen=True)
class EvalProblem:
    """The input documents of the planner's current run, for evaluators that start after
    the console that published them has gone (their texts as received, so that their
    digests match the run id)."""

    run_id: str
    manifest: str
    constraints: str
