"""One robot's control step, from core types only (no ROS type in here).

This is what ``vofleet::Simulation::step()`` (cpp/src/simulation.cpp) does for one robot,
written with the bound primitives of ``vofleet._core``: the preferred command from Pure Pursuit
(a leader) or the slot tracker (a follower), the detour round static obstacles and standing
discs, the VO planner with the nearest moving discs, and the wheel and acceleration limits.
The core has no per-robot controller object yet; when it has one (``vofleet::Controller``),
this module should shrink to a call of it. tests/ros/test_control.py checks, step for step,
that a fleet of RobotControllers moved by WorldModel gives the same run as the Simulation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from vofleet import _core

__all__ = ["RobotView", "HumanView", "StepResult", "RobotController", "role_of", "norm"]


def norm(v) -> float:
    """|v| of a 2-vector as Eigen's Vector2d::norm() computes it (numpy's may differ in the
    last bit, and a bit is enough to make the runs part)."""
    x, y = float(v[0]), float(v[1])
    return math.sqrt(x * x + y * y)


@dataclass
class RobotView:
    """Another robot as a controller sees it: its index in the scenario, pose and command."""

    index: int
    pose: _core.Pose2
    twist: _core.Twist  # what it is executing (its odometry's twist)
    radius_m: float


@dataclass
class HumanView:
    """A moving disc (a human): position (m), velocity (m/s), radius (m)."""

    position: np.ndarray
    velocity: np.ndarray
    radius_m: float


@dataclass
class StepResult:
    command: _core.Twist  # safe and within the limits: what goes to cmd_vel
    preferred: _core.Twist
    target: np.ndarray
    steer_target: np.ndarray
    status: _core.PlanStatus
    samples_evaluated: int
    distance_to_target_m: float
    reached: bool = False


def role_of(world: _core.WorldConfig, index: int) -> _core.RobotRole:
    """leader, follower or independent, as Simulation.roles says."""
    robot = world.robots[index]
    if robot.leader:
        return _core.RobotRole.follower
    if any(r.leader == robot.name for r in world.robots):
        return _core.RobotRole.leader
    return _core.RobotRole.independent


@dataclass
class RobotController:
    """The controller of robot ``index`` of a scenario's WorldConfig.

    It keeps what the Simulation keeps per robot between steps: the Pure Pursuit progress and
    the detour side.
    """

    world: _core.WorldConfig
    index: int
    config: _core.RobotConfig = field(init=False)
    pursuit: Optional[_core.PurePursuit] = field(init=False, default=None)
    planner: _core.VoPlanner = field(init=False)
    detour: _core.DetourState = field(init=False, default_factory=_core.DetourState)
    robot_count: int = field(init=False)

    def __post_init__(self) -> None:
        self.config = self.world.robots[self.index]
        self.robot_count = len(self.world.robots)
        if not self.config.is_follower():
            self.pursuit = _core.PurePursuit(self.config.path, self.config.pursuit)
        self.planner = _core.VoPlanner(self.config.vo, self.config.drive)

    @property
    def is_follower(self) -> bool:
        return self.pursuit is None

    def stop(self, current: _core.Twist, dt_s: float) -> _core.Twist:
        """Braking to a stop within the acceleration limits."""
        return _core.apply_limits(_core.Twist(0.0, 0.0), current, dt_s, self.config.drive)

    def step(self, pose: _core.Pose2, current: _core.Twist, dt_s: float,
             leader_pose: Optional[_core.Pose2] = None, robots: Sequence[RobotView] = (),
             humans: Sequence[HumanView] = (), statics: Sequence[_core.StaticObstacle] = ()) -> StepResult:
        """One control period from the state at one instant (the Simulation's steps 1 and 2).

        ``robots`` are the other robots (any order), ``humans`` the moving discs in a fixed order
        (their index is their identity for the detour), ``statics`` the static obstacles.
        """
        rc = self.config
        statics = list(statics)
        position = pose.position()
        reached = False
        if self.pursuit is None:
            if leader_pose is None:
                raise ValueError("a follower's step needs the leader's pose")
            slot = _core.slot_position(leader=leader_pose, offset=rc.slot)
            sc = _core.track_slot(pose, slot, rc.tracker, rc.drive)
            preferred, target = sc.command, slot
            time_constant = rc.tracker.time_constant_s
            stopped = sc.command.v == 0.0 and sc.command.w == 0.0
            target_distance = 0.0 if stopped else sc.distance_m
            distance = sc.distance_m
        else:
            pc = self.pursuit.update(pose, rc.drive)
            preferred, target = pc.command, pc.target
            time_constant = rc.pursuit.time_constant_s
            target_distance = 0.0 if pc.reached else norm(pc.target - position)
            distance = norm(pc.target - position)
            reached = bool(pc.reached)
        steer_target = target
        # A slot inside a static obstacle can not be reached round it: wait beside it instead.
        reachable = self.pursuit is not None or not any(
            _core.point_obstacle_distance(o, target) <= 0.0 for o in statics)
        if rc.avoidance and rc.detour.enabled and target_distance > 0.0 and reachable:
            steer_target = _core.detour_target(position, target, statics, self._standing(pose, robots, humans),
                                               rc.radius_m + rc.vo.safety_margin_m, rc.detour, self.detour)
            if not np.array_equal(steer_target, target):
                preferred = _core.steer_towards(pose, steer_target, time_constant, rc.drive, target_distance)
        command = preferred
        status = _core.PlanStatus.free
        samples = 0
        if rc.avoidance:
            plan = self.planner.plan(_core.PlannerRobot(pose, current, rc.radius_m), preferred, steer_target,
                                     self._neighbours(pose, robots, humans), statics, dt_s)
            command, status, samples = plan.command, plan.status, plan.samples_evaluated
        command = _core.apply_limits(command, current, dt_s, rc.drive)
        return StepResult(command, preferred, np.asarray(target), np.asarray(steer_target), status, int(samples),
                          distance, reached)

    def _standing(self, pose: _core.Pose2, robots: Sequence[RobotView],
                  humans: Sequence[HumanView]) -> list[_core.DetourDisc]:
        """Robots and humans in range that stand (almost) still; ids: robots by index, humans after."""
        rc = self.config
        p = pose.position()
        reach, slow = rc.vo.neighbour_range_m, rc.detour.standing_speed_mps
        discs = []
        for r in sorted(robots, key=lambda r: r.index):
            q = r.pose.position()
            if abs(r.twist.v) > slow or norm(q - p) > reach:
                continue
            discs.append(_core.DetourDisc(center=q, radius_m=r.radius_m, id=r.index))
        for h, human in enumerate(humans):
            d = human.position - p
            if norm(human.velocity) > slow or norm(d) > reach:
                continue
            discs.append(_core.DetourDisc(center=human.position, radius_m=human.radius_m, id=self.robot_count + h))
        return discs

    def _neighbours(self, pose: _core.Pose2, robots: Sequence[RobotView],
                    humans: Sequence[HumanView]) -> list[_core.MovingDisc]:
        """The nearest moving discs within range (edge to edge), at most max_neighbours,
        nearest first; ties go to humans (the last first), then to the lower robot index, as
        the Simulation's NeighbourIndex orders them (ids -1 - h and j)."""
        p = pose.position()
        reach = self.config.vo.neighbour_range_m
        candidates: list[tuple[float, int, _core.MovingDisc]] = []
        for r in robots:
            d = norm(r.pose.position() - p) - r.radius_m
            if d <= reach:
                candidates.append((d, r.index, _core.MovingDisc(r.pose.position(),
                                                               _core.velocity_vector(r.pose, r.twist), r.radius_m)))
        for h, human in enumerate(humans):
            d = norm(human.position - p) - human.radius_m
            if d <= reach:
                candidates.append((d, -1 - h, _core.MovingDisc(human.position, human.velocity, human.radius_m)))
        candidates.sort(key=lambda c: (c[0], c[1]))
        return [disc for _, _, disc in candidates[:int(self.world.max_neighbours)]]
