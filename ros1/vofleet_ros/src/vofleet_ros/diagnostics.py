"""A controller's health on ``/diagnostics`` (diagnostic_msgs/DiagnosticArray), once a second.

One status per controller, named ``<robot>/<role>: vofleet controller`` (diagnostic_updater puts
the node's name first), hardware id the robot's name, with
what happened since the last report: the ticks by planner status (FREE .. BRAKING, STOPPED),
the loop's period and jitter (ms: mean, and the largest deviation from the nominal period),
the cost of one update (ms: mean and largest), and the age of each input (s; ``never`` when
not heard yet). The level: ERROR while the node stops for a stale or missing input (its own
odometry, its leader), WARN while a leader waits for a path or the planner found nothing
admissible in more than half of the ticks, OK otherwise. The period is
``~diagnostic_period`` (s, default 1), as for every node that uses diagnostic_updater.
"""

from __future__ import annotations

import threading
from typing import Callable, Optional

import diagnostic_updater
from diagnostic_msgs.msg import DiagnosticStatus

from vofleet_ros.msg import ControllerState

__all__ = ["ControllerDiagnostics"]

_STATUS_NAMES = {ControllerState.FREE: "free", ControllerState.AVOIDING: "avoiding",
                 ControllerState.NO_ADMISSIBLE: "no_admissible", ControllerState.INVALID_INPUT: "invalid_input",
                 ControllerState.BRAKING: "braking", ControllerState.STOPPED: "stopped"}


class ControllerDiagnostics:
    """Collects a controller's ticks between two reports, and reports them."""

    def __init__(self, robot: str, role: str, period_s: float,
                 input_ages: Callable[[], list[tuple[str, Optional[float]]]]) -> None:
        self.period_s = period_s
        self.input_ages = input_ages
        self._lock = threading.Lock()
        self._reset()
        self.problem = ""  # why the node stops (ERROR), or waits (WARN, waiting=True)
        self.waiting = False
        self.updater = diagnostic_updater.Updater()
        self.updater.setHardwareID(robot)
        self.updater.add("vofleet controller", self._report)

    def _reset(self) -> None:
        self.counts = {name: 0 for name in _STATUS_NAMES.values()}
        self.ticks = 0
        self.intervals: list[float] = []
        self.costs: list[float] = []
        self._last_tick: Optional[float] = None

    def tick(self, now_s: float, status: int, cost_s: Optional[float] = None) -> None:
        """A tick at ROS time ``now_s`` with the planner's or the node's ``status``, and what the
        update cost (s of wall time; None: the node stopped without one)."""
        with self._lock:
            self.ticks += 1
            self.counts[_STATUS_NAMES.get(status, "stopped")] += 1
            if cost_s is not None:
                self.costs.append(cost_s)
            if self._last_tick is not None:
                self.intervals.append(now_s - self._last_tick)
            self._last_tick = now_s

    def set_state(self, problem: str, waiting: bool = False) -> None:
        self.problem, self.waiting = problem, waiting

    def update(self) -> None:
        """Publishes when the period is over (call it often: each tick and while waiting)."""
        self.updater.update()

    def _report(self, stat):
        with self._lock:
            counts, ticks, intervals, costs = dict(self.counts), self.ticks, self.intervals, self.costs
            last = self._last_tick
            self._reset()
            self._last_tick = last
        if self.problem and not self.waiting:
            stat.summary(DiagnosticStatus.ERROR, self.problem)
        elif self.problem:
            stat.summary(DiagnosticStatus.WARN, self.problem)
        elif ticks == 0:
            stat.summary(DiagnosticStatus.WARN, "no control tick since the last report")
        elif counts["no_admissible"] > ticks / 2:
            stat.summary(DiagnosticStatus.WARN, f"nothing admissible in {counts['no_admissible']} of {ticks} ticks")
        else:
            stat.summary(DiagnosticStatus.OK, "controlling")
        stat.add("ticks", str(ticks))
        for name, count in counts.items():
            stat.add(f"ticks {name}", str(count))
        nominal_ms = 1e3 * self.period_s
        stat.add("period nominal (ms)", f"{nominal_ms:.1f}")
        if intervals:
            stat.add("period mean (ms)", f"{1e3 * sum(intervals) / len(intervals):.1f}")
            stat.add("period jitter max (ms)", f"{max(abs(1e3 * i - nominal_ms) for i in intervals):.1f}")
        if costs:
            stat.add("update mean (ms)", f"{1e3 * sum(costs) / len(costs):.3f}")
            stat.add("update max (ms)", f"{1e3 * max(costs):.3f}")
        for name, age in self.input_ages():
            stat.add(f"age {name} (s)", "never" if age is None else f"{age:.3f}")
        return stat
