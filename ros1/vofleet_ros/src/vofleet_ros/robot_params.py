"""A controller's robot from the parameter server, from its scenario file, or both.

The robot's own keys are the scenario format's (docs/scenarios.md), as private parameters:
``~radius_m``, ``~avoidance``, ``~speed_spread``, for a follower ``~leader`` and ``~slot/*``
(``distance_m``, ``angle_deg``, ``side`` or ``forward_m``, ``left_m``), and the sections
``~drive/*``, ``~pursuit/*``, ``~tracker/*``, ``~vo/*``, ``~detour/*``, ``~leader_slowdown/*``,
with the format's names, units, defaults and checks: they are read by the same reader
(:mod:`vofleet.world`), and a problem is reported as ``~drive/v_max_mps: ...``.

With ``~scenario`` the robot is the file's, and what the server gives replaces the file's value
of that key. Without it the robot is built from the server alone; the other robots it avoids
and reads the odometry of are ``~robots`` (names, or ``{name, radius_m}``; a bare name has
this robot's radius), a follower's leader is added to them, and a leader's followers (whose
formation errors slow it down, ``leader_slowdown``) are ``~followers``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any, Optional

import rosgraph.names
from vofleet import _core, schema
from vofleet.scenario import Scenario, ScenarioError, load_scenario

from .params import BadInput

__all__ = ["ROBOT_KEYS", "FLEET_KEYS", "RobotSetup", "robot_setup", "server_label"]

#: The scenario format's keys of a robot that the server may give (besides its name).
ROBOT_SCALARS = tuple(f.key for f in schema.ROBOT.fields if f.key != "name")
ROBOT_SECTIONS = tuple(s.name for s in schema.ROBOT_SECTIONS)
ROBOT_KEYS = ROBOT_SCALARS + ROBOT_SECTIONS + ("leader", "slot")
#: Without a scenario: the other robots, and a leader's followers.
FLEET_KEYS = ("robots", "followers")

#: The source named in the problems of a robot built from the server alone.
server_label = "parameter server"


@dataclass
class RobotSetup:
    """The world a controller knows (its robot at ``index``), and its followers' indices."""

    world: _core.WorldConfig
    index: int
    followers: list[int]
    #: True when the robot is a leader that has no path yet (it waits for one on a topic).
    needs_path: bool
    #: The capacities the controller is built with (None: the Simulation's, from the scenario).
    capacities: Optional[_core.ControllerConfig] = None


def _server_path(key: str) -> str:
    return "~" + key.replace(".", "/")


def _mapped(error: ScenarioError, index: int, given: set, from_server: bool) -> BadInput:
    """The problems of a robot's keys as the server's parameters (``~drive/v_max_mps: ...``);
    without a scenario, those of the other robots as ``~robots[k]``."""
    lines = []
    own = f"robots[{index}]."
    for (path, message), line in zip(error.problems, error.lines()):
        rest = path[len(own):] if path.startswith(own) else ""
        if rest and (from_server or rest.split(".")[0].split("[")[0] in given):
            lines.append(f"{_server_path(rest)}: {message}")
        elif from_server and path.startswith("robots["):
            k = int(path[len("robots["):path.index("]")])
            lines.append(f"~robots[{k - 1}]{path[path.index(']') + 1:]}: {message}")
        elif from_server:
            lines.append(f"{path or '~'}: {message}")
        else:
            lines.append(f"~scenario: {line}")
    return BadInput(*lines)


def _others(value: Any, radius_m: Any) -> list[dict]:
    """``~robots``: a list of names or {name, radius_m}."""
    if not isinstance(value, list):
        raise BadInput(f"~robots: must be a list of robot names or {{name, radius_m}}, got {value!r}")
    out = []
    for k, item in enumerate(value):
        entry = {"name": item} if isinstance(item, str) else item
        if not isinstance(entry, dict) or not isinstance(entry.get("name"), str) or set(entry) - {"name", "radius_m"}:
            raise BadInput(f"~robots[{k}]: must be a robot name or {{name, radius_m}}, got {item!r}")
        if not rosgraph.names.is_legal_base_name(entry["name"]):
            raise BadInput(f"~robots[{k}]: must be a ROS name (it names the robot's topics), got {entry['name']!r}")
        out.append({"radius_m": radius_m, **entry})
    return out


