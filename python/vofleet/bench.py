"""`vofleet bench`: vofleet beside ORCA, HRVO and a NumPy sampling VO on the same scenes.

Scenes (defined here, once; the C++ timing executable reads them from a scene file):

- ``circle``: the dense differential-drive Circle. N robots of radius r = 0.3 m on a circle of
  radius R = max(4, 1.2 N 2r / pi) swap to their antipodes at 1 m/s, dt = 0.1 s.
- ``circle-rvo``: RVO2's classic Circle (250 agents of radius 1.5 m on a circle of 200 m, 2 m/s,
  neighbour distance 15 m), at dt = 0.1 s.
- ``crowd``: N robots cross a square between random starts and goals (seeded) while humans walk
  straight across it at constant velocity, not avoiding anyone.

Implementations (rows of the table, column ``impl``):

- ``vofleet-planner``: the VO planner alone, per robot-step, timed in C++ by the executable
  ``benchmarks/vofleet_bench`` (it replays every planner call of every step; see its source);
- ``vofleet-step``: the whole world step (neighbour search, Pure Pursuit, detours, planner,
  integration, FCL collision check) driven three ways (column ``driver``): ``cpp`` a plain C++
  loop (the executable), ``python-step`` one Python call per step, ``python-run`` one Python
  call for the whole run; the binding's own cost of a call is measured apart (``step(0)``);
- ``pyrvo-orca``: RVO2's ORCA (PyPI pyrvo), holonomic agents, do_step timed alone;
- ``navground-orca``, ``navground-hrvo``: navground's behaviours with two-wheeled
  differential-drive agents, world.update timed alone;
- ``numpy``: a vectorised NumPy sampling VO with the same samples S and neighbours K, written
  here (its VO part is timed; its neighbour search and integration are not).

Every implementation's overlaps and minimum distance come from the same ground truth, vofleet's
FCL collision world. pyrvo and navground are optional (``pip install vofleet[bench]``); a
missing one is reported and skipped. Nothing here is a test: the numbers are measured, printed,
written, never asserted.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence

import numpy as np

from . import _core
from .figures import new_figure, save_png
from .files import write_atomic

__all__ = ["Scene", "circle_scene", "rvo_circle_scene", "crowd_scene", "run_benchmark", "IMPLS"]

IMPLS = ("vofleet-planner", "vofleet-step", "pyrvo-orca", "navground-orca", "navground-hrvo", "numpy")
SCENES = ("circle", "circle-rvo", "crowd")
#: Goal tolerance of every implementation (m): the robots' Pure Pursuit default.
GOAL_TOLERANCE_M = 0.1
#: A robot "arrives in time" within this many times its free-flight steps (the issue's bound).
ARRIVAL_FACTOR = 6.0
#: vofleet's symmetry breaking in every scene: preferred commands scaled by a factor drawn once
#: per robot from [0.95, 1] (RobotConfig.speed_spread).
SPEED_SPREAD = 0.05
#: vofleet's detour goes round robots slower than this (m/s) and groups of them too close to pass
#: between (detour.standing_speed_mps; the default, 0.05, is for formations). In dense crowds the
#: robots at the edge of a jam creep rather than stand, and 0.1 counts more of them: in the crowd
#: scene 0.05 takes 699 steps with 19 contacts (people walking into robots), 0.1 532 steps with 5;
#: the Circle comes home with both (README, "Dense crowds").
STANDING_SPEED_MPS = 0.1


# --------------------------------------------------------------------------------------------
# Scenes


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
    linear_samples: int = 16  # S = 16 * 25 = 400 (v, w) samples
    angular_samples: int = 25
    horizon_s: float = 3.0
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
                              record=False, robots=robots, humans=human_configs)
    world.symmetry_seed = scene.symmetry_seed
    return world


def _num(*values: Any) -> str:
    """Numbers as Python writes floats: exact round trips through strtod."""
    return " ".join(repr(float(v)) for v in values)


def write_scene_file(scene: Scene, path: Path, check_collisions: bool = True) -> Path:
    """The plain-text scene that benchmarks/vofleet_bench reads (its header comment)."""
    lines = [f"# vofleet bench scene: {scene.label}", f"dt {_num(scene.dt)}", f"time_limit {_num(scene.time_limit_s())}",
             f"max_neighbours {scene.max_neighbours}", f"check_collisions {int(check_collisions)}",
             f"vo {scene.linear_samples} {scene.angular_samples} {_num(scene.horizon_s, scene.neighbour_range_m)} "
             f"{scene.reciprocity}",
             f"pursuit {_num(scene.lookahead_m, scene.time_constant_s)}",
             f"symmetry {_num(scene.speed_spread)} {int(scene.symmetry_seed)}",
             f"detour {_num(scene.standing_speed_mps)}"]
    for (x, y, theta), (gx, gy) in zip(scene.starts, scene.goals):
        lines.append(f"robot {_num(x, y, theta, gx, gy, scene.radius_m, scene.v_max_mps, scene.w_max_radps)}")
    for (x, y), (vx, vy) in zip(scene.human_starts, scene.human_velocities):
        lines.append(f"human {_num(x, y, vx, vy, scene.human_radius_m)}")
    path.write_text("\n".join(lines) + "\n")
    return path


# --------------------------------------------------------------------------------------------
# Ground truth and outcomes, the same for every implementation


class Outcome:
    """Arrivals, overlaps and the least distance of a run, from vofleet's FCL world."""

    def __init__(self, scene: Scene, check_collisions: bool = True) -> None:
        self.scene = scene
        self.world = (_core.CollisionWorld([scene.radius_m] * scene.n, [scene.human_radius_m] * scene.humans, [],
                                           clearance_range_m=2.0) if check_collisions else None)
        self.arrival_step = np.full(scene.n, -1, dtype=np.int64)
        self.steps = 0

    def update(self, positions: np.ndarray, human_positions: np.ndarray, arrived: np.ndarray) -> None:
        self.steps += 1
        new = arrived & (self.arrival_step < 0)
        self.arrival_step[new] = self.steps
        if self.world is not None:
            self.world.update(np.ascontiguousarray(positions, dtype=float),
                              np.ascontiguousarray(human_positions, dtype=float).reshape(-1, 2))

    def row(self) -> dict:
        ff = self.scene.free_flight()
        arrived = self.arrival_step >= 0
        in_time = arrived & (self.arrival_step <= ARRIVAL_FACTOR * ff)
        row = {"arrived": int(arrived.sum()), "arrived_in_time": int(in_time.sum()), "steps": int(self.steps),
               "completed": bool(arrived.all()), "sum_radii": self.scene.sum_radii_m,
               "min_distance": None, "overlaps": None}
        if self.world is not None:
            clearance = self.world.min_clearance_m
            row["min_distance"] = (clearance + self.scene.sum_radii_m) if math.isfinite(clearance) else None
            episodes = self.world.episodes
            row["overlaps"] = int(episodes.total())
            row["overlaps_robot_robot"] = int(episodes.robot_robot)
            row["overlaps_robot_human"] = int(episodes.robot_human)
        return row


