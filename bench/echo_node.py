"""Echo node of bench/bench_nodes.py's transport-floor measurement (no planning code).

Answers every EvalRequest on ``/bench/ping`` with one fixed EvalResult of ``ANSWER_ROWS`` cost
pairs on ``/bench/pong`` (nothing decoded), with the QoS of the evaluation topics, from the thread of a
:class:`~deploy_planner.nodes.direct.DirectReader` as the evaluator node does (``--executor``:
from a subscription callback of the node's executor instead). Run as
``python bench/echo_node.py [--executor]`` with the benchmark's ROS_DOMAIN_ID; stopped by
SIGINT (the package's node ``main()``, deploy_planner.nodes._common.run).
"""
from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

PING = "/bench/ping"
PONG = "/bench/pong"
ANSWER_ROWS = 20  # the costs of a 20-candidate batch


def echo_node(executor: bool = False):
    """The echo node (rclpy must be initialised)."""
    from rclpy.node import Node

    from deploy_planner.nodes._common import INPUT_DEPTH, qos
    from deploy_planner.nodes.direct import DirectReader
    from msg_adapters import EvalResult, ProblemRef, typed
    from msg_adapters import topics as T

    Request, Result = T.EVAL_REQUEST.msg_class, T.EVAL_RESULT.msg_class
    reply = typed.to_msg(EvalResult("bench/0.0@evaluator_1", ProblemRef("bench", "bench"),
                                    tuple((1.5 + k, 30.0 + k) for k in range(ANSWER_ROWS)), evaluator="bench_echo"))

    class EchoNode(Node):
        def __init__(self):
            super().__init__("bench_echo")
            pub = self.create_publisher(Result, PONG, qos(T.EVAL_RESULT))
            self.reader = None

            def answer(msg):
                pub.publish(reply)
            if executor:
                self.create_subscription(Request, PING, answer, qos(T.EVAL_REQUEST, INPUT_DEPTH))
            else:
                self.reader = DirectReader(self, Request, PING, qos(T.EVAL_REQUEST, INPUT_DEPTH), answer,
                                           "echo-reader").start()

        def close(self):
            if self.reader is not None:
                self.reader.close()
    return EchoNode()


def main() -> int:
    from deploy_planner.nodes._common import run

    executor = "--executor" in sys.argv[1:]
    return run(lambda: echo_node(executor), args=[a for a in sys.argv if a != "--executor"])


if __name__ == "__main__":
    sys.exit(main())
