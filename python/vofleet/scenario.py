"""Scenario files: load a YAML file or a plain dict, validate it, build the core's WorldConfig.

Every problem is reported as one line ``FILE: FIELD.PATH: what is wrong``, all of them at
once, in a :class:`ScenarioError` (a :class:`vofleet.ConfigError`, hence a ``ValueError``).
The format and its defaults are described in :mod:`vofleet.schema`.
"""

from __future__ import annotations

import copy
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Optional, Union

import yaml

from . import _core
from .schema import (ANGLE_MAX_DEG, COORDINATE_MAX_M, DETOUR, DRIVE, HUMAN, INT_MAX, LEADER_SLOWDOWN, MAX_BODY_STEPS,
                     MAX_STEPS, PURSUIT, RADIUS_MAX_M, RESHAPE, ROBOT, ROBOT_SECTIONS, SENSING, SHAPE, SOCIAL,
                     SPEED_MAX_MPS, TRACKER, VO, WORLD, Field, Section, check_number)
from .suggest import closest

__all__ = ["Scenario", "ScenarioError", "load_scenario", "read_yaml"]

#: Scenario files larger than this are refused before parsing (bytes).
MAX_FILE_BYTES = 4 * 1024 * 1024
#: Values (mappings, lists and scalars) a file may expand to, an alias counted each time it is used: a
#: few kilobytes of anchors and aliases can stand for a billion values, which no check may walk.
MAX_FILE_VALUES = 1_000_000


class ScenarioError(_core.ConfigError):
    """A scenario that can not be used: one line per problem, each naming the field."""

    def __init__(self, source: str, problems: list[tuple[str, str]]):
        self.source = source
        # A problem in `defaults` is met once per robot; report it once.
        self.problems = list(dict.fromkeys(problems))
        super().__init__("\n".join(self.lines()))

    #: At most this many problems are listed; the rest are counted in one more line.
    MAX_LINES = 10

    def lines(self) -> list[str]:
        shown = self.problems[: self.MAX_LINES]
        lines = [f"{self.source}: {path}: {message}" if path else f"{self.source}: {message}"
                 for path, message in shown]
        if len(self.problems) > len(shown):
            lines.append(f"{self.source}: ... and {len(self.problems) - len(shown)} more problems")
        return lines


