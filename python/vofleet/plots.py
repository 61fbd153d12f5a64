"""Figures of a run: the paper's snapshots, formation error and velocities (Fig. 8-16), and an
animation that can show one robot's velocity obstacles.

Every figure is a :class:`matplotlib.figure.Figure` drawn on its own Agg canvas: nothing here
touches :mod:`matplotlib.pyplot`, so the plots neither change the backend of an interactive
session nor register figures with it (a figure is freed with its last reference, so long sweeps
do not accumulate open figures). matplotlib (>= 3.7) is imported only when a plot is made.

Every file is written whole or not at all: PNGs are rendered to memory and written with
:func:`vofleet.files.write_atomic`; an animation is written to a temporary file beside its
destination and renamed over it.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Optional, Sequence

import numpy as np

from . import _core
from .figures import DPI, PathLike, figure_legend, legend_lines, line_handle, new_figure, patch_handle, save_png
from .files import new_file_mode

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from .results import RunResult

__all__ = ["plot_snapshots", "plot_formation_error", "plot_formation_error_comparison", "plot_velocities", "animate",
           "write_figures", "DPI", "ANIMATION_DPI"]

#: Resolution of animation frames (dots per inch); lower than DPI to keep GIFs small.
ANIMATION_DPI = 100

_ROBOT_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:olive",
                  "tab:cyan", "navy", "darkgoldenrod", "teal")
_HUMAN_COLOURS = ("tab:red", "tab:pink", "crimson", "magenta", "salmon", "darkred")
_STATIC_FACE = "0.62"
_STATIC_EDGE = "0.3"
_PAD_M = 0.6  # margin round the scene in the world views (m)

# --------------------------------------------------------------------------------------------
# The run as plain numpy arrays (the binding copies a series on every attribute access)


@dataclass
class _RobotTrack:
    name: str
    role: str  # leader, follower, independent
    colour: str
    radius_m: float
    config: Any  # _core.RobotConfig
    leader_index: int  # -1 for robots without a leader
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    v: np.ndarray
    w: np.ndarray
    v_preferred: np.ndarray
    w_preferred: np.ndarray
    formation_error: np.ndarray
    status: np.ndarray
    # Followers: the slot (eq 5, 6) the controller tracked at every instant, as recorded (the
    # recording's target; NaN at t = 0, before the first step). None for the other robots.
    slot_x: Optional[np.ndarray] = None
    slot_y: Optional[np.ndarray] = None

    @property
    def label(self) -> str:
        return f"{self.name} ({self.role})"

    @property
    def is_follower(self) -> bool:
        return self.leader_index >= 0


@dataclass
class _HumanTrack:
    name: str
    colour: str
    radius_m: float
    x: np.ndarray
    y: np.ndarray
    note: str = ""  # how it walks, for the legend: empty for the paper's kinematic walkers


def _human_note(config: _core.HumanConfig) -> str:
    """The legend's word on a social-force human: whether it gives way to robots."""
    if config.model != _core.HumanModel.social_force:
        return ""
    return " (social force, sees robots)" if config.notices_robots else " (social force, blind to robots)"


