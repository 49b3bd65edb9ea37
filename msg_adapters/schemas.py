"""JSON Schemas (Draft 2020-12) of the wire documents, and jsonschema errors -> DecodeError.

The schemas state types, required fields, ranges and ``additionalProperties:
false``; cross-field physics (periapsis above the surface, payload within
capacity, order versus releases, epochs in sequence) is checked by hand in
the per-document modules. Every schema is written for version 1, except
eval_request's, select's, timeline's, status's and error's (version 2; version 1 is
still read).
"""
from __future__ import annotations

import re
from functools import lru_cache
from typing import Any, Dict

from jsonschema import Draft202012Validator, validators
from jsonschema.exceptions import ValidationError, best_match

from deploy_planner.astro.bodies import BODIES
from deploy_planner.model import PROPULSION_KINDS

from .errors import DecodeError, format_path
from .evaluation import MAX_WIDTH

#: Longest raw text kept in an error@1 report.
RAW_LIMIT = 1024

#: 1..128 characters, none a control character. Not "...+$": Python's re (jsonschema's) lets "$"
#: match before a final newline, so "demo\n" passed; "(?![\s\S])" is the end in every dialect.
ID = {"type": "string", "minLength": 1, "maxLength": 128,
      "pattern": "^[^\\u0000-\\u001f\\u007f]+(?![\\s\\S])"}
NAME = {"type": "string", "minLength": 1, "maxLength": 64, "pattern": "^[a-z][a-z0-9_]*(?![\\s\\S])"}
EPOCH = {"type": "string", "minLength": 4, "maxLength": 40}
NUMBER = {"type": "number"}
POSITIVE = {"type": "number", "exclusiveMinimum": 0}
NON_NEGATIVE = {"type": "number", "minimum": 0}
COUNT = {"type": "integer", "minimum": 0}


def _obj(properties: Dict[str, Any], required=(), **extra) -> Dict[str, Any]:
    return {"type": "object", "properties": properties, "required": list(required),
            "additionalProperties": False, **extra}


def _nullable(schema: Dict[str, Any]) -> Dict[str, Any]:
    return {"anyOf": [schema, {"type": "null"}]}


ORBIT = _obj({
    "a": POSITIVE,
    "e": {"type": "number", "minimum": 0, "exclusiveMaximum": 1},
    "i": {"type": "number", "minimum": 0, "maximum": 180},
    "raan": NUMBER, "argp": NUMBER, "nu": NUMBER,
    "ltan_h": {"type": ["number", "null"], "minimum": 0, "exclusiveMaximum": 24},
}, required=("a", "e", "i"))

LEG = _obj({
    "kind": NAME,
    "propellant": NON_NEGATIVE,
    "durations": {"type": "object", "propertyNames": NAME, "additionalProperties": NON_NEGATIVE},
    "dv": {"type": "array", "items": NUMBER, "maxItems": 64},
    "variables": {"type": "object", "propertyNames": NAME, "additionalProperties": NUMBER},
}, required=("kind", "propellant", "durations"))

PROBLEM = _obj({"run_id": ID, "manifest_id": ID}, required=("run_id", "manifest_id"))

_HEADER = {"schema": {"type": "string"}}

MANIFEST = _obj({
    **_HEADER,
    "id": ID,
    "body": {"enum": sorted(BODIES)},
    "strategy": NAME,
    "start_epoch": EPOCH,
    "vehicle": _obj({
        "dry_mass": POSITIVE,
        "propellant": NON_NEGATIVE,
        "isp": POSITIVE,
        "thrust": NON_NEGATIVE,
        "n_thrusters": {"type": "integer", "minimum": 1, "maximum": 1000},
        "propulsion": {"enum": list(PROPULSION_KINDS)},
        "payload_capacity": {"type": ["number", "null"], "exclusiveMinimum": 0},
    }, required=("dry_mass", "propellant", "isp")),
    "start_orbit": ORBIT,
    "satellites": {"type": "array", "minItems": 1, "maxItems": 1000, "items": _obj({
        "id": ID, "mass": POSITIVE, "orbit": ORBIT,
        "slot": {"type": ["number", "null"]},
    }, required=("id", "mass", "orbit"))},
    "disposal_orbit": _nullable(ORBIT),
}, required=("schema", "id", "start_epoch", "vehicle", "start_orbit", "satellites"))