class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe loader that rejects a key given twice in one mapping (a silent typo otherwise)."""


def _construct_mapping(loader: _UniqueKeyLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    mapping: dict = {}
    loader.flatten_mapping(node)
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(None, None, "a mapping key must be a scalar",
                                                    key_node.start_mark) from None
        if key in mapping:
            raise yaml.constructor.ConstructorError(None, None, f"key {key!r} given twice",
                                                    key_node.start_mark)
        mapping[key] = loader.construct_object(value_node, deep=deep)
    return mapping


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def read_yaml(path: Union[str, Path]) -> Any:
    """Parses a YAML file; raises ScenarioError for a missing, binary, empty or invalid file."""
    source = str(path)
    try:
        size = os.path.getsize(path)
        if size > MAX_FILE_BYTES:
            raise ScenarioError(source, [("", f"file is {size} bytes, more than the {MAX_FILE_BYTES} allowed")])
        with open(path, "rb") as handle:
            raw = handle.read()
    except OSError as error:
        raise ScenarioError(source, [("", f"cannot read the file: {error.strerror or error}")]) from None
    if b"\x00" in raw:
        raise ScenarioError(source, [("", "not a YAML file (binary content)")])
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise ScenarioError(source, [("", "not a YAML file (not UTF-8 text)")]) from None
    if not text.strip():
        raise ScenarioError(source, [("", "the file is empty")])
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ScenarioError(source, [("", f"not valid YAML{where}: {error.problem}")]) from None
    except yaml.YAMLError as error:
        raise ScenarioError(source, [("", f"not valid YAML: {error}")]) from None
    except RecursionError:
        raise ScenarioError(source, [("", "not usable YAML: nested too deeply")]) from None
    if _expanded_size(data, MAX_FILE_VALUES) > MAX_FILE_VALUES:
        raise ScenarioError(source, [("", f"expands to more than {MAX_FILE_VALUES} values (YAML anchors and "
                                          "aliases used over and over)")])
    return data


def _expanded_size(data: Any, limit: int) -> int:
    """The number of values in `data` as a walk meets them (shared ones each time), counted up to `limit` + 1."""
    count = 0
    stack = [data]
    while stack and count <= limit:
        value = stack.pop()
        count += 1
        if isinstance(value, dict):
            stack.extend(value.values())
            count += len(value)  # the keys
        elif isinstance(value, list):
            stack.extend(value)
    return count


class _Reader:
    """Collects problems while it converts the plain data of a scenario."""

    def __init__(self) -> None:
        self.problems: list[tuple[str, str]] = []

    def error(self, path: str, message: str) -> None:
        self.problems.append((path, message))

    def mapping(self, value: Any, path: str) -> Optional[dict]:
        if not isinstance(value, dict):
            self.error(path, f"must be a mapping, got {_describe(value)}")
            return None
        return value

    def sequence(self, value: Any, path: str) -> Optional[list]:
        if not isinstance(value, list):
            self.error(path, f"must be a list, got {_describe(value)}")
            return None
        return value

    def known_keys(self, mapping: dict, path: str, allowed: Iterable[str]) -> None:
        allowed = set(allowed)
        for key in mapping:
            if key not in allowed:
                close = closest(str(key), allowed)
                hint = f" (did you mean {close!r}?)" if close else ""
                self.error(_join(path, str(key)), f"unknown key{hint}")

    def number(self, value: Any, path: str, check: str = "", integer: bool = False,
               bound: Optional[float] = None) -> Optional[float]:
        """A number of the format; `bound` is its largest magnitude (default: a coordinate's, or
        INT_MAX for a whole number; see schema.UNIT_LIMITS)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.error(path, f"must be a number, got {_describe(value)}{_yaml_number_hint(value)}")
            return None
        if integer and (not isinstance(value, int)):
            self.error(path, f"must be a whole number, got {value!r}")
            return None
        if bound is None:
            bound = INT_MAX if integer else COORDINATE_MAX_M
        try:
            x = float(value)
        except OverflowError:  # an integer beyond any float
            x = math.copysign(math.inf, value)
        problem = check_number(x, check, bound)
        if problem is not None:
            self.error(path, f"{problem}, got {_describe(value)}")
            return None
        return int(value) if integer else x

    def boolean(self, value: Any, path: str) -> Optional[bool]:
        if not isinstance(value, bool):
            self.error(path, f"must be true or false, got {_describe(value)}")
            return None
        return value

    def string(self, value: Any, path: str, allow_empty: bool = False) -> Optional[str]:
        if not isinstance(value, str) or (not allow_empty and not value.strip()):
            self.error(path, f"must be a non-empty string, got {_describe(value)}")
            return None
        return value

    def point(self, value: Any, path: str, bound: float = COORDINATE_MAX_M) -> Optional[tuple[float, float]]:
        if not isinstance(value, list) or len(value) != 2:
            self.error(path, f"must be a point [x, y], got {_describe(value)}")
            return None
        x = self.number(value[0], f"{path}[0]", bound=bound)
        y = self.number(value[1], f"{path}[1]", bound=bound)
        return None if x is None or y is None else (x, y)

    def points(self, value: Any, path: str, minimum: int = 1) -> Optional[list[tuple[float, float]]]:
        items = self.sequence(value, path)
        if items is None:
            return None
        if len(items) < minimum:
            self.error(path, f"needs at least {minimum} point{'s' if minimum > 1 else ''}, got {len(items)}")
            return None
        out = [self.point(item, f"{path}[{i}]") for i, item in enumerate(items)]
        return None if any(p is None for p in out) else out  # type: ignore[return-value]

    def field_value(self, f: Field, value: Any, path: str) -> Any:
        if f.kind == "float":
            return self.number(value, path, f.check, bound=f.bound)
        if f.kind == "int":
            return self.number(value, path, f.check, integer=True, bound=f.bound)
        if f.kind == "bool":
            return self.boolean(value, path)
        if f.kind == "str":
            return self.string(value, path, allow_empty=f.default == "")
        if f.kind == "angle":
            degrees = self.number(value, path, f.check, bound=f.bound)
            return None if degrees is None else math.radians(degrees)
        if f.kind == "choice":
            names = f.choice_names()
            if not isinstance(value, str) or value not in names:
                self.error(path, f"must be one of {', '.join(names)}, got {_describe(value)}")
                return None
            return f.choices.__members__[value]
        raise AssertionError(f"unknown field kind {f.kind}")

    def apply(self, obj: Any, section: Section, mapping: dict, path: str, extra_keys: Iterable[str] = ()) -> None:
        """Sets the attributes of a core struct from a mapping of the section."""
        self.known_keys(mapping, path, [f.key for f in section.fields] + list(extra_keys))
        for f in section.fields:
            if f.key in mapping:
                value = self.field_value(f, mapping[f.key], _join(path, f.key))
                if value is not None:
                    setattr(obj, f.target, value)


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _yaml_number_hint(value: Any) -> str:
    """YAML 1.1 reads 1e3 and 1.5e3 as text (its floats need a dot and a signed exponent)."""
    if isinstance(value, str):
        try:
            float(value)
        except ValueError:
            return ""
        if "e" in value.lower():
            return " (YAML reads this as text: write the exponent with a sign and the mantissa with a dot, " \
                   "as in 1.0e+3)"
    return ""


