"""The implementations of `vofleet bench` driven from Python, each timed by one loop.

Every implementation is a :class:`TimedRun`, one repeat of it on a scene that makes a step at
a time and measures its own clocks; :func:`time_repeats` steps it until it is over, out of
steps or out of time, repeat after repeat. Each ``run_*`` returns a list of rows (dicts);
budgets are in seconds. The outcome of every peer (arrivals, overlaps, the least distance) comes
from the same ground truth, vofleet's FCL world (:class:`Outcome`).
"""

from __future__ import annotations

import math
import statistics
import sys
import time
from dataclasses import dataclass
from typing import Any, Callable, Optional

import numpy as np

from .. import _core
from .numpy_vo import NumpyVo, nearest
from .scenes import ARRIVAL_FACTOR, GOAL_TOLERANCE_M, Scene, float_text, static_obstacles, world_config

__all__ = ["last_arrival", "Outcome", "TimedRun", "Timing", "time_repeats", "run_vofleet_python", "binding_cost_us", "run_pyrvo",
           "run_navground", "run_numpy"]


# --------------------------------------------------------------------------------------------
# Ground truth and outcomes, the same for every implementation


def last_arrival(arrival_steps: np.ndarray) -> Optional[int]:
    """The step of the last robot home of those that arrived (negative: not arrived); None when
    none did."""
    arrived = np.asarray(arrival_steps)[np.asarray(arrival_steps) >= 0]
    return int(arrived.max()) if arrived.size else None


def home_at_end(scene: Scene, positions: np.ndarray) -> int:
    """Robots within their radius of their goal at `positions` (where the run ended): an
    arrival counts the first time a robot was home, this whether it stayed there."""
    delta = scene.goals - np.asarray(positions, dtype=float)[:, :2]
    return int((np.hypot(delta[:, 0], delta[:, 1]) <= scene.radius_m).sum())