CONSTRAINTS = _obj({
    **_HEADER,
    "max_mission_days": {"type": ["number", "null"], "exclusiveMinimum": 0},
    "max_release_days": {"type": "object", "propertyNames": ID, "additionalProperties": POSITIVE,
                         "maxProperties": 1000},
    "propellant_budget": {"type": ["number", "null"], "exclusiveMinimum": 0},
    "penalty_factor": POSITIVE,
    # keys, types, ranges and budgets: planning.OPTIMISER_RULES, checked by constraints.py
    # (planning.check_optimiser) with the same paths and plain-word reasons
    "optimiser": {"type": "object"},
}, required=("schema",))

#: Most rows of a candidate matrix, a result's costs or legs; most values per candidate row.
MAX_ROWS = 100000
MAX_COLS = MAX_WIDTH


def _eval_request(candidates: Dict[str, Any]) -> Dict[str, Any]:
    return _obj({
        **_HEADER,
        "request_id": ID,
        "problem": PROBLEM,
        "candidates": candidates,
        "want_legs": {"type": "boolean"},
    }, required=("schema", "request_id", "problem", "candidates"))


# rows checked by hand (evaluation.number_matrix): jsonschema costs ~20 us per number
EVAL_REQUEST_1 = _eval_request({"type": "array", "minItems": 1, "maxItems": MAX_ROWS})

#: eval_request@2: the candidate matrix as little-endian float64 bytes in base64 (the bytes'
#: length and values are checked by hand, evaluation.float64_matrix).
MATRIX = _obj({
    "shape": {"type": "array", "prefixItems": [{"type": "integer", "minimum": 1, "maximum": MAX_ROWS},
                                               {"type": "integer", "minimum": 1, "maximum": MAX_COLS}],
              "minItems": 2, "maxItems": 2},
    "float64_le": {"type": "string", "minLength": 1},
}, required=("shape", "float64_le"))

EVAL_REQUEST = _eval_request(MATRIX)

EVAL_RESULT = _obj({
    **_HEADER,
    "request_id": ID,
    "problem": PROBLEM,
    "costs": {"type": "array", "minItems": 1, "maxItems": MAX_ROWS},  # rows checked by hand
    "legs": _nullable({"type": "array", "maxItems": MAX_ROWS,
                       "items": {"type": "array", "maxItems": 1001, "items": LEG}}),
    "evaluator": {"type": "string", "maxLength": 128},
}, required=("schema", "request_id", "problem", "costs"))

RELEASE = _obj({
    "satellite_id": ID, "leg": LEG, "epoch": EPOCH, "arrival": ORBIT, "mass_after": POSITIVE,
}, required=("satellite_id", "leg", "epoch", "arrival", "mass_after"))

_PLAN_ITEM_FIELDS = {
    "order": {"type": "array", "minItems": 1, "maxItems": 1000, "items": ID},
    "releases": {"type": "array", "maxItems": 1000, "items": RELEASE},
    "propellant": NON_NEGATIVE,
    "duration": NON_NEGATIVE,
    "feasible": {"type": "boolean"},
    "violations": {"type": "array", "maxItems": 1000, "items": {"type": "string", "maxLength": 512}},
    "disposal": _nullable(LEG),
}
_PLAN_ITEM_REQUIRED = ("order", "releases", "propellant", "duration", "feasible")
PLAN_ITEM_1 = _obj(_PLAN_ITEM_FIELDS, required=_PLAN_ITEM_REQUIRED)
#: plan@2's plan: plan@1's and the optimiser that found it.
PLAN_ITEM = _obj({**_PLAN_ITEM_FIELDS, "found_by": {"type": "string", "maxLength": 64}},
                 required=_PLAN_ITEM_REQUIRED)

