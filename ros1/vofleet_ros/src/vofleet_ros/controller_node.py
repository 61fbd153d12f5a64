"""The ``leader`` and ``follower`` nodes: one robot's controller, on a timer at ``~rate_hz``.

Inputs: its own ``odom``, every other robot's ``/<name>/odom``, ``/obstacles`` (humans and
static obstacles), for a follower its leader's ``/<leader>/controller_state``, and for a leader
each of its followers' ``/<follower>/controller_state``; a leader also takes its path from
``path`` (nav_msgs/Path) and a single goal from ``goal`` (geometry_msgs/PoseStamped, so that
RViz's ``move_base_simple/goal`` can be remapped onto it): a new one replaces the old one, an
empty Path clears it. Outputs: ``cmd_vel`` (geometry_msgs/Twist) and ``controller_state``
(vofleet_ros/ControllerState) at every tick, ``/diagnostics`` once a second
(:mod:`vofleet_ros.diagnostics`), and a dynamic_reconfigure server (:mod:`vofleet_ros.tuning`).
The step itself is :class:`vofleet_ros.control.RobotController`, i.e. a ``vofleet.Controller``:
the core's per-robot controller, the one the Simulation runs.

Formations that reshape (the scenario's ``formations[]``): a leader chooses the shape at each
tick from the odometry of the tick (:class:`vofleet_ros.control.FormationReshaper`, the core's
``ReshapingFormation`` built as the Simulation builds it) and publishes the slots on
``formation_slots`` (vofleet_ros/FormationSlots) before it waits for its followers' states; a
follower takes its slot from its leader's, and with simulated time waits for those of the tick.

The robot comes from ``~scenario``, from the parameter server, or both (the server's values
win): :mod:`vofleet_ros.robot_params`. A leader without a path (none in its scenario, none
received yet) stands still, and its controller_state (STOPPED) says that it waits for one.

Formation-aware avoidance (the scenario's ``vo.weight_slot`` and ``leader_slowdown``): a
follower passes its leader's odometry twist as ``leader_velocity`` (where its slot is going);
a leader passes as ``followers_error_m`` the largest ``distance_to_target`` (the formation
error) of its followers' controller_state that are not older than ``~odom_timeout_s`` and not
STOPPED, or NaN (unknown: no slowdown) when there is none. With simulated time a leader's tick
also waits (``~input_sync_s``) for its followers' states of the tick, so that it hears the
errors of the same instant, as in the Simulation.

Frames: the controller plans in ``~fleet_frame`` (default ``map``); odometry, obstacles and
goals in any other frame are transformed into it with tf2 (:mod:`vofleet_ros.frames`). A node
brakes to a stop (and says so in a throttled warning) when its own odometry is older than
``~odom_timeout_s``; a follower also when its leader's odometry or its leader's
controller_state is older than ``~leader_timeout_s``, and follows again as soon as fresh data
arrive.
"""

from __future__ import annotations

import threading
import time
from typing import Optional

import numpy as np
import rospy

from vofleet import _core

import rosgraph.names
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path

from . import convert
from .control import FormationReshaper, RobotController, RobotView
from .diagnostics import ControllerDiagnostics
from .frames import FleetFrame
from .log import warn_throttled
from .params import BadInput, Param, fail, load_scenario_or_fail, read_params
from .robot_params import FLEET_KEYS, ROBOT_KEYS, RobotSetup, robot_setup
from .tuning import Tuning
from vofleet_ros.msg import ControllerState, FormationSlots, ObstacleArray


def params_for(role: str) -> list[Param]:
    params = [
        Param("scenario", "", "str", doc="path of a scenario file ('' = the robot from the parameter server)"),
        Param("robot", "", "str", doc="the robot's name in the scenario ('' = the node's namespace)"),
        Param("rate_hz", 0.0, "float", "non_negative", "control rate (Hz); 0 = 1 / the scenario's dt_s"),
        Param("odom_timeout_s", 0.5, "float", "positive",
              "brake when the own odometry is older (s); a leader: a follower's older error is unknown"),
        Param("input_sync_s", 0.2, "float", "non_negative",
              "with /use_sim_time: wall s a tick waits for inputs stamped at its time"),
        Param("use_scenario_obstacles", False, "bool",
              doc="take the static obstacles from the scenario file instead of /obstacles"),
        Param("startup_timeout_s", 60.0, "float", "positive",
              "with /use_sim_time: wall s to wait at the start for a publisher on every input"),
        Param("fleet_frame", "map", "str", doc="the frame the fleet plans in; inputs in others go through tf2"),
        Param("transform_wait_s", 0.2, "float", "non_negative",
              "wall s a message waits for its transform into the fleet frame before it is dropped"),
        Param("diagnostic_period", 1.0, "float", "positive", "s between two reports on /diagnostics"),
    ]
    if role == "follower":
        params.append(Param("leader_timeout_s", 0.5, "float", "positive",
                            "brake when the leader's odometry or controller_state is older (s)"))
    return params


