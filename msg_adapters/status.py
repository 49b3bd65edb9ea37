"""status@2 (progress of a planning run) and error@2 (a rejected input).

status@2 adds the states ``queued`` (a manifest accepted, its run id bound, waiting for the
worker) and ``cancelling`` (a cancel@1 reached the running run, which stops at its next
generation), and the optional ``request_id`` of the cancel@1 a status answers; error@2 adds the optional ``request_id`` of the rejected select@2 or cancel@1, so
that the console that sent it finds its answer. status@1 and error@1 are still read.
"""
from __future__ import annotations

import json
import re
from typing import Any, Dict, Optional

from ._common import omit_none
from .errors import DecodeError
from .messages import ErrorReport, Status
from .schemas import RAW_LIMIT

STATUS = "status"
ERROR = "error"
VERSION = 2


def encode_status(s: Status) -> Dict[str, Any]:
    doc = omit_none({"schema": f"{STATUS}@{VERSION}", "run_id": s.run_id, "state": s.state,
                     "generation": int(s.generation), "evaluations": int(s.evaluations),
                     "front_size": int(s.front_size), "hypervolume": s.hypervolume,
                     "eta_s": s.eta_s})
    if s.node:
        doc["node"] = s.node
    if s.request_id is not None:
        doc["request_id"] = s.request_id
    return doc


def build_status(d: Dict[str, Any]) -> Status:
    return Status(run_id=d["run_id"], state=d["state"], generation=int(d["generation"]),
                  evaluations=int(d["evaluations"]), front_size=int(d["front_size"]),
                  hypervolume=d.get("hypervolume"), eta_s=d.get("eta_s"), node=d.get("node", ""),
                  request_id=d.get("request_id"))


def encode_error(e: ErrorReport) -> Dict[str, Any]:
    doc = {"schema": f"{ERROR}@{VERSION}", "source_schema": e.source_schema, "topic": e.topic,
           "path": e.path, "reason": e.reason, "raw": e.raw, "raw_truncated": e.raw_truncated}
    if e.node:
        doc["node"] = e.node
    if e.request_id is not None:
        doc["request_id"] = e.request_id
    return doc


def build_error(d: Dict[str, Any]) -> ErrorReport:
    return ErrorReport(topic=d["topic"], path=d["path"], reason=d["reason"], raw=d["raw"],
                       source_schema=d.get("source_schema"),
                       raw_truncated=d.get("raw_truncated", False), node=d.get("node", ""),
                       request_id=d.get("request_id"))


def request_id_of(raw) -> Optional[str]:
    """The ``request_id`` string of a (possibly invalid) JSON document, if it has a usable one."""
    if isinstance(raw, (bytes, bytearray, memoryview)):
        raw = bytes(raw).decode("utf-8", errors="replace")
    if not isinstance(raw, str) or len(raw) > 65536:
        return None
    try:
        tree = json.loads(raw)
    except (ValueError, RecursionError):
        return None
    return usable_request_id(tree.get("request_id") if isinstance(tree, dict) else None)


def usable_request_id(rid) -> Optional[str]:
    """``rid`` if it is a usable request id (a string of 1 to 128 characters, none a control
    character; lone surrogates escaped), else None."""
    if isinstance(rid, str) and 1 <= len(rid) <= 128 and not _CONTROL.search(rid):
        return _utf8(rid)
    return None


_CONTROL = re.compile("[\u0000-\u001f\u007f]")


_SCHEMA_FIELD = re.compile(r'"schema"\s*:\s*("(?:[^"\\]|\\.){0,128}")')


def report(exc: DecodeError, topic: str, raw, node: str = "",
           request_id: Optional[str] = None) -> ErrorReport:
    """The error@2 record for a DecodeError raised on ``raw`` received on ``topic``.

    ``raw`` (str or bytes) is kept up to :data:`RAW_LIMIT` characters. The
    offending schema is the exception's, else whatever ``"schema": "..."``
    the text holds (it may be unparseable JSON). ``request_id``: that of the
    rejected request (:func:`request_id_of` reads it from ``raw``).
    """
    if isinstance(raw, (bytes, bytearray, memoryview)):
        raw = bytes(raw).decode("utf-8", errors="replace")
    raw = str(raw)
    schema: Optional[str] = exc.schema
    if schema is None:
        m = _SCHEMA_FIELD.search(raw[:65536])
        if m:
            try:
                schema = json.loads(m.group(1))
            except ValueError:
                schema = None
    return ErrorReport(topic=_utf8(topic[:256]), path=_utf8(exc.path[:1024]), reason=_utf8(exc.reason[:2048]),
                       raw=_utf8(raw[:RAW_LIMIT]), source_schema=None if schema is None else _utf8(schema[:128]),
                       raw_truncated=len(raw) > RAW_LIMIT, node=_utf8(node[:128]),
                       request_id=None if request_id is None else _utf8(request_id[:128]))


def _utf8(text: str) -> str:
    """``text`` with lone surrogates written as \\udXXX escapes, so the report can be published."""
    return text if text.isascii() else text.encode("utf-8", "backslashreplace").decode("utf-8")