_PLAN_FIELDS = {
    **_HEADER,
    "run_id": ID,
    "manifest_id": ID,
    "body": {"enum": sorted(BODIES)},
}
PLAN_1 = _obj({**_PLAN_FIELDS, "plans": {"type": "array", "maxItems": 10000, "items": PLAN_ITEM_1}},
              required=("schema", "run_id", "manifest_id", "plans"))
#: plan@2: plan@1 with ``final`` (required) and the plans' ``found_by``.
PLAN = _obj({**_PLAN_FIELDS, "final": {"type": "boolean"},
             "plans": {"type": "array", "maxItems": 10000, "items": PLAN_ITEM}},
            required=("schema", "run_id", "manifest_id", "final", "plans"))

SELECTION_POLICIES = ("min_propellant", "min_duration", "knee")

_SELECT_FIELDS = {
    **_HEADER,
    "run_id": ID,
    "plan_index": {"type": ["integer", "null"], "minimum": 0},
    "policy": {"enum": [*SELECTION_POLICIES, None]},
}
SELECT_1 = _obj(_SELECT_FIELDS, required=("schema", "run_id"))
#: select@2: select@1 and the console's request id, echoed in the answer (timeline or error).
SELECT = _obj({**_SELECT_FIELDS, "request_id": _nullable(ID)}, required=("schema", "run_id"))

#: cancel@1: a run id, or "*" for the running run and every queued one.
CANCEL = _obj({**_HEADER, "run_id": ID, "request_id": ID}, required=("schema", "run_id", "request_id"))

EVENT_KINDS = ("burn", "coast", "drift_wait", "phasing", "release", "disposal")

_TIMELINE_FIELDS = {
    **_HEADER,
    "run_id": ID,
    "manifest_id": ID,
    "plan_index": COUNT,
    "events": {"type": "array", "maxItems": 100000, "items": _obj({
        "kind": {"enum": list(EVENT_KINDS)},
        "start": EPOCH, "end": EPOCH,
        "satellite_id": {"anyOf": [ID, {"type": "null"}]},
        "details": {"type": "object"},
    }, required=("kind", "start", "end"))},
}
_TIMELINE_REQUIRED = ("schema", "run_id", "manifest_id", "plan_index", "events")
TIMELINE_1 = _obj(_TIMELINE_FIELDS, required=_TIMELINE_REQUIRED)
#: timeline@2: timeline@1 and the request id of the select@2 it answers (if any).
TIMELINE = _obj({**_TIMELINE_FIELDS, "request_id": _nullable(ID)}, required=_TIMELINE_REQUIRED)

#: status@2 states; status@1 had all but "queued" and "cancelling".
RUN_STATES = ("idle", "queued", "running", "cancelling", "finished", "aborted")


def _status(states, **extra) -> Dict[str, Any]:
    return _obj({
        **_HEADER,
        "run_id": ID,
        "node": {"type": "string", "maxLength": 128},
        "state": {"enum": list(states)},
        "generation": COUNT,
        "evaluations": COUNT,
        "front_size": COUNT,
        "hypervolume": {"type": ["number", "null"], "minimum": 0},
        "eta_s": {"type": ["number", "null"], "minimum": 0},
        **extra,
    }, required=("schema", "run_id", "state", "generation", "evaluations", "front_size"))


STATUS_1 = _status(s for s in RUN_STATES if s not in ("queued", "cancelling"))
#: status@2: the states queued and cancelling, and the request id of the cancel@1 a status answers.
STATUS = _status(RUN_STATES, request_id=_nullable(ID))

_ERROR_FIELDS = {
    **_HEADER,
    "source_schema": {"type": ["string", "null"], "maxLength": 128},
    "topic": {"type": "string", "maxLength": 256},
    "path": {"type": "string", "maxLength": 1024},
    "reason": {"type": "string", "maxLength": 2048},
    "raw": {"type": "string", "maxLength": RAW_LIMIT},
    "raw_truncated": {"type": "boolean"},
    "node": {"type": "string", "maxLength": 128},
}
#: eval_problem@1: the texts of the running run's manifest and constraints ("" for none);
#: each is decoded with its own schema when an evaluator builds the run's problem.
EVAL_PROBLEM = _obj({
    **_HEADER,
    "run_id": ID,
    "manifest": {"type": "string", "minLength": 1},
    "constraints": {"type": "string"},
}, required=("schema", "run_id", "manifest", "constraints"))

