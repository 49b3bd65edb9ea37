"""select@2 <-> :class:`~msg_adapters.messages.Selection`: exactly one of ``plan_index`` (an
index into the run's front) and ``policy``, and the console's ``request_id``, which the
scheduler echoes in the timeline@2 or error@2 that answers the selection.

select@1 (no ``request_id``; recorded bags hold it) is still read.
"""
from __future__ import annotations

from typing import Any, Dict

from ._common import omit_none
from .errors import DecodeError
from .messages import Selection

NAME = "select"
VERSION = 2


def encode(s: Selection) -> Dict[str, Any]:
    return omit_none({"schema": f"{NAME}@{VERSION}", "run_id": s.run_id,
                      "plan_index": s.plan_index, "policy": s.policy, "request_id": s.request_id})


def build(d: Dict[str, Any]) -> Selection:
    index, policy = d.get("plan_index"), d.get("policy")
    if (index is None) == (policy is None):
        raise DecodeError("$.plan_index" if index is not None else "$.policy",
                          "give exactly one of plan_index and policy")
    return Selection(run_id=d["run_id"], plan_index=None if index is None else int(index),
                     policy=policy, request_id=d.get("request_id"))