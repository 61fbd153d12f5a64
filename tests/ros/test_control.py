"""The nodes' per-robot step and world model against the core's Simulation, without ROS.

The leader and follower nodes call RobotController.step (a vofleet.Controller) and the world
node WorldModel.step (Simulation.step_external); a fleet of them stepped in lockstep must give
exactly the run that ``vofleet run`` gives, so that the ROS nodes are the same controllers and
not a re-implementation that drifts away.
"""

from __future__ import annotations

import json
import math

import pytest
import yaml

from conftest import SCENARIOS
from lockstep import lockstep_run
from vofleet import _core
from vofleet.scenario import load_scenario
from vofleet_ros.control import RobotController
from vofleet_ros.world_model import WorldModel


@pytest.mark.parametrize("name", ["paper_0deg", "paper_m45deg", "paper_m90deg"])
def test_nodes_step_gives_the_simulations_run(name: str) -> None:
    scenario = load_scenario(SCENARIOS / f"{name}.yaml")
    ours = lockstep_run(scenario)
    theirs = scenario.run(record=False).to_dict()
    assert json.dumps(ours, sort_keys=True) == json.dumps(theirs, sort_keys=True)


def test_no_avoidance_also_matches() -> None:
    scenario = load_scenario(SCENARIOS / "paper_0deg.yaml").without_avoidance()
    ours = lockstep_run(scenario)
    theirs = scenario.run(record=False).to_dict()
    assert ours == theirs
    assert ours["collisions"]["total"] > 0  # the control case: the planner is what prevents them


FORMATION_AWARE = ["paper_0deg_formation_aware", "paper_m45deg_formation_aware", "paper_m90deg_formation_aware"]


@pytest.mark.parametrize("name", FORMATION_AWARE)
def test_formation_aware_avoidance_matches(name: str) -> None:
    # vo.weight_slot needs the followers' leader_velocity, leader_slowdown the leader's
    # followers_error_m: both are on in these files. The errors the followers report are the
    # ones the Simulation gives the leader, to the bit.
    scenario = load_scenario(SCENARIOS / f"{name}.yaml")
    ours = lockstep_run(scenario)
    theirs = scenario.run(record=False).to_dict()
    assert json.dumps(ours, sort_keys=True) == json.dumps(theirs, sort_keys=True)


@pytest.mark.parametrize("left_out", ["leader_velocity", "followers_error_m"])
def test_formation_aware_run_needs_both_inputs(left_out: str) -> None:
    # The control case of the test above: without either input the run is another one, so the
    # scenario does test that the nodes pass it.
    scenario = load_scenario(SCENARIOS / "paper_0deg_formation_aware.yaml")
    ours = lockstep_run(scenario, **({"leader_velocity": False} if left_out == "leader_velocity"
                                      else {"followers_error_m": False}))
    theirs = scenario.run(record=False).to_dict()
    assert json.dumps(ours, sort_keys=True) != json.dumps(theirs, sort_keys=True)


def test_followers_error_is_the_largest_known() -> None:
    # What a leader node passes as followers_error_m: the core's, as the Simulation gives it.
    assert _core.followers_error([0.2, float("nan"), 0.7, 0.1]) == 0.7
    assert math.isnan(_core.followers_error([float("nan")]))
    assert math.isnan(_core.followers_error([]))


CROWD = {
    "name": "crowd", "dt_s": 0.1, "time_limit_s": 80.0, "linger_s": 25.0,
    "max_neighbours": 2,  # fewer than the discs around: the nearest are kept
    "defaults": {"drive": {"accel_max_mps2": 1.0}},
    "robots": [
        {"name": "lead", "start": {"x": 0, "y": 0, "theta_deg": 0}, "path": [[0, 0], [8, 0], [8, 6]]},
        {"name": "f1", "leader": "lead", "slot": {"distance_m": 1.0, "angle_deg": 30, "side": "left"},
         "start": "slot"},
        {"name": "f2", "leader": "lead", "slot": {"distance_m": 1.0, "angle_deg": 30, "side": "right"},
         "start": "slot"},
        {"name": "f3", "leader": "f1", "slot": {"forward_m": -1.0, "left_m": 0.0}, "start": "slot"},
        {"name": "stuck", "leader": "lead", "slot": {"forward_m": 0.0, "left_m": -3.0}, "start": [0, -4]},
    ],
    "humans": [
        {"start": [6, 0.2], "heading_deg": 180, "speed_mps": 0.4},
        {"start": [4, -1.5], "velocity": [0.0, 0.3]},
        {"start": [8, 4], "waypoints": [[8, 1], [6, 1]], "speed_mps": 0.5},
        {"start": [3, 2], "velocity": [0.0, 0.0]},
    ],
    "obstacles": [
        {"circle": {"center": [5, 0.8], "radius_m": 0.3}},
        {"box": {"center": [11, 6], "length_m": 2.0, "width_m": 2.0}},  # holds stuck's last slot: it stalls
    ],
}


