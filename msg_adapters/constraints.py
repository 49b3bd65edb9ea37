"""constraints@1 <-> :class:`deploy_planner.model.Constraints`.

``optimiser`` is a free-form JSON object (the optimiser's own settings); like
every document it may hold only finite numbers and at most 32 levels of nesting.
"""
from __future__ import annotations

import copy
from typing import Any, Dict

from deploy_planner.model import Constraints

from ._common import build, omit_none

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
    return build("$", Constraints, **kw)
