"""The field tables (vofleet/fields.hpp): each parameter is declared once in C++, and its check,
its binding and its name follow from that declaration.

For every struct with a table, and every field of it: a value just outside the field's range
makes the struct's validate() raise ConfigError naming exactly that field; a changed value in
range survives pickling and shows in the repr; and the name ends with its unit's suffix.
"""

from __future__ import annotations

import math
import pickle
from typing import Any, Callable

import pytest

from vofleet import _core


def _robot() -> _core.RobotConfig:
    return _core.RobotConfig(name="r", path=[(0.0, 0.0), (1.0, 0.0)])


def _world() -> _core.WorldConfig:
    return _core.WorldConfig(robots=[_robot()])


#: Each struct with a table: a valid value of it, and its check, which raises naming `x.field`
#: (`field` alone for the world, whose fields are top-level keys).
STRUCTS: dict[str, tuple[Callable[[], Any], Callable[[Any], None], str]] = {
    "DiffDriveParams": (_core.DiffDriveParams, lambda p: p.validate("x"), "x."),
    "PurePursuitParams": (_core.PurePursuitParams, lambda p: p.validate("x"), "x."),
    "SlotTrackerParams": (_core.SlotTrackerParams, lambda p: p.validate("x"), "x."),
    "LeaderSlowdownParams": (_core.LeaderSlowdownParams, lambda p: p.validate("x"), "x."),
    "DetourParams": (_core.DetourParams, lambda p: p.validate("x"), "x."),
    "ReshapeParams": (_core.ReshapeParams, lambda p: p.validate("x"), "x."),
    "SocialForceParams": (_core.SocialForceParams, lambda p: p.validate("x"), "x."),
    "SensingParams": (_core.SensingParams, lambda p: p.validate(0.1, "x"), "x."),
    "VoParams": (_core.VoParams, lambda p: p.validate("x"), "x."),
    "FormationShape": (_core.FormationShape, lambda p: p.validate("x"), "x."),
    "ControllerConfig": (_core.ControllerConfig, lambda p: p.validate("x"), "x."),
    "RobotConfig": (_robot, lambda p: p.validate("x"), "x."),
    "HumanConfig": (_core.HumanConfig, lambda p: p.validate("x"), "x."),
    "WorldConfig": (_world, lambda p: p.validate(), ""),
}

#: The suffix a name has for its unit ("-": no unit, no suffix).
UNIT_SUFFIX = {
    "m": "_m", "s": "_s", "m/s": "_mps", "m/s^2": "_mps2", "rad": "_rad", "rad/s": "_radps",
    "rad/s^2": "_radps2", "1/m": "_per_m",
}


def _cases() -> list[tuple[str, dict]]:
    return [(name, f) for name in STRUCTS for f in getattr(_core, name).fields()]


def _outside(f: dict) -> list[float]:
    """Values just outside the field's range (none for a switch or a choice)."""
    if f["kind"] in ("bool", "choice"):
        return []
    lows = {
        "positive": [0.0, -1.0], "non_negative": [-1.0], "non_positive": [1.0], "positive_or_inf": [0.0],
        "unit_interval": [-0.1, 1.5], "at_least_1": [0.0], "at_least_2": [1.0], "at_least_3": [2.0],
        "finite": [], "none": [],
    }[f["check"]]
    values = list(lows)
    if f["kind"] == "float" and f["check"] != "none":
        values += [math.nan] + ([] if f["check"] == "positive_or_inf" else [math.inf])
    if math.isfinite(f["max"]):
        values.append(f["max"] + 1.0)
    return [int(v) for v in values if math.isfinite(v)] if f["kind"] == "int" else values


@pytest.mark.parametrize("struct,f", _cases(), ids=lambda c: c if isinstance(c, str) else c["name"])
def test_a_value_outside_the_range_is_refused_naming_the_field(struct: str, f: dict) -> None:
    make, check, prefix = STRUCTS[struct]
    check(make())  # the defaults are valid
    for bad in _outside(f):
        value = make()
        try:
            setattr(value, f["name"], bad)
        except TypeError:  # an unsigned whole number takes no negative value at all
            assert f["kind"] == "int" and bad < 0
            continue
        with pytest.raises(_core.ConfigError) as error:
            check(value)
        assert str(error.value).startswith(f"{prefix}{f['name']}: "), (bad, str(error.value))


def test_every_checked_field_has_a_value_to_refuse() -> None:
    # So that the test above cannot pass by finding nothing to try.
    unchecked = [(s, f["name"]) for s, f in _cases() if f["kind"] in ("float", "int") and not _outside(f)]
    assert unchecked == []


@pytest.mark.parametrize("struct,f", _cases(), ids=lambda c: c if isinstance(c, str) else c["name"])
def test_a_changed_value_survives_pickling_and_shows_in_the_repr(struct: str, f: dict) -> None:
    make, check, _ = STRUCTS[struct]
    value = make()
    old = getattr(value, f["name"])
    if f["kind"] == "bool":
        new: Any = not old
    elif f["kind"] == "choice":
        new = next(c for c in f["choices"].__members__.values() if c != old)
    elif f["kind"] == "int":
        new = old + 1 if old + 1 <= f["max"] else old - 1
    else:
        new = old * 0.5 if math.isfinite(old) and old != 0 else 0.25 if f["check"] != "non_positive" else -0.25
    setattr(value, f["name"], new)
    assert getattr(value, f["name"]) == new
    copy = pickle.loads(pickle.dumps(value))
    assert getattr(copy, f["name"]) == new
    assert f"{f['name']}={getattr(value, f['name'])!r}" in repr(value)


@pytest.mark.parametrize("struct,f", _cases(), ids=lambda c: c if isinstance(c, str) else c["name"])
def test_the_name_says_the_unit(struct: str, f: dict) -> None:
    suffix = UNIT_SUFFIX.get(f["unit"])
    assert f["unit"] == "-" or suffix is not None, f["unit"]
    if suffix is not None:
        assert f["name"].endswith(suffix), (struct, f["name"], f["unit"])
    assert f["doc"] and "\n" not in f["doc"]


@pytest.mark.parametrize("struct", sorted(STRUCTS))
def test_the_keyword_constructor_takes_every_field(struct: str) -> None:
    cls = getattr(_core, struct)
    fields = cls.fields()
    assert len({f["name"] for f in fields}) == len(fields)
    made = STRUCTS[struct][0]()
    kwargs = {f["name"]: getattr(made, f["name"]) for f in fields}
    again = cls(**kwargs)
    assert all(getattr(again, k) == v for k, v in kwargs.items())
    with pytest.raises(TypeError):
        cls(no_such_field=1.0)
