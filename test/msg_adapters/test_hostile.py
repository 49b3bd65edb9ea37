"""Named hostile inputs: each raises DecodeError with the JSON path of the offending field."""
import base64
import json

import numpy as np
import pytest

import msg_adapters as ma
from msg_adapters._tree import MAX_DOCUMENT_CHARS

from .samples import NAMES, sample


def _set(doc, keys, value):
    """``doc`` with the field at ``keys`` (a path of keys and indices) set to ``value``."""
    node = doc
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    return doc


def _raises(doc_or_text, path, reason_part="", **kw):
    text = doc_or_text if isinstance(doc_or_text, (str, bytes)) else json.dumps(doc_or_text)
    with pytest.raises(ma.DecodeError) as err:
        ma.decode(text, **kw)
    assert err.value.path == path, (err.value.path, err.value.reason)
    assert reason_part in err.value.reason, err.value.reason
    return err.value


@pytest.mark.parametrize("name", NAMES)
def test_samples_are_valid(name):
    obj = ma.decode(json.dumps(sample(name)))
    assert ma.decode(ma.encode(obj)) == obj


# -- malformed text ----------------------------------------------------------------------

@pytest.mark.parametrize("text", ["", "{", '{"schema": "manifest@1",}', "[1, 2", "nul", "{'a': 1}",
                                  '{"a" 1}', "\ufeff{}"])
def test_malformed_json(text):
    _raises(text, "$", "malformed JSON")


def test_not_utf8():
    _raises(b'{"schema": "status@1", "run_id": "\xff"}', "$", "UTF-8")


def test_top_level_not_an_object():
    _raises("[]", "$", "JSON object")
    _raises('"manifest@1"', "$", "JSON object")


def test_deep_nesting_is_rejected_not_a_crash():
    _raises("[" * 100000 + "]" * 100000, "$")  # RecursionError inside json -> DecodeError
    doc = sample("constraints")
    deep = {}
    node = deep
    for _ in range(40):
        node["x"] = {}
        node = node["x"]
    doc["optimiser"] = deep
    _raises(doc, "$.optimiser" + ".x" * 32, "nesting deeper than 32")


def test_huge_document():
    doc = sample("status")
    doc["node"] = "x" * (MAX_DOCUMENT_CHARS + 1)
    _raises(doc, "$", "exceeds the limit")
    _raises(json.dumps(sample("status")), "$", "exceeds the limit", max_chars=50)


def test_huge_arrays_within_size_limit():
    doc = sample("manifest")
    doc["satellites"] = [dict(doc["satellites"][0], id=f"s{k}") for k in range(1001)]
    _raises(doc, "$.satellites", "too long")


def test_alias_bomb_in_yaml_is_bounded():
    lines = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    for k in range(1, 9):
        lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]")
    with pytest.raises(ma.DecodeError) as err:
        ma.decode_tree(ma.parse_yaml("\n".join(lines)))
    assert err.value.path == "$" and "more than" in err.value.reason


# -- schema header -----------------------------------------------------------------------

def test_wrong_schema_version():
    doc = sample("manifest")
    doc["schema"] = "manifest@2"
    e = _raises(doc, "$.schema", "unsupported version 2")
    assert e.schema == "manifest@2"


@pytest.mark.parametrize("value", ["satellite@1", "Manifest@1", "manifest", "manifest@", "@1",
                                   "manifest@01", "manifest@1 "])
def test_unknown_or_malformed_schema(value):
    doc = sample("manifest")
    doc["schema"] = value
    _raises(doc, "$.schema")


def test_schema_missing_or_not_a_string():
    doc = sample("status")
    del doc["schema"]
    _raises(doc, "$.schema", "missing")
    doc["schema"] = 1
    _raises(doc, "$.schema", "string")


def test_expected_schema_is_enforced():
    with pytest.raises(ma.DecodeError) as err:
        ma.decode_manifest(json.dumps(sample("plan")))
    assert err.value.path == "$.schema" and "expected a manifest" in err.value.reason


# -- unknown, missing, wrongly typed fields ----------------------------------------------