class _Scene:
    """Everything a figure needs from a RunResult, read once."""

    def __init__(self, result: "RunResult") -> None:
        scenario = result.scenario
        world = scenario.world
        recording = result.recording
        self.name: str = str(scenario.name)
        self.t = np.asarray(recording.t, dtype=float)
        if self.t.size == 0:
            raise ValueError(f"{self.name}: the run has no recording (it was run with record=False)")
        self.dt_s = float(world.dt_s)
        self.max_neighbours = int(world.max_neighbours)
        self.statics = list(world.statics)
        configs = list(world.robots)
        series = list(recording.robots)
        roles = {m.name: str(m.role.name) for m in result.metrics.robots}
        index = {c.name: i for i, c in enumerate(configs)}
        self.robots: list[_RobotTrack] = []
        for i, (config, s) in enumerate(zip(configs, series)):
            leader_index = index.get(config.leader, -1) if config.leader else -1
            self.robots.append(_RobotTrack(
                name=config.name,
                role=roles.get(config.name, "follower" if leader_index >= 0 else "leader"),
                colour=_ROBOT_COLOURS[i % len(_ROBOT_COLOURS)],
                radius_m=float(config.radius_m),
                config=config,
                leader_index=leader_index,
                x=np.asarray(s.x, dtype=float), y=np.asarray(s.y, dtype=float),
                theta=np.asarray(s.theta, dtype=float),
                v=np.asarray(s.v, dtype=float), w=np.asarray(s.w, dtype=float),
                v_preferred=np.asarray(s.v_preferred, dtype=float),
                w_preferred=np.asarray(s.w_preferred, dtype=float),
                formation_error=np.asarray(s.formation_error, dtype=float),
                status=np.asarray(s.status, dtype=int),
            ))
        # A follower's recorded target is the slot its controller tracked (controller.cpp: the
        # detour point is steer_target, which is not recorded), in the formation's shape of the
        # moment: not the configured slot, which a reshaping formation replaces.
        for robot, s in zip(self.robots, series):
            if robot.is_follower:
                robot.slot_x = np.asarray(s.target_x, dtype=float)
                robot.slot_y = np.asarray(s.target_y, dtype=float)
        self.humans: list[_HumanTrack] = []
        for h, (config, s) in enumerate(zip(list(world.humans), list(recording.humans))):
            self.humans.append(_HumanTrack(
                name=config.name or f"human {h + 1}",
                colour=_HUMAN_COLOURS[h % len(_HUMAN_COLOURS)],
                radius_m=float(config.radius_m),
                x=np.asarray(s.x, dtype=float), y=np.asarray(s.y, dtype=float),
                note=_human_note(config),
            ))
        self._limits: Optional[tuple[float, float, float, float]] = None
        self.fe_means: dict[str, float] = {}
        for m in result.metrics.robots:
            if m.formation_error is not None:
                self.fe_means[m.name] = float(m.formation_error.mean)

    @property
    def instants(self) -> int:
        return int(self.t.size)

    def index_at(self, time_s: Optional[float]) -> int:
        """The recorded instant nearest `time_s` (None: the last), clamped to the run."""
        if time_s is None:
            return self.instants - 1
        if not math.isfinite(float(time_s)):
            raise ValueError(f"snapshot time must be finite or None, got {time_s!r}")
        return int(np.argmin(np.abs(self.t - float(time_s))))

    def robot_index(self, name: str) -> int:
        for i, robot in enumerate(self.robots):
            if robot.name == name:
                return i
        names = ", ".join(r.name for r in self.robots)
        raise ValueError(f"{self.name}: no robot called {name!r} to draw the VO cones of (robots: {names})")

    def paths(self) -> list[tuple[_RobotTrack, np.ndarray]]:
        """The waypoints of every path follower, from its start."""
        out = []
        for robot in self.robots:
            waypoints = np.asarray(robot.config.path, dtype=float).reshape(-1, 2)
            if waypoints.size:
                start = robot.config.start
                pts = np.vstack([[start.x, start.y], waypoints])
                out.append((robot, pts))
        return out

    def limits(self) -> tuple[float, float, float, float]:
        """x0, x1, y0, y1 (m) of the views: the same for every instant of the run.

        They hold the robots over the whole run, the static obstacles and the paths, and the
        humans while they are near that (within a few metres): a human who walks on for long
        after the robots have passed would otherwise shrink the robots to dots.
        """
        if self._limits is None:
            self._limits = self._compute_limits()
        return self._limits

    def _compute_limits(self) -> tuple[float, float, float, float]:
        xs: list[np.ndarray] = []
        ys: list[np.ndarray] = []

        def add(x: np.ndarray, y: np.ndarray, radius: float = 0.0) -> None:
            keep = np.isfinite(x) & np.isfinite(y)
            if np.any(keep):
                xs.extend([x[keep] - radius, x[keep] + radius])
                ys.extend([y[keep] - radius, y[keep] + radius])

        for r in self.robots:
            add(r.x, r.y, r.radius_m)
        for o in self.statics:
            if o.kind == _core.StaticObstacleKind.circle:
                c = np.asarray(o.circle_center, dtype=float).reshape(2)
                add(c[:1], c[1:], float(o.circle_radius_m))
            else:
                v = np.asarray(o.vertices, dtype=float).reshape(-1, 2)
                add(v[:, 0], v[:, 1])
        for _, pts in self.paths():
            add(pts[:, 0], pts[:, 1])
        if xs:
            x0, x1 = float(min(a.min() for a in xs)), float(max(a.max() for a in xs))
            y0, y1 = float(min(a.min() for a in ys)), float(max(a.max() for a in ys))
            near = max(3.0, 0.25 * max(x1 - x0, y1 - y0))
            for h in self.humans:
                inside = (h.x >= x0 - near) & (h.x <= x1 + near) & (h.y >= y0 - near) & (h.y <= y1 + near)
                add(h.x[inside], h.y[inside], h.radius_m)
        else:
            for h in self.humans:
                add(h.x, h.y, h.radius_m)
        if not xs:
            return -1.0, 1.0, -1.0, 1.0
        x0, x1 = float(min(a.min() for a in xs)) - _PAD_M, float(max(a.max() for a in xs)) + _PAD_M
        y0, y1 = float(min(a.min() for a in ys)) - _PAD_M, float(max(a.max() for a in ys)) + _PAD_M
        # A scene that is almost a line (a lone robot on a straight path) still gets some height.
        if y1 - y0 < 2.0:
            mid = 0.5 * (y0 + y1)
            y0, y1 = mid - 1.0, mid + 1.0
        if x1 - x0 < 2.0:
            mid = 0.5 * (x0 + x1)
            x0, x1 = mid - 1.0, mid + 1.0
        return x0, x1, y0, y1


