"""Building a scene: a scenario's plain data turned into the core's WorldConfig.

The robots (with their defaults and sections), formations and their shapes, humans, static
obstacles and sensing of a scenario, each field read through a :class:`vofleet.reader.Reader`,
so that every problem is collected with its field path. Checks that span the scene (known
leaders, unique names, the size of a run) are made here too.
"""

from __future__ import annotations

import math
from typing import Any, Optional

from . import _core
from .reader import Reader, describe, join_path
from .schema import (ANGLE_MAX_DEG, DETOUR, DRIVE, HUMAN, LEADER_SLOWDOWN, MAX_BODY_STEPS, MAX_STEPS, PURSUIT,
                     RADIUS_MAX_M, RESHAPE, ROBOT, ROBOT_SECTIONS, SENSING, SHAPE, SOCIAL, SPEED_MAX_MPS, TRACKER, VO,
                     WORLD)

__all__ = ["build_world"]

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


def build_world(reader: Reader, data: Any) -> Optional[_core.WorldConfig]:
    """The scene of a scenario's plain data as the core's WorldConfig, its problems told to
    `reader`; None when the data is no mapping. The name, description and sweep: section are
    load_scenario's; the core's own validation comes after."""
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


def _check_scene_names(reader: Reader, robots: list[_core.RobotConfig], humans: list[_core.HumanConfig],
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


def _check_run_size(reader: Reader, world: _core.WorldConfig) -> None:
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


def _build_formation(reader: Reader, fd: dict, robots: list[_core.RobotConfig],
                     path: str) -> Optional[_core.FormationConfig]:
    """A formation; its followers' slots (and so `start: slot`) become those of its first shape."""
    reader.known_keys(fd, path, ["leader", "followers", "shapes", "reshape"])
    formation = _core.FormationConfig()
    if "leader" not in fd:
        reader.error(join_path(path, "leader"), "is required")
        return None
    leader = reader.string(fd["leader"], join_path(path, "leader"))
    if leader is None:
        return None
    formation.leader = leader
    by_name = {r.name: r for r in robots}
    if leader not in by_name:
        reader.error(join_path(path, "leader"), f"must name a robot of this scenario, got {leader!r}")
        return None
    if "followers" in fd:
        names = []
        for k, item in enumerate(reader.sequence(fd["followers"], join_path(path, "followers")) or []):
            name = reader.string(item, f"{join_path(path, 'followers')}[{k}]")
            if name is None:
                continue
            robot = by_name.get(name)
            if robot is None:
                reader.error(f"{join_path(path, 'followers')}[{k}]", f"must name a robot of this scenario, got {name!r}")
            elif robot.leader != leader:
                reader.error(f"{join_path(path, 'followers')}[{k}]",
                             f"must be a follower of {leader!r}, got {name!r} with leader {robot.leader or None!r}")
            names.append(name)
    else:
        names = [r.name for r in robots if r.leader == leader]
    if not names:
        reader.error(join_path(path, "followers"), f"needs at least one follower (no robot has leader {leader!r})")
        return None
    formation.followers = names
    if "shapes" not in fd:
        reader.error(join_path(path, "shapes"), "is required: a list of at least one shape")
        return None
    shapes = []
    items = reader.sequence(fd["shapes"], join_path(path, "shapes")) or []
    if not items and isinstance(fd["shapes"], list):
        reader.error(join_path(path, "shapes"), "needs at least one shape")
    for k, item in enumerate(items):
        where = f"{join_path(path, 'shapes')}[{k}]"
        sd = reader.mapping(item, where)
        shape = None if sd is None else _build_shape(reader, sd, len(names), where)
        if shape is not None:
            shapes.append(shape)
    if "reshape" in fd:
        rd = reader.mapping(fd["reshape"], join_path(path, "reshape"))
        if rd is not None:
            params = _core.ReshapeParams()
            reader.apply(params, RESHAPE, rd, join_path(path, "reshape"))
            formation.reshape = params
    if len(shapes) != len(items) or not shapes:
        return None
    formation.shapes = shapes
    first = _core.shape_slots(shapes[0], len(names))
    for name, slot in zip(names, first):
        if name in by_name:  # an unknown follower is reported above
            by_name[name].slot = slot
    return formation


def _build_shape(reader: Reader, sd: dict, followers: int, path: str) -> Optional[_core.FormationShape]:
    shape = _core.FormationShape()
    reader.apply(shape, SHAPE, sd, path, extra_keys=("kind", "offsets"))
    kind = sd.get("kind")
    if not isinstance(kind, str) or kind not in _SHAPE_KINDS:
        reader.error(join_path(path, "kind"), ("is required: " if "kind" not in sd else f"got {describe(kind)}, must be ")
                     + ", ".join(_SHAPE_KINDS))
        return None
    shape.kind = _SHAPE_KINDS[kind]
    if kind == "offsets":
        if "offsets" not in sd:
            reader.error(join_path(path, "offsets"), "is required with kind: offsets")
            return None
        pts = reader.points(sd["offsets"], join_path(path, "offsets"))
        if pts is None:
            return None
        shape.offsets = [_core.SlotOffset(forward_m=f, left_m=left) for f, left in pts]
        for key in ("spacing_m", "angle_deg"):
            if key in sd:
                reader.error(join_path(path, key), "is not used with kind: offsets")
    else:
        if "offsets" in sd:
            reader.error(join_path(path, "offsets"), "is only for kind: offsets")
        if "angle_deg" in sd and kind != "v":
            reader.error(join_path(path, "angle_deg"), "is only for kind: v")
    try:
        _core.shape_slots(shape, followers, path)
    except _core.ConfigError as error:
        reader.error("", str(error))
        return None
    return shape


def _build_robot(reader: Reader, rd: dict, defaults: dict, path: str,
                 formation: Optional[str] = None) -> _core.RobotConfig:
    robot = _core.RobotConfig()
    reader.known_keys(rd, path, [f.key for f in ROBOT.fields] + [s.name for s in ROBOT_SECTIONS]
                      + list(_ROBOT_STRUCTURED))
    if "name" not in rd:
        reader.error(join_path(path, "name"), "is required")
    for f in ROBOT.fields:
        if f.key in rd:
            value = reader.field_value(f, rd[f.key], join_path(path, f.key))
        elif f.key != "name" and f.key in defaults:
            value = reader.field_value(f, defaults[f.key], join_path("defaults", f.key))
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
            m = reader.mapping(own, join_path(path, section.name))
            if m is not None:
                reader.apply(struct, section, m, join_path(path, section.name))
        setattr(robot, _SECTION_CLASSES[section.name], struct)

    if "path" in rd:
        pts = reader.points(rd["path"], join_path(path, "path"))
        if pts is not None:
            robot.path = pts
    if "leader" in rd:
        leader = reader.string(rd["leader"], join_path(path, "leader"))
        if leader is not None:
            robot.leader = leader
    if "slot" in rd and formation is not None and "leader" in rd:
        reader.error(join_path(path, "slot"), f"is given by {formation}: a follower of a formation takes its slots "
                     "from the formation's shapes")
    elif "slot" in rd:
        slot = _build_slot(reader, rd["slot"], join_path(path, "slot"))
        if slot is not None:
            robot.slot = slot
        if "leader" not in rd:
            reader.error(join_path(path, "slot"), "is only for a follower: give `leader` too")
    elif "leader" in rd and formation is None:
        reader.error(join_path(path, "slot"), "is required for a follower (or list it in `formations`)")
    if "path" in rd and "leader" in rd:
        reader.error(path, "needs either `path` or `leader`, not both")
    elif "path" not in rd and "leader" not in rd:
        reader.error(path, "needs a `path` (to follow) or a `leader` (to hold a slot of)")

    start = rd.get("start")
    if start is None:
        if "start" in rd:
            reader.error(join_path(path, "start"), "must be [x, y], {x, y, theta_deg} or slot")
        else:
            reader.error(join_path(path, "start"), "is required: [x, y], {x, y, theta_deg} or slot")
    elif start != "slot":
        pose = _build_pose(reader, start, join_path(path, "start"))
        if pose is not None:
            robot.start = pose
    elif "leader" not in rd:
        reader.error(join_path(path, "start"), "can be `slot` only for a follower")
    return robot


def _build_pose(reader: Reader, value: Any, path: str) -> Optional[_core.Pose2]:
    if isinstance(value, list):
        p = reader.point(value, path)
        return None if p is None else _core.Pose2(x=p[0], y=p[1], theta=0.0)
    m = reader.mapping(value, path)
    if m is None:
        return None
    reader.known_keys(m, path, ["x", "y", "theta_deg"])
    for key in ("x", "y"):
        if key not in m:
            reader.error(join_path(path, key), "is required")
    x = reader.number(m.get("x", 0.0), join_path(path, "x"))
    y = reader.number(m.get("y", 0.0), join_path(path, "y"))
    theta = reader.number(m.get("theta_deg", 0.0), join_path(path, "theta_deg"), bound=ANGLE_MAX_DEG)
    if x is None or y is None or theta is None:
        return None
    return _core.Pose2(x=x, y=y, theta=math.radians(theta))


def _build_slot(reader: Reader, value: Any, path: str) -> Optional[_core.SlotOffset]:
    m = reader.mapping(value, path)
    if m is None:
        return None
    if "distance_m" in m or "angle_deg" in m or "side" in m:
        reader.known_keys(m, path, ["distance_m", "angle_deg", "side"])
        for key in ("distance_m", "angle_deg", "side"):
            if key not in m:
                reader.error(join_path(path, key), "is required with distance_m, angle_deg and side (eq 5, 6)")
        d = reader.number(m.get("distance_m", 1.0), join_path(path, "distance_m"), "positive")
        a = reader.number(m.get("angle_deg", 0.0), join_path(path, "angle_deg"), bound=ANGLE_MAX_DEG)
        side = m.get("side", "left")
        if side not in ("left", "right"):
            reader.error(join_path(path, "side"), f"must be left or right, got {describe(side)}")
            return None
        if d is None or a is None:
            return None
        s = _core.FormationSide.left if side == "left" else _core.FormationSide.right
        return _core.v_slot(distance_m=d, angle_rad=math.radians(a), side=s)
    reader.known_keys(m, path, ["forward_m", "left_m"])
    if "forward_m" not in m or "left_m" not in m:
        reader.error(path, "needs {distance_m, angle_deg, side} or {forward_m, left_m}")
        return None
    fwd = reader.number(m["forward_m"], join_path(path, "forward_m"))
    left = reader.number(m["left_m"], join_path(path, "left_m"))
    if fwd is None or left is None:
        return None
    return _core.SlotOffset(forward_m=fwd, left_m=left)


def _check_leaders(reader: Reader, robots: list[_core.RobotConfig]) -> None:
    """Known leaders (the core checks them too, but one at a time); unique names: _check_scene_names."""
    seen = {robot.name for robot in robots}
    for i, robot in enumerate(robots):
        if robot.leader and robot.leader not in seen:
            reader.error(f"robots[{i}].leader", f"must name a robot of this scenario, got {robot.leader!r}")


def _place_followers(reader: Reader, robots: list[_core.RobotConfig], raw: list[dict]) -> None:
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


def _build_human(reader: Reader, hd: dict, path: str) -> _core.HumanConfig:
    human = _core.HumanConfig()
    reader.apply(human, HUMAN, hd, path, extra_keys=_HUMAN_STRUCTURED)
    if "start" not in hd:
        reader.error(join_path(path, "start"), "is required: [x, y]")
    else:
        p = reader.point(hd["start"], join_path(path, "start"))
        if p is not None:
            human.start = p
    given = [k for k in ("velocity", "heading_deg", "waypoints") if k in hd]
    if len(given) > 1:
        reader.error(path, f"give one of velocity, heading_deg (with speed_mps) or waypoints, not {' and '.join(given)}")
    if "velocity" in hd:
        v = reader.point(hd["velocity"], join_path(path, "velocity"), bound=SPEED_MAX_MPS)
        if v is not None:
            human.velocity = v
        if "speed_mps" in hd:
            reader.error(join_path(path, "speed_mps"), "is for heading_deg or waypoints; velocity sets the speed")
    if "heading_deg" in hd:
        heading = reader.number(hd["heading_deg"], join_path(path, "heading_deg"), bound=ANGLE_MAX_DEG)
        if "speed_mps" not in hd:
            reader.error(join_path(path, "speed_mps"), "is required with heading_deg")
        if heading is not None:
            a = math.radians(heading)
            speed = human.speed_mps
            human.velocity = (speed * math.cos(a), speed * math.sin(a))
    if "waypoints" in hd:
        pts = reader.points(hd["waypoints"], join_path(path, "waypoints"))
        if pts is not None:
            human.waypoints = pts
        if "speed_mps" not in hd:
            reader.error(join_path(path, "speed_mps"), "is required with waypoints")
    model = hd.get("model", "waypoints" if "waypoints" in hd else "constant")
    if not isinstance(model, str) or model not in _HUMAN_MODELS:  # a list or mapping is no key
        reader.error(join_path(path, "model"), f"must be one of {', '.join(_HUMAN_MODELS)}, got {describe(model)}")
        return human
    human.model = _HUMAN_MODELS[model]
    if model == "constant" and "waypoints" in hd:
        reader.error(join_path(path, "model"), "constant walks at a velocity: waypoints need model waypoints or social_force")
    if model == "waypoints" and "waypoints" not in hd:
        reader.error(join_path(path, "waypoints"), "is required with model waypoints")
    if model != "social_force":
        for key in ("notices_robots", "social"):
            if key in hd:
                reader.error(join_path(path, key), f"is for model social_force, not {model}")
    elif "social" in hd:
        social = reader.mapping(hd["social"], join_path(path, "social"))
        if social is not None:
            params = human.social
            reader.apply(params, SOCIAL, social, join_path(path, "social"))
            human.social = params
    return human


def _build_obstacle(reader: Reader, od: dict, path: str) -> Optional[_core.StaticObstacle]:
    reader.known_keys(od, path, ["name", "circle", "box", "polygon"])
    name = ""
    if "name" in od:
        name = reader.string(od["name"], join_path(path, "name")) or ""
    kinds = [k for k in ("circle", "box", "polygon") if k in od]
    if len(kinds) != 1:
        reader.error(path, "needs exactly one of circle, box, polygon" + (f", got {' and '.join(kinds)}" if kinds else ""))
        return None
    kind = kinds[0]
    where = join_path(path, kind)
    m = reader.mapping(od[kind], where)
    if m is None:
        return None
    if kind == "circle":
        reader.known_keys(m, where, ["center", "radius_m"])
        c = reader.point(m.get("center"), join_path(where, "center")) if "center" in m else None
        if "center" not in m:
            reader.error(join_path(where, "center"), "is required: [x, y]")
        if "radius_m" not in m:
            reader.error(join_path(where, "radius_m"), "is required")
            return None
        r = reader.number(m["radius_m"], join_path(where, "radius_m"), "positive", bound=RADIUS_MAX_M)
        if c is None or r is None:
            return None
        return _core.StaticObstacle.circle(center=c, radius_m=r, name=name)
    if kind == "box":
        reader.known_keys(m, where, ["center", "length_m", "width_m", "yaw_deg"])
        missing = [k for k in ("center", "length_m", "width_m") if k not in m]
        for k in missing:
            reader.error(join_path(where, k), "is required")
        if missing:
            return None
        c = reader.point(m["center"], join_path(where, "center"))
        length = reader.number(m["length_m"], join_path(where, "length_m"), "positive")
        width = reader.number(m["width_m"], join_path(where, "width_m"), "positive")
        yaw = reader.number(m.get("yaw_deg", 0.0), join_path(where, "yaw_deg"), bound=ANGLE_MAX_DEG)
        if c is None or length is None or width is None or yaw is None:
            return None
        return _core.StaticObstacle.box(center=c, length_m=length, width_m=width, yaw_rad=math.radians(yaw), name=name)
    reader.known_keys(m, where, ["vertices"])
    if "vertices" not in m:
        reader.error(join_path(where, "vertices"), "is required: [[x, y], ...]")
        return None
    pts = reader.points(m["vertices"], join_path(where, "vertices"), minimum=3)
    if pts is None:
        return None
    try:
        return _core.StaticObstacle.polygon(vertices=pts, name=name)
    except _core.ConfigError as error:
        message = str(error).split(": ", 1)[-1]
        reader.error(join_path(where, "vertices"), message)
        return None
