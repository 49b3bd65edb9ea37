"""Timeline of a planned route: contiguous, dated events ending at each release."""
import numpy as np

from deploy_planner.astro.epochs import iso_to_jd
from deploy_planner.routing.problem import build_plans
from deploy_planner.routing.route import RouteModel
from deploy_planner.schedule import timeline
from test.routing.test_route import constraints, leo_manifest


def test_timeline_events_contiguous_and_releases_at_plan_epochs():
    man = leo_manifest(3, disposal=True)
    model = RouteModel(man, constraints())
    plan = build_plans(model, [[1, 0, 2]], np.zeros((1, 0)))[0]
    tl = timeline(plan, man.start_epoch, plan_index=4)
    assert tl.plan_index == 4
    kinds = [e.kind for e in tl.events]
    assert kinds.count("release") == 3 and kinds[-1] == "disposal"
    assert {"burn", "drift_wait"} <= set(kinds)
    assert abs(iso_to_jd(tl.events[0].start) - man.start_jd) < 1e-7
    for a, b in zip(tl.events, tl.events[1:]):
        assert abs(iso_to_jd(a.end) - iso_to_jd(b.start)) < 2e-7
        assert iso_to_jd(a.end) >= iso_to_jd(a.start)
    rel = [e for e in tl.events if e.kind == "release"]
    assert [e.satellite_id for e in rel] == plan.order
    assert [e.start for e in rel] == [r.epoch for r in plan.releases]
    assert rel[0].details["elements"]["raan"] == plan.releases[0].arrival.raan
    assert abs(iso_to_jd(tl.events[-1].end) - man.start_jd - plan.duration) < 2e-7


def test_timelines_of_a_recorded_front_decode():
    """Every plan of the recorded demo front schedules to a valid timeline@2. The plan's epochs
    are millisecond strings, and a leg computed back from its release started up to 1 ms before
    the previous release: 7 of these 13 timelines were rejected ('events must be sorted by
    start epoch'), also by the consoles reading the live scheduler."""
    import os

    import msg_adapters
    from deploy_planner.recording import read_truncated

    bag = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bags",
                       "seed000_4_4_1_leo6_demo.mcap")
    messages = read_truncated(bag)
    plans = next(msg_adapters.decode_plan(m.text) for m in messages if m.topic == "/deploy/plan")
    manifest = next(msg_adapters.decode_manifest(m.text) for m in messages if m.topic == "/deploy/manifest")
    assert len(plans.plans) == 13
    for k, plan in enumerate(plans.plans):
        tl = timeline(plan, manifest.start_epoch, plan_index=k)
        text = msg_adapters.encode(msg_adapters.TimelineMessage(run_id=plans.run_id, manifest_id=plans.manifest_id,
                                                                timeline=tl))
        assert msg_adapters.decode_timeline(text).timeline == tl


def test_timeline_stops_before_the_legs_a_plan_does_not_fly():
    from dataclasses import replace

    man = leo_manifest(3, disposal=True)
    model = RouteModel(man, constraints())
    plan = build_plans(model, [[1, 0, 2]], np.zeros((1, 0)))[0]
    rels = list(plan.releases)
    rels[1] = replace(rels[1], leg=replace(rels[1].leg, kind="not_flown"))
    tl = timeline(replace(plan, releases=tuple(rels)), man.start_epoch)
    released = [e.satellite_id for e in tl.events if e.kind == "release"]
    assert released == [plan.order[0]]
    assert "disposal" not in {e.kind for e in tl.events}