def _describe(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (dict, list)):
        return "a mapping" if isinstance(value, dict) else f"a list of {len(value)}"
    if isinstance(value, float) and math.isfinite(value) and abs(value) >= 1e6:
        return f"{value:g}"  # 1e+12, not 1000000000000.0
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


_SECTION_CLASSES = {DRIVE.name: "drive", PURSUIT.name: "pursuit", TRACKER.name: "tracker", VO.name: "vo",
                    DETOUR.name: "detour", LEADER_SLOWDOWN.name: "leader_slowdown"}
_ROBOT_STRUCTURED = ("start", "path", "leader", "slot")
_HUMAN_STRUCTURED = ("start", "velocity", "heading_deg", "waypoints", "model", "social")
_HUMAN_MODELS = {"constant": _core.HumanModel.constant, "waypoints": _core.HumanModel.waypoints,
                 "social_force": _core.HumanModel.social_force}
_TOP_STRUCTURED = ("name", "description", "defaults", "robots", "humans", "obstacles", "sweep", "formations",
                   "sensing")
_SHAPE_KINDS = {"v": _core.ShapeKind.v, "line": _core.ShapeKind.line, "column": _core.ShapeKind.column,
                "wedge": _core.ShapeKind.wedge, "diamond": _core.ShapeKind.diamond,
                "offsets": _core.ShapeKind.offsets}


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
            max_steps: Optional[int] = None) -> "RunResult":  # noqa: F821 - resolved at run time
        """Runs the scene to its end (see :func:`vofleet.results.run_scenario`)."""
        from .results import run_scenario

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
    reader = _Reader()
    world = _build_world(reader, data)
    top = data if isinstance(data, dict) else {}
    scenario_name = top.get("name", default_name)
    if not isinstance(scenario_name, str) or not scenario_name:
        reader.error("name", f"must be a non-empty string, got {_describe(scenario_name)}")
    elif not _usable_file_name(scenario_name):
        reader.error("name", "names the output files (NAME.json, NAME_snapshots.png, ...): at most 100 "
                             "characters, no path separator, control character or leading dot, got "
                             f"{_describe(scenario_name)}")
    description = top.get("description", "")
    if not isinstance(description, str):
        reader.error("description", f"must be a string, got {_describe(description)}")
    if "sweep" in top:
        from .sweep import SweepSpec  # late: sweep builds on this module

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


