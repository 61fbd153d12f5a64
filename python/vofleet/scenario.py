"""Scenario files: load a YAML file or a plain dict, validate it, build the core's WorldConfig.

Every problem is reported as one line ``FILE: FIELD.PATH: what is wrong``, all of them at
once, in a :class:`ScenarioError` (a :class:`vofleet.ConfigError`, hence a ``ValueError``).
The format and its defaults are described in :mod:`vofleet.schema`; the file is read and its
fields checked by :mod:`vofleet.reader`, the scene built by :mod:`vofleet.world` and the
``sweep:`` section checked by :mod:`vofleet.sweep_spec`. A :class:`Scenario` runs through
:func:`vofleet.results.run_scenario`.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Optional, Union

from . import _core
from .reader import Reader, ScenarioError, describe, read_yaml
from .results import RunResult, run_scenario
from .sweep_spec import SweepSpec
from .world import build_world

__all__ = ["Scenario", "ScenarioError", "load_scenario", "read_yaml"]


@dataclass
class Scenario:
    """A validated scene: the core's WorldConfig plus where it came from."""

    name: str
    description: str
    source: str
    world: _core.WorldConfig
    data: dict = field(repr=False, default_factory=dict)

    @property
    def robot_names(self) -> list[str]:
        return [r.name for r in self.world.robots]

    def without_avoidance(self) -> "Scenario":
        """The same scene with every robot's preferred command sent to the wheels unfiltered."""
        world = copy.deepcopy(self.world)
        robots = list(world.robots)
        for robot in robots:
            robot.avoidance = False
        world.robots = robots
        return Scenario(self.name, self.description, self.source, world, self.data)

    def simulation(self) -> _core.Simulation:
        return _core.Simulation(self.world)

    def run(self, record: bool = True, progress: Optional[Any] = None,
            max_steps: Optional[int] = None) -> RunResult:
        """Runs the scene to its end (see :func:`vofleet.results.run_scenario`)."""
        return run_scenario(self, record=record, progress=progress, max_steps=max_steps)


def load_scenario(source: Union[str, Path, Mapping[str, Any]], name: Optional[str] = None) -> Scenario:
    """Loads and validates a scenario from a YAML file path or a plain dict.

    Raises :class:`ScenarioError` naming every problem (file, field path, value, expectation).
    """
    if isinstance(source, Mapping):
        label = name or "<dict>"
        data: Any = copy.deepcopy(dict(source))
        default_name = name or "scenario"
    else:
        label = str(source)
        data = read_yaml(source)
        default_name = Path(source).stem
    reader = Reader()
    world = build_world(reader, data)
    top = data if isinstance(data, dict) else {}
    scenario_name = top.get("name", default_name)
    if not isinstance(scenario_name, str) or not scenario_name:
        reader.error("name", f"must be a non-empty string, got {describe(scenario_name)}")
    elif not _usable_file_name(scenario_name):
        reader.error("name", "names the output files (NAME.json, NAME_snapshots.png, ...): at most 100 "
                             "characters, no path separator, control character or leading dot, got "
                             f"{describe(scenario_name)}")
    description = top.get("description", "")
    if not isinstance(description, str):
        reader.error("description", f"must be a string, got {describe(description)}")
    if "sweep" in top:
        try:
            SweepSpec.parse(top["sweep"], label)
        except ScenarioError as error:
            reader.problems.extend(error.problems)
    if not reader.problems and world is not None:
        try:
            world.validate()
        except _core.ConfigError as error:
            reader.error("", str(error))
    if reader.problems:
        raise ScenarioError(label, reader.problems)
    assert world is not None
    return Scenario(str(scenario_name), str(description), label, world, top)


def _usable_file_name(name: str) -> bool:
    return (len(name) <= 100 and not name.startswith(".") and name.strip() == name
            and not any(c in "/\\" or not c.isprintable() for c in name))