# --------------------------------------------------------------------------------------------
# Implementations. Each returns a list of rows (dicts); `budget` is in seconds.


class _Budget:
    def __init__(self, seconds: float) -> None:
        self.deadline = time.perf_counter() + seconds

    def over(self) -> bool:
        return time.perf_counter() > self.deadline


def _progress(label: str, done: int, total: int, force: bool = False) -> None:
    if not sys.stderr.isatty() and not force:
        return
    end = "\n" if force else ""
    print(f"\r  {label}: step {done}/{total}   ", end=end, file=sys.stderr, flush=True)


def _report_every(total: int) -> int:
    return max(1, total // 20)


def run_vofleet_python(scene: Scene, budget_s: float, repeats: int, steps: Optional[int] = None) -> list:
    """vofleet-step driven from Python: one call per step, then one call for the same steps.
    `steps` (the C++ run's length) replaces the scene's step limit when given."""
    limit = scene.step_limit() if steps is None else steps
    rows = []
    per_step_costs, outcome_row = [], None
    for rep in range(repeats):
        sim = _core.Simulation(world_config(scene))
        budget = _Budget(budget_s)
        steps, elapsed = 0, 0.0
        while steps < limit and not budget.over():
            t0 = time.perf_counter()
            state = sim.step(1)
            elapsed += time.perf_counter() - t0
            steps += 1
            if steps % _report_every(limit) == 0:
                _progress(f"{scene.label} vofleet-step (python-step)", steps, limit)
            if state != _core.RunState.running:
                break
        per_step_costs.append(elapsed / (scene.n * max(1, steps)) * 1e6)
        if rep == 0:
            outcome_row = _vofleet_outcome(scene, sim, steps)
        if budget.over():
            break
    rows.append({**outcome_row, "impl": "vofleet-step", "driver": "python-step",
                 "us_per_agent_step": statistics.median(per_step_costs), "repeats": len(per_step_costs)})
    # One call: Simulation.step(k) loops in C++ with the GIL released.
    run_costs = []
    for _ in range(repeats):
        sim = _core.Simulation(world_config(scene))
        steps = outcome_row["steps"]
        t0 = time.perf_counter()
        sim.step(steps)
        run_costs.append((time.perf_counter() - t0) / (scene.n * max(1, steps)) * 1e6)
        if sum(run_costs) * scene.n * steps * 1e-6 > budget_s:
            break
    rows.append({**outcome_row, "impl": "vofleet-step", "driver": "python-run",
                 "us_per_agent_step": statistics.median(run_costs), "repeats": len(run_costs),
                 "binding_us_per_call": binding_cost_us(sim)})
    return rows


def binding_cost_us(sim: Any, calls: int = 20000, blocks: int = 5) -> float:
    """The binding's own cost of one `Simulation.step` call (µs), measured directly: `step(0)` makes
    the same call (argument conversion, GIL release and re-acquire, the result's conversion) and
    steps nothing. Median over `blocks` blocks of `calls` calls. Subtracting two whole runs
    instead would leave the run-to-run noise of the steps themselves, far larger than this."""
    costs = []
    for _ in range(blocks):
        t0 = time.perf_counter()
        for _ in range(calls):
            sim.step(0)
        costs.append((time.perf_counter() - t0) / calls * 1e6)
    return statistics.median(costs)


def _vofleet_outcome(scene: Scene, sim: Any, steps: int) -> dict:
    metrics = sim.metrics()
    ff = scene.free_flight()
    arrived = in_time = 0
    for i, robot in enumerate(metrics.robots):
        t = robot.time_to_target_s
        if t is not None:
            arrived += 1
            in_time += int(round(t / scene.dt) <= ARRIVAL_FACTOR * ff[i])
    clearance = metrics.min_clearance_m
    oscillation = [r.w_sign_changes_per_min for r in metrics.robots]
    return {"arrived": arrived, "arrived_in_time": in_time, "steps": int(steps),
            "completed": bool(metrics.completed), "sum_radii": scene.sum_radii_m,
            "w_sign_changes_per_min": statistics.mean(oscillation) if oscillation else None,
            "min_distance": clearance + scene.sum_radii_m if math.isfinite(clearance) else None,
            "overlaps": int(metrics.collisions.total()), "overlaps_robot_robot": int(metrics.collisions.robot_robot),
            "overlaps_robot_human": int(metrics.collisions.robot_human),
            "overlaps_at_fault": int(metrics.at_fault.total())}


def run_vofleet_cpp(scene: Scene, exe: Path, budget_s: float, repeats: int) -> list:
    """vofleet-planner and vofleet-step (cpp) from benchmarks/vofleet_bench."""
    with tempfile.TemporaryDirectory(prefix="vofleet-bench-") as tmp:
        path = write_scene_file(scene, Path(tmp) / "scene.txt")
        args = [str(exe), str(path), "--repeats", str(repeats), "--budget-s", repr(float(budget_s)), "--by-status"]
        if scene.max_steps is not None:
            args += ["--max-steps", str(scene.max_steps)]
        print(f"  {scene.label} vofleet (C++ loop) ...", file=sys.stderr, flush=True)
        done = subprocess.run(args, capture_output=True, text=True, timeout=max(60.0, 20.0 * budget_s))
    if done.returncode != 0:
        raise RuntimeError(f"{exe} failed: {done.stderr.strip()}")
    out = json.loads(done.stdout)
    arrival = np.asarray(out["arrival_steps"], dtype=float)
    in_time = int(((arrival >= 0) & (arrival <= ARRIVAL_FACTOR * scene.free_flight())).sum())
    common = {"arrived": out["arrived"], "arrived_in_time": in_time, "steps": out["steps"],
              "completed": out["completed"], "sum_radii": scene.sum_radii_m, "min_distance": out["min_distance"],
              "overlaps": out["overlaps"], "overlaps_robot_robot": out["overlaps_robot_robot"],
              "overlaps_robot_human": out["overlaps_robot_human"], "overlaps_at_fault": out.get("overlaps_at_fault"),
              "repeats": out["repeats"],
              "replay_mismatches": out["replay_mismatches"]}
    phases = out["phase_us_per_agent_step"]
    step_row = {**common, "impl": "vofleet-step", "driver": "cpp", "us_per_agent_step": out["us_per_agent_step_step"],
                "phases_us": phases,
                "ms_per_step": out["us_per_agent_step_step"] * scene.n * 1e-3,
                "ms_per_step_without_fcl": (out["us_per_agent_step_step"] - phases["collisions"]) * scene.n * 1e-3}
    plan_row = {**common, "impl": "vofleet-planner", "driver": "cpp", "us_per_agent_step": out["us_per_agent_step_planner"],
                "planner_by_status": out.get("planner_by_status")}
    return [plan_row, step_row]


def _pref_towards(goal_delta: np.ndarray, v_max: float, dt: float) -> np.ndarray:
    """RVO2's Circle preferred velocity: towards the goal, at most v_max, not overshooting."""
    dist = np.hypot(goal_delta[:, 0], goal_delta[:, 1])
    speed = np.minimum(v_max, dist / dt)
    with np.errstate(invalid="ignore", divide="ignore"):
        pref = goal_delta * np.where(dist > 0, speed / dist, 0.0)[:, None]
    return pref


def run_pyrvo(scene: Scene, budget_s: float, repeats: int) -> list:
    import pyrvo  # optional: vofleet[bench]

    limit = scene.step_limit()
    costs, python_costs, outcome = [], [], None
    for rep in range(repeats):
        sim = pyrvo.RVOSimulator(scene.dt, scene.neighbour_range_m, scene.max_neighbours, scene.horizon_s,
                                 scene.horizon_s, scene.radius_m, scene.v_max_mps)
        for x, y, _ in scene.starts:
            sim.add_agent((float(x), float(y)))
        humans = []
        for k in range(scene.humans):
            h = sim.add_agent(tuple(float(c) for c in scene.human_starts[k]))
            sim.set_agent_radius(h, scene.human_radius_m)
            sim.set_agent_max_neighbors(h, 0)  # humans do not avoid
            sim.set_agent_max_speed(h, float(np.hypot(*scene.human_velocities[k])) + 1e-9)
            humans.append(h)
        record = Outcome(scene) if rep == 0 else None
        budget = _Budget(budget_s)
        arrived = np.zeros(scene.n, dtype=bool)
        positions = scene.starts[:, :2].copy()
        steps, orca_s, loop_s = 0, 0.0, 0.0
        while steps < limit and not budget.over() and not arrived.all():
            t0 = time.perf_counter()
            delta = scene.goals - positions
            arrived |= np.hypot(delta[:, 0], delta[:, 1]) <= GOAL_TOLERANCE_M
            pref = _pref_towards(delta, scene.v_max_mps, scene.dt)
            pref[arrived] = 0.0
            for i in range(scene.n):
                sim.set_agent_pref_velocity(i, (float(pref[i, 0]), float(pref[i, 1])))
            for k, h in enumerate(humans):
                sim.set_agent_pref_velocity(h, tuple(float(c) for c in scene.human_velocities[k]))
            t1 = time.perf_counter()
            sim.do_step()
            t2 = time.perf_counter()
            positions = np.array([sim.get_agent_position(i).to_tuple() for i in range(scene.n)])
            t3 = time.perf_counter()
            orca_s += t2 - t1
            loop_s += (t1 - t0) + (t2 - t1) + (t3 - t2)
            steps += 1
            if record is not None:
                hp = np.array([sim.get_agent_position(h).to_tuple() for h in humans]).reshape(-1, 2)
                record.update(positions, hp, np.hypot(*(scene.goals - positions).T) <= GOAL_TOLERANCE_M)
            if steps % _report_every(limit) == 0:
                _progress(f"{scene.label} pyrvo-orca", steps, limit)
        costs.append(orca_s / (scene.n * max(1, steps)) * 1e6)
        python_costs.append(loop_s / (scene.n * max(1, steps)) * 1e6)
        if record is not None:
            outcome = record.row()
        if budget.over():
            break
    return [{**outcome, "impl": "pyrvo-orca", "driver": "cpp", "us_per_agent_step": statistics.median(costs),
             "us_per_agent_step_python_loop": statistics.median(python_costs), "repeats": len(costs)}]


def _navground_world(scene: Scene, behavior: str) -> Any:
    import navground.sim as nsim  # optional: vofleet[bench]

    agents = []
    f = _num
    for (x, y, theta), (gx, gy) in zip(scene.starts, scene.goals):
        agents.append(
            f"  - kinematics: {{type: 2WDiff, wheel_axis: 0.5, max_speed: {f(scene.v_max_mps)}}}\n"
            f"    behavior: {{type: {behavior}, safety_margin: 0.1, horizon: {f(scene.horizon_s)}, "
            f"optimal_speed: {f(scene.v_max_mps)}}}\n"
            f"    state_estimation: {{type: Bounded, range: {f(scene.neighbour_range_m)}}}\n"
            f"    task: {{type: Waypoints, waypoints: [[{f(gx)}, {f(gy)}]], tolerance: {f(GOAL_TOLERANCE_M)}, "
            f"loop: false}}\n"
            f"    position: [{f(x)}, {f(y)}]\n    orientation: {f(theta)}\n    radius: {f(scene.radius_m)}\n"
            f"    control_period: {f(scene.dt)}")
    for (x, y), (vx, vy) in zip(scene.human_starts, scene.human_velocities):
        speed = float(math.hypot(vx, vy))
        far = (x + 1000.0 * vx / speed, y + 1000.0 * vy / speed)
        agents.append(
            f"  - kinematics: {{type: Omni, max_speed: {f(speed)}}}\n"
            f"    behavior: {{type: Dummy, optimal_speed: {f(speed)}}}\n"
            f"    task: {{type: Waypoints, waypoints: [[{f(far[0])}, {f(far[1])}]], tolerance: 0.1, loop: false}}\n"
            f"    position: [{f(x)}, {f(y)}]\n    radius: {f(scene.human_radius_m)}\n    control_period: {f(scene.dt)}")
    return nsim.load_world("agents:\n" + "\n".join(agents))


def run_navground(scene: Scene, behavior: str, budget_s: float, repeats: int) -> list:
    impl = f"navground-{behavior.lower()}"
    limit = scene.step_limit()
    costs, outcome = [], None
    for rep in range(repeats):
        world = _navground_world(scene, behavior)
        agents = list(world.agents)
        robots, humans = agents[:scene.n], agents[scene.n:]
        record = Outcome(scene) if rep == 0 else None
        budget = _Budget(budget_s)
        steps, spent = 0, 0.0
        while steps < limit and not budget.over():
            t0 = time.perf_counter()
            world.update(scene.dt)
            spent += time.perf_counter() - t0
            steps += 1
            positions = np.array([a.position for a in robots], dtype=float)
            arrived = np.array([a.task.done() for a in robots], dtype=bool)
            if record is not None:
                hp = np.array([a.position for a in humans], dtype=float).reshape(-1, 2)
                record.update(positions, hp, arrived)
            if steps % _report_every(limit) == 0:
                _progress(f"{scene.label} {impl}", steps, limit)
            if arrived.all():
                break
        costs.append(spent / (scene.n * max(1, steps)) * 1e6)
        if record is not None:
            outcome = record.row()
        if budget.over():
            break
    return [{**outcome, "impl": impl, "driver": "python-step", "us_per_agent_step": statistics.median(costs),
             "repeats": len(costs)}]


# --------------------------------------------------------------------------------------------
# The NumPy reference: a sampling VO with the same S and K, vectorised over robots and samples


class NumpyVo:
    """A plain sampling VO in NumPy: S = linear x angular (v, w) samples plus the preferred
    command, each mapped to its chord velocity over the horizon, tested against the truncated
    cones of the K nearest discs (eq 12), the admissible one of least penalty (the same penalty
    as vofleet's), or the longest time to collision when none is. No arcs, no statics."""

    def __init__(self, scene: Scene, chunk_elements: int = 1 << 21) -> None:
        self.scene = scene
        v = np.linspace(0.0, scene.v_max_mps, scene.linear_samples)
        w = np.linspace(-scene.w_max_radps, scene.w_max_radps, scene.angular_samples)
        self.v, self.w = (a.ravel() for a in np.meshgrid(v, w, indexing="ij"))
        self.chunk = max(1, chunk_elements // (self.v.size * scene.max_neighbours))
        self.margin = 0.1
        self.weight_command, self.weight_heading = 1.0, 0.5

    def chord_local(self, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        """Chord over the horizon in the robot frame (..., 2), exact for arcs."""
        tau = self.scene.horizon_s
        a = w * tau
        s = v * tau
        small = np.abs(a) < 1e-6
        safe = np.where(small, 1.0, a)
        fx = np.where(small, s, s * np.sin(a) / safe)
        fy = np.where(small, s * a / 2.0, s * (1.0 - np.cos(a)) / safe)
        return np.stack([fx, fy], axis=-1)

    def plan(self, pos: np.ndarray, theta: np.ndarray, pref: np.ndarray, target: np.ndarray,
             nb_pos: np.ndarray, nb_vel: np.ndarray, nb_rad: np.ndarray, nb_mask: np.ndarray) -> np.ndarray:
        """Commands (n, 2) for every robot. nb_* are (n, K, ...) with nb_mask marking real ones."""
        scene, tau = self.scene, self.scene.horizon_s
        n = pos.shape[0]
        out = np.empty((n, 2))
        base = self.chord_local(self.v, self.w) / tau  # (S, 2) robot frame
        for lo in range(0, n, self.chunk):
            hi = min(n, lo + self.chunk)
            c, s = np.cos(theta[lo:hi]), np.sin(theta[lo:hi])
            pref_u = self.chord_local(pref[lo:hi, 0], pref[lo:hi, 1]) / tau  # (m, 2) robot frame
            # Samples: the preferred command first, then the grid; chord velocities in the world.
            local = np.concatenate([pref_u[:, None, :], np.broadcast_to(base, (hi - lo,) + base.shape)], axis=1)
            ux = c[:, None] * local[..., 0] - s[:, None] * local[..., 1]
            uy = s[:, None] * local[..., 0] + c[:, None] * local[..., 1]
            to = target[lo:hi] - pos[lo:hi]
            dist = np.hypot(to[:, 0], to[:, 1])[:, None]
            speed = np.hypot(ux, uy)
            with np.errstate(invalid="ignore", divide="ignore"):
                cos_e = np.where((speed > 1e-12) & (dist > 1e-9),
                                 (ux * to[:, 0:1] + uy * to[:, 1:2]) / (speed * dist), 1.0)
            penalty = (self.weight_command * np.hypot(ux - ux[:, :1], uy - uy[:, :1]) / scene.v_max_mps
                       + self.weight_heading * 0.5 * (1.0 - cos_e))
            # Cones: p = neighbour - robot, relative velocity u - v_B, radius r_A + r_B + margin.
            p = nb_pos[lo:hi] - pos[lo:hi, None, :]  # (m, K, 2)
            r = nb_rad[lo:hi] + scene.radius_m + self.margin  # (m, K)
            rel_x = ux[:, :, None] - nb_vel[lo:hi, None, :, 0]  # (m, S+1, K)
            rel_y = uy[:, :, None] - nb_vel[lo:hi, None, :, 1]
            px, py = p[:, None, :, 0], p[:, None, :, 1]
            pp = (px * px + py * py)
            b = px * rel_x + py * rel_y
            a = rel_x * rel_x + rel_y * rel_y
            with np.errstate(invalid="ignore", divide="ignore"):
                t = np.clip(np.where(a > 0, b / a, 0.0), 0.0, tau)
            closest = pp - 2.0 * t * b + t * t * a
            rr = (r * r)[:, None, :]
            inside = np.where(pp < rr, b > 0.0, (b > 0.0) & (closest < rr)) & nb_mask[lo:hi, None, :]
            admissible = ~inside.any(axis=2)
            masked = np.where(admissible, penalty, np.inf)
            # The preferred command when admissible, else the best admissible sample.
            choice = np.where(admissible[:, 0], 0, np.argmin(masked, axis=1))
            none = ~admissible.any(axis=1)
            if none.any():
                # Longest time to contact: the first root of |p - u t| = r within the horizon.
                cc = pp - rr
                disc = b * b - a * cc
                with np.errstate(invalid="ignore", divide="ignore"):
                    root = np.where((disc >= 0) & (b > 0) & (a > 0), (b - np.sqrt(np.maximum(disc, 0.0))) / a, np.inf)
                root = np.where(cc < 0, np.where(b > 0, 0.0, np.inf), root)
                root = np.where(nb_mask[lo:hi, None, :], root, np.inf)
                ttc = np.minimum(root.min(axis=2), tau)
                choice = np.where(none, np.argmax(ttc, axis=1), choice)
            grid = choice - 1
            v_out = np.where(choice == 0, pref[lo:hi, 0], self.v[np.maximum(grid, 0)])
            w_out = np.where(choice == 0, pref[lo:hi, 1], self.w[np.maximum(grid, 0)])
            out[lo:hi, 0], out[lo:hi, 1] = v_out, w_out
        return out


def _nearest(points: np.ndarray, radii: np.ndarray, n_robots: int, k: int, rng_m: float,
             chunk: int = 1024) -> tuple:
    """The K nearest discs (edge distance <= range) of each robot, brute force in chunks."""
    total = points.shape[0]
    idx = np.zeros((n_robots, k), dtype=np.int64)
    mask = np.zeros((n_robots, k), dtype=bool)
    kk = min(k, total - 1)
    if kk <= 0:
        return idx, mask
    for lo in range(0, n_robots, chunk):
        hi = min(n_robots, lo + chunk)
        d = np.hypot(points[lo:hi, None, 0] - points[None, :, 0], points[lo:hi, None, 1] - points[None, :, 1]) - radii
        d[np.arange(hi - lo), np.arange(lo, hi)] = np.inf
        part = np.argpartition(d, kk - 1, axis=1)[:, :kk]
        idx[lo:hi, :kk] = part
        mask[lo:hi, :kk] = np.take_along_axis(d, part, axis=1) <= rng_m
    return idx, mask


def run_numpy(scene: Scene, budget_s: float, repeats: int) -> list:
    vo = NumpyVo(scene)
    limit = scene.step_limit()
    lookahead, time_constant = 1.0, 1.0
    costs, total_costs, outcome = [], [], None
    for rep in range(repeats):
        pos = scene.starts[:, :2].copy()
        theta = scene.starts[:, 2].copy()
        cmd = np.zeros((scene.n, 2))
        hpos = scene.human_starts.copy()
        radii = np.concatenate([np.full(scene.n, scene.radius_m), np.full(scene.humans, scene.human_radius_m)])
        record = Outcome(scene) if rep == 0 else None
        arrived = np.zeros(scene.n, dtype=bool)
        budget = _Budget(budget_s)
        steps, vo_s, all_s = 0, 0.0, 0.0
        while steps < limit and not budget.over() and not arrived.all():
            t0 = time.perf_counter()
            # Pure Pursuit on the straight path start -> goal (eq 3, 4), then the VO.
            start = scene.starts[:, :2]
            seg = scene.goals - start
            seg_len = np.maximum(np.hypot(seg[:, 0], seg[:, 1]), 1e-12)
            along = np.clip(((pos - start) * seg).sum(axis=1) / seg_len + lookahead, 0.0, seg_len)
            target = start + seg * (along / seg_len)[:, None]
            to_goal = scene.goals - pos
            arrived |= np.hypot(to_goal[:, 0], to_goal[:, 1]) <= GOAL_TOLERANCE_M
            to = target - pos
            d = np.hypot(to[:, 0], to[:, 1])
            alpha = np.arctan2(to[:, 1], to[:, 0]) - theta
            alpha = (alpha + math.pi) % (2.0 * math.pi) - math.pi
            v = np.minimum(d / time_constant, scene.v_max_mps)
            w = np.clip(2.0 * v * np.sin(alpha) / np.maximum(d, 1e-9), -scene.w_max_radps, scene.w_max_radps)
            behind = np.abs(alpha) > math.pi / 2
            v = np.where(behind, 0.0, v)
            w = np.where(behind, np.sign(alpha) * scene.w_max_radps, w)
            pref = np.column_stack([np.where(arrived, 0.0, v), np.where(arrived, 0.0, w)])
            everyone = np.concatenate([pos, hpos]) if scene.humans else pos
            vel = np.column_stack([cmd[:, 0] * np.cos(theta), cmd[:, 0] * np.sin(theta)])
            velocities = np.concatenate([vel, scene.human_velocities]) if scene.humans else vel
            idx, mask = _nearest(everyone, radii, scene.n, scene.max_neighbours, scene.neighbour_range_m)
            t1 = time.perf_counter()
            cmd = vo.plan(pos, theta, pref, target, everyone[idx], velocities[idx], radii[idx], mask)
            t2 = time.perf_counter()
            cmd[arrived] = 0.0
            # Exact unicycle arcs over dt.
            a = cmd[:, 1] * scene.dt
            s_len = cmd[:, 0] * scene.dt
            small = np.abs(a) < 1e-9
            safe = np.where(small, 1.0, a)
            fx = np.where(small, s_len, s_len * np.sin(a) / safe)
            fy = np.where(small, 0.0, s_len * (1.0 - np.cos(a)) / safe)
            c, s = np.cos(theta), np.sin(theta)
            pos = pos + np.column_stack([c * fx - s * fy, s * fx + c * fy])
            theta = theta + a
            hpos = hpos + scene.human_velocities * scene.dt
            all_s += time.perf_counter() - t0
            vo_s += t2 - t1
            steps += 1
            if record is not None:
                record.update(pos, hpos, np.hypot(*(scene.goals - pos).T) <= GOAL_TOLERANCE_M)
            if steps % _report_every(limit) == 0:
                _progress(f"{scene.label} numpy", steps, limit)
        costs.append(vo_s / (scene.n * max(1, steps)) * 1e6)
        total_costs.append(all_s / (scene.n * max(1, steps)) * 1e6)
        if record is not None:
            outcome = record.row()
        if budget.over():
            break
    return [{**outcome, "impl": "numpy", "driver": "python-step", "us_per_agent_step": statistics.median(costs),
             "us_per_agent_step_whole_step": statistics.median(total_costs), "repeats": len(costs)}]


# --------------------------------------------------------------------------------------------
# The whole benchmark


def find_cpp_bench(explicit: Optional[str] = None) -> Optional[Path]:
    """benchmarks/vofleet_bench: the given path, $VOFLEET_BENCH_EXE, or build/bench/ of a checkout."""
    candidates = [explicit, os.environ.get("VOFLEET_BENCH_EXE")]
    root = _checkout_root()
    for base in [Path.cwd()] + ([root] if root else []):
        candidates.append(str(base / "build" / "bench" / "benchmarks" / "vofleet_bench"))
    for c in candidates:
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return Path(c)
    return None


def _checkout_root() -> Optional[Path]:
    for parent in [Path.cwd(), *Path(__file__).resolve().parents]:
        if (parent / "benchmarks" / "vofleet_bench.cpp").is_file() and (parent / "CMakeLists.txt").is_file():
            return parent
    return None


def newer_sources(exe: Path, root: Path) -> list:
    """The C++ sources of the checkout at `root` (cpp/, benchmarks/, CMakeLists.txt) changed
    after `exe` was built: a non-empty list means its rows would be of older code."""
    built = exe.stat().st_mtime
    sources = [root / "CMakeLists.txt"]
    for folder in ("cpp", "benchmarks"):
        sources += [f for f in (root / folder).rglob("*") if f.suffix in (".cpp", ".hpp", ".txt", ".cmake")]
    return sorted(str(f.relative_to(root)) for f in sources if f.is_file() and f.stat().st_mtime > built)


def build_cpp_bench() -> Path:
    """Configures and builds benchmarks/vofleet_bench into build/bench of the checkout."""
    root = _checkout_root()
    if root is None:
        raise RuntimeError("--build-cpp needs a source checkout (benchmarks/vofleet_bench.cpp not found)")
    build = root / "build" / "bench"
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    subprocess.run(["cmake", "-S", str(root), "-B", str(build), *generator, "-DCMAKE_BUILD_TYPE=Release",
                    "-DVOFLEET_BUILD_BENCHMARKS=ON", "-DBUILD_TESTING=OFF"], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(build), "--target", "vofleet_bench", "-j", str(os.cpu_count() or 1)],
                   check=True, stdout=subprocess.DEVNULL)
    return build / "benchmarks" / "vofleet_bench"


def available_peers() -> dict:
    found = {}
    for name, module in (("pyrvo", "pyrvo"), ("navground", "navground.sim")):
        try:
            __import__(module)
            found[name] = True
        except Exception:  # ImportError, or a broken wheel
            found[name] = False
    return found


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
        else:
            raise ValueError(f"unknown scene {name!r} (scenes: {', '.join(SCENES)})")
    return scenes


def run_benchmark(scenes: Sequence[Scene], impls: Sequence[str], repeats: int = 3, budget_s: float = 120.0,
                  cpp_bench: Optional[Path] = None, peer_max_n: int = 1000) -> list:
    """Every implementation on every scene; one row a measurement. Implementations that are not
    installed, or peers on scenes larger than peer_max_n, give a row with a `skipped` reason."""
    peers = available_peers()
    rows: list = []
    # Reciprocity is a mode of vofleet's planner: the peers run once a scene, on its first mode's copy.
    first_mode = scenes[0].reciprocity if scenes else "vo"
    jobs = [(scene, impl) for scene in scenes for impl in impls
            if impl != "vofleet-planner" and (scene.reciprocity == first_mode or impl == "vofleet-step")]
    for k, (scene, impl) in enumerate(jobs, 1):
        print(f"[{k}/{len(jobs)}] {scene.label}: {impl} (free flight {int(scene.free_flight().max())} steps, "
              f"limit {scene.step_limit()} steps)", file=sys.stderr, flush=True)
        name = scene.name if scene.reciprocity == "vo" else f"{scene.name} ({scene.reciprocity})"
        base = {"scene": name, "reciprocity": scene.reciprocity, "n": scene.n, "humans": scene.humans, "dt": scene.dt, "samples": scene.samples,
                "max_neighbours": scene.max_neighbours, "free_flight_steps": int(scene.free_flight().max())}
        started = time.perf_counter()
        try:
            if impl == "vofleet-step":
                new = []
                if cpp_bench is not None:
                    new += run_vofleet_cpp(scene, cpp_bench, budget_s, repeats)
                elif "vofleet-planner" in impls:
                    new.append({"impl": "vofleet-planner",
                                "skipped": "needs benchmarks/vofleet_bench (--build-cpp or --cpp-bench)"})
                if scene.n <= 2000 or cpp_bench is None:
                    cpp_steps = next((r["steps"] for r in new if r.get("driver") == "cpp" and "steps" in r), None)
                    new += run_vofleet_python(scene, budget_s, repeats, steps=cpp_steps)
            elif impl == "pyrvo-orca":
                new = ([{"impl": impl, "skipped": "pyrvo not installed (pip install vofleet[bench])"}]
                       if not peers["pyrvo"] else run_pyrvo(scene, budget_s, repeats))
            elif impl in ("navground-orca", "navground-hrvo"):
                if not peers["navground"]:
                    new = [{"impl": impl, "skipped": "navground not installed (pip install vofleet[bench])"}]
                elif scene.n > peer_max_n:
                    new = [{"impl": impl, "skipped": f"n > {peer_max_n}"}]
                else:
                    new = run_navground(scene, "ORCA" if impl.endswith("orca") else "HRVO", budget_s, repeats)
            elif impl == "numpy":
                new = run_numpy(scene, budget_s, repeats)
            else:
                raise ValueError(f"unknown implementation {impl!r} (implementations: {', '.join(IMPLS)})")
        except Exception as error:  # a peer that fails must not lose the other rows
            new = [{"impl": impl, "skipped": f"failed: {type(error).__name__}: {error}"}]
        elapsed = time.perf_counter() - started
        for row in new:
            row = {**base, **row}
            if "skipped" not in row:
                row["truncated"] = (not row["completed"]) and row["steps"] < scene.step_limit()
            rows.append(row)
            cost = row.get("us_per_agent_step")
            print(f"  -> {row['impl']}{' (' + row['driver'] + ')' if row.get('driver') else ''}: "
                  + (f"{cost:.3f} us/agent-step, arrived {row['arrived']}/{scene.n} in {row['steps']} steps, "
                     f"overlaps {row['overlaps']}" if cost is not None else row.get("skipped", "")),
                  file=sys.stderr, flush=True)
        print(f"  ({elapsed:.1f} s)", file=sys.stderr, flush=True)
    _add_ratios(rows)
    return rows


def _add_ratios(rows: list) -> None:
    """ratio_to_pyrvo: cost / pyrvo-orca's cost on the same scene and size."""
    ref = {(r["scene"], r["n"]): r["us_per_agent_step"] for r in rows
           if r.get("impl") == "pyrvo-orca" and r.get("us_per_agent_step")}
    for r in rows:
        base = ref.get((r["scene"], r["n"]))
        cost = r.get("us_per_agent_step")
        r["ratio_to_pyrvo"] = (cost / base) if (base and cost is not None) else None


# --------------------------------------------------------------------------------------------
# Reports


def machine_description() -> dict:
    model = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        nproc = subprocess.run(["nproc"], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        nproc = str(os.cpu_count())
    versions = {"vofleet": _core.__version__, "python": platform.python_version(), "numpy": np.__version__}
    for name, module in (("pyrvo", "pyrvo"), ("navground", "navground.core")):
        try:
            from importlib.metadata import version

            __import__(module)
            versions[name] = version(name)
        except Exception:
            pass
    return {"cpu": model, "nproc": nproc, "platform": platform.platform(), "versions": versions}


def _fmt(value: Any, digits: int = 2) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if not math.isfinite(value):
            return "-"
        return f"{value:.{digits}f}"
    return str(value)


def _overlaps(r: dict) -> str:
    """Contact episodes, split robot-robot / robot-human when humans are in the scene."""
    if r.get("overlaps") is None:
        return "-"
    # vofleet's own rows also say how many began while the robot moved (at fault, counted once
    # per moving robot in the contact); the peers' rows come from positions only.
    fault = f"; {r['overlaps_at_fault']} at fault" if r.get("overlaps_at_fault") is not None else ""
    if r.get("humans") and r.get("overlaps_robot_human") is not None:
        return f"{r['overlaps']} ({r.get('overlaps_robot_robot')} rr, {r['overlaps_robot_human']} rh{fault})"
    return f"{r['overlaps']} ({fault[2:]})" if fault and r["overlaps"] else str(r["overlaps"])


def markdown(rows: Sequence[dict], machine: dict, command: str, seconds: float) -> str:
    lines = ["# Benchmarks", "",
             "Generated by `vofleet bench` (python/vofleet/bench.py); do not edit by hand.", "",
             f"- command: `{command}`",
             f"- machine: {machine['cpu']}, nproc {machine['nproc']}, {machine['platform']}",
             "- versions: " + ", ".join(f"{k} {v}" for k, v in machine["versions"].items()),
             f"- wall time of the run: {seconds:.0f} s" if math.isfinite(seconds) else "- wall time of the run: -", "",
             "Cost is the median over repeats of wall time per agent-step (µs), on one core. "
             "`ratio` is that cost over pyrvo's ORCA (do_step alone) on the same scene. "
             "`arrived` counts robots at their goal (`in time`: within 6x their free-flight steps); "
             "`steps` is the run's length (to completion, or the step limit, or the time budget: "
             "`trunc`). `min dist` is the least centre distance between two bodies, against the sum "
             "of radii; `overlaps` counts contact episodes. Both come from vofleet's FCL world for "
             "every implementation; vofleet's rows also say how many of them began while the robot "
             "moved (`at fault`, once per moving robot in the contact). vofleet runs with its seeded "
             f"symmetry breaking (`speed_spread` {SPEED_SPREAD:g}, `symmetry_seed` 0: each robot's preferred "
             "command scaled by a factor drawn once from "
             f"[{1 - SPEED_SPREAD:g}, 1]); free flight is measured without it. Its detour goes round "
             f"robots slower than {STANDING_SPEED_MPS:g} m/s (`detour.standing_speed_mps`; the default, "
             "0.05, is for formations).", "",
             "| scene | n | impl | driver | µs/agent-step | ratio | arrived | in time | steps | completed | "
             "min dist (m) | sum radii (m) | overlaps | note |",
             "| --- | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | --- |"]
    for r in rows:
        note = r.get("skipped", "")
        if r.get("truncated"):
            note = (note + " trunc").strip()
        if r.get("ms_per_step") is not None:
            note = (note + f" {r['ms_per_step']:.1f} ms/step, {r['ms_per_step_without_fcl']:.1f} without FCL").strip()
        if r.get("us_per_agent_step_python_loop") is not None:
            note = (note + f" python loop {r['us_per_agent_step_python_loop']:.2f} µs").strip()
        if r.get("w_sign_changes_per_min") is not None:
            note = (note + f" w sign changes {r['w_sign_changes_per_min']:.1f}/min").strip()
        if r.get("replay_mismatches"):
            note = (note + f" replay mismatches {r['replay_mismatches']}").strip()
        n_label = f"{r['n']}" + (f"+{r['humans']}h" if r.get("humans") else "")
        lines.append(" | ".join(["", r["scene"], n_label, r["impl"], r.get("driver", "-"),
                                 _fmt(r.get("us_per_agent_step"), 3), _fmt(r.get("ratio_to_pyrvo"), 2),
                                 _fmt(r.get("arrived")), _fmt(r.get("arrived_in_time")), _fmt(r.get("steps")),
                                 _fmt(r.get("completed")), _fmt(r.get("min_distance"), 3),
                                 _fmt(r.get("sum_radii"), 2), _overlaps(r), note, ""]).strip())
    lines += ["", "## Binding overhead", "",
              "The same vofleet step (µs per agent-step) driven by a plain C++ loop (`cpp`, its own process), "
              "from Python in one call for the whole run (`python-run`) and one call per step "
              "(`python-step`), the two Python ones back to back in one process; on a shared machine "
              "differences of a few percent between these runs are noise. `per call` is the binding's own "
              "cost of one call, measured directly (`Simulation.step(0)`: the same conversion, GIL release "
              "and return, no step); `share` is that cost against one step of the fleet (python-run x n).", "",
              "| scene | n | cpp (µs) | python-run (µs) | python-step (µs) | per call (µs) | share |",
              "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    by_key: dict = {}
    for r in rows:
        if r.get("impl") == "vofleet-step" and r.get("us_per_agent_step") is not None:
            d = by_key.setdefault((r["scene"], r["n"]), {})
            d[r["driver"]] = r["us_per_agent_step"]
            if r.get("binding_us_per_call") is not None:
                d["per_call"] = r["binding_us_per_call"]
    for (scene, n), d in by_key.items():
        per_call = d.get("per_call")
        share = f"{100 * per_call / (d['python-run'] * n):.2g} %" if per_call is not None and d.get("python-run") else "-"
        lines.append(f"| {scene} | {n} | {_fmt(d.get('cpp'), 3)} | {_fmt(d.get('python-run'), 3)} | "
                     f"{_fmt(d.get('python-step'), 3)} | {_fmt(per_call, 2)} | {share} |")
    phase_rows = [r for r in rows if r.get("phases_us")]
    if phase_rows:
        lines += ["", "## Where the step's time goes (µs per agent-step, C++ loop)", "",
                  "| scene | n | index | control (neighbours, pursuit, detour, planner) | move | FCL | ms/step | "
                  "ms/step without FCL |", "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
        for r in phase_rows:
            p = r["phases_us"]
            lines.append(f"| {r['scene']} | {r['n']} | {p['index']:.3f} | {p['control']:.3f} | {p['move']:.3f} | "
                         f"{p['collisions']:.3f} | {r['ms_per_step']:.1f} | {r['ms_per_step_without_fcl']:.1f} |")
    status_rows = [r for r in rows if r.get("planner_by_status")]
    if status_rows:
        lines += ["", "## Where the planner's time goes (C++ replay, by the status of the call)", "",
                  "Every replayed planner call by its `PlanStatus`: `free` (the preferred command is admissible), "
                  "`avoiding` (the first admissible sample in penalty order), `no_admissible` (every sample "
                  "tested, then ranked by time to contact), `braking` (that fallback touches too soon: stop). "
                  "`calls` is the share of calls, `samples` the mean number tested, `µs/call` the mean cost "
                  "of a call (each call made once more and timed alone), `time` the share of the planner's "
                  "time.", "",
                  "| scene | n | status | calls | samples | µs/call | time |",
                  "| --- | ---: | --- | ---: | ---: | ---: | ---: |"]
        for r in status_rows:
            by = {k: v for k, v in r["planner_by_status"].items() if v.get("calls")}
            calls = sum(v["calls"] for v in by.values()) or 1
            timed = all("us_per_call" in v for v in by.values())  # vofleet_bench --by-status
            total = sum(v["calls"] * v["us_per_call"] for v in by.values()) if timed else 0.0
            n_label = f"{r['n']}" + (f"+{r['humans']}h" if r.get("humans") else "")
            for status, v in by.items():
                share = f"{100.0 * v['calls'] * v['us_per_call'] / total:.1f} %" if timed and total > 0 else "-"
                lines.append(f"| {r['scene']} | {n_label} | {status} | {100.0 * v['calls'] / calls:.1f} % | "
                             f"{v['samples']:.1f} | {_fmt(v.get('us_per_call'), 2)} | {share} |")
    return "\n".join(lines) + "\n"


def plot_cost(rows: Sequence[dict], path: Path) -> Path:
    """Log-log cost per agent-step against N on the Circle, one line an implementation."""
    fig = new_figure((6.4, 4.2), dpi=100)
    ax = fig.add_subplot(1, 1, 1)
    series: dict = {}
    for r in rows:
        if r.get("scene") != "circle" or r.get("us_per_agent_step") is None:
            continue
        label = r["impl"] + (f" ({r['driver']})" if r["impl"] == "vofleet-step" else "")
        series.setdefault(label, []).append((r["n"], r["us_per_agent_step"]))
    for label, points in sorted(series.items()):
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("robots N (dense Circle)")
    ax.set_ylabel("cost per agent-step (µs)")
    ax.set_title("Cost per agent-step against N (one core)")
    ax.grid(True, which="both", alpha=0.3)
    if series:
        ax.legend(fontsize="small")
    return save_png(fig, path)


def write_outputs(rows: Sequence[dict], command: str, seconds: float, md_path: Optional[Path],
                  json_path: Optional[Path], plot_path: Optional[Path], machine: Optional[dict] = None) -> list:
    machine = machine or machine_description()
    written = []
    if json_path is not None:
        clean = [{k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in r.items()}
                 for r in rows]
        written.append(write_atomic(json_path, json.dumps({"machine": machine, "command": command, "seconds": seconds,
                                                           "rows": clean}, indent=1) + "\n"))
    if md_path is not None:
        text = markdown(rows, machine, command, seconds)
        if plot_path is not None:
            try:
                rel = os.path.relpath(plot_path, md_path.parent)
            except ValueError:
                rel = str(plot_path)
            text += f"\n![cost per agent-step against N]({rel})\n"
        written.append(write_atomic(md_path, text))
    if plot_path is not None:
        written.append(plot_cost(rows, plot_path))
    return written


def parse_list(text: str, allowed: Optional[Iterable[str]] = None) -> list:
    items = [t.strip() for t in text.split(",") if t.strip()]
    if allowed is not None:
        allowed = list(allowed)
        bad = [t for t in items if t not in allowed]
        if bad:
            raise ValueError(f"unknown {', '.join(bad)} (choose from {', '.join(allowed)})")
    return items


def dataclass_row(scene: Scene) -> dict:
    """The scene's scalar parameters (for reports)."""
    return {f.name: getattr(scene, f.name) for f in dataclasses.fields(scene)
            if not isinstance(getattr(scene, f.name), np.ndarray)}


def main_bench(args: Any, argv: Sequence[str]) -> int:
    """The body of `vofleet bench` (python/vofleet/cli.py parses the arguments)."""
    if args.render:
        # The report and the plot again from the JSON of an earlier run (nothing is measured).
        data = json.loads(Path(args.render).read_text())
        md = Path(args.out_md) if args.out_md else None
        for path in write_outputs(data["rows"], data["command"], float(data.get("seconds", float("nan"))), md, None,
                                  Path(args.plot) if args.plot else None, machine=data["machine"]):
            print(f"wrote {path}")
        return 0
    impls = parse_list(args.impls, IMPLS)
    scenes = scenes_for(parse_list(args.scenes, SCENES), [int(s) for s in parse_list(args.sizes)],
                        args.crowd_n, args.seed, parse_list(args.reciprocity, _core.Reciprocity.__members__))
    exe = None
    if "vofleet-planner" in impls or "vofleet-step" in impls:
        if args.build_cpp and not args.cpp_bench:
            # Always (incrementally): an executable left from earlier sources would time old code.
            print("building benchmarks/vofleet_bench ...", file=sys.stderr, flush=True)
            exe = build_cpp_bench()
        else:
            exe = find_cpp_bench(args.cpp_bench)
            root = _checkout_root()
            stale = newer_sources(exe, root) if exe is not None and root is not None else []
            if stale:
                print(f"warning: {exe} is older than {len(stale)} source file(s) of this checkout "
                      f"({stale[0]}, ...): its rows time older code; --build-cpp rebuilds it", file=sys.stderr)
        if exe is None:
            print("note: benchmarks/vofleet_bench not found (use --build-cpp or --cpp-bench): no "
                  "vofleet-planner rows and no C++ loop", file=sys.stderr)
    if "vofleet-step" not in impls and "vofleet-planner" in impls:
        impls.append("vofleet-step")  # the planner rows come from the same C++ run
    started = time.perf_counter()
    rows = run_benchmark(scenes, impls, repeats=args.repeats, budget_s=args.budget_s, cpp_bench=exe)
    if "vofleet-planner" not in impls:
        rows = [r for r in rows if r.get("impl") != "vofleet-planner"]
    seconds = time.perf_counter() - started
    command = "vofleet bench " + " ".join(argv)
    md = Path(args.out_md) if args.out_md else None
    plot = Path(args.plot) if args.plot else None
    for path in write_outputs(rows, command.strip(), seconds, md, Path(args.json) if args.json else None, plot):
        print(f"wrote {path}")
    print(markdown(rows, machine_description(), command.strip(), seconds))
    return 0
