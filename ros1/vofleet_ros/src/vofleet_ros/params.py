"""Reading and checking a node's parameters, and failing with one clear line.

Every node checks its private (``~``) parameters at start: a wrong type, a value out of range,
an unknown name (a typo) or a scenario file that does not load makes it print one line per
problem, ``NODE: WHAT: what is wrong``, on stderr and exit with code 2, never a traceback.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Any, Callable, NoReturn, Optional, Sequence

import rosgraph.names
import rospy
from vofleet.scenario import ScenarioError, load_scenario
from vofleet.suggest import closest

EXIT_BAD_INPUT = 2

__all__ = ["Param", "BadInput", "read_params", "fail", "load_scenario_or_fail", "EXIT_BAD_INPUT"]


class BadInput(Exception):
    """A problem with a node's input: each line of ``lines`` is printed on its own."""

    def __init__(self, *lines: str):
        self.lines = list(lines)
        super().__init__("\n".join(lines))


@dataclass(frozen=True)
class Param:
    """A private parameter: its name, its default (None: required), type and constraint.

    kind: "float", "int", "bool" or "str"; check: "positive", "non_negative" or "".
    """

    name: str
    default: Any
    kind: str
    check: str = ""
    doc: str = ""


_CHECKS: dict[str, tuple[Callable[[float], bool], str]] = {
    "positive": (lambda x: x > 0, "must be > 0"),
    "non_negative": (lambda x: x >= 0, "must be >= 0"),
}


def _describe(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _convert(p: Param, value: Any) -> tuple[Any, Optional[str]]:
    if p.kind == "bool":
        if isinstance(value, bool):
            return value, None
        return None, f"must be true or false, got {_describe(value)}"
    if p.kind == "str":
        if isinstance(value, str):
            return value, None
        return None, f"must be a string, got {_describe(value)}"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None, f"must be a number, got {_describe(value)}"
    if p.kind == "int" and not isinstance(value, int):
        return None, f"must be a whole number, got {_describe(value)}"
    x = float(value)
    if not math.isfinite(x):
        return None, f"must be a finite number, got {_describe(value)}"
    if p.check:
        ok, text = _CHECKS[p.check]
        if not ok(x):
            return None, f"{text}, got {_describe(value)}"
    return (int(value) if p.kind == "int" else x), None


def read_params(params: Sequence[Param], others: Sequence[str] = ()) -> dict[str, Any]:
    """Reads the node's private parameters; raises BadInput naming every problem. ``others``
    are names read (and checked) elsewhere, not unknown."""
    problems = []
    values: dict[str, Any] = {}
    for p in params:
        key = "~" + p.name
        if not rospy.has_param(key):
            if p.default is None:
                problems.append(f"~{p.name}: is required ({p.doc})" if p.doc else f"~{p.name}: is required")
            values[p.name] = p.default
            continue
        value, problem = _convert(p, rospy.get_param(key))
        if problem:
            problems.append(f"~{p.name}: {problem}")
        values[p.name] = value
    # A private parameter nobody reads is most likely a typo of one that is read.
    prefix = rospy.get_name().rstrip("/") + "/"
    known = {p.name for p in params} | set(others)
    for full in rospy.get_param_names():
        if not full.startswith(prefix):
            continue
        name = full[len(prefix):].split("/", 1)[0]
        if name in known:
            continue
        close = closest(name, known)
        hint = f" (did you mean ~{close}?)" if close else f" (known: {', '.join('~' + k for k in sorted(known))})"
        problems.append(f"~{name}: unknown parameter{hint}")
    if problems:
        raise BadInput(*dict.fromkeys(problems))
    return values


def fail(error: BadInput) -> NoReturn:
    """Prints the problems, one line each, prefixed by the node's name, and exits with 2."""
    name = rospy.get_name() if rospy.core.is_initialized() else "vofleet_ros"
    for line in error.lines:
        print(f"{name}: {line}", file=sys.stderr, flush=True)
    rospy.signal_shutdown("bad input")
    sys.exit(EXIT_BAD_INPUT)


def load_scenario_or_fail(path: str) -> Any:
    """The scenario at ``path``; BadInput with one line per problem if it does not load.

    Beyond the format's own checks, every robot's name must be a legal ROS base name: it is the
    namespace of the robot's topics (``/<name>/cmd_vel``) and frames (``<name>/odom``).
    """
    try:
        scenario = load_scenario(path)
    except ScenarioError as error:
        raise BadInput(*(f"~scenario: {line}" for line in error.lines())) from None
    bad = [f"~scenario: {path}: robots[{i}].name: must be a ROS name (a letter, then letters, digits or _) to "
           f"name the robot's topics and frames, got {_describe(robot.name)}"
           for i, robot in enumerate(scenario.world.robots) if not rosgraph.names.is_legal_base_name(robot.name)]
    if bad:
        raise BadInput(*bad)
    return scenario
