"""Non-finite values in messages: a NaN Twist on cmd_vel is dropped by the world with a
throttled warning and the odometry stays finite; the conversions refuse NaN everywhere."""

from __future__ import annotations

import math
import time

import pytest

from conftest import SCENARIOS, finite, needs_devel, needs_master, wait_for

SCENARIO = SCENARIOS / "paper_0deg.yaml"


@needs_master
def test_nan_twist_is_ignored_and_odometry_stays_finite(launch, recorder) -> None:
    import rospy
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Log

    recorder.record("/robot1/odom", Odometry)
    recorder.record("/rosout", Log)
    # The world alone, at real time, driven by hand; robot1's command times out after 1 s.
    run = launch("world.launch", scenario=SCENARIO, real_time_factor=1.0, cmd_vel_timeout_s=1.0)
    cmd = rospy.Publisher("/robot1/cmd_vel", Twist, queue_size=10)
    wait_for(lambda: cmd.get_num_connections() > 0 and recorder.get("/robot1/odom"), 30, "the world")

    good = Twist()
    good.linear.x = 0.3
    for _ in range(10):  # 0.5 s of a valid command
        cmd.publish(good)
        time.sleep(0.05)
    bad = [Twist() for _ in range(3)]
    bad[0].linear.x = math.nan
    bad[1].angular.z = math.nan
    bad[2].linear.x, bad[2].linear.y = 0.3, math.inf
    nan_from = recorder.clock
    for k in range(15):  # 0.75 s of nothing but NaN: shorter than the command timeout
        cmd.publish(bad[k % 3])
        time.sleep(0.05)
    nan_until = recorder.clock
    time.sleep(0.3)
    cmd.unregister()
    run.stop()

    odom = recorder.get("/robot1/odom")
    for _, m in odom:
        p, q, t = m.pose.pose.position, m.pose.pose.orientation, m.twist.twist
        assert finite(p.x, p.y, p.z, q.x, q.y, q.z, q.w, t.linear.x, t.linear.y, t.angular.z), m
    during = [m.twist.twist.linear.x for clock, m in odom if nan_from + 0.2 <= clock <= nan_until]
    assert during and all(v == pytest.approx(0.3) for v in during), "the NaN commands were not ignored"
    x = [m.pose.pose.position.x for _, m in odom]
    assert x[-1] > x[0] + 0.2  # it drove on the valid command

    warnings = [m for _, m in recorder.get("/rosout") if m.level == Log.WARN and m.name == "/world"
                and "non-finite" in m.msg]
    assert warnings, "no warning about the NaN commands"
    assert len(warnings) <= 2, [w.msg for w in warnings]  # throttled: 15 bad messages in under 2 s


@needs_devel
def test_conversions_refuse_non_finite_values() -> None:
    from geometry_msgs.msg import Point, Twist
    from nav_msgs.msg import Odometry
    from vofleet_ros import convert
    from vofleet_ros.msg import Obstacle, ObstacleArray

    twist = Twist()
    twist.angular.z = math.nan
    with pytest.raises(convert.BadMessage, match="angular.z"):
        convert.twist_from_msg(twist)
    odom = Odometry()
    odom.pose.pose.orientation.w = 1.0
    odom.pose.pose.position.y = math.inf
    with pytest.raises(convert.BadMessage, match="position.y"):
        convert.odometry_from_msg(odom)
    odom.pose.pose.position.y = 0.0
    odom.pose.pose.orientation.w = 0.0
    with pytest.raises(convert.BadMessage, match="unit quaternion"):
        convert.odometry_from_msg(odom)
    for broken in (Obstacle(category=Obstacle.HUMAN, shape=Obstacle.CIRCLE, radius=math.nan),
                   Obstacle(category=Obstacle.STATIC, shape=Obstacle.BOX, length=1.0, width=-1.0),
                   Obstacle(category=Obstacle.STATIC, shape=Obstacle.POLYGON,
                            vertices=[Point(0, 0, 0), Point(1, 0, 0), Point(math.nan, 1, 0)])):
        with pytest.raises(convert.BadMessage):
            convert.obstacles_from_msg(ObstacleArray(obstacles=[broken]))


@needs_devel
def test_obstacles_round_trip_through_the_message() -> None:
    import rospy
    from vofleet import _core
    from vofleet.scenario import load_scenario
    from vofleet_ros import convert

    world = load_scenario(SCENARIO).world
    statics = list(world.statics) + [_core.StaticObstacle.polygon([(0, 0), (1, 0), (0.5, 1)], name="tri")]
    humans = [_core.Human(h) for h in world.humans]
    msg = convert.obstacles_to_msg(statics, humans, rospy.Time(0), "map", [h.name for h in world.humans])
    back_statics, back_humans = convert.obstacles_from_msg(msg)
    def plain(o):
        return [x.tolist() if hasattr(x, "tolist") else x for x in o.__getstate__()]

    assert [plain(s) for s in back_statics] == [plain(s) for s in statics]
    assert [(tuple(h.position), tuple(h.velocity), h.radius_m) for h in back_humans] == \
        [(tuple(h.position), tuple(h.velocity), h.radius_m) for h in humans]
