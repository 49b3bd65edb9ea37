"""DirectReader: a subscription read by its own thread, never by the node's executor."""
import threading
import time

import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from std_msgs.msg import String

from deploy_planner.nodes.dds import use_dds_profile
from deploy_planner.nodes import direct
from deploy_planner.nodes.direct import DirectReader

TOPIC = "/deploy_test/direct"


def string(text):
    """A std_msgs/String: DirectReader reads any message type."""
    return String(data=text)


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
    reader = DirectReader(node, String, TOPIC, 100, handler, "test-reader").start()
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
    got, errors = [], []
    node.get_logger().error = lambda text, **kw: errors.append(text)

    def handler(msg):
        if msg.data == "bad":
            raise ValueError("bad message")
        got.append(msg.data)
    reader = DirectReader(node, String, TOPIC, 100, handler, "test-reader").start()
    try:
        pub = node.create_publisher(String, TOPIC, 100)
        _until(lambda: pub.get_subscription_count() >= 1, 20, ex, "the reader's subscription matched")
        for text in ("a", "bad", "b"):
            pub.publish(string(text))
        _until(lambda: len(got) >= 2, 20, ex, "the messages after the bad one")
        assert got == ["a", "b"] and reader.taken == 3
        assert len(errors) == 1 and "bad message" in errors[0]
    finally:
        reader.close()


@pytest.mark.timeout(60)
def test_close_stops_the_thread_and_later_messages_are_not_handled(ros, monkeypatch):
    node, ex = ros
    got = []
    monkeypatch.setattr(direct, "MAX_WAIT_S", 60.0)  # a close left to the wait's timeout would hang
    reader = DirectReader(node, String, TOPIC, 100, lambda m: got.append(m.data), "test-reader").start()
    pub = node.create_publisher(String, TOPIC, 100)
    _until(lambda: pub.get_subscription_count() >= 1, 20, ex, "the reader's subscription matched")
    pub.publish(string("before"))
    _until(lambda: got == ["before"], 20, ex, "the first message")
    reader.close()  # joins for 5 s at most: the guard condition wakes the wait, not its 60 s timeout
    assert not reader._thread.is_alive()
    pub.publish(string("after"))
    time.sleep(0.3)
    assert got == ["before"]


@pytest.mark.timeout(60)
def test_destroying_the_node_without_close_ends_the_thread(ros):
    node, ex = ros
    other = rclpy.create_node("direct_reader_destroyed", context=node.context)
    errors = []
    got = []
    reader = DirectReader(other, String, TOPIC, 100, got.append, "test-reader").start()
    other.get_logger().error = lambda text, **kw: errors.append(text)  # no error per retry
    pub = node.create_publisher(String, TOPIC, 100)
    _until(lambda: pub.get_subscription_count() >= 1, 20, ex, "the reader's subscription matched")
    pub.publish(string("one"))
    _until(lambda: got, 20, ex, "the message")
    time.sleep(0.2)  # the thread is back in its wait: the node is destroyed under it
    other.destroy_node()
    reader._thread.join(10.0)
    assert not reader._thread.is_alive()
    assert errors == []


@pytest.mark.timeout(60)
def test_close_leaves_the_backlog_queued(ros):
    node, ex = ros
    got, first = [], threading.Event()

    def slow(msg):
        got.append(msg.data)
        first.set()
        time.sleep(0.05)
    reader = DirectReader(node, String, TOPIC, 1000, slow, "test-reader")
    pub = node.create_publisher(String, TOPIC, 1000)
    _until(lambda: pub.get_subscription_count() >= 1, 20, ex, "the reader's subscription matched")
    for k in range(200):  # queued before the thread starts: 10 s of handler time
        pub.publish(string(f"m{k}"))
    time.sleep(0.5)
    reader.start()
    assert first.wait(10.0)
    reader.close()
    assert not reader._thread.is_alive()  # after the handler call in progress, not the backlog
    assert 1 <= len(got) < 100