# A follower whose slot is inside a box waits beside it: a stall.
STALL = {
    "name": "stall", "dt_s": 0.1, "time_limit_s": 30.0, "linger_s": 15.0,
    "robots": [
        {"name": "lead", "start": {"x": 0, "y": 0, "theta_deg": 0}, "path": [[0, 0]]},
        {"name": "waiter", "leader": "lead", "slot": {"forward_m": 3.0, "left_m": 0.0},
         "start": {"x": 0, "y": -2, "theta_deg": 0}},
    ],
    "obstacles": [{"box": {"center": [3, 0], "length_m": 1.0, "width_m": 1.0}}],
}


@pytest.mark.parametrize("data", [CROWD, STALL], ids=["crowd", "stall"])
def test_crowded_and_stuck_scenes_match_too(data: dict) -> None:
    scenario = load_scenario(data, name=data["name"])
    ours = lockstep_run(scenario)
    theirs = scenario.run(record=False).to_dict()
    assert json.dumps(ours, sort_keys=True) == json.dumps(theirs, sort_keys=True)
    if data is STALL:
        assert theirs["stalls"] >= 1  # the case this scene is for


def _doorway_with_shapes(keep: slice):
    data = yaml.safe_load((SCENARIOS / "doorway.yaml").read_text())
    formation = data["formations"][0]
    formation["shapes"] = formation["shapes"][keep]
    if len(formation["shapes"]) == 1:
        del formation["reshape"]
    return load_scenario(data, name="doorway")


@pytest.mark.parametrize("keep", [slice(0, 1), slice(1, 2)], ids=["v", "column"])
def test_a_formation_of_one_shape_matches(keep: slice) -> None:
    # The followers' slots are the shape's (the scenario loader gives them config.slot), and
    # there is nothing to reshape: the nodes run it as vofleet run does, so they accept it.
    scenario = _doorway_with_shapes(keep)
    assert json.dumps(lockstep_run(scenario), sort_keys=True) == \
        json.dumps(scenario.run(record=False).to_dict(), sort_keys=True)


def test_a_reshaping_formation_matches() -> None:
    # The leader's node chooses the shape at each tick from the state of that instant, as the
    # Simulation does, and gives its followers their slots (FormationReshaper); the world's
    # model reshapes too, for the followers' targets and errors in its metrics.
    scenario = _doorway_with_shapes(slice(None))
    theirs = scenario.run(record=False).to_dict()
    ours = lockstep_run(scenario)
    assert len(theirs["reshape_events"]) >= 2  # folds before the door, opens after it
    assert json.dumps(ours, sort_keys=True) == json.dumps(theirs, sort_keys=True)


def test_world_limits_what_it_is_sent() -> None:
    scenario = load_scenario(SCENARIOS / "paper_0deg.yaml")
    model = WorldModel(scenario)
    v_max = scenario.world.robots[0].drive.v_max_mps
    model.step([_core.Twist(5.0, 0.0)] + [_core.Twist()] * 2)
    assert model.commands[0].v == pytest.approx(v_max)
    assert model.poses[0].x == pytest.approx(scenario.world.robots[0].start.x + v_max * scenario.world.dt_s)


def test_follower_stop_brakes_within_the_limits() -> None:
    scenario = load_scenario({
        "dt_s": 0.1,
        "robots": [
            {"name": "a", "start": {"x": 0, "y": 0, "theta_deg": 0}, "path": [[0, 0], [5, 0]]},
            {"name": "b", "leader": "a", "slot": {"forward_m": -1.0, "left_m": 0.0}, "start": "slot",
             "drive": {"accel_max_mps2": 1.0}},
        ],
    })
    controller = RobotController(scenario.world, 1)
    assert controller.stop(_core.Twist(0.5, 0.2), 0.1).v == pytest.approx(0.4)
    assert controller.stop(_core.Twist(0.05, 0.0), 0.1).v == 0.0


def test_world_stops_a_robot_without_a_valid_command() -> None:
    scenario = load_scenario(SCENARIOS / "paper_0deg.yaml")
    world = scenario.world
    model = WorldModel(scenario)
    model.step([_core.Twist(0.3, 0.0)] * 3)
    before = model.commands
    assert before[0].v > 0.0
    model.step([_core.Twist(float("nan"), 0.0)])  # robot 0 non-finite, the others missing
    for robot, was, now in zip(world.robots, before, model.commands):
        assert now.v == _core.apply_limits(_core.Twist(), was, world.dt_s, robot.drive).v < was.v
