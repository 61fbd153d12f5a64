"""The world node's simulation, from core types only (no ROS type in here).

It moves every robot by the command it was sent (the core's apply_limits and exact arc
integration), walks the humans (core Human), counts contacts and clearances with the core's
CollisionWorld, and keeps the same running sums as ``vofleet::Simulation`` so that
:meth:`WorldModel.result` gives a :class:`vofleet.results.RunResult` whose JSON is that of
``vofleet run``. The sums are bookkeeping, repeated here because the Simulation computes the
commands itself and can not be driven from outside.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from vofleet import _core
from vofleet.results import RunResult
from vofleet.scenario import Scenario

from .control import norm, role_of

__all__ = ["WorldModel", "Plan"]


@dataclass
class Plan:
    """What a robot's controller reported for the current step (for avoiding_s and samples)."""

    preferred: _core.Twist
    samples_evaluated: int = 0


@dataclass
class _Sums:
    sum_v: float = 0.0
    sum_w: float = 0.0
    sum_abs_w: float = 0.0
    distance: float = 0.0
    fe_sum: float = 0.0
    fe_sq: float = 0.0
    fe_max: float = 0.0
    fe_final: float = 0.0
    fe_count: int = 0
    avoiding_steps: int = 0
    samples: float = 0.0
    min_clearance: float = math.inf
    at_fault: list = field(default_factory=lambda: [0, 0, 0])  # robot_robot, robot_human, robot_static
    passive: list = field(default_factory=lambda: [0, 0, 0])
    # Stalls: the positions of the last stall window, as a ring; oscillation: signs of w.
    window: list = field(default_factory=list)
    window_next: int = 0
    window_filled: int = 0
    stalled: bool = False
    stalls: int = 0
    stalled_steps: int = 0
    last_w_sign: int = 0
    w_sign_changes: int = 0