def _build_world(reader: _Reader, data: Any) -> Optional[_core.WorldConfig]:
    if data is None:
        reader.error("", "the scenario is empty")
        return None
    top = reader.mapping(data, "(top level)")
    if top is None:
        return None
    world = _core.WorldConfig()
    reader.apply(world, WORLD, top, "", extra_keys=_TOP_STRUCTURED)
    if "sensing" in top:
        sensing_data = reader.mapping(top["sensing"], "sensing")
        if sensing_data is not None:
            sensing = world.sensing
            reader.apply(sensing, SENSING, sensing_data, "sensing")
            world.sensing = sensing

    defaults: dict = {}
    if "defaults" in top:
        d = reader.mapping(top["defaults"], "defaults")
        if d is not None:
            defaults = d
            allowed = [f.key for f in ROBOT.fields if f.key != "name"] + [s.name for s in ROBOT_SECTIONS]
            reader.known_keys(defaults, "defaults", allowed)
            for section in ROBOT_SECTIONS:
                if section.name in defaults:
                    reader.mapping(defaults[section.name], f"defaults.{section.name}")

    robots_data = reader.sequence(top.get("robots"), "robots") if "robots" in top else None
    if "robots" not in top:
        reader.error("robots", "is required: a list of at least one robot")
    robots: list[_core.RobotConfig] = []
    raw_robots: list[dict] = []
    members = _formation_members(top.get("formations"), robots_data)
    for i, item in enumerate(robots_data or []):
        rd = reader.mapping(item, f"robots[{i}]")
        if rd is None:
            continue
        name = rd.get("name")
        robot = _build_robot(reader, rd, defaults, f"robots[{i}]",
                             members.get(name) if isinstance(name, str) else None)
        robots.append(robot)
        raw_robots.append(rd)
    if robots_data is not None and not robots_data:
        reader.error("robots", "needs at least one robot")
    _check_leaders(reader, robots)
    formations = []
    if "formations" in top:
        for i, item in enumerate(reader.sequence(top["formations"], "formations") or []):
            fd = reader.mapping(item, f"formations[{i}]")
            if fd is not None:
                formation = _build_formation(reader, fd, robots, f"formations[{i}]")
                if formation is not None:
                    formations.append(formation)
    world.formations = formations
    _place_followers(reader, robots, raw_robots)
    world.robots = robots

    humans = []
    if "humans" in top:
        for i, item in enumerate(reader.sequence(top["humans"], "humans") or []):
            hd = reader.mapping(item, f"humans[{i}]")
            if hd is not None:
                humans.append(_build_human(reader, hd, f"humans[{i}]"))
    world.humans = humans

    statics = []
    if "obstacles" in top:
        for i, item in enumerate(reader.sequence(top["obstacles"], "obstacles") or []):
            od = reader.mapping(item, f"obstacles[{i}]")
            if od is not None:
                obstacle = _build_obstacle(reader, od, f"obstacles[{i}]")
                if obstacle is not None:
                    statics.append(obstacle)
    world.statics = statics
    _check_scene_names(reader, robots, humans, statics)
    _check_run_size(reader, world)
    return world


def _check_scene_names(reader: _Reader, robots: list[_core.RobotConfig], humans: list[_core.HumanConfig],
                       statics: list[_core.StaticObstacle]) -> None:
    """The robots', humans' and obstacles' names share one namespace (the legends of the figures, the
    markers of the ROS world): a name given twice would draw two bodies as one. Humans and obstacles
    may go unnamed."""
    first: dict[str, str] = {}
    named = [(f"robots[{i}].name", r.name) for i, r in enumerate(robots)]
    named += [(f"humans[{i}].name", h.name) for i, h in enumerate(humans)]
    named += [(f"obstacles[{i}].name", o.name) for i, o in enumerate(statics)]
    for path, name in named:
        if not name:
            continue
        if name in first:
            reader.error(path, f"must be unique among robots, humans and obstacles, got {name!r} (also {first[name]})")
        else:
            first[name] = path


def _check_run_size(reader: _Reader, world: _core.WorldConfig) -> None:
    """A run that validates ends in bounded time and memory: at most MAX_STEPS steps, and at most
    MAX_BODY_STEPS steps times bodies (what its recording keeps)."""
    if not (world.dt_s > 0 and math.isfinite(world.time_limit_s)):
        return  # reported by the fields' own checks
    steps = math.ceil(world.time_limit_s / world.dt_s)
    if steps > MAX_STEPS:
        reader.error("time_limit_s", f"must be at most {MAX_STEPS} control periods (dt_s {world.dt_s:g} s), "
                                     f"got {world.time_limit_s:g} s = {steps} steps")
        return
    bodies = len(world.robots) + len(world.humans)
    if steps * bodies > MAX_BODY_STEPS:
        reader.error("time_limit_s", f"{steps} steps of {bodies} robots and humans make {steps * bodies:.3g} "
                                     f"body-steps to simulate and record, more than the {MAX_BODY_STEPS:.0e} "
                                     "allowed: shorten time_limit_s or lengthen dt_s")


