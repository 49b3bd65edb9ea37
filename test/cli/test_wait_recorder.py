"""When a console waits for the recorder (deploy_planner.cli._wait_recorder): the decision from
the supervisor's report and the graph, and the bound from the environment. The wait itself, at
the user's level (up, SIGKILLed recorder, console verbs): test/nodes/test_control.py."""
import pytest

from deploy_planner.cli._wait_recorder import DEFAULT_WAIT_S, WAIT_ENV, expectation, wait_limit


@pytest.mark.parametrize("state", ["running", "restarting"])
def test_a_supervised_recorder_running_or_restarting_is_waited_for(state):
    # restarting: the killed recorder is gone from the graph, the new one not there yet
    assert expectation({"state": state}, True, recorder_reads=False) == (
        True, f"the supervisor reports the recorder {state}")


@pytest.mark.parametrize("state", ["failed", "stopped"])
def test_a_recorder_left_stopped_is_not_waited_for_and_said(state):
    expected, why = expectation({"state": state}, True, recorder_reads=False)
    assert not expected and why == f"the supervisor reports the recorder {state}"
    # one that still reads (started by hand beside the supervisor) is waited for
    assert expectation({"state": state}, True, recorder_reads=True)[0]


def test_no_recorder_configured_keeps_the_old_behaviour():
    assert expectation(None, True, recorder_reads=False) == (False, "the supervisor runs no recorder")
    assert expectation(None, False, recorder_reads=False) == (False, "")  # no supervisor, no recorder


def test_a_recorder_in_the_graph_without_a_supervisor_is_waited_for():
    assert expectation(None, False, recorder_reads=True) == (True, "a recorder reads the topic")
    assert expectation(None, True, recorder_reads=True)[0]  # up --no-recorder beside a recorder


def test_the_bound_comes_from_the_environment():
    assert wait_limit({}) == DEFAULT_WAIT_S == 30.0
    assert wait_limit({WAIT_ENV: "0"}) == 0.0 and wait_limit({WAIT_ENV: "2.5"}) == 2.5
    assert wait_limit({WAIT_ENV: "-1"}) == 0.0 and wait_limit({WAIT_ENV: " "}) == DEFAULT_WAIT_S
    with pytest.raises(ValueError, match=WAIT_ENV):
        wait_limit({WAIT_ENV: "soon"})


class _Graph:
    """A node whose graph shows ``names`` (a function of the time since start)."""

    def __init__(self, names):
        self.names = names

    def get_node_names_and_namespaces(self):
        return [(n, "/") for n in self.names()]


def _gate(names):
    from deploy_planner.cli._wait_recorder import RecorderGate

    gate = RecorderGate.__new__(RecorderGate)  # the graph part only: no subscription
    gate.node, gate.supervisor_at = _Graph(names), None
    return gate


def test_a_supervisor_discovered_late_is_still_waited_for(monkeypatch):
    """A CI run under load: the supervisor's node name came after 0.3 s, the console decided that
    none ran and published at once while the recorder was being restarted (its select was in no
    bag). The probe now goes on while the graph shows nothing or only part of the node set."""
    import deploy_planner.cli._wait_recorder as W

    clock = [0.0]
    monkeypatch.setattr(W.time, "monotonic", lambda: clock[0])
    late = _gate(lambda: [] if clock[0] < 0.2 else ["planner", "scheduler"] if clock[0] < 0.8
                 else ["planner", "scheduler", W.SUPERVISOR_NODE])
    for t, done in ((0.1, False), (0.5, False), (0.9, False), (2.0, False)):
        clock[0] = t
        assert late._probe_done(0.0) is done, t
    late.supervisor_at = 2.1  # its report arrives
    assert late._probe_done(0.0)
    alone = _gate(lambda: ["planner", "scheduler"])  # a node set started without up
    clock[0] = 0.5
    assert not alone._probe_done(0.0)
    clock[0] = W.NO_SUPERVISOR_S + 0.01
    assert alone._probe_done(0.0)
