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
