"""Non-finite values in messages: a NaN Twist on cmd_vel is dropped by the world with a
throttled warning and the odometry stays finite; the conversions refuse NaN everywhere."""

from __future__ import annotations

import math

import pytest

from conftest import SCENARIOS, finite, needs_devel, needs_master, wait_for

SCENARIO = SCENARIOS / "paper_0deg.yaml"


#: The world's cmd_vel_timeout_s (s of ROS time) and how long the test sends only bad commands:
#: the robot must keep its last valid command throughout. The difference is slack for a loaded
#: machine (a delay of the messages), not a race: the phases are counted on /clock.
CMD_VEL_TIMEOUT_S = 3.0
BAD_FOR_S = 1.0


@needs_master
def test_nan_twist_is_ignored_and_odometry_stays_finite(launch, recorder) -> None:
    import rospy
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry

    recorder.record("/robot1/odom", Odometry)
    # The world alone, at real time, driven by this test on its /clock.
    run = launch("world.launch", scenario=SCENARIO, real_time_factor=1.0, cmd_vel_timeout_s=CMD_VEL_TIMEOUT_S)
    cmd = rospy.Publisher("/robot1/cmd_vel", Twist, queue_size=100)
    wait_for(lambda: cmd.get_num_connections() > 0 and recorder.get("/robot1/odom"), 60, "the world")

    def publish_on_each_tick(make, for_s: float) -> tuple[float, float]:
        """Publishes make(k) once for each /clock tick heard, for ``for_s`` of ROS time."""
        start = last = recorder.clock
        k = 0
        while last < start + for_s:
            wait_for(lambda: recorder.clock > last, 30, "the next /clock tick")
            last = recorder.clock
            cmd.publish(make(k))
            k += 1
        return start, last

    good = Twist()
    good.linear.x = 0.3
    bad = [Twist() for _ in range(3)]
    bad[0].linear.x = math.nan
    bad[1].angular.z = math.nan
    bad[2].linear.x, bad[2].linear.y = 0.3, math.inf
    publish_on_each_tick(lambda k: good, 1.0)
    nan_from, nan_until = publish_on_each_tick(lambda k: bad[k % 3], BAD_FOR_S)
    _, good_until = publish_on_each_tick(lambda k: good, 0.5)
    # The odometry of the steps until then (what the world published after those commands).
    wait_for(lambda: recorder.get("/robot1/odom")[-1][1].header.stamp.to_sec() >= good_until + 0.2, 30,
             "the odometry of the last commands")
    cmd.unregister()
    run.stop()

    odom = [m for _, m in recorder.get("/robot1/odom")]
    for m in odom:
        p, q, t = m.pose.pose.position, m.pose.pose.orientation, m.twist.twist
        assert finite(p.x, p.y, p.z, q.x, q.y, q.z, q.w, t.linear.x, t.linear.y, t.angular.z), m
    # From the first valid command on, the robot drives at 0.3 m/s, through the bad commands.
    driving = [m for m in odom if m.header.stamp.to_sec() <= good_until]
    first = next(k for k, m in enumerate(driving) if m.twist.twist.linear.x > 0.0)
    speeds = [m.twist.twist.linear.x for m in driving[first:]]
    assert speeds and all(v == pytest.approx(0.3) for v in speeds), "the bad commands were not ignored"
    assert driving[first].header.stamp.to_sec() < nan_from < nan_until < driving[-1].header.stamp.to_sec()
    x = [m.pose.pose.position.x for m in odom]
    assert x[-1] > x[0] + 0.2  # it drove on the valid command

    # One warning (throttled to one per 2 s of ROS time) for the bad commands of 1 s; a second
    # one at most should their arrival spread over more than 2 s on a loaded machine.
    warnings = [line for line in run.warnings() if "/robot1/cmd_vel" in line and "non-finite" in line]
    assert 1 <= len(warnings) <= 2, warnings


@needs_devel
def test_conversions_refuse_non_finite_values() -> None:
    from geometry_msgs.msg import Point, Twist
    from nav_msgs.msg import Odometry
    from vofleet import _core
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
    slots = convert.formation_slots_to_msg(1, "column", True, 1.6, ["f1", "f2"],
                                           [_core.SlotOffset(-1.2, 0.0), _core.SlotOffset(-2.4, 0.0)], None, "map")
    assert convert.slot_from_msg(slots, "f2").forward_m == -2.4 and convert.slot_from_msg(slots, "f9") is None
    slots.slots[1].y = math.nan
    with pytest.raises(convert.BadMessage, match="slots.y"):
        convert.slot_from_msg(slots, "f2")
    del slots.slots[1]
    with pytest.raises(convert.BadMessage, match="1 slots for 2 followers"):
        convert.slot_from_msg(slots, "f1")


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