def _format_time(t: float) -> str:
    return f"{round(t):d} s" if abs(t - round(t)) < 1e-6 else f"{t:.1f} s"


# --------------------------------------------------------------------------------------------
# The world view: the same artists serve the snapshots (drawn once) and the animation (updated)


class _WorldView:
    """Robots, humans, static obstacles and paths on one axes, updated to an instant."""

    def __init__(self, ax: "Axes", scene: _Scene) -> None:
        from matplotlib.patches import Circle, Polygon

        self.scene = scene
        self.ax = ax
        x0, x1, y0, y1 = scene.limits()
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(True, color="0.9", linewidth=0.6)
        ax.set_axisbelow(True)
        for o in scene.statics:
            if o.kind == _core.StaticObstacleKind.circle:
                patch = Circle(tuple(np.asarray(o.circle_center, dtype=float)), float(o.circle_radius_m))
            else:
                patch = Polygon(np.asarray(o.vertices, dtype=float).reshape(-1, 2), closed=True)
            patch.set_facecolor(_STATIC_FACE)
            patch.set_edgecolor(_STATIC_EDGE)
            patch.set_linewidth(0.8)
            patch.set_zorder(1)
            ax.add_patch(patch)
        for robot, pts in scene.paths():
            ax.plot(pts[:, 0], pts[:, 1], linestyle=":", linewidth=1.0, color=robot.colour,
                    marker="+", markersize=6, zorder=1.5)
        self.trails = []
        self.bodies = []
        self.headings = []
        self.slots: list[Any] = []
        for robot in scene.robots:
            (trail,) = ax.plot([], [], color=robot.colour, linewidth=1.3, zorder=2)
            body = Circle((0.0, 0.0), robot.radius_m, facecolor=robot.colour, alpha=0.45,
                          edgecolor=robot.colour, linewidth=1.2, zorder=4)
            ax.add_patch(body)
            (heading,) = ax.plot([], [], color="black", linewidth=1.4, solid_capstyle="round", zorder=5)
            slot = None
            if robot.is_follower:
                (slot,) = ax.plot([], [], linestyle="none", marker="x", markersize=6,
                                  markeredgewidth=1.5, color=robot.colour, zorder=5)
            self.trails.append(trail)
            self.bodies.append(body)
            self.headings.append(heading)
            self.slots.append(slot)
        self.human_paths = []
        self.human_bodies = []
        for human in scene.humans:
            (path,) = ax.plot([], [], color=human.colour, linestyle="--", linewidth=1.1, zorder=2)
            body = Circle((0.0, 0.0), human.radius_m, facecolor=human.colour, alpha=0.55,
                          edgecolor=human.colour, linewidth=1.2, zorder=4)
            ax.add_patch(body)
            self.human_paths.append(path)
            self.human_bodies.append(body)

    def update(self, k: int) -> None:
        for robot, trail, body, heading, slot in zip(self.scene.robots, self.trails, self.bodies,
                                                     self.headings, self.slots):
            trail.set_data(robot.x[:k + 1], robot.y[:k + 1])
            x, y, th = robot.x[k], robot.y[k], robot.theta[k]
            body.set_center((x, y))
            # The heading tick reaches a little beyond the footprint, so it reads on small discs.
            reach = 1.4 * robot.radius_m
            heading.set_data([x, x + reach * math.cos(th)], [y, y + reach * math.sin(th)])
            if slot is not None and robot.slot_x is not None:
                slot.set_data([robot.slot_x[k]], [robot.slot_y[k]])
        for human, path, body in zip(self.scene.humans, self.human_paths, self.human_bodies):
            path.set_data(human.x[:k + 1], human.y[:k + 1])
            body.set_center((human.x[k], human.y[k]))

    @staticmethod
    def legend_shape(scene: _Scene) -> list[int]:
        """Lengths of the rows of `legend_rows` (to size a figure before drawing)."""
        rest = 1 + any(r.is_follower for r in scene.robots) + len(scene.paths()) + bool(scene.statics)
        return [len(scene.robots), len(scene.humans), rest]

    def legend_rows(self) -> list[list[tuple[Any, str]]]:
        """Legend entries in rows: robots, humans, the rest."""
        from matplotlib.colors import to_rgba

        scene = self.scene
        robots = [(line_handle(color=r.colour, linewidth=1.3, marker="o", markersize=9,
                                markerfacecolor=to_rgba(r.colour, 0.45), markeredgecolor=r.colour),
                   f"{r.label} and trail") for r in scene.robots]
        humans = [(line_handle(color=h.colour, linestyle="--", linewidth=1.1, marker="o", markersize=9,
                                markerfacecolor=to_rgba(h.colour, 0.55), markeredgecolor=h.colour),
                   f"{h.name}{h.note} and path walked") for h in scene.humans]
        rest: list[tuple[Any, str]] = [(line_handle(color="black", linewidth=1.4), "heading")]
        if any(r.is_follower for r in scene.robots):
            rest.append((line_handle(color="0.2", linestyle="none", marker="x", markersize=6,
                                      markeredgewidth=1.5), "follower's tracked slot (eq 5, 6)"))
        for robot, _ in scene.paths():
            rest.append((line_handle(color=robot.colour, linestyle=":", linewidth=1.0, marker="+",
                                      markersize=6), f"path of {robot.name} (waypoints)"))
        if scene.statics:
            rest.append((patch_handle(facecolor=_STATIC_FACE, edgecolor=_STATIC_EDGE), "static obstacle"))
        return [row for row in (robots, humans, rest) if row]