@pytest.mark.parametrize("where,path", [
    ((), "$.colour"),
    (("vehicle",), "$.vehicle.colour"),
    (("satellites", 2), "$.satellites[2].colour"),
    (("satellites", 1, "orbit"), "$.satellites[1].orbit.colour"),
])
def test_unknown_fields(where, path):
    doc = sample("manifest")
    node = doc
    for k in where:
        node = node[k]
    node["colour"] = "red"
    _raises(doc, path, "unknown field")


@pytest.mark.parametrize("where,field", [
    ((), "id"), ((), "satellites"), (("vehicle",), "isp"), (("satellites", 3), "mass"),
    (("satellites", 0, "orbit"), "a"), (("start_orbit",), "e"),
])
def test_missing_required_fields(where, field):
    doc = sample("manifest")
    node = doc
    for k in where:
        node = node[k]
    del node[field]
    path = "".join(["$"] + [f"[{k}]" if isinstance(k, int) else f".{k}" for k in where] + [f".{field}"])
    _raises(doc, path, "missing")


@pytest.mark.parametrize("name,keys,value,path", [
    ("manifest", ("satellites", 3, "orbit", "e"), "0.1", "$.satellites[3].orbit.e"),
    ("manifest", ("satellites", 0, "mass"), True, "$.satellites[0].mass"),
    ("manifest", ("satellites",), {"sat-1": {}}, "$.satellites"),
    ("manifest", ("vehicle", "n_thrusters"), 1.5, "$.vehicle.n_thrusters"),
    ("manifest", ("id",), 7, "$.id"),
    ("manifest", ("disposal_orbit",), [], "$.disposal_orbit"),
    ("constraints", ("optimiser",), [1], "$.optimiser"),
    ("constraints", ("max_release_days", "sat-1"), "100", '$.max_release_days["sat-1"]'),
    ("eval_request", ("candidates", 1, 2), "3", "$.candidates[1][2]"),
    ("eval_request", ("candidates", 1), 3.0, "$.candidates[1]"),
    ("eval_result", ("costs", 0), [1.0], "$.costs[0]"),
    ("eval_result", ("legs", 1, 0, "durations", "drift_wait"), None, "$.legs[1][0].durations.drift_wait"),
    ("plan", ("plans", 0, "feasible"), "yes", "$.plans[0].feasible"),
    ("select", ("plan_index",), -1, "$.plan_index"),
    ("timeline", ("events", 2, "kind"), "party", "$.events[2].kind"),
    ("status", ("generation",), 1.5, "$.generation"),
    ("error", ("raw",), None, "$.raw"),
])
def test_wrong_types_and_values(name, keys, value, path):
    doc = sample(name)
    _raises(_set(doc, keys, value), path)


# -- numbers -----------------------------------------------------------------------------

@pytest.mark.parametrize("literal", ["NaN", "Infinity", "-Infinity", "1e999", "-1e400"])
def test_non_finite_numbers(literal):
    text = json.dumps(sample("manifest")).replace('"mass": 150.0', f'"mass": {literal}', 1)
    _raises(text, "$.satellites[1].mass", "not finite")


def test_non_finite_in_free_form_and_matrix():
    doc = sample("constraints")
    doc["optimiser"]["leg_variables"]["a_d"][1] = float("nan")
    _raises(json.dumps(doc), "$.optimiser.leg_variables.a_d[1]", "not finite")
    doc = sample("eval_request")
    doc["candidates"][1][0] = float("inf")
    _raises(json.dumps(doc), "$.candidates[1][0]", "not finite")


@pytest.mark.parametrize("literal", ["1e999", "-1e400", "NaN"])
def test_non_finite_literal_inside_a_float_row(literal):
    doc = sample("eval_request")
    text = json.dumps(doc).replace(repr(float(doc["candidates"][1][2])), literal, 1)
    assert literal in text
    _raises(text, "$.candidates[1][2]", "not finite")


def test_float_row_whose_sum_overflows_is_accepted():
    doc = sample("eval_request")
    width = len(doc["candidates"][0])
    doc["candidates"] = [[1.7e308] * width, [-1.7e308] * width]
    req = ma.decode(json.dumps(doc))
    assert req.candidates[0][0] == 1.7e308 and len(req.candidates) == 2