_ERROR_REQUIRED = ("schema", "topic", "path", "reason", "raw")
ERROR_1 = _obj(_ERROR_FIELDS, required=_ERROR_REQUIRED)
#: error@2: error@1 and the request id of the rejected select@2 or cancel@1 (if readable).
ERROR = _obj({**_ERROR_FIELDS, "request_id": _nullable(ID)}, required=_ERROR_REQUIRED)

#: schema name -> JSON Schema of its current version; "name@version" -> that of an older
#: version still read (eval_request@1, select@1, timeline@1, status@1, error@1: recorded bags
#: hold them).
SCHEMAS: Dict[str, Dict[str, Any]] = {
    "manifest": MANIFEST, "constraints": CONSTRAINTS, "eval_request": EVAL_REQUEST,
    "eval_result": EVAL_RESULT, "plan": PLAN, "select": SELECT, "timeline": TIMELINE,
    "status": STATUS, "error": ERROR, "cancel": CANCEL, "eval_problem": EVAL_PROBLEM, "eval_request@1": EVAL_REQUEST_1,
    "plan@1": PLAN_1, "select@1": SELECT_1, "timeline@1": TIMELINE_1, "status@1": STATUS_1, "error@1": ERROR_1,
}


def _is_integer(checker, instance) -> bool:
    # Draft 2020-12 counts 1.0 (and 1e308) as an integer; on the wire an integer is written as one.
    return isinstance(instance, int) and not isinstance(instance, bool)


#: Draft 2020-12 with a strict "integer" type.
StrictValidator = validators.extend(
    Draft202012Validator,
    type_checker=Draft202012Validator.TYPE_CHECKER.redefine("integer", _is_integer))


@lru_cache(maxsize=None)
def validator(name: str):
    """The (cached) validator of schema ``name``."""
    schema = {"$schema": "https://json-schema.org/draft/2020-12/schema", **SCHEMAS[name]}
    Draft202012Validator.check_schema(schema)
    return StrictValidator(schema)


def validate(name: str, doc: Any, schema_text: str) -> None:
    """Validate ``doc`` against the schema ``name``; raise DecodeError at the offending path."""
    plain = PLAIN.get(name)
    if plain is not None and plain(doc):
        return
    err = best_match(validator(name).iter_errors(doc))
    if err is not None:
        raise to_decode_error(err, schema_text)


# -- plain documents of the evaluation round trip, accepted without jsonschema -----------------
# jsonschema costs 0.05-0.08 ms per document whatever its size, paid twice per batch on the
# evaluation round trip. These predicates accept only documents that certainly satisfy
# EVAL_REQUEST / EVAL_RESULT (anything else, e.g. a result with legs, goes through jsonschema,
# which also words the errors); test/msg_adapters/test_plain.py checks them against it.

_CONTROL = re.compile("[\u0000-\u001f\u007f]")


def _plain_id(x) -> bool:
    return type(x) is str and 1 <= len(x) <= 128 and _CONTROL.search(x) is None


def _plain_problem(p) -> bool:
    return type(p) is dict and len(p) == 2 and _plain_id(p.get("run_id")) and _plain_id(p.get("manifest_id"))


_REQUEST_KEYS = frozenset(("schema", "request_id", "problem", "candidates", "want_legs"))
_RESULT_KEYS = frozenset(("schema", "request_id", "problem", "costs", "legs", "evaluator"))


def _plain_head(d, keys: frozenset) -> bool:
    """A plain JSON object with only ``keys`` and a string ``schema``."""
    return type(d) is dict and d.keys() <= keys and type(d.get("schema")) is str


