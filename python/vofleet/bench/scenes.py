"""The scenes of `vofleet bench`, defined once: the dense Circle, RVO2's Circle, a crowd (and
the dense families of :mod:`.families`).

A :class:`Scene` holds the starts, goals and every parameter the implementations share; each
implementation builds its own world from it (vofleet's with :func:`world_config`, the C++
executable's from the plain-text file of :func:`write_scene_file`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from .. import _core

__all__ = ["SCENES", "FAMILY_MAX_N", "GOAL_TOLERANCE_M", "ARRIVAL_FACTOR", "SPEED_SPREAD", "STANDING_SPEED_MPS",
           "Scene", "circle_scene", "rvo_circle_scene", "crowd_scene", "world_config", "static_obstacles",
           "float_text", "write_scene_file", "scenes_for", "dataclass_row"]

#: The scenes by name: these three and the families of :mod:`.families` (sized like the Circle).
SCENES = ("circle", "circle-rvo", "crowd", "swap2", "swap4", "cross90", "cross45", "corridor", "doorway", "shuffle")
#: The largest size of a family scene: --sizes beyond it make the Circle only.
FAMILY_MAX_N = 1000
#: Goal tolerance of every implementation (m): the robots' Pure Pursuit default.
GOAL_TOLERANCE_M = 0.1
#: A robot "arrives in time" within this many times its free-flight steps (the issue's bound).
ARRIVAL_FACTOR = 6.0
#: vofleet's symmetry breaking in every scene: preferred commands scaled by a factor drawn once
#: per robot from [0.95, 1] (RobotConfig.speed_spread).
SPEED_SPREAD = 0.05
#: vofleet's detour goes round robots slower than this (m/s): the default a user gets.
STANDING_SPEED_MPS = _core.DetourParams().standing_speed_mps


@dataclass
class Scene:
    """One benchmark scene: starts, goals and every parameter the implementations share."""

    name: str
    n: int
    dt: float
    starts: np.ndarray  # (n, 3): x, y (m), heading (rad)
    goals: np.ndarray  # (n, 2), m
    radius_m: float
    v_max_mps: float
    w_max_radps: float
    human_starts: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    human_velocities: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    human_radius_m: float = 0.3
    # Static walls, one a row: centre x, centre y (m), length along the yaw, width (m), yaw (rad).
    obstacles: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    linear_samples: int = 16  # S = 16 * 25 = 400 (v, w) samples
    angular_samples: int = 25
    horizon_s: float = _core.VoParams().horizon_s  # vofleet's default; the peers' time horizon too
    neighbour_range_m: float = 10.0
    max_neighbours: int = 10
    lookahead_m: float = 1.0  # Pure Pursuit: v = min(d / time_constant, v_max), d <= lookahead
    time_constant_s: float = 1.0
    max_steps: Optional[int] = None  # None: run until every robot arrives (or the time limit)
    reciprocity: str = "vo"  # vofleet's VoParams.reciprocity (vo, rvo, hrvo); peers ignore it
    # vofleet's seeded symmetry breaking (RobotConfig.speed_spread, WorldConfig.symmetry_seed);
    # free flight is measured without it. Peers ignore it.
    speed_spread: float = SPEED_SPREAD
    symmetry_seed: int = 0
    standing_speed_mps: float = STANDING_SPEED_MPS  # vofleet's detour.standing_speed_mps
    symmetric: bool = False  # every robot's free flight is robot 0's (a Circle)
    free_flight_steps: Optional[np.ndarray] = None  # (n,), filled by free_flight()

    @property
    def humans(self) -> int:
        return int(self.human_starts.shape[0])

    @property
    def samples(self) -> int:
        return self.linear_samples * self.angular_samples

    @property
    def sum_radii_m(self) -> float:
        """The least centre distance without overlap between two bodies of this scene."""
        if self.humans:
            return min(2.0 * self.radius_m, self.radius_m + self.human_radius_m)
        return 2.0 * self.radius_m

    @property
    def label(self) -> str:
        return (f"{self.name} n={self.n}" + (f" +{self.humans} humans" if self.humans else "")
                + (f" {self.reciprocity}" if self.reciprocity != "vo" else ""))

    def time_limit_s(self) -> float:
        ff = self.free_flight()
        return ARRIVAL_FACTOR * float(ff.max()) * self.dt + self.dt

    def step_limit(self) -> int:
        limit = int(math.ceil(self.time_limit_s() / self.dt - 1e-9))
        return min(limit, self.max_steps) if self.max_steps is not None else limit

    def free_flight(self) -> np.ndarray:
        """Steps each robot needs alone (the same controller, nothing in its way)."""
        if self.free_flight_steps is None:
            config = world_config(self, check_collisions=False, avoidance=False, humans=False,
                                  time_limit_s=10.0 * float(np.max(np.hypot(*(self.goals - self.starts[:, :2]).T)))
                                  / self.v_max_mps + 60.0, symmetry_breaking=False)
            if self.symmetric:
                config.robots = config.robots[:1]
            sim = _core.Simulation(config)
            metrics = sim.run()
            steps = []
            for robot in metrics.robots:
                t = robot.time_to_target_s
                steps.append(math.inf if t is None else round(t / self.dt))
            if self.symmetric:
                steps = steps * self.n
            self.free_flight_steps = np.asarray(steps, dtype=float)
        return self.free_flight_steps


def circle_scene(n: int, dt: float = 0.1) -> Scene:
    """The dense differential-drive Circle: r = 0.3 m, R = max(4, 1.2 N 2r / pi), 1 m/s."""
    r = 0.3
    radius = max(4.0, 1.2 * n * 2.0 * r / math.pi)
    a = 2.0 * math.pi * np.arange(n) / n
    starts = np.column_stack([radius * np.cos(a), radius * np.sin(a), a + math.pi])
    goals = -starts[:, :2]
    # 10,000 robots take hours to swap (R = 1.9 km); the cost per step is measured over a prefix.
    max_steps = 60 if n > 2000 else None
    return Scene("circle", n, dt, starts, goals, r, 1.0, 2.0, max_steps=max_steps, symmetric=True)


def rvo_circle_scene(dt: float = 0.1) -> Scene:
    """RVO2's Circle example: 250 agents, radius 1.5 m, circle of 200 m, 2 m/s, neighbours 15 m."""
    n, r, radius = 250, 1.5, 200.0
    a = 2.0 * math.pi * np.arange(n) / n
    starts = np.column_stack([radius * np.cos(a), radius * np.sin(a), a + math.pi])
    return Scene("circle-rvo", n, dt, starts, -starts[:, :2], r, 2.0, 1.0, neighbour_range_m=15.0, lookahead_m=2.0,
                 symmetric=True)


