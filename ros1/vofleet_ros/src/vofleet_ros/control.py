"""One robot's controller for the leader and follower nodes (no ROS type in here).

The control step is the core's ``vofleet::Controller`` (``vofleet.Controller``), the object
``vofleet::Simulation::step()`` calls for each of its robots: the preferred command (Pure
Pursuit or the slot tracker), the detour, the VO planner and the drive's limits. This module
only builds it as the Simulation does (``controller_config``) and turns what a node perceives
into its inputs (``MovingDisc`` ids: robots by index, humans after them, in the order of the
Simulation's neighbour index, ``neighbour_position``), so what a node computes is, by
construction, what the Simulation computes. tests/ros/test_control.py checks it run for run.

Formation-aware avoidance needs two inputs besides the poses, which ``Impl::control()`` of the
Simulation passes too: a follower's ``leader_velocity`` (its leader's executed (v, w), for the
planner's slot term ``vo.weight_slot``) and a leader's ``followers_error_m`` (the largest
formation error its followers report, for ``leader_slowdown``: the core's ``followers_error``).
A node's role is the core's too (``robot_roles``): nothing the Simulation decides is decided
here again.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from vofleet import _core

__all__ = ["RobotView", "HumanView", "RobotController", "FormationReshaper", "controller_config"]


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


def controller_config(world: _core.WorldConfig, index: int,
                      capacities: Optional[_core.ControllerConfig] = None) -> _core.ControllerConfig:
    """Robot ``index``'s ControllerConfig, as the Simulation builds it (controller_config() in
    cpp/sim/src/world_config.cpp): capacities that never truncate what the scenario holds, or
    those of ``capacities`` (obstacles that come from a topic, not from the scenario)."""
    cc = _core.controller_config(robot=world.robots[index], world=world)
    if capacities is not None:
        cc.max_neighbours = capacities.max_neighbours
        cc.max_statics = capacities.max_statics
        cc.max_polygon_vertices = capacities.max_polygon_vertices
    return cc


class RobotController:
    """The controller of robot ``index`` of a scenario's WorldConfig: one ``vofleet.Controller``,
    which keeps what the Simulation keeps per robot between steps (path progress, detour side).
    A path follower whose robot has no path yet has none (``controller`` None) until
    :meth:`set_path`."""

    def __init__(self, world: _core.WorldConfig, index: int,
                 capacities: Optional[_core.ControllerConfig] = None) -> None:
        self.world = world
        self.index = index
        self.config = world.robots[index]
        self.robot_count = len(world.robots)
        self.capacities = capacities
        self.controller_config = controller_config(world, index, capacities)
        self.controller: Optional[_core.Controller] = None
        self.path: list = list(self.config.path)
        if self.config.is_follower():
            self.controller = _core.Controller.follower(self.controller_config, self.config.slot)
        elif self.path:
            self.controller = _core.Controller.path_follower(self.controller_config, self.path)

    @property
    def has_path(self) -> bool:
        return self.controller is not None

    def set_path(self, path) -> None:
        """A path follower's new path ((N, 2) waypoints in the fleet frame, m; empty: none, the
        robot stands): it starts on it as a new controller would. Raises ConfigError for a
        non-finite waypoint."""
        assert not self.config.is_follower()
        self.path = [tuple(p) for p in path]
        self.controller = (_core.Controller.path_follower(self.controller_config, self.path)
                           if self.path else None)

    def set_slot(self, slot: _core.SlotOffset) -> None:
        """A follower's new slot (its leader reshaped), from this step on."""
        self.controller.set_slot(slot)

    def _configured(self, robot: _core.RobotConfig) -> tuple[_core.WorldConfig, _core.ControllerConfig]:
        """The world with ``robot`` in place of this one, and its ControllerConfig."""
        world = copy.deepcopy(self.world)
        robots = list(world.robots)
        robots[self.index] = robot
        world.robots = robots
        return world, controller_config(world, self.index, self.capacities)

    def check(self, robot: _core.RobotConfig) -> Optional[str]:
        """The core's checks of new parameters for this robot (ControllerConfig.validate):
        None, or the problem."""
        try:
            self._configured(robot)[1].validate("robot")
        except _core.ConfigError as error:
            return str(error)
        return None

    def reconfigure(self, robot: _core.RobotConfig) -> None:
        """New parameters of the robot (live tuning), from the next step on; the path, the
        progress along it, the slot and the detour side are kept (Controller.reconfigure).
        Raises ConfigError (nothing changed) for values out of range."""
        world, cc = self._configured(robot)
        if self.controller is not None:
            self.controller.reconfigure(cc)
        else:
            cc.validate("robot")
        self.world, self.config, self.controller_config = world, robot, cc

    @property
    def is_follower(self) -> bool:
        return bool(self.config.is_follower())

    def stop(self, current: _core.Twist, dt_s: float) -> _core.Twist:
        """Braking to a stop within the acceleration limits (and what a path follower without a
        path does)."""
        return _core.apply_limits(_core.Twist(0.0, 0.0), current, dt_s, self.config.drive)

    def neighbours(self, robots: Sequence[RobotView], humans: Sequence[HumanView]) -> list[_core.MovingDisc]:
        """Every other robot and human as a MovingDisc, in the order of the Simulation's
        neighbour index (the core's neighbour_position), so that ties go the same way; the
        Controller keeps the nearest max_neighbours within range itself."""
        discs = [_core.MovingDisc(h.position, h.velocity, h.radius_m, self.robot_count + k)
                 for k, h in enumerate(humans)]
        # A robot that avoids runs this planner too: it reciprocates (vo.reciprocity rvo, hrvo).
        discs += [_core.MovingDisc(r.pose.position(), _core.velocity_vector(r.pose, r.twist), r.radius_m, r.index,
                                   bool(self.world.robots[r.index].avoidance))
                  for r in robots if r.index != self.index]
        discs.sort(key=lambda d: _core.neighbour_position(d.id, self.robot_count, len(humans)))
        return discs

    def step(self, pose: _core.Pose2, current: _core.Twist, dt_s: float,
             leader_pose: Optional[_core.Pose2] = None, robots: Sequence[RobotView] = (),
             humans: Sequence[HumanView] = (), statics: Sequence[_core.StaticObstacle] = (),
             leader_velocity: Optional[_core.Twist] = None,
             followers_error_m: float = math.nan) -> _core.ControlOutput:
        """One control period from the state at one instant: ``Controller.update``.

        ``robots`` are the other robots (any order), ``humans`` the moving discs in a fixed order
        (their index is their identity for the detour), ``statics`` the static obstacles. A
        follower without ``leader_pose`` brakes (flag ``no_leader``). ``leader_velocity`` is a
        follower's leader's current (v, w) (None: standing; the slot term of the planner then
        predicts the slot where it is now); ``followers_error_m`` a leader's largest follower
        error (m; NaN: unknown, no slowdown). The Simulation passes both.
        """
        return self.controller.update(pose, current, dt_s, leader_pose=leader_pose,
                                      neighbours=self.neighbours(robots, humans), statics=list(statics),
                                      leader_velocity=leader_velocity if leader_velocity is not None
                                      else _core.Twist(),
                                      followers_error_m=followers_error_m)


