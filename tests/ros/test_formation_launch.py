"""The three paper scenarios (and the formation-aware 0-degree one) through formation.launch,
with a real roscore, faster than real time and in lockstep: the world's metrics JSON is, every
field of every robot and every total,

- exactly the lockstep run of the nodes' controllers in this process with each robot's heading
  passed through an Odometry quaternion, as the nodes hear it (tests/ros/lockstep.py), and
- within 1e-9 (relative) of ``vofleet run`` of the same file. Not exactly: a heading crosses ROS
  as the quaternion (0, 0, sin(theta / 2), cos(theta / 2)) of nav_msgs/Odometry, and the yaw
  read back from it is off by up to 4.4e-16 rad for about one heading in five, so the
  controllers plan from headings an ulp away from the Simulation's and the metrics differ from
  about the 14th digit on (the first comparison shows that this is the only difference).

A lockstep timeout (a controller that did not answer a step in time) or any other warning of a
node fails the test: the run would then no longer be the lockstep run, and the test says so
rather than report a difference of the metrics.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any

import pytest

from conftest import SCENARIOS, needs_master, wait_for
from lockstep import lockstep_run
from vofleet.scenario import load_scenario

PAPER = ["paper_0deg", "paper_m45deg", "paper_m90deg"]
# And one with formation-aware avoidance: a follower's leader_velocity and a leader's
# followers_error_m cross ROS too (the odometry's twist, the followers' controller_state).
FORMATION_AWARE = ["paper_0deg_formation_aware"]
# And a formation that reshapes: the leader's node chooses the shape and sends the slots.
RESHAPING = ["doorway"]
# Wall-clock safety nets only: in lockstep the world waits for every controller's command and
# each controller's tick for the inputs stamped at it, on messages. On a loaded machine a wait
# may be long; one that ran out would change the run (and is a warning the test fails on), so
# these bound a hung node, not the speed of a working one.
LOCKSTEP_TIMEOUT_S = 30.0
INPUT_SYNC_S = 30.0
LAUNCH_TIMEOUT_S = 300.0


def differences(ours: Any, theirs: Any, rel_tol: float = 0.0, path: str = "") -> list[str]:
    """Every leaf where two metrics JSON documents differ, as 'path: ours != theirs'; numbers
    (not counts) within ``rel_tol`` (relative, with an absolute floor of rel_tol * 1e-3 for
    values near zero) count as equal."""
    if isinstance(ours, dict) and isinstance(theirs, dict):
        out = [f"{path}.{k}: only in {'ROS' if k in ours else 'the other'}" for k in sorted(set(ours) ^ set(theirs))]
        for k in sorted(set(ours) & set(theirs)):
            out += differences(ours[k], theirs[k], rel_tol, f"{path}.{k}")
        return out
    if isinstance(ours, list) and isinstance(theirs, list):
        if len(ours) != len(theirs):
            return [f"{path}: {len(ours)} items != {len(theirs)}"]
        return [d for k, (a, b) in enumerate(zip(ours, theirs)) for d in differences(a, b, rel_tol, f"{path}[{k}]")]
    if isinstance(ours, float) and isinstance(theirs, float):
        same = math.isclose(ours, theirs, rel_tol=rel_tol, abs_tol=rel_tol * 1e-3) or (math.isnan(ours)
                                                                                       and math.isnan(theirs))
    else:
        same = ours == theirs and type(ours) is type(theirs)
    return [] if same else [f"{path}: {ours!r} != {theirs!r}"]


def heading_through_odometry(theta: float) -> float:
    """A heading (rad) as a node reads it from the world's nav_msgs/Odometry."""
    from vofleet_ros import convert

    return convert.yaw_from_quaternion(convert.quaternion_from_yaw(theta))


