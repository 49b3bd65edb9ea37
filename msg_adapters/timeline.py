"""timeline@2 <-> :class:`~msg_adapters.messages.TimelineMessage` of a
:class:`deploy_planner.model.Timeline`. ``request_id`` (optional) is that of the select@2
the timeline answers; a timeline scheduled on a new plan has none. timeline@1 (without
``request_id``) is still read.

Checks beyond the schema: epochs are UTC ISO-8601, each event ends no earlier
than it starts, events are sorted by start, a release names its satellite.
"""
from __future__ import annotations

import copy
from typing import Any, Dict

from deploy_planner.model import Timeline, TimelineEvent

from ._common import epoch_jd
from .errors import DecodeError
from .messages import TimelineMessage

NAME = "timeline"
VERSION = 2


def encode(tm: TimelineMessage) -> Dict[str, Any]:
    t = tm.timeline
    doc = {"schema": f"{NAME}@{VERSION}", "run_id": tm.run_id, "manifest_id": tm.manifest_id,
           "plan_index": int(t.plan_index),
           "events": [{"kind": e.kind, "start": e.start, "end": e.end, "satellite_id": e.satellite_id,
                       "details": copy.deepcopy(e.details)} for e in t.events]}
    if tm.request_id is not None:
        doc["request_id"] = tm.request_id
    return doc


def build(d: Dict[str, Any]) -> TimelineMessage:
    events = []
    last_start = None
    for k, ed in enumerate(d["events"]):
        path = f"$.events[{k}]"
        start = epoch_jd(path + ".start", ed["start"])
        end = epoch_jd(path + ".end", ed["end"])
        if end < start:
            raise DecodeError(path + ".end", "event ends before it starts")
        if last_start is not None and start < last_start:
            raise DecodeError(path + ".start", "events must be sorted by start epoch")
        last_start = start
        sid = ed.get("satellite_id")
        if ed["kind"] == "release" and sid is None:
            raise DecodeError(path + ".satellite_id", "a release event must name its satellite")
        events.append(TimelineEvent(kind=ed["kind"], start=ed["start"], end=ed["end"],
                                    satellite_id=sid, details=dict(ed.get("details", {}))))
    return TimelineMessage(run_id=d["run_id"], manifest_id=d["manifest_id"],
                           timeline=Timeline(plan_index=d["plan_index"], events=events),
                           request_id=d.get("request_id"))