"""The interface seen from a plain rclpy process: two processes that know nothing of
deploy_planner but the message package exchange a typed Timeline over Fast DDS (loopback)."""
import subprocess
import sys
import textwrap

import pytest

PUBLISHER = textwrap.dedent("""
    import time
    import rclpy
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from deploy_planner_msgs.msg import Epoch, Orbit, Timeline, TimelineEvent
    rclpy.init()
    node = rclpy.create_node("plain_publisher")
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    pub = node.create_publisher(Timeline, "/deploy/timeline", qos)
    release = TimelineEvent(kind=TimelineEvent.KIND_RELEASE, start=Epoch(sec=2208988800), end=Epoch(sec=2208988800),
                            satellite_id="sat-1", elements=[Orbit(a_du=1.1, e=0.001, i_deg=97.5)], mass_after_kg=[420.0])
    pub.publish(Timeline(run_id="plain.run", manifest_id="plain", plan_index=0, events=[release]))
    deadline = time.monotonic() + 30
    while pub.get_subscription_count() < 1 and time.monotonic() < deadline:
        time.sleep(0.05)
    pub.wait_for_all_acked(rclpy.duration.Duration(seconds=10))
    time.sleep(0.5)
""")

SUBSCRIBER = textwrap.dedent("""
    import rclpy
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from deploy_planner_msgs.msg import Timeline, TimelineEvent
    rclpy.init()
    node = rclpy.create_node("plain_subscriber")
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    got = []
    node.create_subscription(Timeline, "/deploy/timeline", got.append, qos)
    import time
    deadline = time.monotonic() + 40
    while not got and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    e = got[0].events[0]
    assert e.kind == TimelineEvent.KIND_RELEASE and e.satellite_id == "sat-1"
    print(got[0].run_id, e.start.sec, e.elements[0].i_deg, e.mass_after_kg[0])
""")


@pytest.mark.timeout(90)
def test_two_plain_rclpy_processes_exchange_a_typed_timeline(ros_env):
    sub = subprocess.Popen([sys.executable, "-c", SUBSCRIBER], env=ros_env, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True)
    pub = subprocess.run([sys.executable, "-c", PUBLISHER], env=ros_env, capture_output=True, text=True,
                         timeout=60)
    out, err = sub.communicate(timeout=60)
    assert pub.returncode == 0, pub.stderr
    assert sub.returncode == 0, err
    assert out.split() == ["plain.run", "2208988800", "97.5", "420.0"]  # 2040-01-01: past Time's int32