@needs_master
@pytest.mark.parametrize("name", PAPER + FORMATION_AWARE + RESHAPING)
def test_paper_scenario_through_ros_gives_vofleet_runs_metrics(name: str, launch, recorder, tmp_path: Path) -> None:
    from geometry_msgs.msg import Twist
    from std_msgs.msg import String
    from vofleet_ros.msg import ControllerState, FormationSlots

    scenario = str(SCENARIOS / f"{name}.yaml")  # the same string as the world's ~scenario: the "source" field
    python_run = load_scenario(scenario).run(record=False).to_dict()
    robots = [r["name"] for r in python_run["robots"]]
    for robot in robots:
        recorder.record(f"/{robot}/cmd_vel", Twist)
        recorder.record(f"/{robot}/controller_state", ControllerState)
    recorder.record("/world/metrics", String)
    leaders = [f.leader for f in load_scenario(scenario).world.formations]
    for leader in leaders:
        recorder.record(f"/{leader}/formation_slots", FormationSlots)
    metrics_path = tmp_path / "metrics.json"
    started = time.monotonic()
    run = launch("formation.launch", scenario=scenario, real_time_factor=0, exit_when_done="true",
                 metrics_path=metrics_path, lockstep_timeout_s=LOCKSTEP_TIMEOUT_S, input_sync_s=INPUT_SYNC_S)
    code = run.wait(LAUNCH_TIMEOUT_S)
    wall_s = time.monotonic() - started
    assert code == 0, run.output()[-4000:]
    assert not run.lockstep_timeouts(), run.lockstep_timeouts()
    assert not run.warnings(), "\n".join(run.warnings())
    assert f"{name}: completed after" in run.output() and ", 0 lockstep timeouts" in run.output()

    ros = json.loads(metrics_path.read_text())
    wait_for(lambda: recorder.get("/world/metrics"), 30, "the metrics on /world/metrics")
    assert json.loads(recorder.get("/world/metrics")[-1][1].data) == ros
    # How fast is printed, not asserted: a loaded machine may be slow, and that is no defect.
    stepping = next(line for line in run.output().splitlines() if f"{name}: completed after" in line)
    print(f"\n{name}: {wall_s:.1f} s wall with the start of the nodes; the world: "
          f"{stepping.split(': ', 2)[-1]}; leader's time to target {ros['robots'][0]['time_to_target_s']} s, "
          f"vofleet run {python_run['robots'][0]['time_to_target_s']} s")
    # Exactly the nodes' lockstep run, with the headings they hear.
    nodes_run = lockstep_run(load_scenario(scenario), heading=heading_through_odometry)
    diff = differences(ros, nodes_run)
    assert not diff, f"{len(diff)} metrics differ from the nodes' lockstep run's:\n" + "\n".join(diff[:40])
    # vofleet run within 1e-9: the headings' quaternion (above) is the only difference.
    diff = differences(ros, python_run, rel_tol=1e-9)
    assert not diff, f"{len(diff)} metrics differ from vofleet run's by more than 1e-9:\n" + "\n".join(diff[:40])
    assert ros["state"] == "completed" and ros["collisions"]["total"] == 0  # what the paper scenarios show
    if name in RESHAPING:
        # The shapes the leader's node sent its followers are vofleet run's at every tick heard
        # (the probe may miss some on a loaded machine; the followers, which wait for each, do
        # not: their formation errors above are the Simulation's).
        events = python_run["reshape_events"]
        assert len(events) >= 2

        def shape_at(t: float) -> str:
            shape = load_scenario(scenario).world.formations[0].shapes[0].kind.name
            for e in events:
                if e["time_s"] <= t + 1e-9:
                    shape = e["to"]
            return shape

        slots = [m for _, m in recorder.get(f"/{leaders[0]}/formation_slots")]
        wrong = [(m.header.stamp.to_sec(), m.shape_kind) for m in slots if m.shape_kind != shape_at(m.header.stamp.to_sec())]
        assert not wrong, wrong[:10]
        assert {m.shape_kind for m in slots} == {e["to"] for e in events}, "both shapes heard"
        assert all(len(m.slots) == len(m.followers) == 4 for m in slots)

    # What the probe hears of the controllers: states stamped on the ticks of the scenario's
    # dt_s, never two for one tick, to the last step's (the world needed it to step; the tick at
    # the end may not come before the launch ends, and the last ones may still be on their
    # way). Not every tick: a publisher keeps 10 messages for a subscriber that falls behind,
    # and the probe does on a loaded machine (the world, which waits for each, never does;
    # that every controller answered every step is what the metrics above show).
    dt = ros["dt_s"]
    last_step_s = ros["duration_s"] - dt - 1e-6
    for robot in robots:
        def heard_the_last_step() -> bool:
            return any(m.header.stamp.to_sec() >= last_step_s for _, m in recorder.get(f"/{robot}/controller_state"))

        wait_for(heard_the_last_step, 30, f"{robot}'s controller_state of the last step")
        states = [m for _, m in recorder.get(f"/{robot}/controller_state")]
        # controller_state is latched: a subscriber may get the latest state once more as its
        # connection is added. The same message twice is that; two for one tick are not.
        states = [m for k, m in enumerate(states) if k == 0 or m != states[k - 1]]
        stamps = [m.header.stamp.to_sec() for m in states]
        off_the_ticks = [t for t in stamps if abs(t / dt - round(t / dt)) >= 1e-6]
        assert not off_the_ticks, (robot, off_the_ticks)
        assert all(b > a for a, b in zip(stamps, stamps[1:])), (robot, "two states for a tick, or out of order")
        # One command a tick, never more (a tick at t = 0, one a step, maybe one after the end).
        assert len(recorder.get(f"/{robot}/cmd_vel")) <= ros["steps"] + 2, robot