def _plain_eval_request(d) -> bool:
    if not _plain_head(d, _REQUEST_KEYS):
        return False
    c = d.get("candidates")
    if type(c) is not dict or len(c) != 2 or type(c.get("float64_le")) is not str or not c["float64_le"]:
        return False
    shape = c.get("shape")
    if type(shape) is not list or len(shape) != 2 or type(shape[0]) is not int or type(shape[1]) is not int:
        return False
    return (1 <= shape[0] <= MAX_ROWS and 1 <= shape[1] <= MAX_COLS and _plain_id(d.get("request_id"))
            and _plain_problem(d.get("problem")) and type(d.get("want_legs", False)) is bool)


def _plain_eval_result(d) -> bool:
    if not _plain_head(d, _RESULT_KEYS):
        return False
    costs, who = d.get("costs"), d.get("evaluator", "")
    return (type(costs) is list and 1 <= len(costs) <= MAX_ROWS and d.get("legs") is None
            and type(who) is str and len(who) <= 128 and _plain_id(d.get("request_id"))
            and _plain_problem(d.get("problem")))


#: schema name -> predicate that accepts only valid documents (others: jsonschema decides).
PLAIN = {"eval_request": _plain_eval_request, "eval_result": _plain_eval_result}


def to_decode_error(err: ValidationError, schema_text: str = None) -> DecodeError:
    """Translate one jsonschema error into a DecodeError whose path names the field."""
    # anyOf (nullable fields): report the most specific branch error.
    while err.context:
        err = min(err.context, key=lambda e: (-len(e.absolute_path), str(e.validator)))
    parts = list(err.absolute_path)
    kind = err.validator
    if kind == "required" and isinstance(err.instance, dict):
        missing = [p for p in err.validator_value if p not in err.instance]
        parts.append(missing[0])
        return DecodeError(format_path(parts), "required field is missing", schema_text)
    if kind == "additionalProperties" and isinstance(err.instance, dict):
        known = set(err.schema.get("properties", {}))
        extra = sorted(k for k in err.instance if k not in known)
        if extra:
            parts.append(extra[0])
            return DecodeError(format_path(parts), "unknown field", schema_text)
    if "propertyNames" in err.absolute_schema_path and isinstance(err.instance, str):
        parts.append(err.instance)
        return DecodeError(format_path(parts), f"invalid key: {_short(err.message)}", schema_text)
    if kind == "type":
        return DecodeError(format_path(parts), f"must be of type {_types(err.validator_value)}, "
                           f"got {_json_type(err.instance)}", schema_text)
    template = _MESSAGES.get(kind)
    if template is not None:
        inst = err.instance
        size = len(inst) if isinstance(inst, (list, dict, str)) else None
        return DecodeError(format_path(parts), template.format(v=err.validator_value, size=size,
                                                               got=_short(repr(inst), 60)),
                           schema_text)
    return DecodeError(format_path(parts), _short(err.message), schema_text)


_MESSAGES = {
    "minimum": "must be >= {v}, got {got}",
    "maximum": "must be <= {v}, got {got}",
    "exclusiveMinimum": "must be > {v}, got {got}",
    "exclusiveMaximum": "must be < {v}, got {got}",
    "enum": "must be one of {v}, got {got}",
    "minItems": "too short: needs at least {v} items, got {size}",
    "maxItems": "too long: at most {v} items, got {size}",
    "minLength": "too short: at least {v} characters",
    "maxLength": "too long: at most {v} characters, got {size}",
    "maxProperties": "too many fields: at most {v}, got {size}",
    "pattern": "{got} does not match {v}",
}


def _types(v) -> str:
    return " or ".join(v) if isinstance(v, list) else str(v)


def _json_type(x) -> str:
    if x is None:
        return "null"
    if isinstance(x, bool):
        return "boolean"
    if isinstance(x, (int, float)):
        return "number"
    if isinstance(x, str):
        return "string"
    if isinstance(x, list):
        return "array"
    return "object"


def _short(message: str, limit: int = 200) -> str:
    return message if len(message) <= limit else message[:limit] + "..."
