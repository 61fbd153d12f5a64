"""The dynamic_reconfigure table of a controller: built from the scenario format's declaration,
with the robot's own values as the defaults, and the same checks as a scenario file."""

from __future__ import annotations

import math

import pytest

from conftest import SCENARIOS

pytest.importorskip("dynamic_reconfigure")


def test_the_table_is_the_formats_numbers_and_switches_with_the_robots_values() -> None:
    from vofleet import schema
    from vofleet.scenario import load_scenario
    from vofleet_ros import tuning

    robot = load_scenario(SCENARIOS / "paper_0deg_formation_aware.yaml").world.robots[1]
    table = tuning.config_type(robot)
    names = tuning.tuned_names()
    assert set(table.defaults) == set(names)
    expected = {f"{s.name}/{f.key}" for s in schema.ROBOT_SECTIONS for f in s.fields
                if f.kind in ("float", "int", "bool", "angle")}
    assert set(names) == expected
    assert {"vo/weight_slot", "vo/horizon_s", "vo/safety_margin_m", "vo/linear_samples", "drive/v_max_mps",
            "drive/accel_max_mps2", "detour/oncoming_turn_deg"} <= set(names)
    assert table.defaults["vo/weight_slot"] == robot.vo.weight_slot > 0  # the file's value, not the default
    assert table.defaults["detour/oncoming_turn_deg"] == pytest.approx(math.degrees(robot.detour.oncoming_turn_rad))
    assert table.type["vo/linear_samples"] == "int" and table.type["vo/passive_safety"] == "bool"
    for name in names:
        assert table.min[name] <= table.defaults[name] <= table.max[name], name


def test_a_change_passes_the_formats_checks() -> None:
    from vofleet import _core
    from vofleet_ros import tuning

    robot = _core.RobotConfig()
    changed, problems = tuning.robot_with(robot, {"drive/v_max_mps": 0.4, "vo/linear_samples": 7,
                                                  "detour/oncoming_turn_deg": 30.0})
    assert problems == []
    assert (changed.drive.v_max_mps, changed.vo.linear_samples) == (0.4, 7)
    assert changed.detour.oncoming_turn_rad == pytest.approx(math.radians(30.0))
    assert robot.drive.v_max_mps == _core.DiffDriveParams().v_max_mps, "the robot given is not changed"
    same, problems = tuning.robot_with(robot, {"drive/v_max_mps": 0.0, "vo/horizon_s": 2.0})
    assert problems == ["~drive/v_max_mps: must be > 0, got 0.0"]
    assert same is robot, "nothing of a refused change is taken"