def test_node_limit_counts_float_rows():
    from msg_adapters._tree import check_tree

    check_tree({"rows": [[0.5] * 50] * 2}, max_nodes=104)  # dict + list + 2 rows + 100 floats
    with pytest.raises(ma.DecodeError) as err:
        check_tree({"rows": [[0.5] * 50] * 2}, max_nodes=103)
    assert err.value.path == "$" and "more than" in err.value.reason


def test_lone_surrogates_are_rejected_with_their_path():
    """JSON may escape a lone surrogate ("\\ud800"); UTF-8 (a ROS string) cannot carry it."""
    doc = sample("manifest")
    text = json.dumps(doc).replace('"id": "' + doc["satellites"][1]["id"] + '"', '"id": "a\\ud800"', 1)
    assert "\\ud800" in text
    _raises(text, "$.satellites[1].id", "lone surrogate")
    text = json.dumps(doc).replace('"mass": 150.0', '"\\udc00": 1, "mass": 150.0', 1)
    _raises(text, "$.satellites[1]", "lone surrogate")


def test_error_report_of_a_surrogate_is_publishable():
    exc = ma.DecodeError("$.a\ud800", "bad \udc00 value")
    rep = ma.report(exc, "/deploy/manifest", '{"a\ud800": 1}', node="planner")
    text = ma.encode(rep)
    text.encode("utf-8")  # a std_msgs/String must be valid UTF-8
    assert "\\ud800" in rep.path and "\\udc00" in rep.reason


def test_integer_out_of_range():
    text = json.dumps(sample("status")).replace('"generation": 12', '"generation": ' + "9" * 5000)
    _raises(text, "$.generation", "out of range")
    text = json.dumps(sample("status")).replace('"generation": 12', f'"generation": {2 ** 60}')
    _raises(text, "$.generation", "out of range")


# -- physics -----------------------------------------------------------------------------

@pytest.mark.parametrize("e", [1.0, 1.5, -0.1])
def test_eccentricity_out_of_range(e):
    doc = sample("manifest")
    doc["satellites"][3]["orbit"]["e"] = e
    _raises(doc, "$.satellites[3].orbit.e")


def test_periapsis_below_surface():
    doc = sample("manifest")
    doc["satellites"][2]["orbit"].update(a=1.5, e=0.4)  # rp = 0.9 DU
    _raises(doc, "$.satellites[2].orbit.a", "surface")
    doc = sample("manifest")
    doc["start_orbit"]["a"] = 0.99
    _raises(doc, "$.start_orbit.a", "surface")
    doc = sample("plan")
    doc["plans"][0]["releases"][1]["arrival"]["a"] = 1.0
    _raises(doc, "$.plans[0].releases[1].arrival.a", "surface")


def test_heliocentric_surface_uses_the_sun():
    doc = sample("manifest")
    doc["body"] = "sun"  # DU = 1 AU: the sample's orbits at ~1.1 AU are fine
    assert ma.decode(json.dumps(doc)).central_body.name == "sun"
    doc["satellites"][0]["orbit"].update(a=0.004, e=0.0)  # inside the Sun (R = 0.00465 AU)
    _raises(doc, "$.satellites[0].orbit.a", "sun's surface")


@pytest.mark.parametrize("keys,value,path", [
    (("satellites", 1, "mass"), -5.0, "$.satellites[1].mass"),
    (("satellites", 1, "mass"), 0, "$.satellites[1].mass"),
    (("vehicle", "dry_mass"), -1.0, "$.vehicle.dry_mass"),
    (("vehicle", "propellant"), -0.5, "$.vehicle.propellant"),
    (("vehicle", "isp"), 0.0, "$.vehicle.isp"),
])
def test_negative_masses(keys, value, path):
    doc = sample("manifest")
    _raises(_set(doc, keys, value), path)


def test_payload_over_capacity():
    doc = sample("manifest")
    doc["vehicle"]["payload_capacity"] = 500.0  # satellites total 520 kg
    _raises(doc, "$.vehicle.payload_capacity", "exceeds")
    del doc["vehicle"]["payload_capacity"]
    assert ma.decode(json.dumps(doc)).payload_mass == 520.0


