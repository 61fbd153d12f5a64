"""The world node's simulation, from core types only (no ROS type in here).

One ``vofleet.Simulation`` of the scenario's WorldConfig, driven from outside with
``Simulation.step_external``: the commands are those the world node received on cmd_vel, and
the Simulation applies the drive's limits, moves the robots and humans, counts collisions and
keeps every metric exactly as ``step()`` does. :meth:`WorldModel.result` is therefore the
:class:`vofleet.results.RunResult` of ``vofleet run``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from vofleet import _core
from vofleet.results import RunResult
from vofleet.scenario import Scenario

__all__ = ["WorldModel", "Plan"]


@dataclass
class Plan:
    """What a robot's controller reported for the current step (its controller_state)."""

    preferred: _core.Twist
    samples_evaluated: int = 0
    status: _core.PlanStatus = _core.PlanStatus.free


class WorldModel:
    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        self.world = scenario.world
        self.sim = _core.Simulation(self.world)
        self.roles = list(self.sim.roles)
        # Copies of the Simulation's clock and state, updated after each step: the node's
        # callback threads read them while step_external runs without the GIL.
        self.steps = 0
        self.time_s = 0.0
        self.state = self.sim.state

    @property
    def running(self) -> bool:
        return self.state == _core.RunState.running

    @property
    def dt_s(self) -> float:
        return self.world.dt_s

    @property
    def poses(self) -> list:
        return [r.pose for r in self.sim.robots]

    @property
    def commands(self) -> list:
        """What each robot executed during the last step (within its drive's limits)."""
        return [r.command for r in self.sim.robots]

    @property
    def humans(self) -> list:
        return self.sim.humans

    def human_positions(self) -> np.ndarray:
        return np.array([h.position for h in self.humans]).reshape(-1, 2)

    def step(self, commands: Sequence[_core.Twist], plans: Sequence[Optional[Plan]] = ()) -> _core.RunState:
        """Moves everything by dt with these commands (one per robot; a missing or non-finite one
        is a stop) and updates the metrics. A robot without a report of its controller (plan
        None) counts as not avoiding: its preferred command is taken to be the one it sent."""
        plans = list(plans)
        external = []
        for i, command in enumerate(commands):
            plan = plans[i] if i < len(plans) else None
            if plan is None:
                external.append(_core.ExternalCommand(command=command, preferred=command))
            else:
                external.append(_core.ExternalCommand(command=command, preferred=plan.preferred, status=plan.status,
                                                      samples_evaluated=int(plan.samples_evaluated)))
        self.state = self.sim.step_external(external)
        self.steps = int(self.sim.step_count)
        self.time_s = self.sim.time_s
        return self.state

    def result(self) -> RunResult:
        """The run as ``vofleet run`` reports it (RunResult.to_json is its JSON)."""
        return RunResult(self.scenario, self.sim.metrics(), self.sim.recording, self.state.name,
                         avoidance=all(r.avoidance for r in self.world.robots),
                         reshapes=tuple(self.sim.reshape_events))
