"""Plan -> :class:`~deploy_planner.model.Timeline` of dated events.

Each release leg is laid out backwards from its release epoch (its parts in the
order they are flown): ``coast`` (wait before departure), ``burn`` (transfer_1:
a Lambert arc or a low-thrust thrust arc), ``drift_wait`` (J2 drift across the
RAAN gap), ``burn`` (transfer_2), ``phasing`` (to the slot), then the
``release`` itself (zero length) with the target elements at that epoch. The
disposal leg follows the last release as one ``disposal`` event. Events are
contiguous: each starts where the previous one ended. Zero-length parts are
left out (except releases).
"""
from __future__ import annotations

from dataclasses import asdict
from typing import List

from .astro.epochs import iso_to_jd, jd_to_iso
from .model import Leg, Plan, Timeline, TimelineEvent

#: leg part -> event kind
PART_KIND = {"coast": "coast", "transfer_1": "burn", "drift_wait": "drift_wait",
             "transfer_2": "burn", "phasing": "phasing"}
PART_ORDER = ("coast", "transfer_1", "drift_wait", "transfer_2", "phasing")


def _leg_events(leg: Leg, jd_start: float, sat_id) -> List[TimelineEvent]:
    out = []
    jd = jd_start
    for part in PART_ORDER:
        d = float(leg.durations.get(part, 0.0))
        if d <= 0.0:
            continue
        details = {"part": part, "leg_kind": leg.kind}
        if part == "transfer_1":
            details["propellant"] = leg.variables.get("prop_1", leg.propellant)
            details["dv"] = leg.dv[0] if leg.dv else None
        elif part == "transfer_2":
            details["propellant"] = leg.variables.get("prop_2", 0.0)
            details["dv"] = leg.dv[1] if len(leg.dv) > 1 else None
        elif part == "phasing":
            details["propellant"] = leg.variables.get("prop_phasing", 0.0)
            details["n_rev"] = leg.variables.get("n_rev")
        elif part == "drift_wait":
            details["a_d"] = leg.variables.get("a_d")
            details["i_d"] = leg.variables.get("i_d")
        out.append(TimelineEvent(PART_KIND[part], jd_to_iso(jd), jd_to_iso(jd + d), sat_id,
                                 {k: v for k, v in details.items() if v is not None}))
        jd += d
    return out


#: Rounding of the plan's epochs, ISO strings with milliseconds, plus the float error of a JD [d].
ROUNDING_DAYS = 2e-3 / 86400.0


def timeline(plan: Plan, start_epoch: str, plan_index: int = 0) -> Timeline:
    """Dated events of ``plan`` for a mission starting at ``start_epoch`` (UTC ISO). The events
    end before the first leg the plan does not fly (kind ``not_flown``: the propellant ran out,
    docs/routing.md); neither its releases nor the disposal are scheduled."""
    events: List[TimelineEvent] = []
    jd_prev = iso_to_jd(start_epoch)
    flown = True
    for rel in plan.releases:
        if rel.leg.kind == "not_flown":  # the vehicle ran out of propellant: nothing after it flies
            flown = False
            break
        jd_rel = iso_to_jd(rel.epoch)
        jd_leg = jd_rel - rel.leg.duration
        if 0.0 < jd_prev - jd_leg < ROUNDING_DAYS:
            # the release epochs are millisecond ISO strings: a leg computed back from its
            # release can start up to a millisecond before the previous release (a burn at
            # ...02:07:11.166Z after a release at ...02:07:11.167Z, rejected by timeline@2)
            jd_leg = jd_prev
        events += _leg_events(rel.leg, jd_leg, rel.satellite_id)
        arrival = asdict(rel.arrival)
        events.append(TimelineEvent("release", rel.epoch, rel.epoch, rel.satellite_id,
                                    {"elements": {k: v for k, v in arrival.items() if v is not None},
                                     "mass_after": rel.mass_after}))
        jd_prev = jd_rel
    if plan.disposal is not None and flown and plan.disposal.kind != "not_flown":
        d = plan.disposal
        events.append(TimelineEvent("disposal", jd_to_iso(jd_prev), jd_to_iso(jd_prev + d.duration), None,
                                    {"leg_kind": d.kind, "propellant": d.propellant,
                                     "durations": dict(d.durations)}))
    return Timeline(plan_index=plan_index, events=events)


__all__ = ["timeline", "PART_KIND"]