def test_low_thrust_needs_thrust():
    doc = sample("manifest")
    doc["vehicle"]["propulsion"] = "low_thrust"
    _raises(doc, "$.vehicle.thrust", "thrust")


def test_duplicate_satellite_ids():
    doc = sample("manifest")
    doc["satellites"][3]["id"] = "sat-1"
    _raises(doc, "$.satellites[3].id", "duplicate")


def test_duplicate_json_keys():
    text = json.dumps(sample("manifest")).replace('"mass": 150.0', '"mass": 150.0, "mass": 1.0', 1)
    _raises(text, "$.satellites[1].mass", "duplicate key")


def test_bad_epoch():
    doc = sample("manifest")
    doc["start_epoch"] = "next tuesday"
    _raises(doc, "$.start_epoch", "a date, a time and a UTC offset")
    doc = sample("timeline")
    doc["events"][1]["end"] = "2026-13-01T00:00:00Z"
    _raises(doc, "$.events[1].end", "not a valid date and time")


# -- cross-field checks of the other documents -------------------------------------------

def test_plan_cross_checks():
    doc = sample("plan")
    doc["plans"][0]["order"] = ["sat-2", "sat-2"]
    _raises(doc, "$.plans[0].order[1]", "twice")
    doc = sample("plan")
    doc["plans"][0]["releases"][1]["satellite_id"] = "sat-9"
    _raises(doc, "$.plans[0].releases[1].satellite_id")
    doc = sample("plan")
    doc["plans"][0]["releases"][1]["epoch"] = "2026-01-01T00:00:00Z"
    _raises(doc, "$.plans[0].releases[1].epoch", "decrease")
    doc = sample("plan")
    doc["plans"][0]["releases"][1]["mass_after"] = 800.0
    _raises(doc, "$.plans[0].releases[1].mass_after", "grows")
    doc = sample("plan")
    doc["plans"][0]["violations"] = ["max_mission_days"]
    _raises(doc, "$.plans[0].feasible", "violations")
    doc = sample("plan")
    doc["plans"][0]["releases"].pop()
    _raises(doc, "$.plans[0].releases")


def test_eval_cross_checks():
    doc = sample("eval_result")
    doc["legs"].append([])
    _raises(doc, "$.legs", "3 leg lists for 2 candidates")
    doc = sample("eval_request")
    doc["candidates"] = []
    _raises(doc, "$.candidates")


def test_select_exactly_one():
    doc = sample("select")
    doc["policy"] = "knee"
    _raises(doc, "$.plan_index", "exactly one")
    del doc["plan_index"], doc["policy"]
    _raises(doc, "$.policy", "exactly one")


def test_timeline_cross_checks():
    doc = sample("timeline")
    doc["events"][0]["end"] = "2025-12-31T00:00:00Z"
    _raises(doc, "$.events[0].end", "before")
    doc = sample("timeline")
    doc["events"][2]["start"] = "2026-01-01T00:05:00Z"
    _raises(doc, "$.events[2].start", "sorted")
    doc = sample("timeline")
    doc["events"][2]["satellite_id"] = None
    _raises(doc, "$.events[2].satellite_id", "release")


# -- error@1 of a rejection --------------------------------------------------------------

def test_report_of_a_rejection():
    doc = sample("manifest")
    doc["satellites"][3]["orbit"]["e"] = 1.2
    text = json.dumps(doc) + " " * 2000
    with pytest.raises(ma.DecodeError) as err:
        ma.decode(text)
    rep = ma.report(err.value, "/deploy/manifest", text, node="planner")
    assert rep.path == "$.satellites[3].orbit.e" and rep.source_schema == "manifest@1"
    assert rep.raw_truncated and len(rep.raw) == 1024
    assert ma.decode_error(ma.encode(rep)) == rep
    # unparseable text: the schema is still recovered from the raw text
    with pytest.raises(ma.DecodeError) as err:
        ma.decode('{"schema": "plan@1", "plans": [')
    rep = ma.report(err.value, "/deploy/plan", '{"schema": "plan@1", "plans": [')
    assert rep.source_schema == "plan@1" and rep.path == "$" and not rep.raw_truncated


# -- eval_request@2: the binary candidate matrix ------------------------------------------

