"""Reading scenario files: YAML parsed safely, plain data checked field by field.

:func:`read_yaml` turns a file into plain data (or a :class:`ScenarioError` for a missing,
binary, empty, oversized or malformed file); a :class:`Reader` converts plain data to the
core's values, collecting every problem as ``(FIELD.PATH, what is wrong)`` rather than stopping
at the first. What the fields are is :mod:`vofleet.schema`; what a scene is built of,
:mod:`vofleet.world`; both meet in :func:`vofleet.scenario.load_scenario`.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, Iterable, Optional, Union

import yaml

from . import _core
from .schema import COORDINATE_MAX_M, INT_MAX, Field, Section, check_number
from .suggest import closest

__all__ = ["ScenarioError", "Reader", "read_yaml", "describe", "join_path", "MAX_FILE_BYTES", "MAX_FILE_VALUES",
           "MAX_FILE_NESTING"]

#: Scenario files larger than this are refused before parsing (bytes).
MAX_FILE_BYTES = 4 * 1024 * 1024
#: Values (mappings, lists and scalars) a file may expand to, an alias counted each time it is used: a
#: few kilobytes of anchors and aliases can stand for a billion values, which no check may walk.
MAX_FILE_VALUES = 1_000_000
#: Mappings and lists may nest this deep (a scenario needs five levels). Deeper is refused as it is
#: composed: PyYAML's cost grows with the square of the depth it reaches.
MAX_FILE_NESTING = 64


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


class _NestedTooDeep(yaml.composer.ComposerError):
    """Collections nested deeper than MAX_FILE_NESTING: YAML, but no scenario."""


class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe loader that rejects a key given twice in one mapping (a silent typo otherwise) and
    collections nested more than MAX_FILE_NESTING deep."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: Optional[yaml.Node], index: Any) -> yaml.Node:
        self._depth += 1
        try:
            if self._depth > MAX_FILE_NESTING:
                raise _NestedTooDeep(None, None, f"nested more than {MAX_FILE_NESTING} deep",
                                     self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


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
        what = "not usable YAML" if isinstance(error, _NestedTooDeep) else "not valid YAML"
        raise ScenarioError(source, [("", f"{what}{where}: {error.problem}")]) from None
    except yaml.YAMLError as error:
        raise ScenarioError(source, [("", f"not valid YAML: {error}")]) from None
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


class Reader:
    """Collects problems while it converts the plain data of a scenario: each a (field path,
    message) pair, raised together as one ScenarioError by whoever reads."""

    def __init__(self) -> None:
        self.problems: list[tuple[str, str]] = []

    def error(self, path: str, message: str) -> None:
        self.problems.append((path, message))

    def mapping(self, value: Any, path: str) -> Optional[dict]:
        if not isinstance(value, dict):
            self.error(path, f"must be a mapping, got {describe(value)}")
            return None
        return value

    def sequence(self, value: Any, path: str) -> Optional[list]:
        if not isinstance(value, list):
            self.error(path, f"must be a list, got {describe(value)}")
            return None
        return value

    def known_keys(self, mapping: dict, path: str, allowed: Iterable[str]) -> None:
        allowed = set(allowed)
        for key in mapping:
            if key not in allowed:
                close = closest(str(key), allowed)
                hint = f" (did you mean {close!r}?)" if close else ""
                self.error(join_path(path, str(key)), f"unknown key{hint}")

    def number(self, value: Any, path: str, check: str = "", integer: bool = False,
               bound: Optional[float] = None) -> Optional[float]:
        """A number of the format; `bound` is its largest magnitude (default: a coordinate's, or
        INT_MAX for a whole number; see schema.UNIT_LIMITS)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.error(path, f"must be a number, got {describe(value)}{_yaml_number_hint(value)}")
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
            self.error(path, f"{problem}, got {describe(value)}")
            return None
        return int(value) if integer else x

    def boolean(self, value: Any, path: str) -> Optional[bool]:
        if not isinstance(value, bool):
            self.error(path, f"must be true or false, got {describe(value)}")
            return None
        return value

    def string(self, value: Any, path: str, allow_empty: bool = False) -> Optional[str]:
        if not isinstance(value, str) or (not allow_empty and not value.strip()):
            self.error(path, f"must be a non-empty string, got {describe(value)}")
            return None
        return value

    def point(self, value: Any, path: str, bound: float = COORDINATE_MAX_M) -> Optional[tuple[float, float]]:
        if not isinstance(value, list) or len(value) != 2:
            self.error(path, f"must be a point [x, y], got {describe(value)}")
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
                self.error(path, f"must be one of {', '.join(names)}, got {describe(value)}")
                return None
            return f.choices.__members__[value]
        raise AssertionError(f"unknown field kind {f.kind}")

    def apply(self, obj: Any, section: Section, mapping: dict, path: str, extra_keys: Iterable[str] = ()) -> None:
        """Sets the attributes of a core struct from a mapping of the section."""
        self.known_keys(mapping, path, [f.key for f in section.fields] + list(extra_keys))
        for f in section.fields:
            if f.key in mapping:
                value = self.field_value(f, mapping[f.key], join_path(path, f.key))
                if value is not None:
                    setattr(obj, f.target, value)


def join_path(path: str, key: str) -> str:
    """The field path of `key` within `path` (the top level is "")."""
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


def describe(value: Any) -> str:
    """A value as a problem message quotes it: short, and null, true and false as YAML writes them."""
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
