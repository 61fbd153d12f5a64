"""The nodes' controllers and world model stepped in lockstep in this process, without ROS.

What a fleet of leader and follower nodes and the world node computes when every robot plans
from the same instant, as the world node's lockstep makes them (ros1/README.md, *Time*).
tests/ros/test_control.py compares it with ``vofleet run``, tests/ros/test_formation_launch.py
with the nodes run through ROS.
"""

from __future__ import annotations

import math
from typing import Callable

from vofleet import _core
from vofleet_ros.control import FormationReshaper, HumanView, RobotController, RobotView
from vofleet_ros.world_model import Plan, WorldModel

__all__ = ["lockstep_run"]


def lockstep_run(scenario, leader_velocity: bool = True, followers_error_m: bool = True,
                 heading: Callable[[float], float] = lambda theta: theta) -> dict:
    """The run of the nodes' step, with what each node hears: every robot's odometry (pose and
    executed twist; a follower's leader_velocity is its leader's twist) and, for a leader, the
    formation errors its followers report at the same tick (their own formation_error_m: what a
    leader node hears as distance_to_target of their controller_state). ``followers_error_m`` or
    ``leader_velocity`` False leaves that input out. ``heading`` is what a controller hears of a
    robot's heading (rad): the nodes hear it through the quaternion of nav_msgs/Odometry."""
    model = WorldModel(scenario)
    world = scenario.world
    names = [r.name for r in world.robots]
    leader = [names.index(r.leader) if r.leader else -1 for r in world.robots]
    controllers = [RobotController(world, i) for i in range(len(world.robots))]
    # A leader of a formation chooses its shape at each tick and gives its followers their slots.
    reshapers = [FormationReshaper(world, f) for f in range(len(world.formations))]
    # The followers first: a leader node waits for its followers' states of the tick.
    order = sorted(range(len(controllers)), key=lambda i: not controllers[i].is_follower)
    steps = 0
    while model.running:
        poses = [_core.Pose2(p.x, p.y, heading(p.theta)) for p in model.poses]
        for r in reshapers:
            r.update(poses[r.leader], [poses[i].position() for i in r.members], world.statics, steps * world.dt_s)
            for k, i in enumerate(r.members):
                controllers[i].controller.set_slot(r.slot(k))
        executing = model.commands
        humans = [HumanView(h.position, h.velocity, h.radius_m) for h in model.humans]
        outputs: dict = {}
        for i in order:
            others = [RobotView(j, poses[j], executing[j], world.robots[j].radius_m)
                      for j in range(len(controllers)) if j != i]
            leader_pose = poses[leader[i]] if leader[i] >= 0 else None
            velocity = executing[leader[i]] if leader[i] >= 0 and leader_velocity else None
            error = math.nan  # also for followers: their controller does not use it
            if not controllers[i].is_follower:
                followers = [j for j in range(len(controllers)) if leader[j] == i]
                if followers_error_m:
                    error = _core.followers_error([outputs[j].formation_error_m for j in followers])
            outputs[i] = controllers[i].step(poses[i], executing[i], world.dt_s, leader_pose, others, humans,
                                             world.statics, leader_velocity=velocity, followers_error_m=error)
        commands = [outputs[i].command for i in range(len(controllers))]
        plans = [Plan(outputs[i].preferred, outputs[i].samples_evaluated, outputs[i].plan)
                 for i in range(len(controllers))]
        model.step(commands, plans)
        steps += 1
    return model.result().to_dict()
