"""Echo node of bench/bench_nodes.py's transport-floor measurement (no planning code).

Answers every String on ``/bench/ping`` with its first ``ANSWER_CHARS`` characters on
``/bench/pong``, from the subscription callback, with the QoS of the evaluation topics. Run
as ``python bench/echo_node.py`` with the benchmark's ROS_DOMAIN_ID; stopped by SIGINT
(the package's node ``main()``, deploy_planner.nodes._common.run).
"""
from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

PING = "/bench/ping"
PONG = "/bench/pong"
ANSWER_CHARS = 1000  # about an eval_result@1 of 20 cost pairs


def echo_node():
    """The echo node (rclpy must be initialised)."""
    from rclpy.node import Node
    from std_msgs.msg import String

    from deploy_planner.nodes._common import INPUT_DEPTH, qos, string
    from msg_adapters import topics as T

    node = Node("bench_echo")
    pub = node.create_publisher(String, PONG, qos(T.EVAL_RESULT))
    node.create_subscription(String, PING, lambda msg: pub.publish(string(msg.data[:ANSWER_CHARS])),
                             qos(T.EVAL_REQUEST, INPUT_DEPTH))
    return node


def main() -> int:
    from deploy_planner.nodes._common import run

    return run(echo_node)


if __name__ == "__main__":
    sys.exit(main())
