"""A recorded run as plain numpy arrays, read once: what every figure of a run draws from.

The binding copies a series on every attribute access, so :class:`Scene` reads each robot's and
human's series once, with the colours the figures give them and the limits of the world views.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Optional

import numpy as np

from .. import _core

if TYPE_CHECKING:
    from ..results import RunResult

__all__ = ["RobotTrack", "HumanTrack", "Scene", "format_time"]

_ROBOT_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:olive",
                  "tab:cyan", "navy", "darkgoldenrod", "teal")
_HUMAN_COLOURS = ("tab:red", "tab:pink", "crimson", "magenta", "salmon", "darkred")
_PAD_M = 0.6  # margin round the scene in the world views (m)


@dataclass
class RobotTrack:
    """One robot of a recorded run: its configuration and its series, as arrays."""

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
class HumanTrack:
    """One human of a recorded run: where it walked, as arrays."""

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


class Scene:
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
        self.robots: list[RobotTrack] = []
        for i, (config, s) in enumerate(zip(configs, series)):
            leader_index = index.get(config.leader, -1) if config.leader else -1
            self.robots.append(RobotTrack(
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
        self.humans: list[HumanTrack] = []
        for h, (config, s) in enumerate(zip(list(world.humans), list(recording.humans))):
            self.humans.append(HumanTrack(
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

    def paths(self) -> list[tuple[RobotTrack, np.ndarray]]:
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


def format_time(t: float) -> str:
    """A time as the snapshots' titles give it: ``10 s``, or ``12.5 s``."""
    return f"{round(t):d} s" if abs(t - round(t)) < 1e-6 else f"{t:.1f} s"
