"""Velocity obstacles drawn in the plane: one robot's truncated cones (eq 12) and its command.

A velocity ``u`` is drawn at ``robot + horizon_s * u``, where the robot would be after the VO
horizon; :class:`ConeOverlay` keeps them on an axes, updated to an instant of the run.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Optional

import numpy as np

from .. import _core
from ..figures import line_handle, patch_handle
from .scene import Scene

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["cone_outline", "cone_legs", "ConeOverlay"]


def _wrap(angle: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def cone_outline(cone: Any, origin: np.ndarray, horizon_s: float, far_speed: float,
                  arc_points: int = 48) -> np.ndarray:
    """The outline of a truncated velocity obstacle (a VoCone) as points in the plane.

    A velocity ``u`` is drawn at ``origin + horizon_s * u``: the displacement it gives over the
    horizon. The cone is the region beyond the cap (the disc of the velocities that reach the
    obstacle exactly at the horizon) between the two legs; its legs are cut by an arc at
    `far_speed` (m/s) from the apex, so that every velocity up to that far from the apex that
    is in the cone lies inside the outline.

    Parameters
    ----------
    cone
        A ``_core.VoCone``: ``apex``, ``left``, ``right``, ``cap_center`` (m/s), ``cap_radius``
        (m/s) and ``overlapping``.
    origin
        Where the zero velocity is drawn (m): the robot's position.
    horizon_s
        The scale (s): the VO horizon.
    far_speed
        Distance (m/s) from the apex at which the legs are cut.
    arc_points
        Points on each arc (the cap and the cut).

    Returns
    -------
    numpy.ndarray
        (N, 2) vertices (m) of a closed polygon.
    """
    apex = np.asarray(cone.apex, dtype=float).reshape(2)
    centre = np.asarray(cone.cap_center, dtype=float).reshape(2)
    radius = float(cone.cap_radius)
    origin = np.asarray(origin, dtype=float).reshape(2)
    if cone.overlapping:
        # Already in contact: the legs are meaningless; show the cap disc.
        a = np.linspace(0.0, 2.0 * math.pi, 2 * arc_points, endpoint=False)
        pts = centre + radius * np.column_stack([np.cos(a), np.sin(a)])
        return origin + horizon_s * pts
    left = np.asarray(cone.left, dtype=float).reshape(2)
    right = np.asarray(cone.right, dtype=float).reshape(2)
    axis = centre - apex
    # The legs touch the cap at the foot of the perpendicular from its centre.
    tangent_left = apex + left * max(float(left @ axis), 0.0)
    tangent_right = apex + right * max(float(right @ axis), 0.0)
    far = max(float(far_speed), float(left @ axis) + 2.0 * radius)
    bearing = math.atan2(axis[1], axis[0])
    a_left = bearing + _wrap(math.atan2(left[1], left[0]) - bearing)
    a_right = bearing + _wrap(math.atan2(right[1], right[0]) - bearing)
    a = np.linspace(a_left, a_right, arc_points)
    far_arc = apex + far * np.column_stack([np.cos(a), np.sin(a)])
    # The cap's side that faces the apex, from the right tangent point back to the left one.
    towards_apex = math.atan2(-axis[1], -axis[0])
    b_left = towards_apex + _wrap(math.atan2(*(tangent_left - centre)[::-1]) - towards_apex)
    b_right = towards_apex + _wrap(math.atan2(*(tangent_right - centre)[::-1]) - towards_apex)
    b = np.linspace(b_right, b_left, arc_points)
    near_arc = centre + radius * np.column_stack([np.cos(b), np.sin(b)])
    pts = np.vstack([tangent_left, far_arc, tangent_right, near_arc])
    return origin + horizon_s * pts


def cone_legs(cone: Any, origin: np.ndarray, horizon_s: float) -> Optional[np.ndarray]:
    """The legs of a VoCone from the apex to where they touch the cap, drawn as in
    `cone_outline`: (3, 2) points (left tangent point, apex, right tangent point), or None when
    the discs overlap."""
    if cone.overlapping:
        return None
    apex = np.asarray(cone.apex, dtype=float).reshape(2)
    axis = np.asarray(cone.cap_center, dtype=float).reshape(2) - apex
    left = np.asarray(cone.left, dtype=float).reshape(2)
    right = np.asarray(cone.right, dtype=float).reshape(2)
    pts = np.vstack([apex + left * max(float(left @ axis), 0.0), apex, apex + right * max(float(right @ axis), 0.0)])
    return np.asarray(origin, dtype=float).reshape(2) + horizon_s * pts


def _truncated_cone(rel_position: np.ndarray, obstacle_velocity: np.ndarray, radius_m: float,
                    horizon_s: float) -> Any:
    cone = getattr(_core, "truncated_cone", None)
    if cone is None:
        raise RuntimeError("this build of vofleet._core has no truncated_cone: rebuild the module "
                           "to draw VO cones")
    return cone(rel_position, obstacle_velocity, radius_m, horizon_s)


class ConeOverlay:
    """One robot's velocity obstacles of the moving discs round it, and its command."""

    def __init__(self, ax: "Axes", scene: Scene, robot_index: int) -> None:
        from matplotlib.colors import to_rgba
        from matplotlib.patches import FancyArrowPatch, Polygon

        self.scene = scene
        self.index = robot_index
        self.robot = scene.robots[robot_index]
        vo = self.robot.config.vo
        drive = self.robot.config.drive
        self.horizon_s = float(vo.horizon_s)
        self.margin_m = float(vo.safety_margin_m)
        self.range_m = float(vo.neighbour_range_m)
        self.reach_mps = max(abs(float(drive.v_max_mps)), abs(float(drive.v_min_mps)))
        # One patch per possible neighbour: the other robots, then the humans.
        self.others: list[tuple[str, int, str, float]] = []  # kind, index, colour, radius
        for j, other in enumerate(scene.robots):
            if j != robot_index:
                self.others.append(("robot", j, other.colour, other.radius_m))
        for h, human in enumerate(scene.humans):
            self.others.append(("human", h, human.colour, human.radius_m))
        self.patches = []
        self.legs = []
        for _, _, colour, _ in self.others:
            patch = Polygon(np.zeros((3, 2)), closed=True, facecolor=to_rgba(colour, 0.14),
                            edgecolor=to_rgba(colour, 0.75), linewidth=1.0, zorder=3, visible=False)
            ax.add_patch(patch)
            self.patches.append(patch)
            # The legs up to the cap, thin: the velocities short of the cap are admissible.
            (legs,) = ax.plot([], [], color=to_rgba(colour, 0.6), linewidth=0.8, linestyle=(0, (2, 2)),
                              marker="o", markevery=[1], markersize=3, zorder=3, visible=False)
            self.legs.append(legs)
        self.arrow = FancyArrowPatch((0.0, 0.0), (0.0, 0.0), arrowstyle="-|>", mutation_scale=12,
                                     color="black", linewidth=1.6, zorder=6)
        ax.add_patch(self.arrow)

    def _state(self, kind: str, index: int, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Position (m) and velocity (m/s) of a neighbour at instant k, as the planner saw it."""
        if kind == "robot":
            r = self.scene.robots[index]
            # The command it was executing (cpp/sim/src/perceiver.cpp, Perceiver::gather).
            return (np.array([r.x[k], r.y[k]]),
                    r.v[k] * np.array([math.cos(r.theta[k]), math.sin(r.theta[k])]))
        h = self.scene.humans[index]
        n = h.x.size
        if n < 2:
            return np.array([h.x[k], h.y[k]]), np.zeros(2)
        # The velocity it walks at from instant k on (backward at the last instant).
        a, b = (k, k + 1) if k + 1 < n else (k - 1, k)
        velocity = np.array([h.x[b] - h.x[a], h.y[b] - h.y[a]]) / self.scene.dt_s
        return np.array([h.x[k], h.y[k]]), velocity

    def update(self, k: int) -> None:
        robot = self.robot
        p = np.array([robot.x[k], robot.y[k]])
        near: list[tuple[float, int, np.ndarray, np.ndarray, float]] = []
        for slot, (kind, index, _, radius) in enumerate(self.others):
            position, velocity = self._state(kind, index, k)
            gap = float(np.linalg.norm(position - p)) - radius
            if np.all(np.isfinite(position)) and gap <= self.range_m:
                near.append((gap, slot, position, velocity, radius))
        near.sort(key=lambda item: item[0])
        shown = set()
        for _, slot, position, velocity, radius in near[:self.scene.max_neighbours]:
            combined = robot.radius_m + radius + self.margin_m
            cone = _truncated_cone(position - p, velocity, combined, self.horizon_s)
            far = float(np.linalg.norm(velocity)) + self.reach_mps
            self.patches[slot].set_xy(cone_outline(cone, p, self.horizon_s, far))
            self.patches[slot].set_visible(True)
            legs = cone_legs(cone, p, self.horizon_s)
            if legs is not None:
                self.legs[slot].set_data(legs[:, 0], legs[:, 1])
            self.legs[slot].set_visible(legs is not None)
            shown.add(slot)
        for slot, (patch, legs) in enumerate(zip(self.patches, self.legs)):
            if slot not in shown:
                patch.set_visible(False)
                legs.set_visible(False)
        # The command chosen from this state is the one executed over the next step.
        j = k + 1 if k + 1 < robot.v.size else k
        heading = np.array([math.cos(robot.theta[k]), math.sin(robot.theta[k])])
        self.arrow.set_positions(tuple(p), tuple(p + self.horizon_s * robot.v[j] * heading))

    def legend_rows(self) -> list[list[tuple[Any, str]]]:
        name = self.robot.name
        return [[(patch_handle(facecolor=(0.5, 0.5, 0.5, 0.2), edgecolor=(0.3, 0.3, 0.3, 0.75)),
                  f"VO cones of {name} (velocities × horizon, {self.horizon_s:g} s)"),
                 (line_handle(color="0.4", linewidth=0.8, linestyle=(0, (2, 2)), marker="o", markevery=[1],
                               markersize=3), "cone apex and legs up to the cap"),
                 (line_handle(color="black", linewidth=1.6, marker=">", markersize=6),
                  f"command of {name} (velocity × horizon)")]]
