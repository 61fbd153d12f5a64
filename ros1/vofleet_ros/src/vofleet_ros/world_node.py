"""The ``world`` node: a simulator of a scenario's robots, humans and obstacles.

It is one ``vofleet.Simulation`` of the scenario driven with the commands of ``/<name>/cmd_vel``
(``Simulation.step_external``: the core's limits, motion, humans and metrics), and publishes,
at every step of the scenario's dt_s, in this order:
``/<name>/odom`` (nav_msgs/Odometry, frame ``<name>/odom``, child ``<name>/base_link``), ``/tf``,
``/obstacles`` (vofleet_ros/ObstacleArray, frame ``map``), ``~markers`` (MarkerArray for RViz)
and ``/clock``. The clock is the scenario's time, so the nodes must run with /use_sim_time.

With ``~lockstep`` the world waits, after each clock tick, for a cmd_vel from every robot whose
controller answered the tick before (at most ``~lockstep_timeout_s`` of wall time), so a run is
as fast as the controllers allow and gives what ``vofleet run`` gives; ``~real_time_factor``
paces it (1 = real time, 0 = as fast as possible). Contacts are counted by the core's
CollisionWorld. At the end it publishes the metrics JSON of ``vofleet run`` on ``~metrics``
(std_msgs/String, latched) and writes it to ``~metrics_path`` if that is set.
"""

from __future__ import annotations

import math
import threading
import time
from typing import Optional

import rosgraph
import rospy
from geometry_msgs.msg import TransformStamped
from rosgraph_msgs.msg import Clock
from std_msgs.msg import ColorRGBA, String
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from vofleet import _core
from vofleet.results import format_table

from . import convert
from .log import warn_throttled
from .params import BadInput, Param, fail, load_scenario_or_fail, read_params
from .world_model import Plan, WorldModel
from vofleet_ros.msg import ControllerState

PARAMS = [
    Param("scenario", None, "str", doc="path of a scenario file"),
    Param("real_time_factor", 1.0, "float", "non_negative", "simulated s per wall s; 0 = as fast as possible"),
    Param("lockstep", True, "bool", doc="wait for every answering controller's cmd_vel before each step"),
    Param("lockstep_timeout_s", 0.5, "float", "positive", "wall s to wait for a controller at a step"),
    Param("wait_for_controllers", True, "bool", doc="start only once every robot's cmd_vel has a publisher"),
    Param("startup_timeout_s", 60.0, "float", "positive", "wall s to wait for the controllers at the start"),
    Param("cmd_vel_timeout_s", 0.5, "float", "positive", "a robot whose last cmd_vel is older stops (s)"),
    Param("frame_id", "map", "str", doc="the fixed frame of poses, obstacles and markers"),
    Param("metrics_path", "", "str", doc="write the metrics JSON here at the end ('' = do not)"),
    Param("exit_when_done", False, "bool", doc="exit once the run is over (else keep the last state up)"),
]

_ROLE_COLOURS = {"leader": (0.85, 0.33, 0.10), "follower": (0.0, 0.45, 0.74), "independent": (0.47, 0.67, 0.19)}


