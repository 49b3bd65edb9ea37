"""Wire formats of deploy_planner: domain types <-> the typed messages of deploy_planner_msgs
(:mod:`msg_adapters.typed`, what every topic carries) and <-> versioned JSON documents (the
console's YAML/JSON files, plan.json, the recordings made before the typed interface, and the
tree form in which a typed message is checked).

Every document carries ``"schema": "<name>@<version>"``; the documents are
manifest@1, constraints@1, eval_request@2 (eval_request@1 is still read),
eval_result@1, plan@2, select@2, timeline@2, status@2, error@2 (their version 1 is still
read) and cancel@1 (docs/wire_formats.md). Decoding validates and raises one :class:`DecodeError` whose
``path`` is the JSON path of the offending field. :mod:`msg_adapters.topics` holds the
topic table and QoS.

Public surface::

    encode(obj) -> str                  decode(text, expected=None) -> object
    decode_manifest(text), decode_constraints(text), ... one per schema
    load_manifest_yaml(path), load_constraints_yaml(path), load_yaml(path)
    report(exc, topic, raw) -> ErrorReport (the error@2 record of a rejection)
    typed.to_msg(obj) -> message        typed.from_msg(msg, expected=None) -> object
"""
from .codec import (DOCUMENTS, decode, decode_cancel, decode_constraints, decode_error, decode_eval_problem,
                    decode_eval_request, decode_eval_result, decode_manifest, decode_plan,
                    decode_select, decode_status, decode_timeline, decode_tree, encode, encode_doc)
from .errors import DecodeError
from .messages import (Cancel, ErrorReport, EvalProblem, EvalRequest, EvalResult, PlanSet, ProblemRef,
                       Selection, Status, TimelineMessage)
from .status import report, request_id_of
from .yaml_io import (dump_yaml, load_constraints_yaml, load_manifest_yaml, load_select_yaml,
                      load_yaml, parse_yaml)

__all__ = [
    "DOCUMENTS", "Cancel", "DecodeError", "ErrorReport", "EvalProblem", "EvalRequest", "EvalResult", "PlanSet",
    "ProblemRef", "Selection", "Status", "TimelineMessage", "decode", "decode_cancel",
    "decode_constraints", "decode_error", "decode_eval_problem", "decode_eval_request", "decode_eval_result", "decode_manifest", "decode_plan",
    "decode_select", "decode_status", "decode_timeline", "decode_tree", "dump_yaml", "encode",
    "encode_doc", "load_constraints_yaml", "load_manifest_yaml", "load_select_yaml", "load_yaml",
    "parse_yaml", "report", "request_id_of",
]