def _formation_members(formations: Any, robots: Any) -> dict[str, str]:
    """Robot name -> "formations[i]" for every follower a formation names or implies (no checks)."""
    out: dict[str, str] = {}
    if not isinstance(formations, list) or not isinstance(robots, list):
        return out
    for i, fd in enumerate(formations):
        if not isinstance(fd, dict):
            continue
        names = fd.get("followers")
        if not isinstance(names, list):
            names = [r.get("name") for r in robots if isinstance(r, dict) and r.get("leader") == fd.get("leader")]
        for name in names:
            if isinstance(name, str):
                out.setdefault(name, f"formations[{i}]")
    return out


def _build_formation(reader: _Reader, fd: dict, robots: list[_core.RobotConfig],
                     path: str) -> Optional[_core.FormationConfig]:
    """A formation; its followers' slots (and so `start: slot`) become those of its first shape."""
    reader.known_keys(fd, path, ["leader", "followers", "shapes", "reshape"])
    formation = _core.FormationConfig()
    if "leader" not in fd:
        reader.error(_join(path, "leader"), "is required")
        return None
    leader = reader.string(fd["leader"], _join(path, "leader"))
    if leader is None:
        return None
    formation.leader = leader
    by_name = {r.name: r for r in robots}
    if leader not in by_name:
        reader.error(_join(path, "leader"), f"must name a robot of this scenario, got {leader!r}")
        return None
    if "followers" in fd:
        names = []
        for k, item in enumerate(reader.sequence(fd["followers"], _join(path, "followers")) or []):
            name = reader.string(item, f"{_join(path, 'followers')}[{k}]")
            if name is None:
                continue
            robot = by_name.get(name)
            if robot is None:
                reader.error(f"{_join(path, 'followers')}[{k}]", f"must name a robot of this scenario, got {name!r}")
            elif robot.leader != leader:
                reader.error(f"{_join(path, 'followers')}[{k}]",
                             f"must be a follower of {leader!r}, got {name!r} with leader {robot.leader or None!r}")
            names.append(name)
    else:
        names = [r.name for r in robots if r.leader == leader]
    if not names:
        reader.error(_join(path, "followers"), f"needs at least one follower (no robot has leader {leader!r})")
        return None
    formation.followers = names
    if "shapes" not in fd:
        reader.error(_join(path, "shapes"), "is required: a list of at least one shape")
        return None
    shapes = []
    items = reader.sequence(fd["shapes"], _join(path, "shapes")) or []
    if not items and isinstance(fd["shapes"], list):
        reader.error(_join(path, "shapes"), "needs at least one shape")
    for k, item in enumerate(items):
        where = f"{_join(path, 'shapes')}[{k}]"
        sd = reader.mapping(item, where)
        shape = None if sd is None else _build_shape(reader, sd, len(names), where)
        if shape is not None:
            shapes.append(shape)
    if "reshape" in fd:
        rd = reader.mapping(fd["reshape"], _join(path, "reshape"))
        if rd is not None:
            params = _core.ReshapeParams()
            reader.apply(params, RESHAPE, rd, _join(path, "reshape"))
            formation.reshape = params
    if len(shapes) != len(items) or not shapes:
        return None
    formation.shapes = shapes
    first = _core.shape_slots(shapes[0], len(names))
    for name, slot in zip(names, first):
        if name in by_name:  # an unknown follower is reported above
            by_name[name].slot = slot
    return formation


def _build_shape(reader: _Reader, sd: dict, followers: int, path: str) -> Optional[_core.FormationShape]:
    shape = _core.FormationShape()
    reader.apply(shape, SHAPE, sd, path, extra_keys=("kind", "offsets"))
    kind = sd.get("kind")
    if not isinstance(kind, str) or kind not in _SHAPE_KINDS:
        reader.error(_join(path, "kind"), ("is required: " if "kind" not in sd else f"got {_describe(kind)}, must be ")
                     + ", ".join(_SHAPE_KINDS))
        return None
    shape.kind = _SHAPE_KINDS[kind]
    if kind == "offsets":
        if "offsets" not in sd:
            reader.error(_join(path, "offsets"), "is required with kind: offsets")
            return None
        pts = reader.points(sd["offsets"], _join(path, "offsets"))
        if pts is None:
            return None
        shape.offsets = [_core.SlotOffset(forward_m=f, left_m=left) for f, left in pts]
        for key in ("spacing_m", "angle_deg"):
            if key in sd:
                reader.error(_join(path, key), "is not used with kind: offsets")
    else:
        if "offsets" in sd:
            reader.error(_join(path, "offsets"), "is only for kind: offsets")
        if "angle_deg" in sd and kind != "v":
            reader.error(_join(path, "angle_deg"), "is only for kind: v")
    try:
        _core.shape_slots(shape, followers, path)
    except _core.ConfigError as error:
        reader.error("", str(error))
        return None
    return shape