@dataclass
class WorldModel:
    scenario: Scenario
    world: _core.WorldConfig = field(init=False)
    poses: list = field(init=False)
    commands: list = field(init=False)  # executed during the last step, per robot
    humans: list = field(init=False)
    roles: list = field(init=False)
    steps: int = 0
    time_s: float = 0.0
    state: _core.RunState = _core.RunState.running

    def __post_init__(self) -> None:
        self.world = self.scenario.world
        w = self.world
        n = len(w.robots)
        self.poses = [_core.Pose2(r.start.x, r.start.y, r.start.theta) for r in w.robots]
        self.commands = [_core.Twist() for _ in range(n)]
        self.humans = [_core.Human(h) for h in w.humans]
        self.roles = [role_of(w, i) for i in range(n)]
        names = {r.name: i for i, r in enumerate(w.robots)}
        self.leader = [names[r.leader] if r.leader else -1 for r in w.robots]
        # Observers of the goals: the same Pure Pursuit as the leader node's, used only for
        # the Simulation's "reached" (within goal_tolerance_m on the last segment).
        self._goals = [None if r.leader else _core.PurePursuit(r.path, r.pursuit) for r in w.robots]
        self.reached = [False] * n
        self.time_to_target: list[Optional[float]] = [None] * n
        self._all_reached_at = -1.0
        self._sums = [_Sums() for _ in range(n)]
        window_steps = int(max(1.0, round(w.stall_window_s / w.dt_s)))
        for s in self._sums:
            s.window = [np.zeros(2)] * window_steps
        self._previous_contacts: set = set()
        self.formation_error = [math.nan] * n
        self.collisions: Optional[_core.CollisionWorld] = None
        if w.check_collisions:
            self.collisions = _core.CollisionWorld([r.radius_m for r in w.robots], [h.radius_m for h in self.humans],
                                                   w.statics, w.clearance_range_m)
        self._update_formation_errors()
        self._check_collisions()

    @property
    def running(self) -> bool:
        return self.state == _core.RunState.running

    @property
    def dt_s(self) -> float:
        return self.world.dt_s

    def human_positions(self) -> np.ndarray:
        return np.array([h.position for h in self.humans]).reshape(-1, 2)

    def step(self, commands: Sequence[_core.Twist], plans: Sequence[Optional[Plan]] = ()) -> _core.RunState:
        """Moves everything by dt with these commands (one per robot) and updates the metrics."""
        if not self.running:
            return self.state
        w, dt = self.world, self.world.dt_s
        n = len(w.robots)
        plans = list(plans) + [None] * (n - len(plans))
        # The goals are checked on the state at the start of the step, as the Simulation does.
        for i, goal in enumerate(self._goals):
            if goal is None:
                continue
            if goal.update(self.poses[i], w.robots[i].drive).reached and not self.reached[i]:
                self.reached[i] = True
                self.time_to_target[i] = self.time_s
        for i, robot in enumerate(w.robots):
            # The base enforces its own limits whatever it is sent.
            cmd = _core.apply_limits(commands[i], self.commands[i], dt, robot.drive)
            self.commands[i] = cmd
            self.poses[i] = _core.integrate(self.poses[i], cmd, dt)
            s = self._sums[i]
            s.sum_v += cmd.v
            s.sum_w += cmd.w
            s.sum_abs_w += abs(cmd.w)
            s.distance += abs(cmd.v) * dt
            plan = plans[i]
            if plan is not None:
                s.samples += plan.samples_evaluated
                if abs(cmd.v - plan.preferred.v) > 1e-9 or abs(cmd.w - plan.preferred.w) > 1e-9:
                    s.avoiding_steps += 1
        for h in self.humans:
            h.step(dt)
        self.steps += 1
        self.time_s = self.steps * dt
        self._update_formation_errors()
        for i in range(n):
            if self.leader[i] < 0:
                continue
            s, e = self._sums[i], self.formation_error[i]
            s.fe_sum += e
            s.fe_sq += e * e
            s.fe_max = max(s.fe_max, e)
            s.fe_final = e
            s.fe_count += 1
        for i in range(n):
            self._watch_progress(i)
        self._check_collisions()
        all_reached = all(self.reached[i] for i in range(n) if self.leader[i] < 0)
        if all_reached and self._all_reached_at < 0.0:
            self._all_reached_at = self.time_s
        if all_reached and self.time_s - self._all_reached_at >= w.linger_s - 1e-9:
            self.state = _core.RunState.completed
        elif self.time_s >= w.time_limit_s - 1e-9:
            self.state = _core.RunState.time_limit
        return self.state

    def _update_formation_errors(self) -> None:
        for i, robot in enumerate(self.world.robots):
            if self.leader[i] < 0:
                self.formation_error[i] = math.nan
                continue
            slot = _core.slot_position(leader=self.poses[self.leader[i]], offset=robot.slot)
            self.formation_error[i] = norm(slot - self.poses[i].position())

    def _watch_progress(self, i: int) -> None:
        """Stalls and oscillation of robot i after a step, as the Simulation counts them."""
        w, s = self.world, self._sums[i]
        cmd = self.commands[i]
        sign = 1 if cmd.w > 1e-3 else (-1 if cmd.w < -1e-3 else 0)
        if sign != 0:
            if s.last_w_sign != 0 and sign != s.last_w_sign:
                s.w_sign_changes += 1
            s.last_w_sign = sign
        now = self.poses[i].position()
        then = s.window[s.window_next]  # the oldest entry once the ring is full
        s.window[s.window_next] = now
        s.window_next = (s.window_next + 1) % len(s.window)
        if s.window_filled < len(s.window):
            s.window_filled += 1
            return
        at_goal = self.reached[i] if self.leader[i] < 0 else self.formation_error[i] <= w.stall_distance_m
        stalled = not at_goal and norm(now - then) < w.stall_distance_m
        if stalled and not s.stalled:
            s.stalls += 1
        s.stalled = stalled
        s.stalled_steps += 1 if stalled else 0

    def _check_collisions(self) -> None:
        if self.collisions is None:
            return
        robots = np.array([p.position() for p in self.poses]).reshape(-1, 2)
        step = self.collisions.update(robots, self.human_positions())
        for s, c in zip(self._sums, step.robot_clearance_m):
            s.min_clearance = min(s.min_clearance, float(c))
        # A contact that begins (the pair was not in contact at the last update) is the fault of
        # each robot in it that was moving; one standing still was run into (passive).
        contacts = {(int(c.kind), c.robot, c.other) for c in step.contacts}
        for kind, robot, other in sorted(contacts - self._previous_contacts):
            for i in (robot, other) if kind == int(_core.ContactClass.robot_robot) else (robot,):
                moving = abs(self.commands[i].v) > self.world.moving_threshold_mps
                (self._sums[i].at_fault if moving else self._sums[i].passive)[kind] += 1
        self._previous_contacts = contacts

    def metrics(self) -> _core.RunMetrics:
        w = self.world
        steps = max(1.0, float(self.steps))
        robots = []
        samples_total = 0.0
        episodes = self.collisions.robot_episodes if self.collisions else None
        in_contact = self.collisions.robot_steps_in_contact if self.collisions else None
        at_fault, passive, stalls = [0, 0, 0], [0, 0, 0], 0
        for i, robot in enumerate(w.robots):
            s = self._sums[i]
            at_fault = [a + b for a, b in zip(at_fault, s.at_fault)]
            passive = [a + b for a, b in zip(passive, s.passive)]
            stalls += s.stalls
            fe = None
            if self.leader[i] >= 0 and s.fe_count > 0:
                fe = _core.FormationErrorStats(s.fe_sum / s.fe_count, math.sqrt(s.fe_sq / s.fe_count), s.fe_max,
                                               s.fe_final)
            mean_samples = s.samples / steps
            samples_total += mean_samples
            robots.append(_core.RobotMetrics(
                name=robot.name, role=self.roles[i], mean_v=s.sum_v / steps, mean_w=s.sum_w / steps,
                mean_abs_w=s.sum_abs_w / steps, distance_m=s.distance, time_to_target_s=self.time_to_target[i],
                formation_error=fe, collisions=episodes[i] if episodes else _core.CollisionCounts(),
                steps_in_contact=in_contact[i] if in_contact else 0, min_clearance_m=s.min_clearance,
                avoiding_s=s.avoiding_steps * w.dt_s, mean_samples_evaluated=mean_samples))
            robots[-1].at_fault = _core.CollisionCounts(*s.at_fault)
            robots[-1].passive = _core.CollisionCounts(*s.passive)
            robots[-1].stalls = s.stalls
            robots[-1].stalled_s = s.stalled_steps * w.dt_s
            robots[-1].w_sign_changes_per_min = s.w_sign_changes / (self.time_s / 60.0) if self.time_s > 0 else 0.0
        metrics = _core.RunMetrics(
            dt_s=w.dt_s, duration_s=self.time_s, steps=self.steps, completed=self.state == _core.RunState.completed,
            robots=robots, collisions=self.collisions.episodes if self.collisions else _core.CollisionCounts(),
            steps_in_contact=self.collisions.steps_in_contact if self.collisions else 0,
            min_clearance_m=min((s.min_clearance for s in self._sums), default=math.inf),
            mean_samples_evaluated=samples_total / max(1, len(w.robots)))
        metrics.at_fault = _core.CollisionCounts(*at_fault)
        metrics.passive = _core.CollisionCounts(*passive)
        metrics.stalls = stalls
        return metrics

    def result(self) -> RunResult:
        """The run as ``vofleet run`` reports it (RunResult.to_json is its JSON)."""
        return RunResult(self.scenario, self.metrics(), _core.Recording(), self.state.name,
                         avoidance=all(r.avoidance for r in self.world.robots))
