"""ROS messages to vofleet core types and back (SI units; REP 103 axes; yaw about +z).

Every ``*_from_msg`` function checks what it is given and raises :class:`BadMessage` naming
the first non-finite or impossible field, so that a node can drop the message with a warning
instead of integrating or planning with it.
"""

from __future__ import annotations

import math
from typing import Iterable, Optional, Sequence

import numpy as np
from geometry_msgs.msg import Point, Quaternion, Twist, Vector3
from nav_msgs.msg import Odometry

from vofleet import _core

from .control import HumanView
from vofleet_ros.msg import FormationSlots, Obstacle, ObstacleArray

__all__ = ["BadMessage", "require_finite", "yaw_from_quaternion", "quaternion_from_yaw", "twist_from_msg", "twist_to_msg",
           "odometry_from_msg", "odometry_to_msg", "obstacles_from_msg", "obstacles_to_msg", "point_msg",
           "formation_slots_to_msg", "slot_from_msg"]


class BadMessage(ValueError):
    """A message that must not be used; the text names the field."""


def require_finite(values: Iterable[tuple[str, float]]) -> None:
    for name, value in values:
        if not math.isfinite(value):
            raise BadMessage(f"{name} is {value}")


def yaw_from_quaternion(q: Quaternion) -> float:
    """The rotation about +z of a quaternion (rad, in (-pi, pi])."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def quaternion_from_yaw(yaw: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def twist_from_msg(msg: Twist) -> _core.Twist:
    """(v, w) = (linear.x, angular.z); every component must be finite."""
    require_finite((f"linear.{a}", getattr(msg.linear, a)) for a in "xyz")
    require_finite((f"angular.{a}", getattr(msg.angular, a)) for a in "xyz")
    return _core.Twist(msg.linear.x, msg.angular.z)


def twist_to_msg(twist: _core.Twist) -> Twist:
    msg = Twist()
    msg.linear.x = float(twist.v)
    msg.angular.z = float(twist.w)
    return msg


def odometry_from_msg(msg: Odometry) -> tuple[_core.Pose2, _core.Twist]:
    """The planar pose (m, rad) and the twist (m/s, rad/s, in the child frame)."""
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    require_finite((f"pose.position.{a}", getattr(p, a)) for a in "xyz")
    require_finite((f"pose.orientation.{a}", getattr(q, a)) for a in "xyzw")
    norm = math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w)
    if not 0.5 < norm < 1.5:
        raise BadMessage(f"pose.orientation is not a unit quaternion (norm {norm:.3g})")
    twist = twist_from_msg(msg.twist.twist)
    return _core.Pose2(p.x, p.y, yaw_from_quaternion(q)), twist


def odometry_to_msg(pose: _core.Pose2, twist: _core.Twist, stamp, frame_id: str, child_frame_id: str) -> Odometry:
    msg = Odometry()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.child_frame_id = child_frame_id
    msg.pose.pose.position.x = float(pose.x)
    msg.pose.pose.position.y = float(pose.y)
    msg.pose.pose.orientation = quaternion_from_yaw(pose.theta)
    msg.twist.twist = twist_to_msg(twist)
    return msg


def point_msg(p: Sequence[float]) -> Point:
    return Point(x=float(p[0]), y=float(p[1]), z=0.0)


def obstacles_from_msg(msg: ObstacleArray) -> tuple[list[_core.StaticObstacle], list[HumanView]]:
    """The static obstacles and the humans (moving discs, in the order they were sent)."""
    statics: list[_core.StaticObstacle] = []
    humans: list[HumanView] = []
    for k, o in enumerate(msg.obstacles):
        where = f"obstacles[{k}]"
        require_finite((f"{where}.{f}", getattr(o, f)) for f in ("radius", "length", "width", "yaw"))
        require_finite((f"{where}.position.{a}", getattr(o.position, a)) for a in "xy")
        require_finite((f"{where}.velocity.{a}", getattr(o.velocity, a)) for a in "xy")
        for j, v in enumerate(o.vertices):
            require_finite((f"{where}.vertices[{j}].{a}", getattr(v, a)) for a in "xy")
        centre = (o.position.x, o.position.y)
        if o.category == Obstacle.HUMAN:
            if o.shape != Obstacle.CIRCLE or not o.radius > 0:
                raise BadMessage(f"{where}: a HUMAN must be a CIRCLE with radius > 0")
            humans.append(HumanView(np.array(centre), np.array((o.velocity.x, o.velocity.y)), float(o.radius)))
            continue
        if o.category != Obstacle.STATIC:
            raise BadMessage(f"{where}.category is {o.category}, not STATIC or HUMAN")
        try:
            if o.shape == Obstacle.CIRCLE:
                statics.append(_core.StaticObstacle.circle(centre, o.radius, name=o.name))
            elif o.shape == Obstacle.BOX:
                statics.append(_core.StaticObstacle.box(centre, o.length, o.width, o.yaw, name=o.name))
            elif o.shape == Obstacle.POLYGON:
                statics.append(_core.StaticObstacle.polygon([(v.x, v.y) for v in o.vertices], name=o.name))
            else:
                raise BadMessage(f"{where}.shape is {o.shape}, not CIRCLE, BOX or POLYGON")
            statics[-1].validate(where)
        except _core.ConfigError as error:
            raise BadMessage(str(error)) from None
    return statics, humans


def obstacles_to_msg(statics: Sequence[_core.StaticObstacle], humans: Sequence[_core.Human], stamp,
                     frame_id: str, human_names: Sequence[str] = ()) -> ObstacleArray:
    msg = ObstacleArray()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    for s in statics:
        o = Obstacle(category=Obstacle.STATIC, name=s.name)
        if s.kind == _core.StaticObstacleKind.circle:
            o.shape, o.position, o.radius = Obstacle.CIRCLE, point_msg(s.circle_center), s.circle_radius_m
        elif s.kind == _core.StaticObstacleKind.box:
            o.shape, o.position = Obstacle.BOX, point_msg(s.box_center)
            o.length, o.width, o.yaw = s.box_length_m, s.box_width_m, s.box_yaw_rad
        else:
            o.shape = Obstacle.POLYGON
            vertices = np.asarray(s.vertices)
            o.position = point_msg(vertices.mean(axis=0))
            o.vertices = [point_msg(v) for v in vertices]
        msg.obstacles.append(o)
    names = list(human_names) + [""] * (len(humans) - len(human_names))
    for h, name in zip(humans, names):
        v = h.velocity
        msg.obstacles.append(Obstacle(category=Obstacle.HUMAN, shape=Obstacle.CIRCLE, name=name,
                                      position=point_msg(h.position), radius=h.radius_m,
                                      velocity=Vector3(x=float(v[0]), y=float(v[1]), z=0.0)))
    return msg


def formation_slots_to_msg(shape: int, shape_kind: str, reshaped: bool, corridor_width_m: float,
                           followers: Sequence[str], slots: Sequence[_core.SlotOffset], stamp,
                           frame_id: str) -> FormationSlots:
    msg = FormationSlots(shape=shape, shape_kind=shape_kind, reshaped=reshaped, corridor_width_m=corridor_width_m,
                         followers=list(followers), slots=[point_msg((s.forward_m, s.left_m)) for s in slots])
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    return msg


def slot_from_msg(msg: FormationSlots, follower: str) -> Optional[_core.SlotOffset]:
    """``follower``'s slot in a FormationSlots (None: the message is not for it); BadMessage for
    a non-finite slot or a message whose lists differ in length."""
    if follower not in msg.followers:
        return None
    if len(msg.slots) != len(msg.followers):
        raise BadMessage(f"{len(msg.slots)} slots for {len(msg.followers)} followers")
    p = msg.slots[msg.followers.index(follower)]
    require_finite((("slots.x", p.x), ("slots.y", p.y)))
    return _core.SlotOffset(p.x, p.y)
