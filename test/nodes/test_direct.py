"""DirectReader: a subscription read by its own thread, never by the node's executor."""
import threading
import time

import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from std_msgs.msg import String

from deploy_planner.nodes._common import string
from deploy_planner.nodes.dds import use_dds_profile
from deploy_planner.nodes import direct
from deploy_planner.nodes.direct import DirectReader

TOPIC = "/deploy_test/direct"


@pytest.fixture
def ros(domain_id):
    use_dds_profile()
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    node = rclpy.create_node("direct_reader_test", context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    yield node, ex
    ex.shutdown(timeout_sec=1.0)
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)


def _until(done, timeout_s, ex, what):
    deadline = time.monotonic() + timeout_s
    while not done():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        ex.spin_once(timeout_sec=0.02)


@pytest.mark.timeout(60)
def test_messages_reach_the_handler_in_order_in_the_reader_thread(ros):
    node, ex = ros
    got, threads = [], set()

    def handler(msg):
        got.append(msg.data)
        threads.add(threading.current_thread().name)
    reader = DirectReader(node, String, TOPIC, 100, handler, "test-reader")
    try:
        pub = node.create_publisher(String, TOPIC, 100)
        _until(lambda: pub.get_subscription_count() >= 1, 20, ex, "the reader's subscription matched")
        names = {i.node_name for i in node.get_subscriptions_info_by_topic(TOPIC)}
        assert "direct_reader_test" in names  # the graph shows the node as the reader
        for k in range(50):
            pub.publish(string(f"m{k}"))
        _until(lambda: len(got) >= 50, 20, ex, "50 messages")
        ex.spin_once(timeout_sec=0.2)  # the executor never takes one of them
        assert got == [f"m{k}" for k in range(50)]
        assert threads == {"test-reader"}
        assert reader.taken == 50
    finally:
        reader.close()


@pytest.mark.timeout(60)
def test_a_failing_handler_is_logged_and_reading_goes_on(ros):
    node, ex = ros
    got = []

    def handler(msg):
        if msg.data == "bad":
            raise ValueError("bad message")
        got.append(msg.data)
    reader = DirectReader(node, String, TOPIC, 100, handler, "test-reader")
    try:
        pub = node.create_publisher(String, TOPIC, 100)
        _until(lambda: pub.get_subscription_count() >= 1, 20, ex, "the reader's subscription matched")
        for text in ("a", "bad", "b"):
            pub.publish(string(text))
        _until(lambda: len(got) >= 2, 20, ex, "the messages after the bad one")
        assert got == ["a", "b"] and reader.taken == 3
    finally:
        reader.close()


@pytest.mark.timeout(60)
def test_close_stops_the_thread_and_later_messages_are_not_handled(ros, monkeypatch):
    node, ex = ros
    got = []
    monkeypatch.setattr(direct, "MAX_WAIT_S", 60.0)  # a close left to the wait's timeout would hang
    reader = DirectReader(node, String, TOPIC, 100, lambda m: got.append(m.data), "test-reader")
    pub = node.create_publisher(String, TOPIC, 100)
    _until(lambda: pub.get_subscription_count() >= 1, 20, ex, "the reader's subscription matched")
    pub.publish(string("before"))
    _until(lambda: got == ["before"], 20, ex, "the first message")
    t0 = time.monotonic()
    reader.close()
    assert time.monotonic() - t0 < 30.0  # woken by its guard condition, not by the 60 s timeout
    assert not reader._thread.is_alive()
    pub.publish(string("after"))
    time.sleep(0.3)
    assert got == ["before"]


@pytest.mark.timeout(60)
def test_destroying_the_node_without_close_ends_the_thread(ros):
    node, ex = ros
    other = rclpy.create_node("direct_reader_destroyed", context=node.context)
    errors = []
    reader = DirectReader(other, String, TOPIC, 100, lambda m: None, "test-reader")
    other.get_logger().error = lambda text, **kw: errors.append(text)  # no error per retry
    other.destroy_node()
    reader._thread.join(10.0)
    assert not reader._thread.is_alive()
    assert errors == []
