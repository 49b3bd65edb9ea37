"""Echo node of bench/bench_nodes.py's transport-floor measurement (no planning code).

Answers every String on ``/bench/ping`` with its first ``ANSWER_CHARS`` characters on
``/bench/pong``, from the subscription callback, with the QoS of the evaluation topics. Run
as ``python bench/echo_node.py`` with the benchmark's ROS_DOMAIN_ID; stopped by SIGINT.
"""
from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

PING = "/bench/ping"
PONG = "/bench/pong"
ANSWER_CHARS = 1000  # about an eval_result@1 of 20 cost pairs


def main() -> int:
    from deploy_planner.nodes._common import qos, restore_sigint
    from deploy_planner.nodes.dds import use_dds_profile

    restore_sigint()
    use_dds_profile()
    import rclpy
    from rclpy.executors import ExternalShutdownException
    from std_msgs.msg import String

    from msg_adapters import topics as T

    rclpy.init()
    node = rclpy.create_node("bench_echo")
    pub = node.create_publisher(String, PONG, qos(T.EVAL_RESULT))

    def echo(msg: String) -> None:
        out = String()
        out.data = msg.data[:ANSWER_CHARS]
        pub.publish(out)

    node.create_subscription(String, PING, echo, qos(T.EVAL_REQUEST, 1000))
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
