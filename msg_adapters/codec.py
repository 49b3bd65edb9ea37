"""Encode domain objects to wire JSON and decode wire JSON (or YAML trees) back.

Decoding runs, in order: strict JSON parse (:mod:`._tree`), generic tree
checks (finite numbers, no duplicate keys, bounded depth), the ``schema``
header (known name, supported version, the one expected), the JSON Schema of
that document (:mod:`.schemas`), and the document's own cross-field checks
while building the domain objects. Every rejection is one :class:`DecodeError`.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Callable, Dict, Mapping, Optional, Tuple

from deploy_planner.model import Constraints, Manifest

from . import cancel as _cancel
from . import constraints as _constraints
from . import evaluation as _evaluation
from . import manifest as _manifest
from . import plan as _plan
from . import selection as _selection
from . import status as _status
from . import timeline as _timeline
from ._tree import MAX_DOCUMENT_CHARS, check_tree, dumps, parse_json
from .errors import DecodeError
from .messages import (Cancel, ErrorReport, EvalProblem, EvalRequest, EvalResult, PlanSet, Selection, Status,
                       TimelineMessage)
from .schemas import validate


@dataclass(frozen=True)
class DocumentType:
    """One wire document: its name, current version, Python type, encoder and builder;
    ``older``: builders of older versions still read (their JSON Schemas are
    ``schemas.SCHEMAS["name@version"]``)."""

    name: str
    version: int
    type: type
    encode: Callable[[Any], Dict[str, Any]]
    build: Callable[[Dict[str, Any]], Any]
    older: Mapping[int, Callable[[Dict[str, Any]], Any]] = None

    @property
    def schema(self) -> str:
        return f"{self.name}@{self.version}"

    @property
    def versions(self) -> Tuple[int, ...]:
        """Versions decoded, oldest first (the last is the one written)."""
        return tuple(sorted(self.older or ())) + (self.version,)


DOCUMENTS: Dict[str, DocumentType] = {d.name: d for d in (
    DocumentType("manifest", 1, Manifest, _manifest.encode, _manifest.build_manifest),
    DocumentType("constraints", 1, Constraints, _constraints.encode, _constraints.build_constraints),
    DocumentType("eval_request", 2, EvalRequest, _evaluation.encode_request, _evaluation.build_request,
                 older={1: _evaluation.build_request_v1}),
    DocumentType("eval_result", 1, EvalResult, _evaluation.encode_result, _evaluation.build_result),
    DocumentType("plan", 2, PlanSet, _plan.encode, _plan.build, older={1: _plan.build}),
    DocumentType("select", 2, Selection, _selection.encode, _selection.build,
                 older={1: _selection.build}),
    DocumentType("timeline", 2, TimelineMessage, _timeline.encode, _timeline.build,
                 older={1: _timeline.build}),
    DocumentType("status", 2, Status, _status.encode_status, _status.build_status,
                 older={1: _status.build_status}),
    DocumentType("error", 2, ErrorReport, _status.encode_error, _status.build_error,
                 older={1: _status.build_error}),
    DocumentType("cancel", 1, Cancel, _cancel.encode, _cancel.build),
    DocumentType("eval_problem", 1, EvalProblem, _evaluation.encode_problem, _evaluation.build_problem),
)}

_BY_TYPE = {d.type: d for d in DOCUMENTS.values()}
_SCHEMA_RE = re.compile(r"^([a-z][a-z0-9_]*)@(0|[1-9][0-9]{0,5})$")


def encode_doc(obj: Any) -> Dict[str, Any]:
    """The JSON-ready dict of a domain or wire object (its type selects the schema)."""
    try:
        doc_type = _BY_TYPE[type(obj)]
    except KeyError:
        raise TypeError(f"no wire schema for {type(obj).__name__}") from None
    return doc_type.encode(obj)


def encode(obj: Any, indent: Optional[int] = None) -> str:
    """JSON text of ``obj`` (compact unless ``indent``), ready for std_msgs/String.data."""
    return dumps(encode_doc(obj), indent=indent)


def parse_header(tree: Any, expected: Optional[str] = None) -> Tuple[DocumentType, str, int]:
    """Check the ``schema`` field; returns the document type, the schema string and its
    version (one the type reads)."""
    if not isinstance(tree, dict):
        raise DecodeError("$", "a document must be a JSON object")
    if "schema" not in tree:
        raise DecodeError("$.schema", "required field is missing")
    text = tree["schema"]
    if not isinstance(text, str):
        raise DecodeError("$.schema", "must be a string 'name@version'")
    m = _SCHEMA_RE.fullmatch(text)
    if not m:
        raise DecodeError("$.schema", f"{text[:64]!r} is not of the form 'name@version'")
    name, version = m.group(1), int(m.group(2))
    doc_type = DOCUMENTS.get(name)
    if doc_type is None:
        raise DecodeError("$.schema", f"unknown schema {name!r}; known: {sorted(DOCUMENTS)}", text)
    if version not in doc_type.versions:
        raise DecodeError("$.schema", f"unsupported version {version} of {name}; "
                          f"supported: {', '.join(map(str, doc_type.versions))}", text)
    if expected is not None and name != expected:
        raise DecodeError("$.schema", f"expected a {expected} document, got {text}", text)
    return doc_type, text, version


def decode_tree(tree: Any, expected: Optional[str] = None) -> Any:
    """Decode an already parsed tree (from JSON or YAML) into its domain/wire object."""
    peek = tree.get("schema") if isinstance(tree, dict) else None
    peek = peek[:128] if isinstance(peek, str) else None
    try:
        check_tree(tree)
        doc_type, text, version = parse_header(tree, expected)
        if version == doc_type.version:
            validate(doc_type.name, tree, text)
            return doc_type.build(tree)
        validate(f"{doc_type.name}@{version}", tree, text)  # an older version still read
        return doc_type.older[version](tree)
    except DecodeError as exc:
        if exc.schema is None:
            exc.schema = peek
        raise


def decode(text, expected: Optional[str] = None, max_chars: int = MAX_DOCUMENT_CHARS) -> Any:
    """Decode JSON text (str or UTF-8 bytes); ``expected`` restricts the schema name.

    Input that exhausts the interpreter (RecursionError, MemoryError: nesting or size beyond
    what the parser and the limits of :mod:`._tree` catch first) is a DecodeError at ``$``
    too, so that no input can stop a node."""
    try:
        return decode_tree(parse_json(text, max_chars=max_chars), expected)
    except (RecursionError, MemoryError) as exc:
        raise DecodeError("$", f"document cannot be decoded: {type(exc).__name__} "
                          "(too deeply nested or too large)") from None


def _decoder(name: str):
    def fn(text, max_chars: int = MAX_DOCUMENT_CHARS):
        return decode(text, expected=name, max_chars=max_chars)

    fn.__name__ = f"decode_{name}"
    fn.__doc__ = f"Decode a {name}@{DOCUMENTS[name].version} document (DecodeError otherwise)."
    return fn


decode_manifest = _decoder("manifest")
decode_constraints = _decoder("constraints")
decode_eval_request = _decoder("eval_request")
decode_eval_result = _decoder("eval_result")
decode_plan = _decoder("plan")
decode_select = _decoder("select")
decode_timeline = _decoder("timeline")
decode_status = _decoder("status")
decode_error = _decoder("error")
decode_cancel = _decoder("cancel")
decode_eval_problem = _decoder("eval_problem")