def _build_robot(reader: _Reader, rd: dict, defaults: dict, path: str,
                 formation: Optional[str] = None) -> _core.RobotConfig:
    robot = _core.RobotConfig()
    reader.known_keys(rd, path, [f.key for f in ROBOT.fields] + [s.name for s in ROBOT_SECTIONS]
                      + list(_ROBOT_STRUCTURED))
    if "name" not in rd:
        reader.error(_join(path, "name"), "is required")
    for f in ROBOT.fields:
        if f.key in rd:
            value = reader.field_value(f, rd[f.key], _join(path, f.key))
        elif f.key != "name" and f.key in defaults:
            value = reader.field_value(f, defaults[f.key], _join("defaults", f.key))
        else:
            continue
        if value is not None:
            setattr(robot, f.target, value)
    for section in ROBOT_SECTIONS:
        struct = getattr(robot, _SECTION_CLASSES[section.name])
        base = defaults.get(section.name)
        if isinstance(base, dict):
            reader.apply(struct, section, base, f"defaults.{section.name}")
        own = rd.get(section.name)
        if own is not None or section.name in rd:
            m = reader.mapping(own, _join(path, section.name))
            if m is not None:
                reader.apply(struct, section, m, _join(path, section.name))
        setattr(robot, _SECTION_CLASSES[section.name], struct)

    if "path" in rd:
        pts = reader.points(rd["path"], _join(path, "path"))
        if pts is not None:
            robot.path = pts
    if "leader" in rd:
        leader = reader.string(rd["leader"], _join(path, "leader"))
        if leader is not None:
            robot.leader = leader
    if "slot" in rd and formation is not None and "leader" in rd:
        reader.error(_join(path, "slot"), f"is given by {formation}: a follower of a formation takes its slots "
                     "from the formation's shapes")
    elif "slot" in rd:
        slot = _build_slot(reader, rd["slot"], _join(path, "slot"))
        if slot is not None:
            robot.slot = slot
        if "leader" not in rd:
            reader.error(_join(path, "slot"), "is only for a follower: give `leader` too")
    elif "leader" in rd and formation is None:
        reader.error(_join(path, "slot"), "is required for a follower (or list it in `formations`)")
    if "path" in rd and "leader" in rd:
        reader.error(path, "needs either `path` or `leader`, not both")
    elif "path" not in rd and "leader" not in rd:
        reader.error(path, "needs a `path` (to follow) or a `leader` (to hold a slot of)")

    start = rd.get("start")
    if start is None:
        if "start" in rd:
            reader.error(_join(path, "start"), "must be [x, y], {x, y, theta_deg} or slot")
        else:
            reader.error(_join(path, "start"), "is required: [x, y], {x, y, theta_deg} or slot")
    elif start != "slot":
        pose = _build_pose(reader, start, _join(path, "start"))
        if pose is not None:
            robot.start = pose
    elif "leader" not in rd:
        reader.error(_join(path, "start"), "can be `slot` only for a follower")
    return robot


def _build_pose(reader: _Reader, value: Any, path: str) -> Optional[_core.Pose2]:
    if isinstance(value, list):
        p = reader.point(value, path)
        return None if p is None else _core.Pose2(x=p[0], y=p[1], theta=0.0)
    m = reader.mapping(value, path)
    if m is None:
        return None
    reader.known_keys(m, path, ["x", "y", "theta_deg"])
    for key in ("x", "y"):
        if key not in m:
            reader.error(_join(path, key), "is required")
    x = reader.number(m.get("x", 0.0), _join(path, "x"))
    y = reader.number(m.get("y", 0.0), _join(path, "y"))
    theta = reader.number(m.get("theta_deg", 0.0), _join(path, "theta_deg"), bound=ANGLE_MAX_DEG)
    if x is None or y is None or theta is None:
        return None
    return _core.Pose2(x=x, y=y, theta=math.radians(theta))