class Outcome:
    """Arrivals, overlaps and the least distance of a run, from vofleet's FCL world."""

    def __init__(self, scene: Scene, check_collisions: bool = True) -> None:
        self.scene = scene
        self.world = (_core.CollisionWorld([scene.radius_m] * scene.n, [scene.human_radius_m] * scene.humans,
                                           static_obstacles(scene), clearance_range_m=2.0)
                      if check_collisions else None)
        self.arrival_step = np.full(scene.n, -1, dtype=np.int64)
        self.steps = 0
        self.positions = scene.starts[:, :2].copy()

    def update(self, positions: np.ndarray, human_positions: np.ndarray, arrived: np.ndarray) -> None:
        self.steps += 1
        self.positions = np.asarray(positions, dtype=float)
        new = arrived & (self.arrival_step < 0)
        self.arrival_step[new] = self.steps
        if self.world is not None:
            self.world.update(np.ascontiguousarray(positions, dtype=float),
                              np.ascontiguousarray(human_positions, dtype=float).reshape(-1, 2))

    def row(self) -> dict:
        ff = self.scene.free_flight()
        arrived = self.arrival_step >= 0
        in_time = arrived & (self.arrival_step <= ARRIVAL_FACTOR * ff)
        row = {"arrived": int(arrived.sum()), "arrived_in_time": int(in_time.sum()),
               "home_at_end": home_at_end(self.scene, self.positions), "steps": int(self.steps),
               "last_arrival_steps": last_arrival(self.arrival_step),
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
# The timing loop, the same for every implementation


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


class TimedRun:
    """One repeat of an implementation on a scene, stepped by :func:`time_repeats`.

    ``seconds[c]`` is the time clock c measured over the steps so far: what the implementation
    times of a step (its planner alone, say) and, for some, more of it (the whole step).
    """

    def __init__(self, clocks: int = 1) -> None:
        self.seconds = [0.0] * clocks

    def step(self) -> bool:
        """Makes one step; True when the run is over after it."""
        raise NotImplementedError

    def outcome(self, steps: int) -> dict:
        """Arrivals, overlaps, the least distance and so on of the run after `steps` steps."""
        raise NotImplementedError


@dataclass
class Timing:
    """What :func:`time_repeats` measured."""

    us_per_agent_step: list[float]  # one a clock: the median over the repeats (µs per agent-step)
    repeats: int  # the repeats made
    outcome: Any  # the first repeat's dict; None when no repeat was made (repeats < 1)


def time_repeats(scene: Scene, label: str, budget_s: float, repeats: int, limit: int,
                 start: Callable[[bool], TimedRun]) -> Timing:
    """Up to `repeats` runs of ``start(first)``, each stepped until it is over, `limit` steps or
    `budget_s` of wall time; a run cut short by its budget is the last one. `first` is True for
    the first repeat, whose outcome is kept (the others need not record one)."""
    costs: list[list[float]] = []
    outcome: Optional[dict] = None
    for rep in range(repeats):
        run = start(rep == 0)
        budget = _Budget(budget_s)
        steps = 0
        while steps < limit and not budget.over():
            over = run.step()
            steps += 1
            if steps % _report_every(limit) == 0:
                _progress(label, steps, limit)
            if over:
                break
        costs.append([seconds / (scene.n * max(1, steps)) * 1e6 for seconds in run.seconds])
        if rep == 0:
            outcome = run.outcome(steps)
        if budget.over():
            break
    return Timing([statistics.median(clock) for clock in zip(*costs)], len(costs), outcome)


class _GroundTruthRun(TimedRun):
    """A run whose outcome is the ground truth (:class:`Outcome`) of the positions it records:
    the peers' and the NumPy reference's, whose own worlds do not count contacts."""

    def __init__(self, scene: Scene, first: bool, clocks: int = 1) -> None:
        super().__init__(clocks)
        self.scene = scene
        self.record = Outcome(scene) if first else None

    def outcome(self, steps: int) -> dict:
        assert self.record is not None
        return self.record.row()


# --------------------------------------------------------------------------------------------
# vofleet, driven from Python


class _VofleetRun(TimedRun):
    """vofleet-step, one Python call per step."""

    def __init__(self, scene: Scene) -> None:
        super().__init__()
        self.scene = scene
        self.sim = _core.Simulation(world_config(scene))

    def step(self) -> bool:
        t0 = time.perf_counter()
        state = self.sim.step(1)
        self.seconds[0] += time.perf_counter() - t0
        return state != _core.RunState.running

    def outcome(self, steps: int) -> dict:
        return _vofleet_outcome(self.scene, self.sim, steps)


def run_vofleet_python(scene: Scene, budget_s: float, repeats: int, steps: Optional[int] = None) -> list:
    """vofleet-step driven from Python: one call per step, then one call for the same steps.
    `steps` (the C++ run's length) replaces the scene's step limit when given."""
    limit = scene.step_limit() if steps is None else steps
    rows = []
    timing = time_repeats(scene, f"{scene.label} vofleet-step (python-step)", budget_s, repeats, limit,
                          lambda first: _VofleetRun(scene))
    outcome_row = timing.outcome
    rows.append({**outcome_row, "impl": "vofleet-step", "driver": "python-step",
                 "us_per_agent_step": timing.us_per_agent_step[0], "repeats": timing.repeats})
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
    arrival = np.full(scene.n, -1)
    for i, robot in enumerate(metrics.robots):
        t = robot.time_to_target_s
        if t is not None:
            arrived += 1
            arrival[i] = round(t / scene.dt)
            in_time += int(arrival[i] <= ARRIVAL_FACTOR * ff[i])
    clearance = metrics.min_clearance_m
    oscillation = [r.w_sign_changes_per_min for r in metrics.robots]
    positions = np.array([[r.pose.x, r.pose.y] for r in sim.robots])
    return {"arrived": arrived, "arrived_in_time": in_time, "home_at_end": home_at_end(scene, positions),
            "steps": int(steps), "last_arrival_steps": last_arrival(arrival),
            "completed": bool(metrics.completed), "sum_radii": scene.sum_radii_m,
            "w_sign_changes_per_min": statistics.mean(oscillation) if oscillation else None,
            "min_distance": clearance + scene.sum_radii_m if math.isfinite(clearance) else None,
            "overlaps": int(metrics.collisions.total()), "overlaps_robot_robot": int(metrics.collisions.robot_robot),
            "overlaps_robot_human": int(metrics.collisions.robot_human),
            "overlaps_at_fault": int(metrics.at_fault.total())}


# --------------------------------------------------------------------------------------------
# The peers: RVO2's ORCA (pyrvo), navground's ORCA and HRVO


def _pref_towards(goal_delta: np.ndarray, v_max: float, dt: float) -> np.ndarray:
    """RVO2's Circle preferred velocity: towards the goal, at most v_max, not overshooting."""
    dist = np.hypot(goal_delta[:, 0], goal_delta[:, 1])
    speed = np.minimum(v_max, dist / dt)
    with np.errstate(invalid="ignore", divide="ignore"):
        pref = goal_delta * np.where(dist > 0, speed / dist, 0.0)[:, None]
    return pref


class _PyrvoRun(_GroundTruthRun):
    """pyrvo-orca: clock 0 times do_step alone, clock 1 the whole Python loop."""

    def __init__(self, scene: Scene, first: bool) -> None:
        import pyrvo  # optional: vofleet[bench]

        super().__init__(scene, first, clocks=2)
        self.sim = sim = pyrvo.RVOSimulator(scene.dt, scene.neighbour_range_m, scene.max_neighbours, scene.horizon_s,
                                            scene.horizon_s, scene.radius_m, scene.v_max_mps)
        for x, y, _ in scene.starts:
            sim.add_agent((float(x), float(y)))
        self.humans = []
        for k in range(scene.humans):
            h = sim.add_agent(tuple(float(c) for c in scene.human_starts[k]))
            sim.set_agent_radius(h, scene.human_radius_m)
            sim.set_agent_max_neighbors(h, 0)  # humans do not avoid
            sim.set_agent_max_speed(h, float(np.hypot(*scene.human_velocities[k])) + 1e-9)
            self.humans.append(h)
        for wall in static_obstacles(scene):  # (a box's corners, counter-clockwise, as RVO2 wants them)
            sim.add_obstacle([tuple(float(c) for c in corner) for corner in wall.vertices])
        if len(scene.obstacles):
            sim.process_obstacles()
        self.arrived = np.zeros(scene.n, dtype=bool)
        self.positions = scene.starts[:, :2].copy()

    def step(self) -> bool:
        scene, sim, humans, arrived = self.scene, self.sim, self.humans, self.arrived
        t0 = time.perf_counter()
        delta = scene.goals - self.positions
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
        positions = self.positions = np.array([sim.get_agent_position(i).to_tuple() for i in range(scene.n)])
        t3 = time.perf_counter()
        self.seconds[0] += t2 - t1
        self.seconds[1] += (t1 - t0) + (t2 - t1) + (t3 - t2)
        if self.record is not None:
            hp = np.array([sim.get_agent_position(h).to_tuple() for h in humans]).reshape(-1, 2)
            self.record.update(positions, hp, np.hypot(*(scene.goals - positions).T) <= GOAL_TOLERANCE_M)
        # Every robot was at its goal at the start of this step.
        return bool(arrived.all())


def run_pyrvo(scene: Scene, budget_s: float, repeats: int) -> list:
    timing = time_repeats(scene, f"{scene.label} pyrvo-orca", budget_s, repeats, scene.step_limit(),
                          lambda first: _PyrvoRun(scene, first))
    return [{**timing.outcome, "impl": "pyrvo-orca", "driver": "cpp",
             "us_per_agent_step": timing.us_per_agent_step[0],
             "us_per_agent_step_python_loop": timing.us_per_agent_step[1], "repeats": timing.repeats}]


def _navground_world(scene: Scene, behavior: str) -> Any:
    import navground.sim as nsim  # optional: vofleet[bench]

    agents = []
    f = float_text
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
    walls = []
    for wall in static_obstacles(scene):
        corners = wall.vertices
        for a, b in zip(corners, np.roll(corners, -1, axis=0)):
            walls.append(f"  - line: [[{f(a[0])}, {f(a[1])}], [{f(b[0])}, {f(b[1])}]]")
    return nsim.load_world(("walls:\n" + "\n".join(walls) + "\n" if walls else "") + "agents:\n" + "\n".join(agents))


class _NavgroundRun(_GroundTruthRun):
    """navground-orca or navground-hrvo: world.update timed alone."""

    def __init__(self, scene: Scene, behavior: str, first: bool) -> None:
        super().__init__(scene, first)
        self.world = _navground_world(scene, behavior)
        agents = list(self.world.agents)
        self.robots, self.humans = agents[:scene.n], agents[scene.n:]

    def step(self) -> bool:
        t0 = time.perf_counter()
        self.world.update(self.scene.dt)
        self.seconds[0] += time.perf_counter() - t0
        positions = np.array([a.position for a in self.robots], dtype=float)
        arrived = np.array([a.task.done() for a in self.robots], dtype=bool)
        if self.record is not None:
            hp = np.array([a.position for a in self.humans], dtype=float).reshape(-1, 2)
            self.record.update(positions, hp, arrived)
        return bool(arrived.all())


def run_navground(scene: Scene, behavior: str, budget_s: float, repeats: int) -> list:
    impl = f"navground-{behavior.lower()}"
    timing = time_repeats(scene, f"{scene.label} {impl}", budget_s, repeats, scene.step_limit(),
                          lambda first: _NavgroundRun(scene, behavior, first))
    return [{**timing.outcome, "impl": impl, "driver": "python-step",
             "us_per_agent_step": timing.us_per_agent_step[0], "repeats": timing.repeats}]


# --------------------------------------------------------------------------------------------
# The NumPy reference


class _NumpyRun(_GroundTruthRun):
    """numpy: clock 0 times the VO alone, clock 1 the whole step (Pure Pursuit, neighbour search,
    VO, integration)."""

    lookahead, time_constant = 1.0, 1.0

    def __init__(self, scene: Scene, vo: NumpyVo, first: bool) -> None:
        super().__init__(scene, first, clocks=2)
        self.vo = vo
        self.pos = scene.starts[:, :2].copy()
        self.theta = scene.starts[:, 2].copy()
        self.cmd = np.zeros((scene.n, 2))
        self.hpos = scene.human_starts.copy()
        self.radii = np.concatenate([np.full(scene.n, scene.radius_m), np.full(scene.humans, scene.human_radius_m)])
        self.arrived = np.zeros(scene.n, dtype=bool)

    def step(self) -> bool:
        scene, arrived, radii = self.scene, self.arrived, self.radii
        pos, theta, cmd, hpos = self.pos, self.theta, self.cmd, self.hpos
        lookahead, time_constant = self.lookahead, self.time_constant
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
        idx, mask = nearest(everyone, radii, scene.n, scene.max_neighbours, scene.neighbour_range_m)
        t1 = time.perf_counter()
        cmd = self.vo.plan(pos, theta, pref, target, everyone[idx], velocities[idx], radii[idx], mask)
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
        self.seconds[1] += time.perf_counter() - t0
        self.seconds[0] += t2 - t1
        self.pos, self.theta, self.cmd, self.hpos = pos, theta, cmd, hpos
        if self.record is not None:
            self.record.update(pos, hpos, np.hypot(*(scene.goals - pos).T) <= GOAL_TOLERANCE_M)
        # Every robot was at its goal at the start of this step.
        return bool(arrived.all())


def run_numpy(scene: Scene, budget_s: float, repeats: int) -> list:
    vo = NumpyVo(scene)
    timing = time_repeats(scene, f"{scene.label} numpy", budget_s, repeats, scene.step_limit(),
                          lambda first: _NumpyRun(scene, vo, first))
    return [{**timing.outcome, "impl": "numpy", "driver": "python-step",
             "us_per_agent_step": timing.us_per_agent_step[0],
             "us_per_agent_step_whole_step": timing.us_per_agent_step[1], "repeats": timing.repeats}]
