"""The test process's own rclpy node: records every /deploy/* message (as its document's JSON
text), publishes with acks (a document's text as the topic's typed message, or a message)."""
import json
import time

import rclpy
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor

from deploy_planner.nodes.dds import use_dds_profile
from msg_adapters import topics as T
from msg_adapters import typed


class Probe:
    def __init__(self, domain_id: int):
        use_dds_profile()
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node("deploy_ops_test_probe", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.got = {name: [] for name in T.TOPICS}
        self.pubs = {}
        for topic in T.TOPICS.values():
            profile = T.to_rclpy(dict(topic.qos, depth=10000))
            self.node.create_subscription(topic.msg_class, topic.name,
                                          lambda m, n=topic.name: self.got[n].append(typed.document_text(m)),
                                          profile)

    def docs(self, topic):
        return [json.loads(t) for t in self.got[topic]]

    def spin_until(self, done, timeout_s, what="condition"):
        deadline = time.monotonic() + timeout_s
        while not done():
            if time.monotonic() > deadline:
                raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")
            self.executor.spin_once(timeout_sec=0.05)

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.05)

    def publisher(self, topic):
        if topic.name not in self.pubs:
            self.pubs[topic.name] = self.node.create_publisher(topic.msg_class, topic.name,
                                                               T.to_rclpy(topic.writer_qos))
        return self.pubs[topic.name]

    def wait_readers(self, topic, node_names, timeout_s=30.0):
        """Wait until each named node subscribes to ``topic``."""
        def ok():
            names = {i.node_name for i in self.node.get_subscriptions_info_by_topic(topic.name)}
            return set(node_names) <= names
        self.spin_until(ok, timeout_s, f"{node_names} reading {topic.name}")

    def wait_writers(self, topic, node_names, timeout_s=30.0):
        def ok():
            names = {i.node_name for i in self.node.get_publishers_info_by_topic(topic.name)}
            return set(node_names) <= names
        self.spin_until(ok, timeout_s, f"{node_names} writing {topic.name}")

    def wait_recorder(self, topic, since, spin_once=None, limit_s=None):
        """Wait as a console does before it publishes on ``topic`` (deploy_planner.cli.
        _wait_recorder): until the recorder that the supervisor or the graph shows matched the
        probe's writer, by a recorder report received after ``since`` (monotonic s). None: no
        recorder expected; True: matched; False: not within the limit. ``spin_once(s)`` spins
        the probe (default: its executor)."""
        from deploy_planner.cli._wait_recorder import RecorderGate

        if getattr(self, "gate", None) is None:
            self.gate_said = []
            self.gate = RecorderGate(self.node, self.gate_said.append)
        spin_once = spin_once or (lambda s: self.executor.spin_once(timeout_sec=s))
        return self.gate.wait([(topic, self.publisher(topic))], since, spin_once, limit_s)

    def publish(self, topic, text, ack_s=10.0, ack=True):
        """Publish ``text`` (a valid document of the topic: its typed message) or a message;
        returns the message."""
        pub = self.publisher(topic)
        if isinstance(text, str):
            from deploy_planner.cli._ros import message_of

            text = message_of(topic, text)
        pub.publish(text)
        if ack:
            assert pub.wait_for_all_acked(Duration(seconds=ack_s)), f"no ack on {topic.name}"
        self.executor.spin_once(timeout_sec=0)
        return text

    def close(self):
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)