def _build_slot(reader: _Reader, value: Any, path: str) -> Optional[_core.SlotOffset]:
    m = reader.mapping(value, path)
    if m is None:
        return None
    if "distance_m" in m or "angle_deg" in m or "side" in m:
        reader.known_keys(m, path, ["distance_m", "angle_deg", "side"])
        for key in ("distance_m", "angle_deg", "side"):
            if key not in m:
                reader.error(_join(path, key), "is required with distance_m, angle_deg and side (eq 5, 6)")
        d = reader.number(m.get("distance_m", 1.0), _join(path, "distance_m"), "positive")
        a = reader.number(m.get("angle_deg", 0.0), _join(path, "angle_deg"), bound=ANGLE_MAX_DEG)
        side = m.get("side", "left")
        if side not in ("left", "right"):
            reader.error(_join(path, "side"), f"must be left or right, got {_describe(side)}")
            return None
        if d is None or a is None:
            return None
        s = _core.FormationSide.left if side == "left" else _core.FormationSide.right
        return _core.v_slot(distance_m=d, angle_rad=math.radians(a), side=s)
    reader.known_keys(m, path, ["forward_m", "left_m"])
    if "forward_m" not in m or "left_m" not in m:
        reader.error(path, "needs {distance_m, angle_deg, side} or {forward_m, left_m}")
        return None
    fwd = reader.number(m["forward_m"], _join(path, "forward_m"))
    left = reader.number(m["left_m"], _join(path, "left_m"))
    if fwd is None or left is None:
        return None
    return _core.SlotOffset(forward_m=fwd, left_m=left)


def _check_leaders(reader: _Reader, robots: list[_core.RobotConfig]) -> None:
    """Known leaders (the core checks them too, but one at a time); unique names: _check_scene_names."""
    seen = {robot.name for robot in robots}
    for i, robot in enumerate(robots):
        if robot.leader and robot.leader not in seen:
            reader.error(f"robots[{i}].leader", f"must name a robot of this scenario, got {robot.leader!r}")


def _place_followers(reader: _Reader, robots: list[_core.RobotConfig], raw: list[dict]) -> None:
    """Followers with ``start: slot`` start at their slot, facing like their leader."""
    by_name = {r.name: i for i, r in enumerate(robots) if r.name}
    resolved = [rd.get("start") != "slot" for rd in raw]
    for _ in range(len(robots)):
        for i, rd in enumerate(raw):
            if resolved[i] or rd.get("start") != "slot" or not robots[i].leader:
                continue
            j = by_name.get(robots[i].leader)
            if j is None or j == i or not resolved[j]:
                continue
            leader_pose = robots[j].start
            p = _core.slot_position(leader=leader_pose, offset=robots[i].slot)
            robots[i].start = _core.Pose2(x=float(p[0]), y=float(p[1]), theta=leader_pose.theta)
            resolved[i] = True


