"""Domain and wire objects <-> the typed messages of deploy_planner_msgs (docs/wire_formats.md).

Every topic carries one message type (:data:`TYPES`). Encoding: :func:`to_msg`. Decoding:
:func:`from_msg` reads the message's fields into the tree of its document (the JSON form that
the console's YAML/JSON files and the recordings before the typed interface hold) and decodes
that with every check of :mod:`msg_adapters.codec`; a rejection is one DecodeError whose path
names the message's field (``$.satellites[2].orbit.a_du``). The evaluation round trip has its
own conversions without a tree (:mod:`.evaluation`).

Only the message classes are imported (no rclpy): the generated ``deploy_planner_msgs``
Python package, built by make (tools/build_interfaces.py).
"""
from __future__ import annotations

import dataclasses
import json
from typing import Any, Callable, Dict, NamedTuple, Optional

from .. import codec
from .._tree import dumps, parse_json
from ..errors import DecodeError
from ..messages import EvalRequest, EvalResult
from . import documents as _d
from . import evaluation as _e

PACKAGE = "deploy_planner_msgs"


class MessageType(NamedTuple):
    """One top-level message: its document name, type name and tree conversions."""

    document: str
    name: str          # e.g. "PlanSet"
    to_message: Callable[[Dict[str, Any]], Any]
    to_tree: Callable[[Any], Dict[str, Any]]

    @property
    def ros_type(self) -> str:
        """``deploy_planner_msgs/msg/<Name>``."""
        return f"{PACKAGE}/msg/{self.name}"

    @property
    def cls(self):
        return getattr(_d._msg(), self.name)


def _problem_msg(d):
    """EvalProblem of eval_problem@1, whose texts are those of :func:`document_text` (the
    planner's received documents): their trees are turned into messages as they are, so that
    the evaluators digest the very texts the run id was made of."""
    msg = _d._msg().EvalProblem(run_id=d["run_id"], manifest=_d.manifest_msg(_valid_tree(d["manifest"], "manifest")))
    if d["constraints"]:
        msg.constraints = [_d.constraints_msg(_valid_tree(d["constraints"], "constraints"))]
    return msg


def _valid_tree(text: str, document: str) -> Dict[str, Any]:
    tree = parse_json(text)
    try:
        codec.decode_tree(tree, document)
    except DecodeError as exc:
        raise ValueError(f"eval_problem's {document} is not a valid {document} document "
                         f"({exc.path}: {exc.reason}); an EvalProblem carries a {TYPES[document].name}") from None
    return tree


def _problem_tree(msg):
    return {"schema": "eval_problem@1", "run_id": str(msg.run_id),
            "manifest": document_text(msg.manifest, "manifest"),
            "constraints": document_text(msg.constraints[0], "constraints") if len(msg.constraints) else ""}


TYPES: Dict[str, MessageType] = {t.document: t for t in (
    MessageType("manifest", "Manifest", _d.manifest_msg, _d.manifest_tree),
    MessageType("constraints", "Constraints", _d.constraints_msg, _d.constraints_tree),
    MessageType("eval_request", "EvalRequest", None, None),
    MessageType("eval_result", "EvalResult", None, None),
    MessageType("plan", "PlanSet", _d.plan_set_msg, _d.plan_set_tree),
    MessageType("select", "Select", _d.select_msg, _d.select_tree),
    MessageType("timeline", "Timeline", _d.timeline_msg, _d.timeline_tree),
    MessageType("status", "Status", _d.status_msg, _d.status_tree),
    MessageType("error", "ErrorReport", _d.error_msg, _d.error_tree),
    MessageType("cancel", "Cancel", _d.cancel_msg, _d.cancel_tree),
    MessageType("eval_problem", "EvalProblem", _problem_msg, _problem_tree),
)}
_BY_NAME = {t.name: t for t in TYPES.values()}
#: ``deploy_planner_msgs/msg/<Name>`` -> its document name
DOCUMENT_OF = {t.ros_type: t.document for t in TYPES.values()}


def message_type(msg) -> MessageType:
    """The MessageType of a message (by its class name; KeyError if not one of ours)."""
    return _BY_NAME[type(msg).__name__]


