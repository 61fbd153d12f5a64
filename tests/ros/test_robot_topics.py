"""A controller on a real robot (issue 21): no scenario file, its robot on the parameter server,
odometry and goals in other frames than the fleet's (tf2), its path from topics, live tuning
with dynamic_reconfigure, and its health on /diagnostics.

The robot is simulated here by the test: a unicycle that integrates the node's cmd_vel at
20 Hz of wall time and publishes its odometry in the frame ``odom``, which a static transform
puts at (1, 2) in ``map``, turned by 90 degrees. The nodes run on wall time (no /clock).
"""

from __future__ import annotations

import math
import os
import subprocess
import threading
import time
from typing import Optional

import pytest

from conftest import PACKAGE, needs_master, wait_for, wait_for_nodes_gone

#: map -> odom: the odometry's origin at (1, 2) in the fleet frame, turned by 90 degrees.
ODOM_IN_MAP = (1.0, 2.0, math.pi / 2)


def odom_to_map(x: float, y: float) -> tuple[float, float]:
    tx, ty, yaw = ODOM_IN_MAP
    return tx + math.cos(yaw) * x - math.sin(yaw) * y, ty + math.sin(yaw) * x + math.cos(yaw) * y


def map_to_odom(x: float, y: float) -> tuple[float, float]:
    tx, ty, yaw = ODOM_IN_MAP
    dx, dy = x - tx, y - ty
    return math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy


def wall_stamp():
    import rospy

    return rospy.Time.from_sec(time.time())


class Unicycle:
    """A robot ``name`` that drives on its cmd_vel and publishes /<name>/odom in ``odom``."""

    def __init__(self, name: str, x: float = 0.0, y: float = 0.0, theta: float = 0.0, drive: bool = True) -> None:
        import rospy
        from geometry_msgs.msg import Twist
        from nav_msgs.msg import Odometry

        self.lock = threading.Lock()
        self.pose = [x, y, theta]
        self.cmd = (0.0, 0.0)
        self.commands: list[tuple[float, float]] = []
        self.pub = rospy.Publisher(f"/{name}/odom", Odometry, queue_size=10)
        self.sub = rospy.Subscriber(f"/{name}/cmd_vel", Twist, self._on_cmd, queue_size=10) if drive else None
        self.name = name
        self.running = True
        self.thread = threading.Thread(target=self._loop, daemon=True)
        self.thread.start()

    def _on_cmd(self, msg) -> None:
        with self.lock:
            self.cmd = (msg.linear.x, msg.angular.z)
            self.commands.append(self.cmd)

    def _loop(self) -> None:
        from nav_msgs.msg import Odometry

        dt = 0.05
        while self.running:
            with self.lock:
                v, w = self.cmd
                x, y, th = self.pose
                self.pose = [x + v * math.cos(th) * dt, y + v * math.sin(th) * dt, th + w * dt]
                x, y, th = self.pose
            m = Odometry()
            m.header.stamp = wall_stamp()
            m.header.frame_id = "odom"
            m.child_frame_id = f"{self.name}/base_link"
            m.pose.pose.position.x, m.pose.pose.position.y = x, y
            m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(th / 2), math.cos(th / 2)
            m.twist.twist.linear.x, m.twist.twist.angular.z = v, w
            self.pub.publish(m)
            time.sleep(dt)

    def map_position(self) -> tuple[float, float]:
        with self.lock:
            return odom_to_map(self.pose[0], self.pose[1])

    def close(self) -> None:
        self.running = False
        self.thread.join()
        self.pub.unregister()
        if self.sub:
            self.sub.unregister()


class Latest:
    """The latest message of a topic, and all of them."""

    def __init__(self, topic: str, msg_type) -> None:
        import rospy

        self.lock = threading.Lock()
        self.messages: list = []
        self.sub = rospy.Subscriber(topic, msg_type, self._on, queue_size=100)

    def _on(self, msg) -> None:
        with self.lock:
            self.messages.append(msg)

    def last(self):
        with self.lock:
            return self.messages[-1] if self.messages else None

    def all(self) -> list:
        with self.lock:
            return list(self.messages)

    def close(self) -> None:
        self.sub.unregister()


