"""A controller's robot from the parameter server (vofleet_ros.robot_params) and its inputs in
other frames (vofleet_ros.frames), without a roscore: the server's values win over the
scenario's, and every kind of input is moved into the fleet frame."""

from __future__ import annotations

import math

import pytest

from conftest import SCENARIOS, needs_devel

pytest.importorskip("tf2_ros")


def test_the_servers_values_win_over_the_scenarios_and_the_rest_stays() -> None:
    from vofleet.scenario import load_scenario
    from vofleet_ros.robot_params import robot_setup

    scenario = load_scenario(SCENARIOS / "paper_0deg.yaml")
    before = scenario.world.robots[1]
    setup = robot_setup("follower", "robot2", {"drive": {"v_max_mps": 0.35}, "vo": {"horizon_s": 4.0},
                                               "slot": {"forward_m": -2.0, "left_m": 0.5}}, scenario)
    robot = setup.world.robots[setup.index]
    assert (robot.drive.v_max_mps, robot.vo.horizon_s) == (0.35, 4.0)
    assert (robot.slot.forward_m, robot.slot.left_m) == (-2.0, 0.5)
    assert robot.drive.w_max_radps == before.drive.w_max_radps  # the file's, where the server is silent
    assert robot.vo.linear_samples == before.vo.linear_samples
    assert [r.name for r in setup.world.robots] == scenario.robot_names and not setup.needs_path
    assert scenario.world.robots[1].drive.v_max_mps == before.drive.v_max_mps, "the scenario is not changed"


def test_a_robot_from_the_server_alone() -> None:
    from vofleet import _core
    from vofleet_ros.robot_params import robot_setup

    setup = robot_setup("leader", "scout", {"radius_m": 0.25, "robots": ["r2", {"name": "r3", "radius_m": 0.5}],
                                            "followers": ["f1"], "pursuit": {"lookahead_m": 0.8}}, None)
    robots = setup.world.robots
    assert [r.name for r in robots] == ["scout", "r2", "r3", "f1"]
    assert [r.radius_m for r in robots] == [0.25, 0.25, 0.5, 0.25]
    assert setup.needs_path and list(robots[0].path) == [] and robots[0].pursuit.lookahead_m == 0.8
    assert setup.followers == [3]
    assert robots[0].vo.horizon_s == _core.VoParams().horizon_s  # the format's default
    follower = robot_setup("follower", "f1", {"leader": "scout", "slot": {"distance_m": 1.0, "angle_deg": 30.0,
                                                                         "side": "right"}}, None)
    assert [r.name for r in follower.world.robots] == ["f1", "scout"]
    assert follower.world.robots[0].leader == "scout"
    expected = _core.v_slot(1.0, math.radians(30.0), _core.FormationSide.right)
    assert follower.world.robots[0].slot.left_m == pytest.approx(expected.left_m)


def _frames(x: float, y: float, yaw: float):
    import rospy
    import tf2_ros
    from geometry_msgs.msg import TransformStamped
    from vofleet_ros.frames import FleetFrame

    buffer = tf2_ros.Buffer()
    t = TransformStamped()
    t.header.frame_id, t.child_frame_id = "map", "sensor"
    t.transform.translation.x, t.transform.translation.y = x, y
    t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    buffer.set_transform_static(t, "test")
    return FleetFrame("map", 0.05, buffer=buffer), rospy


@needs_devel
def test_inputs_in_another_frame_are_moved_into_the_fleet_frame() -> None:
    from geometry_msgs.msg import Point, PoseStamped
    from nav_msgs.msg import Odometry, Path
    from vofleet_ros import convert
    from vofleet_ros.msg import Obstacle, ObstacleArray

    frames, rospy = _frames(1.0, 2.0, math.pi / 2)  # sensor's (a, b) is map's (1 - b, 2 + a)
    odom = Odometry()
    odom.header.frame_id = "sensor"
    odom.pose.pose.position.x, odom.pose.pose.position.y = 3.0, 1.0
    odom.pose.pose.orientation = convert.quaternion_from_yaw(3.0)
    odom.twist.twist.linear.x, odom.twist.twist.angular.z = 0.4, -0.2
    pose, twist = frames.odometry(odom)
    assert (pose.x, pose.y) == pytest.approx((0.0, 5.0))
    assert pose.theta == pytest.approx(3.0 + math.pi / 2 - 2 * math.pi)  # wrapped into (-pi, pi]
    assert (twist.v, twist.w) == (0.4, -0.2)  # in the child frame: as it is

    msg = ObstacleArray()
    msg.header.frame_id = "sensor"
    msg.obstacles = [
        Obstacle(category=Obstacle.STATIC, shape=Obstacle.CIRCLE, position=Point(1, 0, 0), radius=0.5),
        Obstacle(category=Obstacle.STATIC, shape=Obstacle.BOX, position=Point(0, 1, 0), length=2.0, width=1.0, yaw=0.1),
        Obstacle(category=Obstacle.STATIC, shape=Obstacle.POLYGON, vertices=[Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)]),
        Obstacle(category=Obstacle.HUMAN, shape=Obstacle.CIRCLE, position=Point(2, 0, 0), radius=0.3)]
    msg.obstacles[3].velocity.x = 1.0
    statics, humans = frames.obstacles(msg)
    assert tuple(statics[0].circle_center) == pytest.approx((1.0, 3.0))
    assert tuple(statics[1].box_center) == pytest.approx((0.0, 2.0)) and statics[1].box_yaw_rad == pytest.approx(
        0.1 + math.pi / 2)
    assert [tuple(v) for v in statics[2].vertices] == [pytest.approx(p) for p in ((1, 2), (1, 3), (0, 2))]
    assert tuple(humans[0].position) == pytest.approx((1.0, 4.0)) and tuple(humans[0].velocity) == pytest.approx((0, 1))
    assert msg.obstacles[0].position.x == 1.0, "the message itself is not changed"

    path = Path()
    path.header.frame_id = "sensor"
    path.poses = [PoseStamped(), PoseStamped()]
    path.poses[1].header.frame_id = "map"  # a pose with a frame of its own keeps it
    path.poses[1].pose.position.x = 7.0
    assert frames.path(path) == [pytest.approx((1.0, 2.0)), pytest.approx((7.0, 0.0))]

    lost = Odometry()
    lost.header.frame_id = "nowhere"
    lost.pose.pose.orientation.w = 1.0
    with pytest.raises(convert.BadMessage, match="'nowhere'.*'map'"):
        frames.odometry(lost)
