"""The evaluation round trip in typed messages, without a tree in between: EvalRequest's
candidates are one float64 array (n_candidates x width, row by row) and EvalResult's costs
two float64 arrays; the arrays go in and out as buffers (no per-number Python work).

The checks are those of eval_request@2 and eval_result@1 (:mod:`msg_adapters.evaluation`),
with the same paths in the messages' field names.
"""
from __future__ import annotations

import array
import re

import numpy as np

from .._common import encode_leg
from ..errors import DecodeError
from ..evaluation import MAX_WIDTH
from ..messages import EvalRequest, EvalResult, ProblemRef
from ..schemas import _CONTROL, MAX_ROWS
from .documents import _msg, leg_msg, leg_tree


def _float64s(values) -> array.array:
    out = array.array("d")
    out.frombytes(np.ascontiguousarray(values, dtype=np.float64).tobytes())
    return out


def check_id(path: str, value, optional: bool = False) -> str:
    """An id: 1 to 128 characters, none a control character ("" allowed if ``optional``)."""
    s = str(value)
    if optional and s == "":
        return s
    if not 1 <= len(s) <= 128:
        raise DecodeError(path, "too short: at least 1 characters" if not s else
                          f"too long: at most 128 characters, got {len(s)}")
    if _CONTROL.search(s):
        raise DecodeError(path, "must not hold a control character")
    return s


def _problem_msg(p: ProblemRef):
    return _msg().ProblemRef(run_id=p.run_id, manifest_id=p.manifest_id)


def _problem(msg) -> ProblemRef:
    return ProblemRef(check_id("$.problem.run_id", msg.problem.run_id),
                      check_id("$.problem.manifest_id", msg.problem.manifest_id))


def request_msg(r: EvalRequest):
    """EvalRequest message of a request (ValueError for a ragged or non-finite matrix)."""
    return rows_request_msg(r.request_id, r.problem, r.candidates, r.want_legs)


def rows_request_msg(request_id: str, problem: ProblemRef, rows, want_legs: bool = False):
    """EvalRequest message of the n x k candidate matrix ``rows`` (any array-like; ValueError
    for a ragged or non-finite one), without building an :class:`EvalRequest` first."""
    a = np.asarray(rows, dtype=np.float64)
    if a.ndim != 2:
        raise ValueError(f"a candidate matrix must be n x k, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError("a candidate matrix must hold finite numbers only")
    return _msg().EvalRequest(request_id=request_id, problem=_problem_msg(problem),
                              n_candidates=a.shape[0], width=a.shape[1], candidates=_float64s(a),
                              want_legs=bool(want_legs))


def request_from_msg(msg) -> EvalRequest:
    """The request of an EvalRequest message (DecodeError naming the field)."""
    rid = check_id("$.request_id", msg.request_id)
    n, k = int(msg.n_candidates), int(msg.width)
    if not 1 <= n <= MAX_ROWS:
        raise DecodeError("$.n_candidates", f"must be 1 to {MAX_ROWS}, got {n}")
    if not 1 <= k <= MAX_WIDTH:
        raise DecodeError("$.width", f"must be 1 to {MAX_WIDTH}, got {k}")
    a = _values(msg.candidates)
    if a.size != n * k:
        raise DecodeError("$.candidates", f"holds {a.size} values; {n} candidates of width {k} need {n * k}")
    a = a.reshape(n, k)
    bad = ~np.isfinite(a)
    if bad.any():
        j, i = (int(x) for x in np.argwhere(bad)[0])
        raise DecodeError(f"$.candidates[{j * k + i}]", f"value [{j}][{i}] is not finite ({float(a[j, i])!r})")
    return EvalRequest(request_id=rid, problem=_problem(msg), candidates=tuple(map(tuple, a.tolist())),
                       want_legs=bool(msg.want_legs))


def result_msg(r: EvalResult):
    m = _msg()
    c = np.asarray(r.costs, dtype=np.float64).reshape(-1, 2)
    legs = [] if r.legs is None else [m.CandidateLegs(legs=[leg_msg(encode_leg(leg)) for leg in row])
                                       for row in r.legs]
    return m.EvalResult(request_id=r.request_id, problem=_problem_msg(r.problem),
                        propellant_kg=_float64s(c[:, 0]), duration_d=_float64s(c[:, 1]), legs=legs,
                        evaluator=r.evaluator)


def _values(x) -> np.ndarray:
    if isinstance(x, array.array):
        return np.frombuffer(memoryview(x).cast("B"), dtype=np.float64)
    return np.asarray(x, dtype=np.float64)


def result_from_msg(msg) -> EvalResult:
    """The result of an EvalResult message (DecodeError naming the field)."""
    rid = check_id("$.request_id", msg.request_id)
    prop, dur = _values(msg.propellant_kg), _values(msg.duration_d)
    if not 1 <= prop.size <= MAX_ROWS:
        raise DecodeError("$.propellant_kg", f"must hold 1 to {MAX_ROWS} values, got {prop.size}")
    if dur.size != prop.size:
        raise DecodeError("$.duration_d", f"holds {dur.size} values for {prop.size} propellant values")
    for name, v in (("propellant_kg", prop), ("duration_d", dur)):
        bad = ~np.isfinite(v)
        if bad.any():
            j = int(np.argmax(bad))
            raise DecodeError(f"$.{name}[{j}]", f"must be finite, got {float(v[j])!r}")
    if len(msg.legs):  # legs (final plans only): every field checked by eval_result@1's schema
        from ..codec import decode_tree

        tree = {"schema": "eval_result@1", "request_id": rid,
                "problem": {"run_id": str(msg.problem.run_id), "manifest_id": str(msg.problem.manifest_id)},
                "costs": [[p, d] for p, d in zip(prop.tolist(), dur.tolist())],
                "legs": [[leg_tree(f"$.legs[{j}].legs[{i}]", leg) for i, leg in enumerate(row.legs)]
                         for j, row in enumerate(msg.legs)],
                "evaluator": str(msg.evaluator)}
        try:
            return decode_tree(tree, "eval_result")
        except DecodeError as exc:
            from .documents import message_path

            path = re.sub(r"^\$\.legs\[(\d+)\]\[(\d+)\]", r"$.legs[\1].legs[\2]", exc.path)
            exc.path = message_path(path, msg, exc.reason.startswith("invalid key"))
            exc.args = (f"{exc.path}: {exc.reason}",)
            raise
    who = str(msg.evaluator)
    if len(who) > 128:
        raise DecodeError("$.evaluator", f"too long: at most 128 characters, got {len(who)}")
    return EvalResult(request_id=rid, problem=_problem(msg), costs=tuple(zip(prop.tolist(), dur.tolist())),
                      legs=None, evaluator=who)
