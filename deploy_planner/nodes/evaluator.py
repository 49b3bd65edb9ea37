"""Transfer evaluator node: stateless batch evaluation for the planner.

It holds the recent manifests and constraints (from their latched topics, by
digest) and answers the eval_request@1 batches addressed to it (request id
``...@<its node name>`` or ``...@*``) with eval_result@1 costs, computed by
:func:`deploy_planner.nodes.remote.evaluate_rows` (the kernels of offline
planning). The problem of a request is found from its run id
(``<manifest id>.<manifest digest><constraints digest>.<n>``). Work runs in a
worker thread; several evaluators share a run (the planner splits each batch,
docs/operations.md). Give each instance a distinct node name
(``--ros-args -r __node:=evaluator_2``).
"""
from __future__ import annotations

import collections
import queue
import re
import threading
import time
from typing import Optional

from rclpy.node import Node
from std_msgs.msg import String

import msg_adapters
from msg_adapters import topics as T

from ..routing.problem import DeploymentProblem
from . import remote
from ._common import INPUT_DEPTH, declare, digest, parse_run_id, publish_error, qos, run, string

_REQUEST_ID = re.compile(r'"request_id"\s*:\s*"((?:[^"\\]|\\.){1,256})"')


class EvaluatorNode(Node):
    """See the module docstring."""

    def __init__(self, name: str = "evaluator", **kwargs):
        super().__init__(name, **kwargs)
        self.keep = declare(self, "documents_kept", 64, "manifests and constraints held, each")
        self.cache_size = declare(self, "problems_cached", 8, "route problems kept built")
        self.wait_s = declare(self, "document_wait_s", 3.0,
                              "how long a request waits for its manifest/constraints to arrive")
        self.pub_result = self.create_publisher(String, T.EVAL_RESULT.name, qos(T.EVAL_RESULT))
        self.pub_errors = self.create_publisher(String, T.ERRORS.name, qos(T.ERRORS))
        self.create_subscription(String, T.MANIFEST.name, self._on_manifest, qos(T.MANIFEST, INPUT_DEPTH))
        self.create_subscription(String, T.CONSTRAINTS.name, self._on_constraints,
                                 qos(T.CONSTRAINTS, INPUT_DEPTH))
        self.create_subscription(String, T.EVAL_REQUEST.name, self._on_request,
                                 qos(T.EVAL_REQUEST, INPUT_DEPTH))
        self._docs = threading.Condition()
        self._manifests: "collections.OrderedDict[str, str]" = collections.OrderedDict()
        self._constraints: "collections.OrderedDict[str, str]" = collections.OrderedDict({digest(""): ""})
        self._problems: "collections.OrderedDict[tuple, DeploymentProblem]" = collections.OrderedDict()
        self._jobs: "queue.Queue[Optional[str]]" = queue.Queue()
        self.n_answered = 0
        self._worker = threading.Thread(target=self._work, name="evaluator-worker", daemon=True)
        self._worker.start()

    # -- documents --------------------------------------------------------------------------
    def _store(self, table, text: str) -> None:
        with self._docs:
            table[digest(text)] = text
            table.move_to_end(digest(text))
            while len(table) > self.keep:
                table.popitem(last=False)
            self._docs.notify_all()

    def _on_manifest(self, msg: String) -> None:
        self._store(self._manifests, msg.data)  # validated when a request needs it

    def _on_constraints(self, msg: String) -> None:
        self._store(self._constraints, msg.data)

    def _problem(self, run_id: str) -> Optional[DeploymentProblem]:
        key = parse_run_id(run_id)
        if key is None:
            raise msg_adapters.DecodeError("$.problem.run_id", f"not a planner run id: {run_id!r}")
        deadline = time.monotonic() + self.wait_s
        with self._docs:
            while key[0] not in self._manifests or key[1] not in self._constraints:
                left = deadline - time.monotonic()
                if left <= 0:
                    return None
                self._docs.wait(left)
            if key in self._problems:
                self._problems.move_to_end(key)
                return self._problems[key]
            mtext, ctext = self._manifests[key[0]], self._constraints[key[1]]
        manifest = msg_adapters.decode_manifest(mtext)
        constraints = msg_adapters.decode_constraints(ctext) if ctext else None
        problem = DeploymentProblem.from_manifest(manifest, constraints)
        with self._docs:
            self._problems[key] = problem
            while len(self._problems) > self.cache_size:
                self._problems.popitem(last=False)
        return problem

    # -- requests ---------------------------------------------------------------------------
    def _on_request(self, msg: String) -> None:
        m = _REQUEST_ID.search(msg.data[:4096])
        if m is not None and remote.request_assignee(m.group(1)) not in ("*", self.get_name()):
            return  # addressed to another evaluator: cheap skip without decoding the batch
        self._jobs.put(msg.data)

    def _work(self) -> None:
        while True:
            text = self._jobs.get()
            if text is None:
                return
            try:
                self._answer(text)
            except msg_adapters.DecodeError as exc:
                publish_error(self, self.pub_errors, exc, T.EVAL_REQUEST.name, text)
            except Exception as exc:  # noqa: BLE001 - one bad batch must not stop the node
                self.get_logger().error(f"evaluation failed: {exc!r}")

    def _answer(self, text: str) -> None:
        req = msg_adapters.decode_eval_request(text)
        if remote.request_assignee(req.request_id) not in ("*", self.get_name()):
            return
        problem = self._problem(req.problem.run_id)
        if problem is None:
            self.get_logger().warning(f"request {req.request_id}: manifest/constraints of run "
                                      f"{req.problem.run_id} not received; not answered")
            return
        try:
            F = remote.evaluate_rows(problem, req.as_array())
        except ValueError as exc:
            raise msg_adapters.DecodeError("$.candidates", str(exc)) from None
        res = msg_adapters.EvalResult(request_id=req.request_id, problem=req.problem,
                                      costs=tuple(tuple(c) for c in remote.encode_costs(F)),
                                      evaluator=self.get_name())
        self.pub_result.publish(string(msg_adapters.encode(res)))
        self.n_answered += 1

    def close(self) -> None:
        self._jobs.put(None)
        self._worker.join(timeout=5.0)


def main(args=None) -> int:
    return run(EvaluatorNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
