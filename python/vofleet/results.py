"""Running a scenario and what comes out of it: metrics, time series, JSON, a Table II."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional, Protocol, Union

import numpy as np

from . import _core
from .files import write_atomic

__all__ = ["RunResult", "RunnableScenario", "run_scenario", "format_table", "json_value"]


class RunnableScenario(Protocol):
    """What a run and its result need of a scenario; :class:`vofleet.scenario.Scenario` is one.

    vofleet.scenario builds on this module (Scenario.run), so this module names no class of it.
    """

    name: str
    source: str
    world: _core.WorldConfig

    @property
    def robot_names(self) -> list[str]: ...


def json_value(value: Any) -> Any:
    """`value` with every non-finite float as None (JSON has no inf or nan), at every depth."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: json_value(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_value(v) for v in value]
    return value


def _reshape_dict(event: Any, world: Any) -> dict:
    formation = world.formations[event.formation]
    return {"time_s": event.time_s, "formation": event.formation, "leader": formation.leader,
            "from": formation.shapes[event.from_shape].kind.name, "to": formation.shapes[event.to_shape].kind.name,
            "from_shape": event.from_shape, "to_shape": event.to_shape, "corridor_width_m": event.corridor_width_m}


@dataclass
class RunResult:
    """One run: the scenario, the core's metrics and recording, and the final state."""

    scenario: RunnableScenario
    metrics: Any  # _core.RunMetrics
    recording: Any  # _core.Recording
    state: str
    avoidance: bool = True
    reshapes: tuple = ()  # _core.ReshapeEvent of each shape change, in time order

    def robot(self, name: str) -> Any:
        for r in self.metrics.robots:
            if r.name == name:
                return r
        raise KeyError(name)

    def series(self, name: str) -> Any:
        """The time series (a RobotSeries of numpy arrays) of the robot called `name`."""
        return self.recording.robots[self.scenario.robot_names.index(name)]

    def to_dict(self) -> dict:
        """The run as JSON values, in the one shape documented in docs/results.md: the scenario and
        how the run ended, then the core's metrics as RunMetrics.to_dict() gives them (names
        with their units), the reshape events, the version. Non-finite numbers are None."""
        out: dict[str, Any] = {
            "scenario": self.scenario.name,
            "source": self.scenario.source,
            "avoidance": self.avoidance,
            "state": self.state,
        }
        out.update(self.metrics.to_dict())
        out["reshape_events"] = [_reshape_dict(e, self.scenario.world) for e in self.reshapes]
        out["version"] = _core.__version__
        return json_value(out)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2, allow_nan=False) + "\n"

    def write_json(self, path: Union[str, Path]) -> Path:
        return write_atomic(path, self.to_json())

    def table(self) -> str:
        return format_table(self.to_dict())


def run_scenario(scenario: RunnableScenario, record: bool = True,
                 progress: Optional[Callable[[float, float], None]] = None,
                 chunk_steps: int = 100, max_steps: Optional[int] = None) -> RunResult:
    """Runs a scenario to its end in the C++ core.

    With `progress`, the run advances `chunk_steps` steps per call into the core and reports
    (simulated time, time limit) between chunks; without it, one call runs it all. With
    `max_steps`, the run stops after that many steps at the latest (its state is then
    ``running`` if it had not ended).
    """
    if max_steps is not None and max_steps < 0:
        raise ValueError(f"max_steps: must be >= 0, got {max_steps}")
    world = scenario.world
    if world.record != record:
        world = _copy_world(world, record=record)
    sim = _core.Simulation(world)
    if progress is None and max_steps is None:
        sim.run()
    else:
        left = math.inf if max_steps is None else max_steps
        while left > 0 and sim.state == _core.RunState.running:
            chunk = int(min(chunk_steps, left))
            sim.step(chunk)
            left -= chunk
            if progress is not None:
                progress(sim.time_s, world.time_limit_s)
    return RunResult(scenario, sim.metrics(), sim.recording, sim.state.name,
                     avoidance=all(r.avoidance for r in world.robots), reshapes=tuple(sim.reshape_events))


def _copy_world(world: Any, record: bool) -> Any:
    import copy

    w = copy.deepcopy(world)
    w.record = record
    return w


def _fmt(x: Optional[float], digits: int = 3) -> str:
    if x is None:
        return "-"
    return f"{x:.{digits}f}"


def format_table(run: dict) -> str:
    """A table shaped like the paper's Table II: one column per robot."""
    robots = run["robots"]
    rows = [
        ("Mean linear velocity (m/s)", [_fmt(r["mean_v"]) for r in robots]),
        ("Mean angular velocity (rad/s)", [_fmt(r["mean_w"]) for r in robots]),
        ("Distance (m)", [_fmt(r["distance_m"]) for r in robots]),
        ("Time to target (s)", [_fmt(r["time_to_target_s"], 1) for r in robots]),
        ("Formation error, mean (m)", [_fmt(r["formation_error"]["mean"]) if r["formation_error"] else "-"
                                       for r in robots]),
        ("Formation error, RMS / max (m)", [
            f"{r['formation_error']['rms']:.3f} / {r['formation_error']['max']:.3f}" if r["formation_error"] else "-"
            for r in robots]),
        ("Collisions", [str(r["collisions"]["total"]) for r in robots]),
        ("Min clearance (m)", [_fmt(r["min_clearance_m"]) for r in robots]),
        ("Avoiding (s)", [_fmt(r["avoiding_s"], 1) for r in robots]),
        ("Max |dv/dt| (m/s^2)", [_fmt(r.get("max_linear_accel_mps2"), 2) for r in robots]),
        ("Max |dw/dt| (rad/s^2)", [_fmt(r.get("max_angular_accel_radps2"), 2) for r in robots]),
        ("Steps over accel limits", [str(r.get("accel_limit_violations", "-")) for r in robots]),
    ]
    header = [""] + [f"{r['name']} ({r['role']})" for r in robots]
    widths = [max(len(header[0]), *(len(label) for label, _ in rows))]
    for j in range(len(robots)):
        widths.append(max(len(header[j + 1]), *(len(vals[j]) for _, vals in rows)))
    lines = ["  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(header, widths)))]
    lines.append("  ".join("-" * w for w in widths))
    for label, vals in rows:
        lines.append("  ".join([label.ljust(widths[0])] + [v.rjust(w) for v, w in zip(vals, widths[1:])]))
    c = run["collisions"]
    lines.append("")
    lines.append(f"{run['scenario']}: {run['state']} after {run['duration_s']:.1f} s; collisions: "
                 f"{c['total']} (robot-robot {c['robot_robot']}, robot-human {c['robot_human']}, "
                 f"robot-static {c['robot_static']}); min clearance {_fmt(run['min_clearance_m'])} m")
    for e in run.get("reshape_events", []):
        lines.append(f"reshape at {e['time_s']:.1f} s: {e['leader']}'s formation {e['from']} -> {e['to']} "
                     f"(corridor {_fmt(e['corridor_width_m'], 2)} m)")
    return "\n".join(lines)


def series_arrays(result: RunResult) -> dict[str, np.ndarray]:
    """All time series as a flat dict of arrays (for .npz files)."""
    out: dict[str, np.ndarray] = {"t": np.asarray(result.recording.t)}
    for name, s in zip(result.scenario.robot_names, result.recording.robots):
        for key in ("x", "y", "theta", "v", "w", "v_preferred", "w_preferred", "target_x", "target_y",
                    "formation_error", "status", "samples_evaluated"):
            out[f"{name}.{key}"] = np.asarray(getattr(s, key))
    return out