# --------------------------------------------------------------------------------------------
# Velocity obstacles, drawn in the plane


def _wrap(angle: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _cone_outline(cone: Any, origin: np.ndarray, horizon_s: float, far_speed: float,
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


def _cone_legs(cone: Any, origin: np.ndarray, horizon_s: float) -> Optional[np.ndarray]:
    """The legs of a VoCone from the apex to where they touch the cap, drawn as in
    `_cone_outline`: (3, 2) points (left tangent point, apex, right tangent point), or None when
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


class _ConeOverlay:
    """One robot's velocity obstacles of the moving discs round it, and its command."""

    def __init__(self, ax: "Axes", scene: _Scene, robot_index: int) -> None:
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
            # The command it was executing (simulation.cpp, gather_neighbours).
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
            self.patches[slot].set_xy(_cone_outline(cone, p, self.horizon_s, far))
            self.patches[slot].set_visible(True)
            legs = _cone_legs(cone, p, self.horizon_s)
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


# --------------------------------------------------------------------------------------------
# Snapshots (Fig. 8, 11, 14)


def _panel_layout(n: int, width_m: float, height_m: float) -> tuple[int, int, float]:
    """Rows, columns and scale (inches per metre) that make the panels largest on a page."""
    max_width_in, max_height_in = 12.0, 10.0
    best = (1, n, 0.0)
    best_score = 0.0
    for rows in range(1, n + 1):
        cols = math.ceil(n / rows)
        if (rows - 1) * cols >= n:
            continue
        # Room for titles, tick labels and the legend.
        scale = min((max_width_in - 0.9) / (cols * width_m),
                    (max_height_in - 1.8 - 0.55 * rows) / (rows * height_m))
        # An empty panel wastes a corner of the page: take such a grid only when much larger.
        score = scale * (1.0 if rows * cols == n else 0.8)
        if score > best_score:
            best, best_score = (rows, cols, scale), score
    return best


def plot_snapshots(result: "RunResult", path: PathLike,
                   times: Sequence[Optional[float]] = (10.0, 20.0, None)) -> Path:
    """Writes the robots, humans and obstacles at a few instants, one panel each (PNG).

    Each panel shows the robots as their footprints with a heading tick and their trails so
    far, the slots (eq 5, 6) the followers' controllers tracked as crosses, the humans as discs
    with their paths so far (dashed), the static obstacles in grey and each path follower's
    waypoints (dotted). The panels share their limits (the whole run) and an equal aspect, like
    Fig. 8, 11 and 14.

    A follower's cross is the recording's target at that instant (``target_x``, ``target_y``):
    the slot its controller tracked in the step that ended then, from the leader's pose at the
    start of that step and in the formation's shape of that step (a reshaping formation's
    column in a doorway, not the configured slot). At t = 0, before the first step, there is
    none.

    Parameters
    ----------
    result
        A recorded run.
    path
        The PNG to write.
    times
        The instants (s) to show, one panel each; None is the end of the run. Each is taken
        at the nearest recorded instant (so one past the end shows the end).

    Returns
    -------
    pathlib.Path
        `path`.

    Raises
    ------
    ValueError
        The run was not recorded, `times` is empty or a time is not finite.
    """
    scene = _Scene(result)
    times = list(times)
    if not times:
        raise ValueError("plot_snapshots: give at least one time")
    indices = [scene.index_at(t) for t in times]
    x0, x1, y0, y1 = scene.limits()
    rows, cols, scale = _panel_layout(len(indices), x1 - x0, y1 - y0)
    width_in = cols * (x1 - x0) * scale + 0.9
    legend_in = 0.22 * legend_lines(_WorldView.legend_shape(scene), 4 if width_in >= 10.0 else 3) + 0.2
    fig = new_figure((width_in, rows * ((y1 - y0) * scale + 0.55) + 0.6 + legend_in))
    axes = fig.subplots(rows, cols, sharex=True, sharey=True, squeeze=False).ravel()
    view = None
    for ax, k in zip(axes, indices):
        view = _WorldView(ax, scene)
        view.update(k)
        end = " (end)" if k == scene.instants - 1 else ""
        ax.set_title(f"t = {_format_time(float(scene.t[k]))}{end}")
    for ax in axes[len(indices):]:
        ax.set_visible(False)
    for i, ax in enumerate(axes[:len(indices)]):
        row, col = divmod(i, cols)
        if row == rows - 1 or i + cols >= len(indices):
            ax.set_xlabel("x (m)")
        if col == 0:
            ax.set_ylabel("y (m)")
    assert view is not None
    figure_legend(fig, view.legend_rows())
    fig.suptitle(f"{scene.name}: robots, humans and obstacles")
    return save_png(fig, path)


# --------------------------------------------------------------------------------------------
# Formation error (Fig. 9, 12, 15)


def plot_formation_error(result: "RunResult", path: PathLike) -> Path:
    """Writes each follower's formation error over time, with its mean as a line (PNG).

    The formation error is the distance (m) between a follower and its slot (eq 5, 6); the
    mean is the run's ``formation_error.mean`` metric, the value set against the paper.

    Parameters
    ----------
    result
        A recorded run.
    path
        The PNG to write.

    Returns
    -------
    pathlib.Path
        `path`.
    """
    scene = _Scene(result)
    fig = new_figure((7.5, 4.2))
    ax = fig.subplots()
    followers = [r for r in scene.robots if r.is_follower]
    for robot in followers:
        ax.plot(scene.t, robot.formation_error, color=robot.colour, linewidth=1.5, label=robot.name)
        mean = scene.fe_means.get(robot.name)
        if mean is None:
            finite = robot.formation_error[np.isfinite(robot.formation_error)]
            mean = float(finite.mean()) if finite.size else float("nan")
        if math.isfinite(mean):
            ax.axhline(mean, color=robot.colour, linestyle="--", linewidth=1.0,
                       label=f"{robot.name} mean: {mean:.3f} m")
    if not followers:
        ax.text(0.5, 0.5, "no followers in this scenario", transform=ax.transAxes, ha="center",
                va="center", color="0.4")
    ax.set_xlim(float(scene.t[0]), float(scene.t[-1]))
    ax.set_ylim(bottom=0.0)
    # Shape changes of reshaping formations: a new shape moves the slots, the error jumps.
    formations = result.scenario.world.formations
    for event in result.reshapes:
        shape = formations[event.formation].shapes[event.to_shape].kind.name
        ax.axvline(event.time_s, color="0.35", linestyle=":", linewidth=1.0)
        ax.annotate(f"to {shape}", (event.time_s, 1.0), xycoords=("data", "axes fraction"), xytext=(3, -3),
                    textcoords="offset points", ha="left", va="top", fontsize="small", color="0.25")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("formation error (m)")
    ax.set_title(f"{scene.name}: formation error of the followers")
    ax.grid(True, color="0.9", linewidth=0.6)
    if followers:
        ax.legend(loc="best", fontsize="small")
    return save_png(fig, path)


def plot_formation_error_comparison(baseline: "RunResult", variant: "RunResult", path: PathLike,
                                    labels: tuple[str, str] = ("paper", "formation-aware")) -> Path:
    """Writes the followers' formation error of two runs of the same scene over each other (PNG).

    For formation-aware avoidance (README): `baseline` is the paper scenario, `variant` the same
    scene with the slot term and the leader slowdown. Each follower keeps its colour; the baseline
    is drawn solid, the variant dashed, and the legend gives each run's mean error.

    Parameters
    ----------
    baseline, variant
        Recorded runs whose followers have the same names.
    path
        The PNG to write.
    labels
        What to call the two runs in the legend.

    Returns
    -------
    pathlib.Path
        `path`.
    """
    scenes = (_Scene(baseline), _Scene(variant))
    fig = new_figure((7.5, 4.2))
    ax = fig.subplots()
    end = 0.0
    for scene, label, style in zip(scenes, labels, ("-", "--")):
        end = max(end, float(scene.t[-1]))
        for robot in (r for r in scene.robots if r.is_follower):
            mean = scene.fe_means.get(robot.name, float("nan"))
            ax.plot(scene.t, robot.formation_error, color=robot.colour, linestyle=style, linewidth=1.4,
                    label=f"{robot.name}, {label}: mean {mean:.3f} m")
    ax.set_xlim(0.0, end)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("formation error (m)")
    ax.set_title(f"{scenes[0].name}: formation error, {labels[0]} (solid) and {labels[1]} (dashed)")
    ax.grid(True, color="0.9", linewidth=0.6)
    ax.legend(loc="best", fontsize="small")
    return save_png(fig, path)


# --------------------------------------------------------------------------------------------
# Velocities (Fig. 10, 13, 16)


def _intervals(t: np.ndarray, mask: np.ndarray) -> list[tuple[float, float]]:
    """Time intervals (s) of the steps flagged by `mask`: entry k covers (t[k-1], t[k]]."""
    out: list[tuple[float, float]] = []
    start = None
    for k in range(1, t.size):
        if mask[k] and start is None:
            start = t[k - 1]
        elif not mask[k] and start is not None:
            out.append((float(start), float(t[k - 1])))
            start = None
    if start is not None:
        out.append((float(start), float(t[-1])))
    return out


def plot_velocities(result: "RunResult", path: PathLike) -> Path:
    """Writes each robot's linear and angular velocity over time, on stacked axes (PNG).

    The executed command is solid, the preferred command (Pure Pursuit or slot tracker) dashed
    and faint. A strip below them shows, one row per robot, the steps in which its VO planner
    did not pass the preferred command on: light for ``avoiding`` (the best admissible sample),
    dark for ``no_admissible``, ``braking`` or ``invalid_input``. (Shading the velocity axes themselves
    mixes the robots' colours where their intervals overlap.)

    Parameters
    ----------
    result
        A recorded run.
    path
        The PNG to write.

    Returns
    -------
    pathlib.Path
        `path`.
    """
    scene = _Scene(result)
    n = len(scene.robots)
    fig = new_figure((8.5, 6.2 + 0.18 * n))
    ax_v, ax_w, ax_s = fig.subplots(3, 1, sharex=True,
                                    gridspec_kw={"height_ratios": [1.0, 1.0, 0.12 + 0.09 * n]})
    # The leader last, so that its line is on top.
    for robot in reversed(scene.robots):
        for ax, executed, preferred in ((ax_v, robot.v, robot.v_preferred), (ax_w, robot.w, robot.w_preferred)):
            # Entry k is the command of the step that ended at t[k].
            ax.plot(scene.t, preferred, color=robot.colour, linestyle="--", linewidth=1.0, alpha=0.55,
                    drawstyle="steps-pre")
            ax.plot(scene.t, executed, color=robot.colour, linewidth=1.4, drawstyle="steps-pre")
    for row, robot in enumerate(scene.robots):
        y = n - 1 - row
        for statuses, alpha in (((1,), 0.45), ((2, 3, 4), 1.0)):
            spans = _intervals(scene.t, np.isin(robot.status, statuses))
            if spans:
                ax_s.broken_barh([(a, b - a) for a, b in spans], (y - 0.35, 0.7), facecolors=robot.colour,
                                 alpha=alpha, linewidth=0)
    ax_s.set_ylim(-0.6, n - 0.4)
    ax_s.set_yticks(range(n), [r.name for r in reversed(scene.robots)], fontsize="small")
    ax_s.tick_params(axis="y", length=0)
    never = not any(np.any(r.status != 0) for r in scene.robots)
    ax_s.set_title("VO planner changed the preferred command" + (": never" if never else ""),
                   fontsize="small", loc="left", pad=3)
    ax_v.set_ylabel("linear velocity v (m/s)")
    ax_w.set_ylabel("angular velocity ω (rad/s)")
    ax_s.set_xlabel("time (s)")
    ax_s.set_xlim(float(scene.t[0]), float(scene.t[-1]))
    for ax in (ax_v, ax_w):
        ax.grid(True, color="0.9", linewidth=0.6)
        ax.axhline(0.0, color="0.5", linewidth=0.6)
    ax_s.grid(True, axis="x", color="0.9", linewidth=0.6)
    robots = [(line_handle(color=r.colour, linewidth=1.4), r.label) for r in scene.robots]
    styles = [(line_handle(color="0.2", linewidth=1.4), "executed command"),
              (line_handle(color="0.2", linestyle="--", alpha=0.55), "preferred command"),
              (patch_handle(facecolor="0.2", alpha=0.45), "avoiding"),
              (patch_handle(facecolor="0.2"), "no admissible sample / braking / invalid input")]
    figure_legend(fig, [robots, styles])
    fig.suptitle(f"{scene.name}: velocities of the robots")
    return save_png(fig, path)


# --------------------------------------------------------------------------------------------
# Animation


def _frame_indices(instants: int, max_frames: int, stride: Optional[int] = None) -> list[int]:
    """Recorded instants to draw: every `stride`-th (made coarser to stay within `max_frames`),
    always the first and the last."""
    if max_frames < 1:
        raise ValueError(f"max_frames must be >= 1, got {max_frames}")
    if stride is not None and stride < 1:
        raise ValueError(f"stride must be >= 1, got {stride}")
    if instants <= 0:
        return []
    step = max(stride or 1, math.ceil(instants / max_frames))
    frames = list(range(0, instants, step))
    if frames[-1] != instants - 1:
        if len(frames) < max_frames:
            frames.append(instants - 1)
        else:
            frames[-1] = instants - 1
    return frames


def _animation_writer(path: Path, fps: int) -> Any:
    from matplotlib.animation import FFMpegWriter, PillowWriter

    suffix = path.suffix.lower()
    if suffix == ".gif":
        return PillowWriter(fps=fps)
    if suffix == ".mp4":
        if shutil.which("ffmpeg") is None:
            raise RuntimeError(f"{path}: writing MP4 needs ffmpeg on the PATH; write a .gif instead")
        return FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    raise ValueError(f"{path}: an animation is written as .gif or .mp4, not {path.suffix or 'no extension'!r}")


def animate(result: "RunResult", path: PathLike, cones: Optional[str] = None, fps: int = 10,
            stride: Optional[int] = None, max_frames: int = 300,
            progress: Optional[Callable[[int, int], None]] = None) -> Path:
    """Writes the run as an animation: a GIF, or an MP4 when `path` ends in .mp4 (needs ffmpeg).

    Each frame shows the scene as in :func:`plot_snapshots`. With `cones`, it also shows that
    robot's truncated velocity obstacles (eq 12) of the other robots and humans its planner
    considers (within ``vo.neighbour_range_m``, at most ``max_neighbours``, nearest first;
    static obstacles are not drawn) and its command as an arrow, both in the plane: a velocity
    ``u`` is drawn at ``robot + vo.horizon_s * u``, where the robot would be after the horizon.
    Each cone is built with radius ``robot.radius_m + obstacle radius + vo.safety_margin_m``
    from the recorded state (a robot's velocity is its executed command along its heading, a
    human's its recorded displacement over the next step / dt); the arrow is the command chosen
    from that state. The planner tests arcs piece by piece, so a command may be admissible
    although its straight-line arrow touches a cone. A neighbour that already overlaps the
    robot (its cone is then every closing velocity) is drawn as its cap disc only.

    Parameters
    ----------
    result
        A recorded run.
    path
        The .gif or .mp4 to write.
    cones
        Name of the robot whose VO cones to draw; None draws none.
    fps
        Frames per second of the animation.
    stride
        Draw every stride-th recorded instant; None (or one too fine for `max_frames`) picks
        the finest stride that keeps the frame count at most `max_frames`.
    max_frames
        Largest number of frames; the first and last instants are always drawn.
    progress
        Called as ``progress(frames_done, frames_total)`` after each frame.

    Returns
    -------
    pathlib.Path
        `path`.

    Raises
    ------
    ValueError
        `cones` names no robot, the extension is neither .gif nor .mp4, or an argument is out
        of range.
    RuntimeError
        An MP4 is asked for and ffmpeg is not installed.
    """
    path = Path(path)
    if fps < 1:
        raise ValueError(f"fps must be >= 1, got {fps}")
    scene = _Scene(result)
    robot_index = scene.robot_index(cones) if cones is not None else -1
    frames = _frame_indices(scene.instants, max_frames, stride)
    writer = _animation_writer(path, int(fps))

    x0, x1, y0, y1 = scene.limits()
    width_in = 9.0
    axes_height = width_in * (y1 - y0) / (x1 - x0)
    legend_height = legend_lines(_WorldView.legend_shape(scene) + ([3] if cones is not None else []), 3)
    height_in = float(np.clip(axes_height, 2.5, 9.0)) + 1.0 + 0.22 * legend_height
    fig = new_figure((width_in + 0.8, height_in), dpi=ANIMATION_DPI)
    ax = fig.subplots()
    view = _WorldView(ax, scene)
    overlay = _ConeOverlay(ax, scene, robot_index) if robot_index >= 0 else None
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    rows = view.legend_rows()
    if overlay is not None:
        rows += overlay.legend_rows()
    figure_legend(fig, rows)
    title = ax.set_title(f"{scene.name}: t = {scene.t[frames[0]]:.1f} s")

    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        # Lay the figure out once: constrained layout would redo it (a second draw) every frame.
        view.update(frames[0])
        if overlay is not None:
            overlay.update(frames[0])
        fig.canvas.draw()
        fig.set_layout_engine("none")
        with writer.saving(fig, str(tmp), ANIMATION_DPI):
            for done, k in enumerate(frames, start=1):
                view.update(k)
                if overlay is not None:
                    overlay.update(k)
                title.set_text(f"{scene.name}: t = {scene.t[k]:.1f} s")
                writer.grab_frame()
                if progress is not None:
                    progress(done, len(frames))
        with open(tmp, "rb") as handle:
            os.fsync(handle.fileno())
        os.chmod(tmp, new_file_mode())
        os.replace(tmp, path)
    except BaseException:
        try:
            tmp.unlink()
        except OSError:
            pass
        raise
    finally:
        fig.clear()
    return path


# --------------------------------------------------------------------------------------------
# All of them


def _file_stem(name: str) -> str:
    """The scenario name as a file name: no separators or spaces."""
    stem = re.sub(r"[^\w.-]+", "_", name).lstrip(".")
    return stem or "scenario"


def write_figures(result: "RunResult", out_dir: PathLike, animation: bool = True,
                  cones: Optional[str] = None, animation_format: str = "gif", max_frames: int = 300,
                  progress: Optional[Callable[[int, int], None]] = None) -> list[Path]:
    """Writes the snapshots, formation error, velocities and (optionally) animation of a run.

    The files are ``<name>_snapshots.png``, ``<name>_formation_error.png``,
    ``<name>_velocities.png`` and ``<name>_animation.<animation_format>`` in `out_dir`, where
    ``<name>`` is the scenario name (characters other than letters, digits, ``.``, ``-`` and
    ``_`` replaced by ``_``).

    Parameters
    ----------
    result
        A recorded run.
    out_dir
        Directory to write into (created if missing).
    animation
        Write the animation too (the slowest part).
    cones
        Name of the robot whose VO cones the animation shows; None shows none.
    animation_format
        ``"gif"`` or ``"mp4"`` (needs ffmpeg).
    max_frames
        Largest number of frames of the animation (see :func:`animate`).
    progress
        Passed to :func:`animate`.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order above.

    Raises
    ------
    ValueError
        `cones` names no robot or `animation_format` is neither gif nor mp4; checked before
        anything is written.
    RuntimeError
        MP4 is asked for and ffmpeg is not installed (checked before anything is written).
    """
    out = Path(out_dir)
    stem = _file_stem(result.scenario.name)
    fmt = animation_format.lower().lstrip(".")
    if animation:
        if fmt not in ("gif", "mp4"):
            raise ValueError(f"animation_format must be gif or mp4, got {animation_format!r}")
        if fmt == "mp4" and shutil.which("ffmpeg") is None:
            raise RuntimeError("animation_format mp4 needs ffmpeg on the PATH; use gif")
        if cones is not None and cones not in result.scenario.robot_names:
            _Scene(result).robot_index(cones)  # raises the ValueError naming the robot
    out.mkdir(parents=True, exist_ok=True)
    paths = [
        plot_snapshots(result, out / f"{stem}_snapshots.png"),
        plot_formation_error(result, out / f"{stem}_formation_error.png"),
        plot_velocities(result, out / f"{stem}_velocities.png"),
    ]
    if animation:
        paths.append(animate(result, out / f"{stem}_animation.{fmt}", cones=cones, max_frames=max_frames,
                             progress=progress))
    return paths