class _Latest:
    """The newest value of an input, with its stamp (ROS time)."""

    __slots__ = ("stamp", "value")

    def __init__(self) -> None:
        self.stamp: Optional[rospy.Time] = None
        self.value = None


class ControllerNode:
    def __init__(self, role: str, setup: RobotSetup, params: dict):
        self.role = role
        self.p = params
        self.world = setup.world
        self.index = setup.index
        self.controller = RobotController(self.world, self.index, setup.capacities)
        self.config = self.world.robots[self.index]
        self.name = self.config.name
        self.names = [r.name for r in self.world.robots]
        self.role_name = _core.robot_roles(self.world)[self.index].name
        rate = params["rate_hz"] or 1.0 / self.world.dt_s
        self.period_ns = int(round(1e9 / rate))
        self.dt_s = self.period_ns * 1e-9
        self.sim_time = bool(rospy.get_param("/use_sim_time", False))
        self.leader_index = self.names.index(self.config.leader) if self.config.leader else -1
        self.frames = FleetFrame(params["fleet_frame"], params["transform_wait_s"])
        self._cond = threading.Condition()
        self.odom = [_Latest() for _ in self.names]
        self.obstacles = _Latest()
        self.leader_state = _Latest()
        self._new_path: Optional[list] = None  # a path from a topic, for the next tick
        # A leader's followers: their controller_state (stamp, (status, distance_to_target)).
        self.follower_indices = list(setup.followers)
        self.follower_states = {j: _Latest() for j in self.follower_indices}
        # Inputs a tick waits for (sim time): odometry by index, "obstacles", ("state", j), and a
        # follower's "leader state" of the tick before (the leader's of this tick waits for ours).
        self._sync = set(range(len(self.names))) | {"obstacles"} | {("state", j) for j in self.follower_indices}
        if self.leader_index >= 0:
            self._sync.add("leader state")
        self._stopped_because = ""
        # cmd_vel is advertised once the inputs are connected (run()): the world starts stepping
        # when every robot's cmd_vel has a publisher. controller_state is advertised first, so
        # that a leader can connect to its followers' and the world see that this node reports,
        # and latched: a subscriber whose connection this node adds only after it has sent the
        # state of a tick (a subscriber counts it a little before) still gets that state.
        self.state_pub = rospy.Publisher("controller_state", ControllerState, queue_size=10, latch=True)
        self.cmd_pub: Optional[rospy.Publisher] = None
        self.subs = []
        for i, name in enumerate(self.names):
            topic = "odom" if i == self.index else f"/{name}/odom"
            self.subs.append(rospy.Subscriber(topic, convert.Odometry, self._on_odom, i, queue_size=10))
        self.subs.append(rospy.Subscriber("/obstacles", ObstacleArray, self._on_obstacles, queue_size=10))
        if self.leader_index >= 0:
            leader = self.names[self.leader_index]
            self.leader_state_sub = rospy.Subscriber(f"/{leader}/controller_state", ControllerState,
                                                     self._on_leader_state, queue_size=10)
            self.subs.append(self.leader_state_sub)
        self.state_subs = {j: rospy.Subscriber(f"/{self.names[j]}/controller_state", ControllerState,
                                               self._on_follower_state, j, queue_size=10)
                           for j in self.follower_indices}
        # A leader's path and goal (not waited for: a path comes when someone sends one).
        self.goal_subs = [] if self.controller.is_follower else [
            rospy.Subscriber("path", Path, self._on_goal, 0, queue_size=1),
            rospy.Subscriber("goal", PoseStamped, self._on_goal, 1, queue_size=1)]
        # Formations: a leader chooses their shapes at each tick and publishes the slots; a follower
        # of one takes its slot from there (and with simulated time waits for those of the tick).
        self.reshapers = [FormationReshaper(self.world, f) for f, fc in enumerate(self.world.formations)
                          if fc.leader == self.name]
        self.slots_pub = (rospy.Publisher("formation_slots", FormationSlots, queue_size=10, latch=True)
                          if self.reshapers else None)
        self.slots = _Latest()
        if self.leader_index >= 0:
            self.slots_sub = rospy.Subscriber(f"/{self.names[self.leader_index]}/formation_slots", FormationSlots,
                                              self._on_slots, queue_size=10)
            if any(self.name in fc.followers for fc in self.world.formations):
                self.subs.append(self.slots_sub)
                self._sync.add("slots")
        # The formation's clock: the Simulation's steps * dt_s at the scenario's rate.
        self._time_unit_s = self.world.dt_s if not params["rate_hz"] else self.dt_s
        if params["use_scenario_obstacles"]:
            self._statics = list(self.world.statics)
        else:
            self._statics = []
        self.diagnostics = ControllerDiagnostics(self.name, role, self.dt_s, self._input_ages)
        self.tuning = Tuning(self.config, self.controller.check)

    def _input_ages(self) -> list[tuple[str, Optional[float]]]:
        """The age of each input now (s; None: never heard), for the diagnostics."""
        now = rospy.get_rostime()
        with self._cond:
            ages = [(self.subs[self.index].resolved_name, self._age(self.odom[self.index], now))]
            if self.leader_index >= 0:
                ages.append((self.subs[self.leader_index].resolved_name, self._age(self.odom[self.leader_index], now)))
                ages.append((self.leader_state_sub.resolved_name, self._age(self.leader_state, now)))
            ages.append(("/obstacles", self._age(self.obstacles, now)))
            ages += [(self.state_subs[j].resolved_name, self._age(self.follower_states[j], now))
                     for j in self.follower_indices]
        return ages

    # ---- inputs -----------------------------------------------------------------------------

    def _on_odom(self, msg, i: int) -> None:
        try:
            value = self.frames.odometry(msg)
        except convert.BadMessage as error:
            topic = self.subs[i].resolved_name
            warn_throttled(topic, 2.0, f"{topic}: dropped an Odometry: {error}")
            return
        with self._cond:
            self.odom[i].stamp, self.odom[i].value = msg.header.stamp, value
            self._sync.add(i)
            self._cond.notify_all()

    def _on_obstacles(self, msg) -> None:
        try:
            statics, humans = self.frames.obstacles(msg)
        except convert.BadMessage as error:
            warn_throttled("/obstacles", 2.0, f"/obstacles: dropped an ObstacleArray: {error}")
            return
        with self._cond:
            self.obstacles.stamp, self.obstacles.value = msg.header.stamp, (statics, humans)
            self._sync.add("obstacles")
            self._cond.notify_all()

    def _on_goal(self, msg, which: int) -> None:
        """A Path (``which`` 0) or a single goal (1): the leader's new path, from the next tick."""
        try:
            points = self.frames.path(msg) if which == 0 else [self.frames.pose_stamped(msg)]
        except convert.BadMessage as error:
            topic = self.goal_subs[which].resolved_name
            warn_throttled(topic, 2.0, f"{topic}: dropped a {type(msg).__name__}: {error}")
            return
        with self._cond:
            self._new_path = points
        what = (f"a goal at ({points[0][0]:.2f}, {points[0][1]:.2f})" if which == 1 else
                f"a path of {len(points)} waypoints" if points else "an empty path: standing still")
        rospy.loginfo(f"{self.name}: {what} in {self.frames.frame}")

    def _on_slots(self, msg) -> None:
        if self._from_another_run(msg, self.slots_sub.resolved_name):
            return
        try:
            slot = convert.slot_from_msg(msg, self.name)
        except convert.BadMessage as error:
            topic = self.slots_sub.resolved_name
            warn_throttled(topic, 2.0, f"{topic}: dropped a FormationSlots: {error}")
            return
        if slot is None:
            return  # another formation's
        with self._cond:
            self.slots.stamp, self.slots.value = msg.header.stamp, slot
            self._sync.add("slots")
            self._cond.notify_all()

    def _from_another_run(self, msg, topic: str) -> bool:
        """With simulated time, a state stamped more than two periods past this node's clock
        (the latched one of a node of an earlier run, met at the start): not used."""
        if not self.sim_time or msg.header.stamp <= rospy.get_rostime() + rospy.Duration(0, 2 * self.period_ns):
            return False
        warn_throttled(topic, 5.0, f"{topic}: ignored a ControllerState stamped {msg.header.stamp.to_sec():.1f} s, "
                                   f"ahead of this node's clock (from an earlier run?)")
        return True

    def _on_leader_state(self, msg) -> None:
        # (Topic names from the scenario: a latched message may come before the subscriber is stored.)
        if self._from_another_run(msg, f"/{self.names[self.leader_index]}/controller_state"):
            return
        with self._cond:
            self.leader_state.stamp = msg.header.stamp
            self._sync.add("leader state")
            self._cond.notify_all()

    def _on_follower_state(self, msg, j: int) -> None:
        if self._from_another_run(msg, f"/{self.names[j]}/controller_state"):
            return
        distance = msg.distance_to_target
        if not np.isfinite(distance) or distance < 0.0:
            topic = self.state_subs[j].resolved_name
            warn_throttled(topic, 2.0, f"{topic}: dropped a ControllerState: distance_to_target {distance} "
                                       "is not a finite distance")
            return
        with self._cond:
            latest = self.follower_states[j]
            latest.stamp, latest.value = msg.header.stamp, (msg.status, distance)
            self._sync.add(("state", j))
            self._cond.notify_all()

    # ---- the tick ---------------------------------------------------------------------------

    def _wait_inputs(self, now: rospy.Time, states: bool = True) -> None:
        """With simulated time, waits (briefly, wall clock) for the inputs stamped at ``now``, so
        that every robot plans from the same instant, as in ``vofleet run``; a follower also for
        its leader's controller_state of the tick before (in lockstep the leader sent it before
        the world stepped, but it may still be on its way: without it the follower would take
        its leader for silent). An input that does not come is not waited for again until it is
        heard, and the tick says so in a warning: it plans from older inputs than the Simulation
        would."""
        limit = self.p["input_sync_s"]
        if not self.sim_time or limit <= 0:
            return
        deadline = time.monotonic() + limit
        before = now - rospy.Duration(0, self.period_ns) if now.to_nsec() >= self.period_ns else None

        def missing() -> list:
            out = []
            for key in self._sync:
                if not states and isinstance(key, tuple):
                    continue
                if key == "leader state":
                    if before is not None and (self.leader_state.stamp is None or self.leader_state.stamp < before):
                        out.append(key)
                    continue
                if key == "obstacles":
                    latest = self.obstacles
                elif key == "slots":
                    latest = self.slots
                elif isinstance(key, tuple):
                    latest = self.follower_states[key[1]]
                else:
                    latest = self.odom[key]
                if latest.stamp is None or latest.stamp < now:
                    out.append(key)
            return out

        with self._cond:
            while not rospy.is_shutdown():
                late = missing()
                remaining = deadline - time.monotonic()
                if not late:
                    return
                if remaining <= 0:
                    for key in late:
                        self._sync.discard(key)
                    topics = ", ".join(sorted(self._input_topic(key) for key in late))
                    warn_throttled("input sync", 5.0, f"{self.name}: t = {now.to_sec():.1f} s: no {topics} stamped "
                                                      f"at the tick within input_sync_s {limit:g} s (wall): "
                                                      "planning from older inputs")
                    return
                # In slices, so that a shutdown does not wait for a long ~input_sync_s.
                self._cond.wait(min(remaining, 0.1))

    def _input_topic(self, key) -> str:
        """The topic of an input a tick waits for (a key of self._sync)."""
        if key == "obstacles":
            return "/obstacles"
        if key == "leader state":
            return self.leader_state_sub.resolved_name
        if key == "slots":
            return self.slots_sub.resolved_name
        if isinstance(key, tuple):
            return self.state_subs[key[1]].resolved_name
        return self.subs[key].resolved_name

    def _age(self, latest: _Latest, now: rospy.Time) -> Optional[float]:
        return None if latest.stamp is None else (now - latest.stamp).to_sec()

    def _followers_error(self, now: rospy.Time) -> float:
        """The largest formation error of the followers (m) among their fresh states (not older
        than ~odom_timeout_s, not STOPPED: a stopped follower does not know its error); NaN
        when none is fresh. Called with self._cond held."""
        errors = []
        for latest in self.follower_states.values():
            age = self._age(latest, now)
            if age is None or age > self.p["odom_timeout_s"]:
                continue
            status, distance = latest.value
            if status != ControllerState.STOPPED:
                errors.append(distance)
        return _core.followers_error(errors)

    def _apply_changes(self) -> None:
        """A tuned robot (dynamic_reconfigure) and a new path take effect at the tick."""
        robot = self.tuning.take()
        if robot is not None:
            try:
                self.controller.reconfigure(robot)
            except _core.ConfigError as error:  # checked before it was taken: not expected
                rospy.logerr(f"{self.name}: dynamic_reconfigure: not taken: {error}")
        with self._cond:
            path, self._new_path = self._new_path, None
        if path is not None:
            try:
                self.controller.set_path(path)
            except _core.ConfigError as error:
                rospy.logwarn(f"{self.name}: dropped a path: {error}")

    def _statics_from(self, obstacles) -> list:
        """The static obstacles of a tick: the scenario's with ~use_scenario_obstacles, else those of
        the last ObstacleArray heard (``obstacles``: (statics, humans), or None)."""
        if self.p["use_scenario_obstacles"]:
            return self._statics
        return obstacles[0] if obstacles is not None else []

    def _reshape(self, now: rospy.Time) -> None:
        """A leader's formations choose their shapes from the odometry of the tick (the
        followers' states are not needed, and they wait for these slots) and publish them."""
        with self._cond:
            odom = [o.value for o in self.odom]
            obstacles = self.obstacles.value
        statics = self._statics_from(obstacles)
        time_s = (now.to_nsec() // self.period_ns) * self._time_unit_s
        for r in self.reshapers:
            changed = False
            if all(odom[i] is not None for i in [r.leader, *r.members]):
                changed = r.update(odom[r.leader][0], [odom[i][0].position() for i in r.members], statics, time_s)
            if changed:
                rospy.loginfo(f"{self.name}: t = {time_s:.1f} s: the formation takes shape {r.shape} "
                              f"({r.shapes[r.shape].kind.name})")
            self.slots_pub.publish(convert.formation_slots_to_msg(
                r.shape, r.shapes[r.shape].kind.name, changed, r.chooser.corridor.width_m,
                [self.names[i] for i in r.members], [r.slot(k) for k in range(len(r.members))], now,
                self.frames.frame))

    def tick(self, now: rospy.Time, started: rospy.Time) -> None:
        if self.reshapers:  # the followers wait for the slots before they send their states
            self._wait_inputs(now, states=False)
            self._reshape(now)
        self._wait_inputs(now)
        self._apply_changes()
        with self._cond:
            slot = self.slots.value
            self.slots.value = None
        if slot is not None:
            self.controller.set_slot(slot)
        with self._cond:
            odom = [o.value for o in self.odom]
            own_age = self._age(self.odom[self.index], now)
            leader_age = self._age(self.odom[self.leader_index], now) if self.leader_index >= 0 else None
            # Before the leader's first state the node counts from its own start.
            state_stamp = self.leader_state.stamp or started
            obstacles = self.obstacles.value
            followers_error_m = self._followers_error(now)
        pose, current = odom[self.index]
        key, reason = "", ""
        if own_age is None or own_age > self.p["odom_timeout_s"]:
            key = "odom"
            reason = f"own odometry is {own_age:.2f} s old (odom_timeout_s {self.p['odom_timeout_s']:g})"
        elif self.leader_index >= 0:
            leader = self.names[self.leader_index]
            timeout = self.p["leader_timeout_s"]
            state_age = (now - state_stamp).to_sec()
            if leader_age is None or leader_age > timeout:
                key = "leader odom"
                reason = (f"leader {leader}'s odometry is "
                          f"{'missing' if leader_age is None else f'{leader_age:.2f} s old'} "
                          f"(leader_timeout_s {timeout:g})")
            elif state_age > timeout:
                key = "leader state"
                reason = (f"leader {leader}'s controller is silent for {state_age:.2f} s "
                          f"(leader_timeout_s {timeout:g})")
        if reason:
            self._stop(now, current, key, reason)
            return
        if not self.controller.has_path:
            self._stop(now, current, "path", f"waiting for a path on {self.goal_subs[0].resolved_name} or a goal on "
                                             f"{self.goal_subs[1].resolved_name}", waiting=True)
            return
        if self._stopped_because:
            rospy.loginfo(f"{self.name}: {'a path' if self._stopped_because == 'path' else 'inputs fresh again'}: "
                          f"{self.role} control resumes")
            self._stopped_because = ""
            self.diagnostics.set_state("")
        humans = obstacles[1] if obstacles is not None else []
        statics = self._statics_from(obstacles)
        robots = [RobotView(j, odom[j][0], odom[j][1], self.world.robots[j].radius_m)
                  for j in range(len(self.names)) if j != self.index and odom[j] is not None]
        # A follower's leader: its pose, and its executed (v, w) for where the slot is going.
        leader_pose, leader_velocity = odom[self.leader_index] if self.leader_index >= 0 else (None, None)
        started_s = time.perf_counter()
        out = self.controller.step(pose, current, self.dt_s, leader_pose, robots, humans, statics,
                                   leader_velocity=leader_velocity, followers_error_m=followers_error_m)
        cost_s = time.perf_counter() - started_s
        if out.has(_core.ControlFlag.invalid_input):
            warn_throttled("invalid input", 5.0, f"{self.name}: the controller refused a non-finite or negative "
                                                 "input: stopping")
        if out.has(_core.ControlFlag.statics_truncated) or out.has(_core.ControlFlag.neighbours_truncated):
            warn_throttled("truncated", 30.0, f"{self.name}: more obstacles than the scenario's capacities: "
                                              "the nearest are kept")
        if self.controller.is_follower:
            distance = out.formation_error_m
        else:
            d = out.target - pose.position()
            distance = float(np.hypot(d[0], d[1]))
        # The state first: the world steps as soon as it has every command.
        self.state_pub.publish(self._state(now, int(out.plan), out.preferred, out.command, out.target,
                                           out.steer_target, out.samples_evaluated, distance,
                                           out.has(_core.ControlFlag.reached)))
        self.cmd_pub.publish(convert.twist_to_msg(out.command))
        self.diagnostics.tick(rospy.get_rostime().to_sec(), int(out.plan), cost_s)
        self.diagnostics.update()

    def _stop(self, now: rospy.Time, current: _core.Twist, key: str, reason: str, waiting: bool = False) -> None:
        """Brakes to a stop: an input is missing or stale, or (``waiting``) a leader has no path."""
        if key != self._stopped_because:
            (rospy.loginfo if waiting else rospy.logwarn)(f"{self.name}: {reason}: braking to a stop")
        elif not waiting:
            warn_throttled("stopped", 5.0, f"{self.name}: {reason}: stopped")
        self._stopped_because = key
        self.diagnostics.set_state(reason, waiting)
        command = self.controller.stop(current, self.dt_s)
        pose = self.odom[self.index].value[0]
        self.state_pub.publish(self._state(now, ControllerState.STOPPED, _core.Twist(), command, pose.position(),
                                           pose.position(), 0, 0.0, False, reason))
        self.cmd_pub.publish(convert.twist_to_msg(command))
        self.diagnostics.tick(rospy.get_rostime().to_sec(), ControllerState.STOPPED)
        self.diagnostics.update()

    def _state(self, now, status: int, preferred, command, target, steer_target, samples: int, distance: float,
               reached: bool, reason: str = "") -> ControllerState:
        msg = ControllerState(robot=self.name, role=self.role_name, status=status, reason=reason,
                              preferred=convert.twist_to_msg(preferred), command=convert.twist_to_msg(command),
                              target=convert.point_msg(target), steer_target=convert.point_msg(steer_target),
                              samples_evaluated=samples, distance_to_target=distance, reached=reached)
        msg.header.stamp = now
        msg.header.frame_id = self.frames.frame
        return msg

    def _wait_for_input_publishers(self) -> None:
        """With simulated time, waits (at most ~startup_timeout_s, wall) until every input has a
        connected publisher: a message of the first tick sent before its subscriber connected
        would be lost, and the tick would wait for it in vain and plan without it."""
        subs = self.subs + list(self.state_subs.values())
        deadline = time.monotonic() + self.p["startup_timeout_s"]
        next_note = time.monotonic() + 5.0
        while not rospy.is_shutdown():
            missing = [s.resolved_name for s in subs if s.get_num_connections() == 0]
            if not missing:
                return
            now = time.monotonic()
            if now > deadline:
                rospy.logwarn(f"{self.name}: no publisher on {', '.join(missing)} after "
                              f"{self.p['startup_timeout_s']:g} s: starting anyway")
                return
            if now > next_note:
                rospy.loginfo(f"{self.name}: waiting for a publisher on {', '.join(missing)}")
                next_note = now + 5.0
            time.sleep(0.02)

    def run(self) -> int:
        if self.sim_time:
            self._wait_for_input_publishers()
        self.cmd_pub = rospy.Publisher("cmd_vel", convert.Twist, queue_size=10)
        own = self.subs[self.index].resolved_name
        rospy.loginfo(f"{self.name} ({self.role_name}): waiting for {own}")
        self.diagnostics.set_state(f"no odometry on {own} yet")
        next_note = time.monotonic() + 5.0
        while not rospy.is_shutdown():
            with self._cond:
                if self.odom[self.index].stamp is not None:
                    break
                self._cond.wait(0.1)
            self.diagnostics.update()
            if time.monotonic() > next_note:
                rospy.loginfo(f"{self.name}: still waiting for {own}")
                next_note = time.monotonic() + 5.0
        self.diagnostics.set_state("")
        period = rospy.Duration(0, self.period_ns)
        next_tick = rospy.get_rostime()
        started = next_tick
        rospy.loginfo(f"{self.name} ({self.role_name}): {1e9 / self.period_ns:g} Hz on {self.cmd_pub.resolved_name}")
        while not rospy.is_shutdown():
            now = rospy.get_rostime()
            if now < next_tick:
                if not _sleep_until(next_tick):
                    next_tick = rospy.get_rostime()  # the clock went backwards: start again
                continue
            self.tick(next_tick if now - next_tick < period else now, started)
            next_tick = next_tick + period
            if next_tick <= now:  # fell behind by more than a period: skip the missed ticks
                next_tick = now + period
        return 0


def _sleep_until(t: rospy.Time) -> bool:
    """Sleeps until ROS time ``t`` (or shutdown); False if the clock went backwards.

    Not rospy.sleep: with simulated time at 0 it first waits for the clock to move and then
    sleeps the whole duration, which skips the first period.
    """
    start = rospy.get_rostime()
    if rospy.rostime.is_wallclock():
        remaining = (t - start).to_sec()
        if remaining > 0:
            time.sleep(min(remaining, 0.5))
        return rospy.get_rostime() >= start
    cond = rospy.rostime.get_rostime_cond()
    with cond:
        while not rospy.is_shutdown():
            now = rospy.get_rostime()
            if now < start:
                return False
            if now >= t:
                return True
            cond.wait(0.5)
    return True


def main(role: str) -> int:
    rospy.init_node(role)
    try:
        params = read_params(params_for(role), others=ROBOT_KEYS + FLEET_KEYS)
        private = rospy.get_param("~", {})
        robot = params["robot"] or rospy.get_namespace().strip("/").split("/")[-1]
        if not robot:
            raise BadInput("~robot: is required when the node runs outside a robot's namespace")
        scenario = None
        if params["scenario"]:
            scenario = load_scenario_or_fail(params["scenario"])
            _check_role(role, robot, scenario, params["scenario"])
        else:
            if not rosgraph.names.is_legal_base_name(robot):
                raise BadInput(f"~robot: must be a ROS name (a letter, then letters, digits or _), got {robot!r}")
            if params["use_scenario_obstacles"]:
                raise BadInput("~use_scenario_obstacles: needs ~scenario")
        setup = robot_setup(role, robot, private, scenario)
    except BadInput as error:
        fail(error)
    return ControllerNode(role, setup, params).run()


def _check_role(role: str, robot: str, scenario, path: str) -> None:
    names = scenario.robot_names
    if robot not in names:
        raise BadInput(f"~robot: no robot called {robot!r} in {path} (robots: {', '.join(names)})")
    config = scenario.world.robots[names.index(robot)]
    if role == "leader" and config.is_follower():
        raise BadInput(f"~robot: {robot} follows {config.leader} in {path}: run the follower node for it")
    if role == "follower" and not config.is_follower():
        raise BadInput(f"~robot: {robot} follows a path in {path}: run the leader node for it")