def to_msg(obj: Any):
    """The typed message of a domain or wire object (ValueError if a value has no field)."""
    if isinstance(obj, EvalRequest):
        return _e.request_msg(obj)
    if isinstance(obj, EvalResult):
        return _e.result_msg(obj)
    tree = codec.encode_doc(obj)
    name = tree["schema"].split("@", 1)[0]
    return TYPES[name].to_message(tree)


def to_tree(msg, document: Optional[str] = None) -> Dict[str, Any]:
    """The document tree of a message (``document``: its document name, when the message is
    not a compiled class, e.g. decoded from a bag); DecodeError for what no tree holds."""
    t = TYPES[document] if document else message_type(msg)
    if t.document == "eval_request":
        return codec.encode_doc(_e.request_from_msg(msg))
    if t.document == "eval_result":
        return codec.encode_doc(_e.result_from_msg(msg))
    return t.to_tree(msg)


def document_text(msg, document: Optional[str] = None) -> str:
    """Canonical JSON of a message's document tree: what the run ids digest, and the raw text
    of an error report (the message's content in the console's file format). Never raises: a
    tree with non-finite numbers is written with NaN/Infinity (no document decodes from it),
    and a message no tree holds as its fields (:func:`fields_text`)."""
    try:
        tree = to_tree(msg, document)
    except (DecodeError, RecursionError, MemoryError):
        return fields_text(msg)
    try:
        return dumps(tree)
    except ValueError:
        return json.dumps(tree, allow_nan=True, ensure_ascii=False, separators=(",", ":"))
    except (RecursionError, MemoryError):
        return fields_text(msg)


def _field_names(msg):
    if hasattr(msg, "get_fields_and_field_types"):  # a compiled message
        return list(msg.get_fields_and_field_types())
    if dataclasses.is_dataclass(msg):  # rosbags
        return [f.name for f in dataclasses.fields(msg)]
    return list(getattr(msg, "__slots__", ()))  # mcap-ros2-support


def _plain(value, depth: int = 0):
    if isinstance(value, (str, bool, int, float)) or value is None:
        return value
    if getattr(value, "shape", None) == ():  # a numpy scalar (rosbags' arrays)
        return value.item()
    if depth > 40:
        return "..."
    names = _field_names(value)
    if names:
        return {n: _plain(getattr(value, n), depth + 1) for n in names}
    try:
        return [_plain(v, depth + 1) for v in value]
    except TypeError:
        return str(value)


def fields_text(msg, limit: int = 65536) -> str:
    """JSON of a message's fields, the same for a compiled message and for one decoded from a
    bag by mcap-ros2-support or rosbags (``{"Name": {field: value, ...}}``; NaN as NaN), cut at
    about ``limit`` characters."""
    name = type(msg).__name__.rsplit("__", 1)[-1]
    text = json.dumps({name: _plain(msg)}, allow_nan=True, ensure_ascii=False, separators=(",", ":"),
                      default=str)
    return text if len(text) <= limit else text[:limit] + "..."


def message_path_of(path: str, text: str, document: str) -> str:
    """The message-field path of a tree ``path`` in the document ``text`` (one
    :func:`document_text` wrote; e.g. a constraint found wrong when a run starts); ``path``
    itself if the text holds no message."""
    try:
        return _d.message_path(path, TYPES[document].to_message(parse_json(text)))
    except Exception:  # noqa: BLE001 - only a nicer path
        return path


def from_msg(msg, expected: Optional[str] = None, document: Optional[str] = None) -> Any:
    """The domain or wire object of a typed message, checked as its document is; DecodeError
    naming the message's field. ``expected``: the document name the topic carries."""
    t = TYPES[document] if document else message_type(msg)
    if expected is not None and t.document != expected:
        raise DecodeError("$", f"expected a {TYPES[expected].name} message, got {t.name}")
    if t.document == "eval_request":
        return _e.request_from_msg(msg)
    if t.document == "eval_result":
        return _e.result_from_msg(msg)
    try:
        return codec.decode_tree(t.to_tree(msg), t.document)
    except DecodeError as exc:
        exc.path = _d.message_path(exc.path, msg, exc.reason.startswith(("invalid key", "duplicate")))
        exc.schema = t.ros_type
        exc.args = (f"{exc.path}: {exc.reason}",)
        raise


rows_request_msg = _e.rows_request_msg

__all__ = ["DOCUMENT_OF", "TYPES", "message_path_of", "rows_request_msg", "MessageType", "document_text", "from_msg", "message_type", "to_msg", "to_tree"]