def publish_odom_frame() -> object:
    import tf2_ros
    from geometry_msgs.msg import TransformStamped

    broadcaster = tf2_ros.StaticTransformBroadcaster()
    t = TransformStamped()
    t.header.stamp = wall_stamp()
    t.header.frame_id, t.child_frame_id = "map", "odom"
    t.transform.translation.x, t.transform.translation.y = ODOM_IN_MAP[0], ODOM_IN_MAP[1]
    t.transform.rotation.z, t.transform.rotation.w = math.sin(ODOM_IN_MAP[2] / 2), math.cos(ODOM_IN_MAP[2] / 2)
    broadcaster.sendTransform(t)
    return broadcaster


def start_node(node_type: str, namespace: str, params: dict) -> subprocess.Popen:
    import rospy

    rospy.set_param("/use_sim_time", False)
    node = f"/{namespace}/{node_type}"
    if rospy.has_param(node):
        rospy.delete_param(node)
    for key, value in params.items():
        rospy.set_param(f"{node}/{key}", value)
    env = dict(os.environ)
    return subprocess.Popen([str(PACKAGE / "scripts" / node_type), f"__ns:=/{namespace}", f"__name:={node_type}"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)


def stop_node(process: subprocess.Popen) -> str:
    import signal

    if process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(15)
        except subprocess.TimeoutExpired:
            process.kill()
    out, _ = process.communicate()
    return out


def dynparam(*args: str) -> subprocess.CompletedProcess:
    """``rosrun vofleet_ros dynparam ...``, as ros1/README.md says."""
    return subprocess.run(["rosrun", "vofleet_ros", "dynparam", *args], capture_output=True, text=True, timeout=60)


def diagnostic(messages: list, name: str, level: Optional[int] = None) -> list:
    """The statuses called ``name`` (with ``level``) in DiagnosticArray messages."""
    return [s for m in messages for s in m.status if s.name == name and (level is None or s.level == level)]


@needs_master
def test_a_leader_without_a_scenario_takes_its_goals_from_topics_in_any_frame(probe_node) -> None:
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Path
    import rospy
    from vofleet_ros.msg import ControllerState

    broadcaster = publish_odom_frame()
    robot = Unicycle("scout")
    states = Latest("/scout/controller_state", ControllerState)
    diagnostics = Latest("/diagnostics", DiagnosticArray)
    node = start_node("leader", "scout", {"radius_m": 0.25, "drive": {"v_max_mps": 0.6, "accel_max_mps2": 2.0},
                                          "pursuit": {"goal_tolerance_m": 0.15}})
    goal_pub = rospy.Publisher("/scout/goal", PoseStamped, queue_size=1, latch=True)
    path_pub = rospy.Publisher("/scout/path", Path, queue_size=1, latch=True)
    name = "scout/leader: vofleet controller"
    try:
        # No path yet: it stands, and says so in its state and on /diagnostics (WARN).
        wait_for(lambda: states.last() is not None and "waiting for a path" in states.last().reason, 60,
                 "the leader to wait for a path")
        assert states.last().status == ControllerState.STOPPED
        assert states.last().header.frame_id == "map"
        x, y = robot.map_position()
        assert (states.last().target.x, states.last().target.y) == pytest.approx((x, y), abs=1e-9), \
            "its pose is the odometry's, moved into map"
        wait_for(lambda: diagnostic(diagnostics.all(), name, DiagnosticStatus.WARN), 10, "a WARN on /diagnostics")
        assert all(c == (0.0, 0.0) for c in robot.commands), "it stood still"

        # A goal in the odometry's frame: (0, -3) in odom is (4, 2) in map.
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.header.stamp = wall_stamp()
        goal.pose.position.x, goal.pose.position.y = 0.0, -3.0
        goal.pose.orientation.w = 1.0
        goal_pub.publish(goal)
        wait_for(lambda: states.last().status != ControllerState.STOPPED, 10, "the leader to start")
        assert (states.last().target.x, states.last().target.y) == pytest.approx((4.0, 2.0), abs=1e-6)
        wait_for(lambda: states.last().reached, 60, "the leader to reach its goal")
        assert math.dist(robot.map_position(), (4.0, 2.0)) < 0.15 + 0.05
        ok = diagnostic(diagnostics.all(), name, DiagnosticStatus.OK)
        assert ok, "an OK status while it drove"
        values = {kv.key: kv.value for kv in ok[-1].values}
        assert float(values["period nominal (ms)"]) == pytest.approx(100.0)
        assert int(values["ticks"]) >= 5 and float(values["update max (ms)"]) > 0.0
        assert values["age /scout/odom (s)"] != "never"

        # Live tuning: a slower drive, read back, taken from the next tick on; a bad value refused.
        out = dynparam("set", "/scout/leader", "drive/v_max_mps", "0.3")
        assert out.returncode == 0, out.stdout + out.stderr
        got = dynparam("get", "/scout/leader")
        assert "'drive/v_max_mps': 0.3" in got.stdout, got.stdout + got.stderr
        refused = dynparam("set", "/scout/leader", "drive/v_max_mps", "0.0")  # must be > 0
        assert refused.returncode == 0, refused.stdout + refused.stderr
        assert "'drive/v_max_mps': 0.3" in dynparam("get", "/scout/leader").stdout, "the bad value was refused"
        start = len(robot.commands)

        # A path in map: it replaces the goal; its waypoints are taken as they are.
        path = Path()
        path.header.frame_id = "map"
        path.header.stamp = wall_stamp()
        for px, py in ((4.0, 2.0), (4.0, 3.5), (2.5, 3.5)):
            pose = PoseStamped()
            pose.pose.position.x, pose.pose.position.y = px, py
            pose.pose.orientation.w = 1.0
            path.poses.append(pose)
        path_pub.publish(path)
        wait_for(lambda: not states.last().reached, 10, "the new path to be taken")
        wait_for(lambda: states.last().reached, 90, "the leader to reach the end of the path")
        assert math.dist(robot.map_position(), (2.5, 3.5)) < 0.2
        driven = robot.commands[start:]
        assert driven and max(v for v, _ in driven) <= 0.3 + 1e-9, "the tuned limit held"
        assert max(v for v, _ in driven) > 0.2

        # An empty path clears it: the leader stands and waits again.
        path_pub.publish(Path())
        wait_for(lambda: "waiting for a path" in states.last().reason, 10, "the leader to wait again")

        # Its odometry stops: it brakes, and /diagnostics says ERROR with the reason.
        robot.running = False
        wait_for(lambda: "own odometry is" in states.last().reason, 10, "the leader to stop for its odometry")
        wait_for(lambda: any("own odometry" in s.message for s in diagnostic(diagnostics.all(), name,
                                                                             DiagnosticStatus.ERROR)),
                 10, "an ERROR on /diagnostics")
    finally:
        out = stop_node(node)
        for closable in (robot, states, diagnostics):
            closable.close()
        goal_pub.unregister()
        path_pub.unregister()
        del broadcaster
        wait_for_nodes_gone()
    assert "dynamic_reconfigure: refused: ~drive/v_max_mps: must be > 0" in out, out[-3000:]


@needs_master
def test_a_follower_without_a_scenario_holds_its_slot_from_the_server(probe_node) -> None:
    import rospy
    from vofleet import _core
    from vofleet_ros.msg import ControllerState

    broadcaster = publish_odom_frame()
    leader = Unicycle("boss", x=0.5, y=-0.5, theta=0.3, drive=False)  # no controller: it just stands there
    follower = Unicycle("mate", x=-1.0, y=0.5)
    states = Latest("/mate/controller_state", ControllerState)
    leader_state = rospy.Publisher("/boss/controller_state", ControllerState, queue_size=1)
    slot = {"distance_m": 1.2, "angle_deg": 30.0, "side": "left"}
    node = start_node("follower", "mate", {"leader": "boss", "slot": slot, "robots": [{"name": "boss", "radius_m": 0.4}]})
    stop = threading.Event()

    def leader_alive() -> None:  # the leader's controller says it is there
        while not stop.is_set():
            msg = ControllerState(robot="boss", role="leader")
            msg.header.stamp = wall_stamp()
            leader_state.publish(msg)
            time.sleep(0.05)

    beat = threading.Thread(target=leader_alive, daemon=True)
    beat.start()
    try:
        wait_for(lambda: states.last() is not None and states.last().status != ControllerState.STOPPED, 60,
                 "the follower to follow")
        lx, ly = odom_to_map(0.5, -0.5)
        expected = _core.slot_position(_core.Pose2(lx, ly, 0.3 + ODOM_IN_MAP[2]),
                                       _core.v_slot(1.2, math.radians(30.0), _core.FormationSide.left))
        target = states.last().target
        assert (target.x, target.y) == pytest.approx(tuple(expected), abs=1e-6)
        wait_for(lambda: math.dist(follower.map_position(), tuple(expected)) < 0.3, 60, "the follower at its slot")
    finally:
        stop.set()
        beat.join()
        stop_node(node)
        for closable in (leader, follower, states):
            closable.close()
        leader_state.unregister()
        del broadcaster
        wait_for_nodes_gone()
