"""eval_request@2 (@1 still read) and eval_result@1: candidate batches and their costs.

A request's candidates form a rectangular n x k matrix. eval_request@2 carries
it as ``{"shape": [n, k], "float64_le": base64 of the n*k little-endian float64
values, row by row}``; eval_request@1 as n JSON arrays of k numbers (recorded
bags hold it). Writing and parsing a batch's numbers as JSON text was the largest
part of a request's cost (docs/operations.md, "Evaluation protocol"); the bytes
are the same float64 values, so both versions decode to the same request. A
result holds n cost pairs (propellant [kg], duration [d]) and, if present,
exactly one list of legs per candidate.
"""
from __future__ import annotations

import base64
import binascii
from typing import Any, Dict

import numpy as np

from ._common import decode_leg, encode_leg
from .errors import DecodeError
from .messages import EvalProblem, EvalRequest, EvalResult, ProblemRef

REQUEST = "eval_request"
RESULT = "eval_result"
VERSION = 1  # eval_result
REQUEST_VERSION = 2


def _problem(p: ProblemRef) -> Dict[str, str]:
    return {"run_id": p.run_id, "manifest_id": p.manifest_id}


def encode_request(r: EvalRequest) -> Dict[str, Any]:
    """eval_request@2 (ValueError for a non-finite or ragged candidate matrix)."""
    return {"schema": f"{REQUEST}@{REQUEST_VERSION}", "request_id": r.request_id,
            "problem": _problem(r.problem), "candidates": encode_float64_matrix(r.candidates),
            "want_legs": bool(r.want_legs)}


def encode_request_v1(r: EvalRequest) -> Dict[str, Any]:
    """eval_request@1 (what older planners sent and recorded bags hold)."""
    return {"schema": f"{REQUEST}@1", "request_id": r.request_id,
            "problem": _problem(r.problem),
            "candidates": [[float(x) for x in row] for row in r.candidates],
            "want_legs": bool(r.want_legs)}


def encode_float64_matrix(rows) -> Dict[str, Any]:
    """``{"shape": [n, k], "float64_le": base64}`` of an n x k matrix of finite numbers."""
    a = np.asarray(rows, dtype="<f8")
    if a.ndim != 2:
        raise ValueError(f"a candidate matrix must be n x k, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError("a candidate matrix must hold finite numbers only")
    return {"shape": [int(a.shape[0]), int(a.shape[1])],
            "float64_le": base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")}


def float64_matrix(path: str, d: Dict[str, Any]):
    """Rows (tuples of floats) of an eval_request@2 matrix whose schema is already checked."""
    n, k = d["shape"]
    text = d["float64_le"]
    try:
        raw = base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError) as exc:
        raise DecodeError(f"{path}.float64_le", f"not base64 ({exc})") from None
    if len(raw) != 8 * n * k:
        raise DecodeError(f"{path}.float64_le", f"holds {len(raw)} bytes; shape {n} x {k} "
                          f"needs {8 * n * k} (little-endian float64, row by row)")
    a = np.frombuffer(raw, dtype="<f8").reshape(n, k)
    bad = ~np.isfinite(a)
    if bad.any():
        j, i = (int(x) for x in np.argwhere(bad)[0])
        raise DecodeError(f"{path}.float64_le", f"value [{j}][{i}] is not finite ({float(a[j, i])!r})")
    return tuple(map(tuple, a.tolist()))


#: Longest candidate vector accepted.
MAX_WIDTH = 1000


_FLOAT = {float}


def number_matrix(path: str, rows, width=None):
    """Rows of a rectangular matrix of JSON numbers as tuples of floats.

    The width is ``width`` if given, else that of row 0 (1..MAX_WIDTH). Hand-written
    because a batch holds thousands of numbers and per-item JSON Schema is slow.
    (Finiteness was already checked on the whole tree.)
    """
    out = []
    for j, row in enumerate(rows):
        if not isinstance(row, list):
            raise DecodeError(f"{path}[{j}]", "must be an array of numbers")
        if width is None:
            if not 1 <= len(row) <= MAX_WIDTH:
                raise DecodeError(f"{path}[{j}]", f"must hold 1 to {MAX_WIDTH} numbers")
            width = len(row)
        elif len(row) != width:
            raise DecodeError(f"{path}[{j}]", f"has {len(row)} values, expected {width} "
                              "(rows must all be as long as the first)")
        if set(map(type, row)) <= _FLOAT:
            out.append(tuple(row))
            continue
        for i, x in enumerate(row):
            if type(x) not in (int, float):  # bool is not a number here
                raise DecodeError(f"{path}[{j}][{i}]", "must be a number")
        out.append(tuple(float(x) for x in row))
    return tuple(out)


def _request(d: Dict[str, Any], candidates) -> EvalRequest:
    return EvalRequest(request_id=d["request_id"], problem=ProblemRef(**d["problem"]),
                       candidates=candidates, want_legs=d.get("want_legs", False))


def build_request(d: Dict[str, Any]) -> EvalRequest:
    """An eval_request@2 tree (schema-checked) as a request."""
    return _request(d, float64_matrix("$.candidates", d["candidates"]))


def build_request_v1(d: Dict[str, Any]) -> EvalRequest:
    """An eval_request@1 tree (schema-checked) as a request."""
    return _request(d, number_matrix("$.candidates", d["candidates"]))


def encode_result(r: EvalResult) -> Dict[str, Any]:
    doc = {"schema": f"{RESULT}@{VERSION}", "request_id": r.request_id,
           "problem": _problem(r.problem),
           "costs": [[float(c[0]), float(c[1])] for c in r.costs]}
    if r.legs is not None:
        doc["legs"] = [[encode_leg(leg) for leg in legs] for legs in r.legs]
    if r.evaluator:
        doc["evaluator"] = r.evaluator
    return doc


def build_result(d: Dict[str, Any]) -> EvalResult:
    costs = number_matrix("$.costs", d["costs"], width=2)
    legs = d.get("legs")
    if legs is not None:
        if len(legs) != len(costs):
            raise DecodeError("$.legs", f"{len(legs)} leg lists for {len(costs)} candidates")
        legs = tuple(tuple(decode_leg(f"$.legs[{j}][{i}]", ld) for i, ld in enumerate(row))
                     for j, row in enumerate(legs))
    return EvalResult(request_id=d["request_id"], problem=ProblemRef(**d["problem"]),
                      costs=costs, legs=legs, evaluator=d.get("evaluator", ""))


PROBLEM_DOC = "eval_problem"


def encode_problem(p: EvalProblem) -> Dict[str, Any]:
    return {"schema": f"{PROBLEM_DOC}@1", "run_id": p.run_id, "manifest": p.manifest,
            "constraints": p.constraints}


def build_problem(d: Dict[str, Any]) -> EvalProblem:
    return EvalProblem(run_id=d["run_id"], manifest=d["manifest"], constraints=d["constraints"])
