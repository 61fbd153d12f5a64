"""Poses, obstacles and goals in any frame, brought into the fleet frame with tf2.

Every controller plans in one frame shared by the fleet (``~fleet_frame``, default ``map``).
A message in another frame (wheel odometry in ``odom``, a goal from RViz, obstacles from a
sensor) is transformed with tf2 (the planar part: a translation and a rotation about +z). A
message whose ``frame_id`` is the fleet frame, or empty, is taken as it is.

The transform is looked up at the message's stamp, or the latest one when tf2 has none that
new yet (amcl's map -> odom comes at a few Hz). When there is none at all, a callback waits
for it at most ``wait_s`` of wall time (at the start, a message may come before its static
transform; with simulated time ROS time may stand still meanwhile), then the message is
dropped with :class:`convert.BadMessage`, which names the frames.
"""

from __future__ import annotations

import copy
import math
import time
from typing import Optional

import rospy
import tf2_ros

from vofleet import _core

from . import convert

__all__ = ["Planar", "FleetFrame"]


class Planar:
    """A planar transform: p' = R(yaw) p + (x, y). The identity (a frame that coincides with the
    fleet's, like the simulated odometry's) gives back exactly what it is given."""

    __slots__ = ("x", "y", "yaw", "c", "s", "identity")

    def __init__(self, x: float = 0.0, y: float = 0.0, yaw: float = 0.0) -> None:
        self.x, self.y, self.yaw = x, y, yaw
        self.c, self.s = math.cos(yaw), math.sin(yaw)
        self.identity = x == 0.0 and y == 0.0 and yaw == 0.0

    def point(self, px: float, py: float) -> tuple[float, float]:
        if self.identity:
            return px, py
        return self.c * px - self.s * py + self.x, self.s * px + self.c * py + self.y

    def vector(self, vx: float, vy: float) -> tuple[float, float]:
        if self.identity:
            return vx, vy
        return self.c * vx - self.s * vy, self.s * vx + self.c * vy

    def pose(self, pose: _core.Pose2) -> _core.Pose2:
        if self.identity:
            return pose
        x, y = self.point(pose.x, pose.y)
        theta = pose.theta + self.yaw  # both in (-pi, pi]: one turn brings it back
        if theta > math.pi:
            theta -= 2.0 * math.pi
        elif theta <= -math.pi:
            theta += 2.0 * math.pi
        return _core.Pose2(x, y, theta)


class FleetFrame:
    """tf2 lookups into the fleet frame (a tf2 buffer and its listener)."""

    def __init__(self, fleet_frame: str, wait_s: float, buffer: Optional[tf2_ros.Buffer] = None) -> None:
        """``buffer``: a tf2 buffer filled elsewhere (None: one of its own, with a listener on /tf)."""
        self.frame = fleet_frame
        self.wait_s = wait_s
        self.buffer = buffer if buffer is not None else tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer) if buffer is None else None

    def _is_fleet(self, frame_id: str) -> bool:
        return frame_id.lstrip("/") in ("", self.frame.lstrip("/"))

    def transform(self, frame_id: str, stamp: rospy.Time) -> Planar:
        """The planar transform from ``frame_id`` into the fleet frame at ``stamp`` (or the latest)."""
        if self._is_fleet(frame_id):
            return Planar()
        source = frame_id.lstrip("/")
        deadline = time.monotonic() + self.wait_s
        while True:
            for when in (stamp, rospy.Time(0)):
                try:
                    t = self.buffer.lookup_transform(self.frame, source, when).transform
                except tf2_ros.TransformException as error:
                    problem = str(error)
                    continue
                q = t.rotation
                return Planar(t.translation.x, t.translation.y, convert.yaw_from_quaternion(q))
            if time.monotonic() >= deadline or rospy.is_shutdown():
                raise convert.BadMessage(f"no transform from {source!r} into the fleet frame {self.frame!r} "
                                         f"({problem.strip()})")
            time.sleep(0.01)

    def odometry(self, msg) -> tuple[_core.Pose2, _core.Twist]:
        """An Odometry's pose in the fleet frame; its twist (in the child frame) as it is."""
        pose, twist = convert.odometry_from_msg(msg)
        return self.transform(msg.header.frame_id, msg.header.stamp).pose(pose), twist

    def obstacles(self, msg):
        """An ObstacleArray's statics and humans in the fleet frame (convert.obstacles_from_msg)."""
        if self._is_fleet(msg.header.frame_id):
            return convert.obstacles_from_msg(msg)
        tf = self.transform(msg.header.frame_id, msg.header.stamp)
        moved = copy.deepcopy(msg)
        for o in moved.obstacles:
            o.position.x, o.position.y = tf.point(o.position.x, o.position.y)
            o.velocity.x, o.velocity.y = tf.vector(o.velocity.x, o.velocity.y)
            o.yaw += tf.yaw
            for v in o.vertices:
                v.x, v.y = tf.point(v.x, v.y)
        return convert.obstacles_from_msg(moved)

    def pose_stamped(self, msg, default_frame: str = "", default_stamp: Optional[rospy.Time] = None
                     ) -> tuple[float, float]:
        """A geometry_msgs/PoseStamped's position in the fleet frame; a pose without a frame or a
        stamp of its own (the poses of a nav_msgs/Path) takes the path's."""
        p = msg.pose.position
        convert.require_finite((f"pose.position.{a}", getattr(p, a)) for a in "xy")
        frame = msg.header.frame_id or default_frame
        stamp = msg.header.stamp if not msg.header.stamp.is_zero() or default_stamp is None else default_stamp
        return self.transform(frame, stamp).point(p.x, p.y)

    def path(self, msg) -> list[tuple[float, float]]:
        """A nav_msgs/Path's waypoints in the fleet frame (empty: no path)."""
        return [self.pose_stamped(pose, msg.header.frame_id, msg.header.stamp) for pose in msg.poses]