def _names(value: Any, key: str) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(n, str) for n in value):
        raise BadInput(f"~{key}: must be a list of robot names, got {value!r}")
    return list(value)


def robot_setup(role: str, name: str, private: dict, scenario: Optional[Scenario]) -> RobotSetup:
    """The controller's robot ``name`` in ``role`` (``leader`` or ``follower``) from the node's
    private parameters ``private`` and ``scenario`` (None: from the server alone); raises
    BadInput naming every problem."""
    given = {k: private[k] for k in ROBOT_KEYS if k in private}
    if role == "leader" and ("leader" in given or "slot" in given):
        raise BadInput(*(f"~{k}: is for a follower: run the follower node for a robot with a leader"
                         for k in ("leader", "slot") if k in given))
    if scenario is not None:
        return _from_scenario(role, name, given, scenario, private)
    return _from_server(role, name, given, private)


def _overlay(rd: dict, given: dict) -> None:
    for key, value in given.items():
        if key in ROBOT_SECTIONS and isinstance(value, dict) and isinstance(rd.get(key), dict):
            rd[key] = {**rd[key], **value}
        else:
            rd[key] = value


def _from_scenario(role: str, name: str, given: dict, scenario: Scenario, private: dict) -> RobotSetup:
    problems = [f"~{k}: is only read without ~scenario (the scenario's robots are used)"
                for k in FLEET_KEYS if k in private]
    if problems:
        raise BadInput(*problems)
    names = scenario.robot_names
    index = names.index(name)
    if given:
        data = copy.deepcopy(scenario.data)
        rd = data["robots"][index]
        _overlay(rd, given)
        try:
            scenario = load_scenario(data, name=scenario.source)
        except ScenarioError as error:
            raise _mapped(error, index, set(given), from_server=False) from None
    world = scenario.world
    followers = [j for j, r in enumerate(world.robots) if r.leader == name]
    return RobotSetup(world, index, followers, needs_path=False)


def _from_server(role: str, name: str, given: dict, private: dict) -> RobotSetup:
    rd: dict = {"name": name, "start": [0.0, 0.0], **given}
    if role == "follower" and "leader" not in given:
        raise BadInput("~leader: is required without ~scenario (the name of the robot whose slot this one holds)")
    if role == "leader":
        rd["path"] = [[0.0, 0.0]]  # checked as a path follower; its path comes from a topic
    others = _others(private.get("robots", []), rd.get("radius_m", _core.RobotConfig().radius_m))
    leader = given.get("leader")
    if isinstance(leader, str) and leader not in [o["name"] for o in others]:
        others.append({"name": leader, "radius_m": rd.get("radius_m", _core.RobotConfig().radius_m)})
    followers = _names(private.get("followers", []), "followers")
    if role == "follower" and followers:
        raise BadInput("~followers: is for a leader")
    known = [o["name"] for o in others]
    others += [{"name": f, "radius_m": rd.get("radius_m", _core.RobotConfig().radius_m)}
               for f in followers if f not in known]
    robots = [rd] + [{**o, "start": [0.0, 0.0], "path": [[0.0, 0.0]]} for o in others]
    try:
        scenario = load_scenario({"robots": robots}, name=server_label)
    except ScenarioError as error:
        raise _mapped(error, 0, set(given), from_server=True) from None
    world = scenario.world
    robots_config = list(world.robots)
    if role == "leader":
        robots_config[0].path = []
    world.robots = robots_config
    names = [r.name for r in robots_config]
    return RobotSetup(world, 0, [names.index(f) for f in followers], needs_path=role == "leader",
                      capacities=_core.ControllerConfig())
