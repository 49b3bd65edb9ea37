"""cancel@1 <-> :class:`~msg_adapters.messages.Cancel`: the run to abort (a run id, or ``*``
for the running run and every queued one) and the console's ``request_id``.

The planner aborts the running run (between two generations, or while it waits for
evaluators) or removes a queued one; either ends with the run's status ``aborted``. A run id
that is neither running nor queued is rejected on /deploy/errors (error@2 with the
``request_id``).
"""
from __future__ import annotations

from typing import Any, Dict

from .messages import Cancel

NAME = "cancel"
VERSION = 1
ALL = "*"


def encode(c: Cancel) -> Dict[str, Any]:
    return {"schema": f"{NAME}@{VERSION}", "run_id": c.run_id, "request_id": c.request_id}


def build(d: Dict[str, Any]) -> Cancel:
    return Cancel(run_id=d["run_id"], request_id=d["request_id"])