def crowd_scene(n: int = 100, humans: Optional[int] = None, seed: int = 1, dt: float = 0.1) -> Scene:
    """Random crossings: n robots between random starts and goals in a square of about 8 m^2 a
    robot, at least half its side apart; humans walk straight across at 0.8 m/s (seeded)."""
    rng = np.random.default_rng(seed)
    humans = max(1, n // 5) if humans is None else humans
    side = max(8.0, math.sqrt(8.0 * n))

    def clear_of(p: np.ndarray, others: np.ndarray, min_gap: float) -> bool:
        # Rejection sampling, one array comparison per draw (a Python loop over the points
        # took 11 s for n = 2000); the same draws and the same decisions as point by point.
        return bool(np.all(np.hypot(p[0] - others[:, 0], p[1] - others[:, 1]) >= min_gap))

    starts_xy = np.empty((n, 2))
    placed = 0
    while placed < n:
        p = rng.uniform(0.0, side, size=2)
        if clear_of(p, starts_xy[:placed], 1.2):
            starts_xy[placed] = p
            placed += 1
    goals = np.empty_like(starts_xy)
    for i, s in enumerate(starts_xy):
        while True:
            g = rng.uniform(0.0, side, size=2)
            if np.hypot(*(g - s)) >= 0.5 * side and clear_of(g, goals[:i], 1.2):
                goals[i] = g
                break
    heading = np.arctan2(goals[:, 1] - starts_xy[:, 1], goals[:, 0] - starts_xy[:, 0])
    # Humans enter from the left or the bottom edge, 2 m outside, and cross at 0.8 m/s.
    h_starts, h_vel = [], []
    for k in range(humans):
        along = rng.uniform(0.1 * side, 0.9 * side)
        angle = rng.uniform(-0.3, 0.3)
        if k % 2 == 0:
            h_starts.append((-2.0, along))
            h_vel.append((0.8 * math.cos(angle), 0.8 * math.sin(angle)))
        else:
            h_starts.append((along, -2.0))
            h_vel.append((0.8 * math.sin(angle), 0.8 * math.cos(angle)))
    return Scene("crowd", n, dt, np.column_stack([starts_xy, heading]), goals, 0.3, 1.0, 2.0,
                 human_starts=np.asarray(h_starts).reshape(-1, 2),
                 human_velocities=np.asarray(h_vel).reshape(-1, 2))


def world_config(scene: Scene, check_collisions: bool = True, avoidance: bool = True, humans: bool = True,
                 time_limit_s: Optional[float] = None, symmetry_breaking: bool = True) -> Any:
    """The scene as a vofleet WorldConfig (record off); without symmetry_breaking every robot
    drives its nominal preferred command (the free flight)."""
    vo = _core.VoParams(linear_samples=scene.linear_samples, angular_samples=scene.angular_samples,
                        horizon_s=scene.horizon_s, neighbour_range_m=scene.neighbour_range_m,
                        reciprocity=_core.Reciprocity.__members__[scene.reciprocity])
    drive = _core.DiffDriveParams(v_max_mps=scene.v_max_mps, w_max_radps=scene.w_max_radps)
    pursuit = _core.PurePursuitParams(lookahead_m=scene.lookahead_m, time_constant_s=scene.time_constant_s)
    detour = _core.DetourParams(standing_speed_mps=scene.standing_speed_mps)
    robots = []
    for i in range(scene.n):
        x, y, theta = (float(c) for c in scene.starts[i])
        robots.append(_core.RobotConfig(name=f"r{i}", radius_m=scene.radius_m, start=_core.Pose2(x, y, theta),
                                        drive=drive, path=[(x, y), tuple(float(c) for c in scene.goals[i])],
                                        pursuit=pursuit, vo=vo, detour=detour, avoidance=avoidance,
                                        speed_spread=scene.speed_spread if symmetry_breaking else 0.0))
    human_configs = []
    if humans:
        for k in range(scene.humans):
            human_configs.append(_core.HumanConfig(name=f"h{k}", radius_m=scene.human_radius_m,
                                                   start=scene.human_starts[k], velocity=scene.human_velocities[k]))
    world = _core.WorldConfig(dt_s=scene.dt, time_limit_s=time_limit_s or scene.time_limit_s(),
                              max_neighbours=scene.max_neighbours, check_collisions=check_collisions,
                              record=False, robots=robots, humans=human_configs, statics=static_obstacles(scene))
    world.symmetry_seed = scene.symmetry_seed
    return world


def static_obstacles(scene: Scene) -> list:
    """The scene's walls as vofleet StaticObstacles (boxes)."""
    return [_core.StaticObstacle.box((float(cx), float(cy)), float(length), float(width), float(yaw))
            for cx, cy, length, width, yaw in scene.obstacles]


def float_text(*values: Any) -> str:
    """Numbers as Python writes floats: exact round trips through strtod."""
    return " ".join(repr(float(v)) for v in values)


def write_scene_file(scene: Scene, path: Path, check_collisions: bool = True) -> Path:
    """The plain-text scene that benchmarks/vofleet_bench reads (its header comment)."""
    lines = [f"# vofleet bench scene: {scene.label}", f"dt {float_text(scene.dt)}",
             f"time_limit {float_text(scene.time_limit_s())}",
             f"max_neighbours {scene.max_neighbours}", f"check_collisions {int(check_collisions)}",
             f"vo {scene.linear_samples} {scene.angular_samples} "
             f"{float_text(scene.horizon_s, scene.neighbour_range_m)} {scene.reciprocity}",
             f"pursuit {float_text(scene.lookahead_m, scene.time_constant_s)}",
             f"symmetry {float_text(scene.speed_spread)} {int(scene.symmetry_seed)}",
             f"detour {float_text(scene.standing_speed_mps)}"]
    for (x, y, theta), (gx, gy) in zip(scene.starts, scene.goals):
        lines.append(f"robot {float_text(x, y, theta, gx, gy, scene.radius_m, scene.v_max_mps, scene.w_max_radps)}")
    for (x, y), (vx, vy) in zip(scene.human_starts, scene.human_velocities):
        lines.append(f"human {float_text(x, y, vx, vy, scene.human_radius_m)}")
    for box in scene.obstacles:
        lines.append(f"box {float_text(*box)}")
    path.write_text("\n".join(lines) + "\n")
    return path


def scenes_for(names: Sequence[str], sizes: Sequence[int], crowd_n: int, seed: int,
               reciprocities: Sequence[str] = ("vo",)) -> list:
    """The scenes by name, each once per reciprocity mode of vofleet's planner (run_benchmark
    runs the peers on the first mode's copy only: the mode is vofleet's)."""
    scenes = [dataclasses.replace(scene, reciprocity=mode)
              for scene in _scenes_by_name(names, sizes, crowd_n, seed) for mode in reciprocities]
    return scenes


def _scenes_by_name(names: Sequence[str], sizes: Sequence[int], crowd_n: int, seed: int) -> list:
    scenes = []
    for name in names:
        if name == "circle":
            scenes += [circle_scene(n) for n in sizes]
        elif name == "circle-rvo":
            scenes.append(rvo_circle_scene())
        elif name == "crowd":
            scenes.append(crowd_scene(crowd_n, seed=seed))
        elif name in SCENES:
            from .families import family_scene  # (families builds on Scene)

            scenes += [family_scene(name, n, seed) for n in sizes if n <= FAMILY_MAX_N]
        else:
            raise ValueError(f"unknown scene {name!r} (scenes: {', '.join(SCENES)})")
    return scenes


def dataclass_row(scene: Scene) -> dict:
    """The scene's scalar parameters (for reports)."""
    return {f.name: getattr(scene, f.name) for f in dataclasses.fields(scene)
            if not isinstance(getattr(scene, f.name), np.ndarray)}
