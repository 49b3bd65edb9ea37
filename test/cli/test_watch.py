"""watch's Follow: which run it follows and when it is done (no ROS)."""
from deploy_planner.cli.watch import Follow


def _st(run, state, front_size=0):
    return {"run_id": run, "state": state, "front_size": front_size}


def test_follows_the_first_live_run_and_ends_with_its_timeline():
    f = Follow()
    assert not f.status(_st("old", "finished", 3))  # an ended run is not followed
    assert f.status(_st("new", "running")) and f.run == "new" and not f.done()
    f.take_timeline({"run_id": "old"})
    assert not f.done()
    f.take_timeline({"run_id": "new"})
    assert f.done()


def test_an_empty_front_or_a_rejected_plan_ends_the_watch():
    f = Follow("r1")
    f.status(_st("r1", "finished", 0))
    assert f.done()  # no timeline will come: the scheduler publishes none for an empty front
    g = Follow("r2")
    g.status(_st("r2", "finished", 5))
    assert not g.done()
    g.error({"topic": "/deploy/plan", "raw": '{"schema":"plan@1","run_id":"r1"'})
    assert not g.done()  # another run's plan
    g.error({"topic": "/deploy/plan", "raw": '{"schema":"plan@1","run_id":"r2"'})
    assert g.done()