class WorldNode:
    def __init__(self, scenario, params: dict):
        self.scenario = scenario
        self.p = params
        self.model = WorldModel(scenario)
        w = self.model.world
        self.names = [r.name for r in w.robots]
        n = len(self.names)
        self.dt_ns = int(round(w.dt_s * 1e9))
        self.frame = params["frame_id"]
        self._cond = threading.Condition()
        self._commands = [_core.Twist() for _ in range(n)]
        self._command_time: list[Optional[float]] = [None] * n  # world time (s) a command arrived
        self._answered = [False] * n
        self._plans: list = [None] * n  # (stamp, Plan) of the latest controller_state
        self._reports = [False] * n  # the controller's state comes with its command (it is connected)
        # Steps at which a controller did not answer in time: the run is then no longer the
        # lockstep run of `vofleet run` (each is also a warning, and counted at the end).
        self.lockstep_timeouts = 0
        self.odom_pubs = [rospy.Publisher(f"/{name}/odom", convert.Odometry, queue_size=10) for name in self.names]
        self.tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=10)
        self.tf_static_pub = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        self.obstacles_pub = rospy.Publisher("/obstacles", convert.ObstacleArray, queue_size=10)
        self.markers_pub = rospy.Publisher("~markers", MarkerArray, queue_size=2)
        self.metrics_pub = rospy.Publisher("~metrics", String, queue_size=1, latch=True)
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.cmd_subs = [rospy.Subscriber(f"/{name}/cmd_vel", convert.Twist, self._on_cmd_vel, i, queue_size=10)
                         for i, name in enumerate(self.names)]
        self.state_subs = [rospy.Subscriber(f"/{name}/controller_state", ControllerState, self._on_state, i,
                                            queue_size=10) for i, name in enumerate(self.names)]
        self._static_markers = self._make_static_markers()

    # ---- inputs -----------------------------------------------------------------------------

    def _on_cmd_vel(self, msg, i: int) -> None:
        try:
            twist = convert.twist_from_msg(msg)
        except convert.BadMessage as error:
            warn_throttled(f"cmd_vel {i}", 2.0, f"/{self.names[i]}/cmd_vel: dropped a Twist with a non-finite "
                                                f"value ({error}); {self.names[i]} keeps its last valid command")
            return
        with self._cond:
            self._commands[i] = twist
            self._command_time[i] = self.model.time_s
            self._answered[i] = True
            self._cond.notify_all()

    def _on_state(self, msg, i: int) -> None:
        p, c = msg.preferred, msg.command
        if not all(math.isfinite(x) for x in (p.linear.x, p.angular.z, c.linear.x, c.angular.z)):
            warn_throttled(f"state {i}", 2.0, f"/{self.names[i]}/controller_state: dropped a message with a "
                                              "non-finite value")
            return
        with self._cond:
            # STOPPED (the node stopped for a missing input) is not a planner's status: the planner did not run.
            status = _core.PlanStatus(msg.status) if msg.status < ControllerState.STOPPED else _core.PlanStatus.free
            plan = Plan(_core.Twist(p.linear.x, p.angular.z), int(msg.samples_evaluated), status)
            self._plans[i] = (msg.header.stamp, plan)
            self._cond.notify_all()

    # ---- outputs ----------------------------------------------------------------------------

    def stamp(self) -> rospy.Time:
        # Integer nanoseconds, so that the controllers' periods land exactly on the ticks.
        return rospy.Time(0, self.model.steps * self.dt_ns)

    def publish_static(self) -> None:
        transforms = []
        for name in self.names:
            t = TransformStamped()
            t.header.stamp = rospy.Time(0)
            t.header.frame_id = self.frame
            t.child_frame_id = f"{name}/odom"  # the simulated odometry does not drift
            t.transform.rotation.w = 1.0
            transforms.append(t)
        self.tf_static_pub.publish(TFMessage(transforms))

    def publish_state(self) -> None:
        stamp = self.stamp()
        m = self.model
        transforms = []
        for i, name in enumerate(self.names):
            odom = convert.odometry_to_msg(m.poses[i], m.commands[i], stamp, f"{name}/odom", f"{name}/base_link")
            self.odom_pubs[i].publish(odom)
            t = TransformStamped()
            t.header = odom.header
            t.child_frame_id = odom.child_frame_id
            t.transform.translation.x = odom.pose.pose.position.x
            t.transform.translation.y = odom.pose.pose.position.y
            t.transform.rotation = odom.pose.pose.orientation
            transforms.append(t)
        self.tf_pub.publish(TFMessage(transforms))
        self.obstacles_pub.publish(convert.obstacles_to_msg(m.world.statics, m.humans, stamp, self.frame,
                                                            [h.name for h in m.world.humans]))
        if self.markers_pub.get_num_connections() > 0:
            self.markers_pub.publish(self._markers(stamp))
        self.clock_pub.publish(Clock(clock=stamp))

    def _marker(self, ns: str, k: int, kind: int, rgb, alpha: float = 1.0) -> Marker:
        mk = Marker(ns=ns, id=k, type=kind, action=Marker.ADD)
        mk.header.frame_id = self.frame
        mk.pose.orientation.w = 1.0
        mk.color = ColorRGBA(rgb[0], rgb[1], rgb[2], alpha)
        return mk

    def _make_static_markers(self) -> list[Marker]:
        w = self.model.world
        out = []
        for k, s in enumerate(w.statics):
            if s.kind == _core.StaticObstacleKind.circle:
                mk = self._marker("statics", k, Marker.CYLINDER, (0.4, 0.4, 0.4))
                mk.pose.position = convert.point_msg(s.circle_center)
                mk.scale.x = mk.scale.y = 2.0 * s.circle_radius_m
            elif s.kind == _core.StaticObstacleKind.box:
                mk = self._marker("statics", k, Marker.CUBE, (0.4, 0.4, 0.4))
                mk.pose.position = convert.point_msg(s.box_center)
                mk.pose.orientation = convert.quaternion_from_yaw(s.box_yaw_rad)
                mk.scale.x, mk.scale.y = s.box_length_m, s.box_width_m
            else:
                mk = self._marker("statics", k, Marker.LINE_STRIP, (0.4, 0.4, 0.4))
                vertices = list(s.vertices)
                mk.points = [convert.point_msg(v) for v in vertices + vertices[:1]]
                mk.scale.x = 0.05
            mk.pose.position.z = 0.25
            mk.scale.z = 0.5
            out.append(mk)
        for i, r in enumerate(w.robots):
            if len(r.path):
                mk = self._marker("paths", i, Marker.LINE_STRIP, (0.2, 0.6, 0.2), 0.6)
                mk.points = [convert.point_msg(p) for p in r.path]
                mk.scale.x = 0.03
                out.append(mk)
        return out

    def _markers(self, stamp) -> MarkerArray:
        m = self.model
        out = list(self._static_markers)
        for i, r in enumerate(m.world.robots):
            rgb = _ROLE_COLOURS[m.roles[i].name]
            body = self._marker("robots", i, Marker.CYLINDER, rgb, 0.8)
            body.pose.position = convert.point_msg(m.poses[i].position())
            body.pose.position.z = 0.1
            body.scale.x = body.scale.y = 2.0 * r.radius_m
            body.scale.z = 0.2
            heading = self._marker("headings", i, Marker.ARROW, (0.1, 0.1, 0.1))
            heading.pose.position = body.pose.position
            heading.pose.position.z = 0.25
            heading.pose.orientation = convert.quaternion_from_yaw(m.poses[i].theta)
            heading.scale.x, heading.scale.y, heading.scale.z = r.radius_m + 0.2, 0.05, 0.05
            label = self._marker("names", i, Marker.TEXT_VIEW_FACING, (0.1, 0.1, 0.1))
            label.pose.position = convert.point_msg(m.poses[i].position())
            label.pose.position.z = 0.6
            label.scale.z = 0.25
            label.text = r.name
            out += [body, heading, label]
        for k, h in enumerate(m.humans):
            mk = self._marker("humans", k, Marker.CYLINDER, (0.93, 0.69, 0.13), 0.8)
            mk.pose.position = convert.point_msg(h.position)
            mk.pose.position.z = 0.85
            mk.scale.x = mk.scale.y = 2.0 * h.radius_m
            mk.scale.z = 1.7
            out.append(mk)
        for mk in out:
            mk.header.stamp = stamp
        return MarkerArray(out)

    # ---- the loop ---------------------------------------------------------------------------

    def _reporting(self) -> set[str]:
        """The robots whose controller_state has a publisher registered with the master."""
        topics = {topic for topic, _ in rosgraph.Master(rospy.get_name()).getPublishedTopics("/")}
        return {name for name in self.names if f"/{name}/controller_state" in topics}

    def wait_for_controllers(self) -> list[bool]:
        """Waits until every robot's cmd_vel has a publisher, and its controller_state too where
        a node publishes one (the controller nodes advertise it before cmd_vel): the state of
        the first step must not be lost. Returns whose cmd_vel has one."""
        deadline = time.monotonic() + self.p["startup_timeout_s"]
        next_note = time.monotonic() + 5.0
        while not rospy.is_shutdown():
            connected = [s.get_num_connections() > 0 for s in self.cmd_subs]
            if not self.p["wait_for_controllers"]:
                return connected
            missing_topics = [f"/{n}/cmd_vel" for n, c in zip(self.names, connected) if not c]
            if not missing_topics:
                reporting = self._reporting()
                missing_topics = [f"/{n}/controller_state" for n, sub in zip(self.names, self.state_subs)
                                  if n in reporting and sub.get_num_connections() == 0]
                if not missing_topics:
                    return connected
            now = time.monotonic()
            missing = ", ".join(missing_topics)
            if now > deadline:
                rospy.logwarn(f"no publisher on {missing} after {self.p['startup_timeout_s']:g} s: starting anyway")
                return connected
            if now > next_note:
                rospy.loginfo(f"waiting for a controller on {missing}")
                next_note = now + 5.0
            time.sleep(0.05)
        return [False] * len(self.names)

    def _plan_now(self, i: int) -> Optional[Plan]:
        """Robot i's controller_state for the current step, if it has come."""
        entry = self._plans[i]
        return entry[1] if entry is not None and entry[0] == self.stamp() else None

    def _has_answered(self, i: int) -> bool:
        """A cmd_vel since the clock tick, and the state stamped with it if the controller sends one."""
        return self._answered[i] and (not self._reports[i] or self._plan_now(i) is not None)

    def _wait_for_answers(self, awaited: list[bool], timeout_s: float) -> None:
        """Waits (wall clock) for a cmd_vel from every awaited robot; republishes the state now
        and then, for a subscriber that connected late."""
        deadline = time.monotonic() + timeout_s
        next_republish = time.monotonic() + 0.25
        with self._cond:
            while not rospy.is_shutdown():
                if all(self._has_answered(i) for i, want in enumerate(awaited) if want):
                    return
                now = time.monotonic()
                if now >= deadline:
                    late = [self.names[i] for i, want in enumerate(awaited) if want and not self._has_answered(i)]
                    self.lockstep_timeouts += 1
                    rospy.logwarn(f"lockstep timeout at t = {self.model.time_s:.1f} s: no cmd_vel (with its "
                                  f"controller_state) from {', '.join(late)} within {timeout_s:g} s (wall): "
                                  "stepping without waiting for them until they answer")
                    return
                if now >= next_republish:
                    self._cond.release()
                    try:
                        self.publish_state()
                    finally:
                        self._cond.acquire()
                    next_republish = now + 0.25
                self._cond.wait(min(deadline, next_republish) - now)

    def run(self) -> int:
        m = self.model
        self.publish_static()
        awaited = self.wait_for_controllers() if self.p["lockstep"] else []
        if rospy.is_shutdown():
            return 0
        rospy.loginfo(f"{self.scenario.name}: {len(self.names)} robots, {len(m.humans)} humans, "
                      f"{len(m.world.statics)} obstacles; dt {m.dt_s:g} s, real time factor "
                      f"{self.p['real_time_factor']:g}{', lockstep' if self.p['lockstep'] else ''}")
        rtf = self.p["real_time_factor"]
        wall_start = time.monotonic()
        timeout = self.p["cmd_vel_timeout_s"]
        while not rospy.is_shutdown() and m.running:
            if rtf > 0:
                delay = wall_start + m.time_s / rtf - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            with self._cond:
                self._answered = [False] * len(self.names)
                # A controller whose controller_state is connected sends one with each command.
                self._reports = [s.get_num_connections() > 0 for s in self.state_subs]
            self.publish_state()
            if self.p["lockstep"]:
                first = m.steps == 0
                self._wait_for_answers(awaited, self.p["startup_timeout_s"] if first else self.p["lockstep_timeout_s"])
                with self._cond:
                    awaited = list(self._answered)
            with self._cond:
                commands = []
                for i, name in enumerate(self.names):
                    t = self._command_time[i]
                    if t is None or m.time_s - t > timeout + 1e-9:
                        if t is not None:
                            warn_throttled(f"timeout {i}", 5.0, f"/{name}/cmd_vel: nothing for {m.time_s - t:.1f} s "
                                                        f"(cmd_vel_timeout_s {timeout:g}): {name} stops")
                        commands.append(_core.Twist())
                    else:
                        commands.append(self._commands[i])
                plans = [self._plan_now(i) for i in range(len(self.names))]
            m.step(commands, plans)
        if rospy.is_shutdown():
            return 0
        self.publish_state()
        result = m.result()
        text = result.to_json()
        self.metrics_pub.publish(String(data=text))
        timeouts = f", {self.lockstep_timeouts} lockstep timeouts" if self.p["lockstep"] else ""
        rospy.loginfo(f"{self.scenario.name}: {result.state} after {m.time_s:.1f} s (simulated) in "
                      f"{time.monotonic() - wall_start:.1f} s (wall){timeouts}\n{format_table(result.to_dict())}")
        if self.p["metrics_path"]:
            try:
                result.write_json(self.p["metrics_path"])
                rospy.loginfo(f"wrote {self.p['metrics_path']}")
            except OSError as error:
                rospy.logerr(f"~metrics_path: cannot write {self.p['metrics_path']}: {error.strerror or error}")
                return 1
        if self.p["exit_when_done"]:
            time.sleep(0.5)  # let the latched metrics reach late subscribers
            return 0
        rospy.spin()
        return 0


def main() -> int:
    rospy.init_node("world")
    try:
        params = read_params(PARAMS)
        scenario = load_scenario_or_fail(params["scenario"])
        if not rospy.get_param("/use_sim_time", False):
            raise BadInput("/use_sim_time: must be true, the world publishes /clock "
                           "(formation.launch sets it)")
    except BadInput as error:
        fail(error)
    return WorldNode(scenario, params).run()
