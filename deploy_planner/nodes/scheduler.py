"""Scheduler node: picks a plan of the front and publishes its timeline (latched).

On every /deploy/plan it schedules the plan chosen by the ``policy`` parameter
(``knee``, ``min_propellant`` a.k.a. ``cheapest``, ``min_duration`` a.k.a.
``fastest``); a /deploy/select (select@2: a policy or a ``plan_index`` into the
front of run ``run_id``, ``*`` meaning the latest run) re-schedules. The timeline
is :func:`deploy_planner.schedule.timeline` of the chosen plan.

An interim front (/deploy/plan/interim, plan@2 with ``final`` false) is kept so that a
select can pick from it while the run goes on; it is not scheduled by itself. When a plan
of an interim front was selected, the run's final front is kept for later selects but not
scheduled by policy (the operator's choice stands until they select again).

Each selection gets exactly one answer carrying its ``request_id``: the timeline@2
it produced, or one error@2 on /deploy/errors (no plan yet, unknown run, index past
the front, invalid document; the request id is read from the raw text when the
document is invalid). A timeline made on a new plan has no request id.
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from rclpy.node import Node

import msg_adapters
from msg_adapters import topics as T

from ..astro.epochs import iso_to_jd, jd_to_iso
from ..routing.pareto import knee_point
from ..schedule import timeline
from ._common import decode, declare, publish, publish_error, publisher, request_id_of, run, subscribe

ALIASES = {"fastest": "min_duration", "cheapest": "min_propellant", "knee": "knee",
           "min_duration": "min_duration", "min_propellant": "min_propellant"}


def choose(plans, policy: str) -> int:
    """Index of the plan ``policy`` picks (among the feasible plans when there are any)."""
    policy = ALIASES[policy]
    pool = [k for k, p in enumerate(plans) if p.feasible] or list(range(len(plans)))
    F = np.array([[plans[k].propellant, plans[k].duration] for k in pool])
    if policy == "min_propellant":
        j = int(np.lexsort((F[:, 1], F[:, 0]))[0])
    elif policy == "min_duration":
        j = int(np.lexsort((F[:, 0], F[:, 1]))[0])
    else:
        j = knee_point(F)
    return pool[j]


def start_epoch(plan, manifest=None) -> str:
    """The mission start: the manifest's, else the first release minus its leg's duration."""
    if manifest is not None:
        return manifest.start_epoch
    first = plan.releases[0]
    return jd_to_iso(iso_to_jd(first.epoch) - first.leg.duration)


class SchedulerNode(Node):
    """See the module docstring."""

    def __init__(self, name: str = "scheduler", **kwargs):
        super().__init__(name, **kwargs)
        self.policy = declare(self, "policy", "knee", "default choice: knee | cheapest | fastest")
        if self.policy not in ALIASES:
            raise ValueError(f"policy must be one of {sorted(ALIASES)}, got {self.policy!r}")
        self.pub_timeline = publisher(self, T.TIMELINE)
        self.pub_errors = publisher(self, T.ERRORS)
        subscribe(self, T.MANIFEST, self._on_manifest)
        subscribe(self, T.PLAN, self._on_plan)
        subscribe(self, T.PLAN_INTERIM, self._on_interim)
        subscribe(self, T.SELECT, self._on_select)
        self._manifests = {}
        self._plans: Optional[msg_adapters.PlanSet] = None
        self._selected_early: Optional[str] = None  # run id whose interim front was selected from

    def _on_manifest(self, msg) -> None:
        try:
            m = decode(msg, "manifest")
        except msg_adapters.DecodeError:
            return  # the planner reports rejected manifests
        self._manifests[m.id] = m
        while len(self._manifests) > 64:
            self._manifests.pop(next(iter(self._manifests)))

    def _on_plan(self, msg) -> None:
        try:
            ps = decode(msg, "plan")
        except msg_adapters.DecodeError as exc:
            publish_error(self, self.pub_errors, exc, T.PLAN.name, msg)
            return
        early = self._selected_early == ps.run_id
        self._plans, self._selected_early = ps, None
        if early:  # the operator chose from an interim front: the final one is kept for selects
            self.get_logger().info(f"run {ps.run_id}: final front of {len(ps.plans)} plans received; "
                                   "not scheduled (a plan of an interim front was selected)")
            return
        if ps.plans:
            try:
                self._schedule(choose(ps.plans, self.policy))
            except Exception as exc:  # noqa: BLE001 - a plan that cannot be scheduled must not stop the node
                publish_error(self, self.pub_errors, msg_adapters.DecodeError("$", f"scheduling failed: {exc!r}"),
                              T.PLAN.name, msg)

    def _on_interim(self, msg) -> None:
        """An interim front (plan@2, final false) of the running run: kept for selects, not
        scheduled; a final front of the same run already received wins."""
        try:
            ps = decode(msg, "plan")
        except msg_adapters.DecodeError as exc:
            publish_error(self, self.pub_errors, exc, T.PLAN_INTERIM.name, msg)
            return
        if self._plans is not None and self._plans.run_id == ps.run_id and self._plans.final:
            return
        self._plans = ps

    def _on_select(self, msg) -> None:
        try:
            sel = None
            sel = decode(msg, "select")
            ps = self._plans
            if ps is None or not ps.plans:
                raise msg_adapters.DecodeError("$.run_id", "no plan has been received yet")
            if sel.run_id not in ("*", ps.run_id):
                raise msg_adapters.DecodeError("$.run_id", f"unknown run {sel.run_id!r}; the latest "
                                               f"run is {ps.run_id!r}")
            if sel.plan_index is not None and sel.plan_index >= len(ps.plans):
                raise msg_adapters.DecodeError("$.plan_index", f"{sel.plan_index} is out of range: "
                                               f"the front holds {len(ps.plans)} plans")
        except msg_adapters.DecodeError as exc:
            rid = sel.request_id if sel is not None else request_id_of(msg)
            publish_error(self, self.pub_errors, exc, T.SELECT.name, msg, request_id=rid)
            return
        index = sel.plan_index if sel.plan_index is not None else choose(ps.plans, sel.policy)
        if not ps.final:
            self._selected_early = ps.run_id
        try:
            self._schedule(index, sel.request_id)
        except Exception as exc:  # noqa: BLE001 - the selection still gets its one answer
            publish_error(self, self.pub_errors, msg_adapters.DecodeError("$", f"scheduling failed: {exc!r}"),
                          T.SELECT.name, msg, request_id=sel.request_id)

    def _schedule(self, index: int, request_id: Optional[str] = None) -> None:
        ps = self._plans
        chosen = ps.plans[index]
        tl = timeline(chosen, start_epoch(chosen, self._manifests.get(ps.manifest_id)), plan_index=index)
        publish(self.pub_timeline, msg_adapters.TimelineMessage(run_id=ps.run_id, manifest_id=ps.manifest_id,
                                                                timeline=tl, request_id=request_id))
        why = "" if request_id is None else f" for select {request_id}"
        self.get_logger().info(f"run {ps.run_id}: scheduled plan {index}{why} ({len(tl.events)} events)")


def main(args=None) -> int:
    return run(SchedulerNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
