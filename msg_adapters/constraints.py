"""constraints@1 <-> :class:`deploy_planner.model.Constraints`.

``optimiser`` holds the optimiser's and the route model's settings; its keys, types,
ranges and budget limits are checked by :func:`deploy_planner.planning.check_optimiser`
(the domain's rules, ``planning.OPTIMISER_RULES``), reported at ``$.optimiser....``.
What depends on the manifest (e.g. ``a_d`` bounds above the central body's surface) is
checked when a run starts (``planning.check_inputs``).
"""
from __future__ import annotations

import copy
from typing import Any, Dict

from deploy_planner.model import Constraints

from ._common import build, check_model, omit_none

NAME = "constraints"
VERSION = 1


def encode(c: Constraints) -> Dict[str, Any]:
    return omit_none({
        "schema": f"{NAME}@{VERSION}",
        "max_mission_days": c.max_mission_days,
        "max_release_days": dict(c.max_release_days),
        "propellant_budget": c.propellant_budget,
        "penalty_factor": c.penalty_factor,
        "optimiser": copy.deepcopy(c.optimiser),
    })


def build_constraints(d: Dict[str, Any]) -> Constraints:
    kw = {k: d[k] for k in ("max_mission_days", "max_release_days", "propellant_budget",
                            "penalty_factor", "optimiser") if d.get(k) is not None}
    constraints = build("$", Constraints, **kw)
    from deploy_planner.planning import check_optimiser  # the routing modules: loaded on first use

    check_model("$", check_optimiser, constraints.optimiser)
    return constraints