def _build_human(reader: _Reader, hd: dict, path: str) -> _core.HumanConfig:
    human = _core.HumanConfig()
    reader.apply(human, HUMAN, hd, path, extra_keys=_HUMAN_STRUCTURED)
    if "start" not in hd:
        reader.error(_join(path, "start"), "is required: [x, y]")
    else:
        p = reader.point(hd["start"], _join(path, "start"))
        if p is not None:
            human.start = p
    given = [k for k in ("velocity", "heading_deg", "waypoints") if k in hd]
    if len(given) > 1:
        reader.error(path, f"give one of velocity, heading_deg (with speed_mps) or waypoints, not {' and '.join(given)}")
    if "velocity" in hd:
        v = reader.point(hd["velocity"], _join(path, "velocity"), bound=SPEED_MAX_MPS)
        if v is not None:
            human.velocity = v
        if "speed_mps" in hd:
            reader.error(_join(path, "speed_mps"), "is for heading_deg or waypoints; velocity sets the speed")
    if "heading_deg" in hd:
        heading = reader.number(hd["heading_deg"], _join(path, "heading_deg"), bound=ANGLE_MAX_DEG)
        if "speed_mps" not in hd:
            reader.error(_join(path, "speed_mps"), "is required with heading_deg")
        if heading is not None:
            a = math.radians(heading)
            speed = human.speed_mps
            human.velocity = (speed * math.cos(a), speed * math.sin(a))
    if "waypoints" in hd:
        pts = reader.points(hd["waypoints"], _join(path, "waypoints"))
        if pts is not None:
            human.waypoints = pts
        if "speed_mps" not in hd:
            reader.error(_join(path, "speed_mps"), "is required with waypoints")
    model = hd.get("model", "waypoints" if "waypoints" in hd else "constant")
    if not isinstance(model, str) or model not in _HUMAN_MODELS:  # a list or mapping is no key
        reader.error(_join(path, "model"), f"must be one of {', '.join(_HUMAN_MODELS)}, got {_describe(model)}")
        return human
    human.model = _HUMAN_MODELS[model]
    if model == "constant" and "waypoints" in hd:
        reader.error(_join(path, "model"), "constant walks at a velocity: waypoints need model waypoints or social_force")
    if model == "waypoints" and "waypoints" not in hd:
        reader.error(_join(path, "waypoints"), "is required with model waypoints")
    if model != "social_force":
        for key in ("notices_robots", "social"):
            if key in hd:
                reader.error(_join(path, key), f"is for model social_force, not {model}")
    elif "social" in hd:
        social = reader.mapping(hd["social"], _join(path, "social"))
        if social is not None:
            params = human.social
            reader.apply(params, SOCIAL, social, _join(path, "social"))
            human.social = params
    return human


def _build_obstacle(reader: _Reader, od: dict, path: str) -> Optional[_core.StaticObstacle]:
    reader.known_keys(od, path, ["name", "circle", "box", "polygon"])
    name = ""
    if "name" in od:
        name = reader.string(od["name"], _join(path, "name")) or ""
    kinds = [k for k in ("circle", "box", "polygon") if k in od]
    if len(kinds) != 1:
        reader.error(path, "needs exactly one of circle, box, polygon" + (f", got {' and '.join(kinds)}" if kinds else ""))
        return None
    kind = kinds[0]
    where = _join(path, kind)
    m = reader.mapping(od[kind], where)
    if m is None:
        return None
    if kind == "circle":
        reader.known_keys(m, where, ["center", "radius_m"])
        c = reader.point(m.get("center"), _join(where, "center")) if "center" in m else None
        if "center" not in m:
            reader.error(_join(where, "center"), "is required: [x, y]")
        if "radius_m" not in m:
            reader.error(_join(where, "radius_m"), "is required")
            return None
        r = reader.number(m["radius_m"], _join(where, "radius_m"), "positive", bound=RADIUS_MAX_M)
        if c is None or r is None:
            return None
        return _core.StaticObstacle.circle(center=c, radius_m=r, name=name)
    if kind == "box":
        reader.known_keys(m, where, ["center", "length_m", "width_m", "yaw_deg"])
        missing = [k for k in ("center", "length_m", "width_m") if k not in m]
        for k in missing:
            reader.error(_join(where, k), "is required")
        if missing:
            return None
        c = reader.point(m["center"], _join(where, "center"))
        length = reader.number(m["length_m"], _join(where, "length_m"), "positive")
        width = reader.number(m["width_m"], _join(where, "width_m"), "positive")
        yaw = reader.number(m.get("yaw_deg", 0.0), _join(where, "yaw_deg"), bound=ANGLE_MAX_DEG)
        if c is None or length is None or width is None or yaw is None:
            return None
        return _core.StaticObstacle.box(center=c, length_m=length, width_m=width, yaw_rad=math.radians(yaw), name=name)
    reader.known_keys(m, where, ["vertices"])
    if "vertices" not in m:
        reader.error(_join(where, "vertices"), "is required: [[x, y], ...]")
        return None
    pts = reader.points(m["vertices"], _join(where, "vertices"), minimum=3)
    if pts is None:
        return None
    try:
        return _core.StaticObstacle.polygon(vertices=pts, name=name)
    except _core.ConfigError as error:
        message = str(error).split(": ", 1)[-1]
        reader.error(_join(where, "vertices"), message)
        return None
