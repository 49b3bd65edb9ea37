"""status@2 / error@2 and the request ids of the control documents (select@2, cancel@1):
what the version-1 readers refuse, what report() and request_id_of() take from a raw text."""
import json

import pytest

import msg_adapters as ma


def _status(schema, state, **extra):
    return json.dumps({"schema": schema, "run_id": "r", "state": state, "generation": 0,
                       "evaluations": 0, "front_size": 0, **extra})


@pytest.mark.parametrize("state", ["queued", "cancelling"])
def test_new_states_only_in_status_2(state):
    assert ma.decode_status(_status("status@2", state, request_id="c-1")).request_id == "c-1"
    with pytest.raises(ma.DecodeError) as err:
        ma.decode_status(_status("status@1", state))
    assert err.value.path == "$.state"


@pytest.mark.parametrize("name,doc", [
    ("select", {"schema": "select@1", "run_id": "*", "plan_index": 1, "request_id": "s-1"}),
    ("timeline", {"schema": "timeline@1", "run_id": "r", "manifest_id": "m", "plan_index": 0, "events": [],
                  "request_id": "s-1"}),
    ("status", json.loads(_status("status@1", "running", request_id="s-1"))),
    ("error", {"schema": "error@1", "topic": "/deploy/select", "path": "$", "reason": "x", "raw": "",
               "request_id": "s-1"}),
])
def test_request_id_is_unknown_to_version_1(name, doc):
    with pytest.raises(ma.DecodeError) as err:
        ma.decode(json.dumps(doc), expected=name)
    assert (err.value.path, err.value.reason) == ("$.request_id", "unknown field")
    doc["schema"] = doc["schema"].replace("@1", "@2")
    assert ma.decode(json.dumps(doc), expected=name).request_id == "s-1"


def test_version_1_reads_without_a_request_id():
    sel = ma.decode_select('{"schema": "select@1", "run_id": "*", "policy": "knee"}')
    assert sel == ma.Selection(run_id="*", policy="knee") and sel.request_id is None
    assert ma.encode(sel) == '{"schema":"select@2","run_id":"*","policy":"knee"}'


def test_cancel_needs_a_run_and_a_request_id():
    assert ma.decode_cancel('{"schema":"cancel@1","run_id":"*","request_id":"c"}') == ma.Cancel("*", "c")
    for doc, path in (({"schema": "cancel@1", "run_id": "*"}, "$.request_id"),
                      ({"schema": "cancel@1", "request_id": "c"}, "$.run_id"),
                      ({"schema": "cancel@1", "run_id": "", "request_id": "c"}, "$.run_id"),
                      ({"schema": "cancel@1", "run_id": "r", "request_id": "c\n"}, "$.request_id")):
        with pytest.raises(ma.DecodeError) as err:
            ma.decode_cancel(json.dumps(doc))
        assert err.value.path == path


@pytest.mark.parametrize("raw,expected", [
    ('{"schema":"select@2","run_id":"*","plan_index":-1,"request_id":"select-ab"}', "select-ab"),
    ('{"schema":"cancel@1","run_id":7,"request_id":"cancel-1"}', "cancel-1"),   # invalid, id readable
    ('{"request_id": "a\\u0001b"}', None),                                    # control character
    ('{"request_id": ""}', None),
    ('{"request_id": "' + "x" * 129 + '"}', None),
    ('{"request_id": 5}', None),
    ('[{"request_id": "x"}]', None),
    ('{"request_id": "x"', None),                                             # not JSON
    ("[" * 100000 + "]" * 100000, None),                                      # too deep / too long
    (b'{"request_id": "bytes-1"}', "bytes-1"),
])
def test_request_id_of_a_raw_text(raw, expected):
    assert ma.request_id_of(raw) == expected


def test_report_carries_the_request_id():
    raw = '{"schema":"select@2","run_id":"*","plan_index":9,"request_id":"select-9"}'
    rep = ma.report(ma.DecodeError("$.plan_index", "9 is out of range"), "/deploy/select", raw,
                    node="scheduler", request_id=ma.request_id_of(raw))
    doc = json.loads(ma.encode(rep))
    assert doc["schema"] == "error@2" and doc["request_id"] == "select-9" and doc["source_schema"] == "select@2"
    assert ma.decode_error(ma.encode(rep)) == rep
    assert "request_id" not in json.loads(ma.encode(ma.report(ma.DecodeError("$", "x"), "/t", "{}")))