class FormationReshaper:
    """The shape chooser of a formation (``world.formations[index]``), built as the Simulation
    builds it (cpp/sim/src/simulation.cpp): its leader runs it at every tick from the state of
    that instant and tells its followers their slots. ``members`` are the followers' indices in
    the world, in the formation's order (follower k holds ``slot(k)``)."""

    def __init__(self, world: _core.WorldConfig, index: int) -> None:
        formation = world.formations[index]
        names = [r.name for r in world.robots]
        self.leader = names.index(formation.leader)
        self.members = [names.index(name) for name in formation.followers]
        footprint = max(world.robots[i].radius_m for i in [self.leader, *self.members])
        self.shapes = list(formation.shapes)
        self.chooser = _core.ReshapingFormation(self.shapes, len(self.members), footprint, formation.reshape)

    def update(self, leader_pose: _core.Pose2, positions: Sequence, statics: Sequence[_core.StaticObstacle],
               time_s: float) -> bool:
        """One cycle at ``time_s`` (the Simulation's time: steps * dt_s) from the leader's pose and
        the followers' positions (m, in the formation's order); True when the shape changed."""
        return self.chooser.update(leader_pose, [tuple(p) for p in positions], list(statics), time_s)

    def slot(self, k: int) -> _core.SlotOffset:
        return self.chooser.slot(k)

    @property
    def shape(self) -> int:
        return self.chooser.shape