def _matrix_doc(values=None, shape=None):
    doc = sample("eval_request@2")
    if values is not None:
        a = np.asarray(values, dtype="<f8")
        doc["candidates"] = {"shape": list(a.shape) if shape is None else shape,
                             "float64_le": base64.b64encode(a.tobytes()).decode("ascii")}
    return doc


def test_eval_request_versions_decode_to_the_same_request():
    assert ma.decode(json.dumps(sample("eval_request@2"))) == ma.decode(json.dumps(sample("eval_request")))


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf")])
def test_binary_matrix_non_finite_value_is_named(value):
    _raises(_matrix_doc([[0.1, 0.2, 3.0], [0.5, value, 1.0]]), "$.candidates.float64_le",
            "value [1][1] is not finite")


@pytest.mark.parametrize("shape,needs", [([2, 2], "needs 32"), ([3, 3], "needs 72"), ([1, 6], None)])
def test_binary_matrix_length_must_match_its_shape(shape, needs):
    doc = _matrix_doc([[0.1, 0.2, 3.0], [0.5, 0.6, 1.0]], shape=shape)
    if needs is None:  # 6 values read as one row of 6: a valid, different request
        assert ma.decode(json.dumps(doc)).candidates == ((0.1, 0.2, 3.0, 0.5, 0.6, 1.0),)
    else:
        _raises(doc, "$.candidates.float64_le", needs)


@pytest.mark.parametrize("text,reason", [("!!!!", "not base64"), ("AAAAAAAAAAA", "not base64"),
                                         ("AAAA AAAAAAA=", "not base64"), ("", "too short")])
def test_binary_matrix_must_be_strict_base64(text, reason):
    doc = sample("eval_request@2")
    doc["candidates"] = {"shape": [1, 1], "float64_le": text}
    _raises(doc, "$.candidates.float64_le", reason)


@pytest.mark.parametrize("keys,value,path", [
    (("candidates", "shape"), [2], "$.candidates.shape"),
    (("candidates", "shape"), [2, 3, 1], "$.candidates.shape"),
    (("candidates", "shape", 1), 3.0, "$.candidates.shape[1]"),
    (("candidates", "shape", 0), 0, "$.candidates.shape[0]"),
    (("candidates", "shape", 1), 1001, "$.candidates.shape[1]"),
    (("candidates", "shape", 0), True, "$.candidates.shape[0]"),
    (("candidates", "float64_le"), 12, "$.candidates.float64_le"),
    (("candidates", "rows"), 2, "$.candidates.rows"),
    (("candidates",), [[0.1, 0.2, 3.0]], "$.candidates"),
])
def test_binary_matrix_fields(keys, value, path):
    doc = sample("eval_request@2")
    _raises(_set(doc, keys, value), path)


def test_binary_matrix_missing_fields():
    for field in ("shape", "float64_le"):
        doc = sample("eval_request@2")
        del doc["candidates"][field]
        _raises(doc, f"$.candidates.{field}", "missing")


def test_version_1_candidates_are_rejected_under_version_2_and_vice_versa():
    doc = sample("eval_request")
    doc["schema"] = "eval_request@2"
    _raises(doc, "$.candidates", "object")
    doc = sample("eval_request@2")
    doc["schema"] = "eval_request@1"
    _raises(doc, "$.candidates", "array")


def test_unsupported_eval_request_version_lists_the_supported_ones():
    doc = sample("eval_request@2")
    doc["schema"] = "eval_request@3"
    _raises(doc, "$.schema", "supported: 1, 2")


def test_encoding_a_non_finite_candidate_fails():
    req = ma.decode(json.dumps(sample("eval_request@2")))
    bad = ma.EvalRequest(request_id=req.request_id, problem=req.problem,
                         candidates=((0.1, float("nan"), 3.0),))
    with pytest.raises(ValueError, match="finite"):
        ma.encode(bad)


@pytest.mark.parametrize("name", ["plan", "eval_request", "eval_request@2", "manifest"])
def test_schema_with_a_trailing_newline_is_rejected(name):
    doc = sample(name)
    doc["schema"] += "\n"
    _raises(doc, "$.schema", "not of the form")
