"""The soak (test/nodes/soak.py): the supervised node set under valid and hostile input, selects,
cancels and random SIGKILLs. A short version runs in make test; make validate runs the long one
and prints the figures that docs/operations.md quotes."""
import json

import pytest

from .soak import CONSOLE_TOPICS, run_soak


def _check(fig):
    print("\nsoak figures: " + json.dumps(fig.as_dict(), indent=1, default=str))
    assert fig.valid_manifests
    wrong = {mid: states for mid, states in fig.terminal.items() if len(states) != 1}
    assert not wrong, f"valid manifests without exactly one terminal status: {wrong}"
    # outside a recorder outage, a message may be missing only if the recorder reported it (lost,
    # or published by a writer before the recorder matched it: a node restarted by the soak)
    silent = {t: v for t, v in fig.per_topic.items() if v["missing_otherwise"] > v["reported_by_recorder"]}
    assert not silent, f"messages missing from the bags, not in an outage and not reported: {silent}"
    # the probe waits for the recorder as the console verbs do before it publishes on a console
    # topic: none of those may be missing outside an outage (2 were, before the wait)
    console = {t: v["missing_otherwise"] for t, v in fig.per_topic.items() if t in CONSOLE_TOPICS}
    assert not any(console.values()), f"console messages missing outside recorder outages: {console}"
    assert fig.selects["unanswered"] <= fig.kills["scheduler"], fig.selects
    # a cancel that reaches the planner as its run ends is answered by the run's "finished"
    assert fig.cancels["unanswered"] == 0, fig.cancels
    assert sum(fig.restarts.values()) == sum(fig.kills.values()), (fig.restarts, fig.kills)


@pytest.mark.timeout(400)
def test_short_soak(up, probe, tmp_path):
    _check(run_soak(up, probe, tmp_path, duration_s=45.0, kill_every_s=10.0))


@pytest.mark.validate
@pytest.mark.timeout(1500)
def test_long_soak(up, probe, tmp_path):
    _check(run_soak(up, probe, tmp_path, duration_s=600.0, kill_every_s=25.0))
