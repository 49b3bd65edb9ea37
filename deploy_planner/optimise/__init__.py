"""Multi-objective optimisers that see only batch evaluation functions, never ROS.

Public surface:

* :func:`mopso` / :class:`MopsoSettings` / :class:`Swarm` - MOPSO after Coello et al. 2004
  on ``evaluate(X (n, d)) -> F (n, 2)`` over :class:`Variables` (bounds, integer mask);
* :func:`branch_and_bound` / :class:`BranchAndBoundSettings` - seed 000 Algorithm 1 hybrid
  on a :class:`RouteProblem`;
* :func:`paco` / :class:`PacoSettings` - seed 001 P-ACO outer loop with MOPSO inner loop
  on a :class:`RouteProblem`;
* :func:`beam_search` / :class:`BeamSettings` / :func:`beam_evaluation_bound` - multi-objective
  beam search over release orders with per-leg search and a MOPSO polish (issue 14 item 3);
* :class:`Progress` (per-generation status; a callback returning False cancels),
  :class:`Result` / :class:`RouteResult`;
* :class:`BlockEncoding` (order rank or Lehmer digits + leg variables),
  :func:`bounding` (seed 000 eq. 2.8), :func:`select_tour_point` (seed 001 eqs. 12-15).

See ``docs/optimisers.md``.
"""
from ._common import Progress, Result, RouteResult, Variables
from .beam import BeamSettings, beam_evaluation_bound, beam_search
from .bounding import bounding, pareto_bounding
from .branch_and_bound import BranchAndBoundSettings, branch_and_bound
from .encoding import BlockEncoding
from .mopso import MopsoSettings, Swarm, mopso
from .paco import PacoSettings, paco, select_tour_point
from .problem import RouteProblem

__all__ = [
    "Progress", "Result", "RouteResult", "Variables", "bounding", "pareto_bounding",
    "BranchAndBoundSettings", "branch_and_bound", "BlockEncoding", "MopsoSettings", "Swarm",
    "mopso", "RouteProblem", "PacoSettings", "paco", "select_tour_point",
    "BeamSettings", "beam_search", "beam_evaluation_bound",
]
