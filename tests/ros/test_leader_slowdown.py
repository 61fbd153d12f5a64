"""A leader node hears its followers' formation error on their controller_state: it slows down
(leader_slowdown) while a fresh, not STOPPED state reports a large error, and keeps full speed
when the error is small, comes from a stopped follower or is older than ~odom_timeout_s.

The leader node runs alone, on a clock and inputs this test publishes (no world, no followers):
every robot stands at its start, so the leader's preferred command is the same at every tick
but for the slowdown's scale."""

from __future__ import annotations

import signal
import subprocess
import time

import pytest

from conftest import PACKAGE, SCENARIOS, needs_master, wait_for

SCENARIO = SCENARIOS / "paper_0deg_formation_aware.yaml"
DT_NS = 100_000_000  # the scenario's dt_s
ODOM_TIMEOUT_S = 0.5
# The leader's tick waits (wall) for the inputs this test stamps at it: long enough that a loaded
# machine cannot make it plan from the inputs of the tick before. It waits so long once, for the
# follower that goes quiet below (then it no longer waits for it).
INPUT_SYNC_S = 5.0


@needs_master
def test_leader_slows_down_for_its_followers_error(recorder, probe_node: str, tmp_path) -> None:
    import rospy
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Clock
    from vofleet.scenario import load_scenario
    from vofleet_ros import convert
    from vofleet_ros.msg import ControllerState, ObstacleArray
    from vofleet_ros.world_model import WorldModel

    scenario = load_scenario(SCENARIO)
    slowdown = scenario.world.robots[0].leader_slowdown
    names = [r.name for r in scenario.world.robots]
    poses = WorldModel(scenario).poses
    assert names == ["robot1", "robot2", "robot3"] and slowdown.gain_per_m > 0

    rospy.set_param("/use_sim_time", True)
    if rospy.has_param("/robot1/leader"):  # what an earlier launch left there
        rospy.delete_param("/robot1/leader")
    for key, value in {"scenario": str(SCENARIO), "robot": "robot1", "odom_timeout_s": ODOM_TIMEOUT_S,
                       "input_sync_s": INPUT_SYNC_S}.items():
        rospy.set_param(f"/robot1/leader/{key}", value)
    clock = rospy.Publisher("/clock", Clock, queue_size=10)
    odom = [rospy.Publisher(f"/{n}/odom", Odometry, queue_size=10) for n in names]
    obstacles = rospy.Publisher("/obstacles", ObstacleArray, queue_size=10)
    states = {n: rospy.Publisher(f"/{n}/controller_state", ControllerState, queue_size=10) for n in names[1:]}
    recorder.record("/robot1/controller_state", ControllerState)
    log = open(tmp_path / "leader.log", "w")
    node = subprocess.Popen([str(PACKAGE / "scripts" / "leader"), "__name:=leader", "__ns:=/robot1"],
                            stdout=log, stderr=subprocess.STDOUT)
    try:
        def publish(k: int, errors: dict) -> rospy.Time:
            """The inputs stamped at tick k (errors: follower -> (status, distance)), then the clock."""
            stamp = rospy.Time(0, k * DT_NS)
            for i, name in enumerate(names):
                # In the fleet frame: no world here publishes a transform from another one.
                odom[i].publish(convert.odometry_to_msg(poses[i], convert.twist_from_msg(convert.Twist()), stamp,
                                                        "map", f"{name}/base_link"))
            obstacles.publish(convert.obstacles_to_msg([], [], stamp, "map", []))
            for name, (status, distance) in errors.items():
                msg = ControllerState(robot=name, role="follower", status=status, distance_to_target=distance)
                msg.header.stamp = stamp
                states[name].publish(msg)
            clock.publish(Clock(clock=stamp))
            return stamp

        def leader_state(stamp: rospy.Time):
            found = [m for _, m in recorder.get("/robot1/controller_state") if m.header.stamp == stamp]
            return found[0] if found else None

        def tick(errors: dict):
            step[0] += 1
            stamp = publish(step[0], errors)
            wait_for(lambda: leader_state(stamp) is not None, 60, f"the leader's state at tick {step[0]}")
            return leader_state(stamp)

        small = {"robot2": (ControllerState.FREE, 0.2), "robot3": (ControllerState.FREE, 0.3)}
        # Until the node is up (it waits for its odometry, then ticks on the clock) and heard:
        # the inputs of a tick again every 0.5 s, for the subscriptions that connect late (not a
        # deadline: a tick the node answers late is followed by the next).
        step = [0]
        deadline = time.monotonic() + 120
        while True:
            stamp = publish(step[0], small)
            heard = time.monotonic() + 0.5
            while leader_state(stamp) is None and time.monotonic() < heard:
                time.sleep(0.02)
            if leader_state(stamp) is not None:
                break
            assert node.poll() is None, (tmp_path / "leader.log").read_text()
            assert time.monotonic() < deadline, "the leader node did not come up"
            step[0] += 1

        full = tick(small).preferred.linear.x
        assert full > 0.1
        lagging = 3.0  # m: s = max(floor, 1 / (1 + k * (e - dead band)))
        scale = max(slowdown.min_speed_fraction, 1.0 / (1.0 + slowdown.gain_per_m * (lagging - slowdown.dead_band_m)))
        assert scale < 0.9
        large = dict(small, robot2=(ControllerState.FREE, lagging))
        slow = tick(large)
        assert slow.status != ControllerState.STOPPED, slow.reason
        assert slow.preferred.linear.x == pytest.approx(scale * full, rel=1e-9)
        # A stopped follower does not know its error: not heard.
        assert tick(dict(small, robot2=(ControllerState.STOPPED, lagging))).preferred.linear.x == pytest.approx(full)
        # robot2's large error, then nothing more from it: heard until it is older than the timeout.
        assert tick(large).preferred.linear.x == pytest.approx(scale * full)
        quiet = {"robot3": small["robot3"]}
        for age in range(1, int(round(ODOM_TIMEOUT_S * 1e9 / DT_NS)) + 1):
            assert tick(quiet).preferred.linear.x == pytest.approx(scale * full), f"{age} ticks old"
        after = tick(quiet)
        assert after.status != ControllerState.STOPPED, after.reason
        assert after.preferred.linear.x == pytest.approx(full)
    finally:
        node.send_signal(signal.SIGINT)
        try:
            node.wait(10)
        except subprocess.TimeoutExpired:
            node.kill()
            node.wait()
        log.close()
        for pub in [clock, obstacles, *odom, *states.values()]:
            pub.unregister()
