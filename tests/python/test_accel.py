"""The paper's scenarios under acceleration limits (1 m/s^2, 2 rad/s^2): zero collisions from the
FCL world, every leader arrives, and every executed command is reachable from the one before."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest

from vofleet import _core
from vofleet.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
NAMES = ("paper_0deg", "paper_m45deg", "paper_m90deg")
ACCEL = {name: ROOT / "scenarios" / f"{name}_accel.yaml" for name in NAMES}
LINEAR_MPS2, ANGULAR_RADPS2 = 1.0, 2.0
TOL = 1e-9


@pytest.fixture(scope="module")
def runs() -> dict:
    return {name: load_scenario(path).run() for name, path in ACCEL.items()}


@pytest.mark.parametrize("name", NAMES)
def test_accel_file_is_the_paper_file_with_limits(name: str) -> None:
    limited = load_scenario(ACCEL[name])
    plain = load_scenario(ROOT / "scenarios" / f"{name}.yaml")
    assert limited.name == f"{name}_accel"
    for a, b in zip(limited.world.robots, plain.world.robots):
        assert a.drive.accel_max_mps2 == LINEAR_MPS2
        assert a.drive.angular_accel_max_radps2 == ANGULAR_RADPS2
        assert b.drive.has_acceleration_limits() is False
        assert (a.name, a.leader, a.drive.v_max_mps) == (b.name, b.leader, b.drive.v_max_mps)
    assert [h.start.tolist() for h in limited.world.humans] == [h.start.tolist() for h in plain.world.humans]
    # Everything else is the paper file's (README: copies that differ only in defaults.drive,
    # name and description).
    data = copy.deepcopy(limited.data)
    drive = data["defaults"]["drive"]
    assert (drive.pop("accel_max_mps2"), drive.pop("angular_accel_max_radps2")) == (LINEAR_MPS2, ANGULAR_RADPS2)
    strip = [{k: v for k, v in d.items() if k not in ("name", "description")} for d in (data, plain.data)]
    assert strip[0] == strip[1]


@pytest.mark.parametrize("name", NAMES)
def test_collision_free_and_complete_under_limits(runs: dict, name: str) -> None:
    run = runs[name].to_dict()
    assert run["completed"], run["state"]
    assert run["collisions"]["total"] == 0, run["collisions"]
    for robot in run["robots"]:
        assert robot["collisions"]["total"] == 0, robot
        assert robot["min_clearance_m"] is not None and robot["min_clearance_m"] > 0.0, robot
    assert run["robots"][0]["time_to_target_s"] is not None


@pytest.mark.parametrize("name", NAMES)
def test_executed_accelerations_within_limits(runs: dict, name: str) -> None:
    result = runs[name]
    assert result.metrics.accel_limit_violations == 0
    for robot in result.metrics.robots:
        assert robot.accel_limit_violations == 0, robot.name
        assert robot.max_linear_accel_mps2 <= LINEAR_MPS2 + TOL, robot.name
        assert robot.max_angular_accel_radps2 <= ANGULAR_RADPS2 + TOL, robot.name
    # The recorded commands themselves (index 0 is t = 0, at rest): each step changes v by at
    # most a * dt and w by at most alpha * dt.
    dt = result.metrics.dt_s
    for name_r, series in zip(result.scenario.robot_names, result.recording.robots):
        dv = np.abs(np.diff(np.asarray(series.v)))
        dw = np.abs(np.diff(np.asarray(series.w)))
        assert len(dv) == result.metrics.steps
        assert dv.max() <= LINEAR_MPS2 * dt + TOL, name_r
        assert dw.max() <= ANGULAR_RADPS2 * dt + TOL, name_r


@pytest.mark.parametrize("name", NAMES)
def test_without_limits_the_same_scenario_accelerates_harder(name: str) -> None:
    # The limits bind: the paper's file (no limits) starts and swerves harder than them, and
    # its recorded series break them.
    result = load_scenario(ROOT / "scenarios" / f"{name}.yaml").run()
    leader = result.metrics.robots[0]
    assert leader.max_linear_accel_mps2 > LINEAR_MPS2 and leader.max_angular_accel_radps2 > ANGULAR_RADPS2
    assert leader.accel_limit_violations == 0  # no limit, nothing over it
    dv = np.abs(np.diff(np.asarray(result.recording.robots[0].v)))
    assert dv.max() > LINEAR_MPS2 * result.metrics.dt_s


def test_core_check_on_recorded_series_agrees_and_can_fail(runs: dict) -> None:
    limited = runs["paper_0deg"]
    unlimited = load_scenario(ROOT / "scenarios" / "paper_0deg.yaml").run()
    drive = limited.scenario.world.robots[0].drive
    dt = limited.metrics.dt_s
    for result, over in ((limited, False), (unlimited, True)):
        for series, metrics in zip(result.recording.robots, result.metrics.robots):
            # Entry 0 is t = 0 (at rest, the initial command); the steps follow.
            stats = _core.acceleration_stats(series.v[1:], series.w[1:], dt, drive)
            assert stats.steps == result.metrics.steps
            assert stats.max_linear_mps2 == metrics.max_linear_accel_mps2
            assert stats.max_angular_radps2 == metrics.max_angular_accel_radps2
            # Against the limited drive: nothing over for the limited run, steps over for the other.
            assert (stats.steps_over_limit > 0) is over, metrics.name
