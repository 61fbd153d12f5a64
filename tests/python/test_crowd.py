"""scenarios/crowd_social.yaml: the paper's V through a crowd of social-force humans, and the
scenario format of the human models (model, notices_robots, social)."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest

from vofleet import _core
from vofleet.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[2]
CROWD = ROOT / "scenarios" / "crowd_social.yaml"


@pytest.fixture(scope="module")
def crowd():
    scenario = load_scenario(CROWD)
    sim = scenario.simulation()
    metrics = sim.run().to_dict()
    return scenario, sim, metrics


def test_crowd_has_social_humans_that_notice_robots_and_some_that_do_not(crowd) -> None:
    scenario, _, _ = crowd
    humans = scenario.world.humans
    assert len(humans) >= 4
    assert all(h.model == _core.HumanModel.social_force for h in humans)
    assert {h.notices_robots for h in humans} == {True, False}


def test_crowd_run_has_no_at_fault_and_no_robot_robot_collision(crowd) -> None:
    _, _, m = crowd
    assert m["completed"], m
    assert m["at_fault"]["total"] == 0, m["at_fault"]
    assert m["collisions"]["robot_robot"] == 0, m["collisions"]
    for robot in m["robots"]:
        assert robot["at_fault"]["total"] == 0, robot


def test_crowd_humans_really_meet_the_robots_and_give_way(crowd) -> None:
    """The run is no empty success: humans walk within half a metre of the robots, every one
    of them steps off its straight line, and the same scene without avoidance collides."""
    scenario, sim, _ = crowd
    rec = sim.recording
    gaps = []
    for series, config in zip(rec.humans, scenario.world.humans):
        x, y = np.asarray(series.x), np.asarray(series.y)
        start, goal = np.asarray(config.start), np.asarray(config.waypoints[-1])
        direction = (goal - start) / np.linalg.norm(goal - start)
        off_line = np.abs((x - start[0]) * direction[1] - (y - start[1]) * direction[0])
        assert off_line.max() > 0.2, config.name
        for robot, rc in zip(rec.robots, scenario.world.robots):
            gaps.append(np.min(np.hypot(x - robot.x, y - robot.y)) - config.radius_m - rc.radius_m)
    assert min(gaps) < 0.5
    blind = load_scenario(CROWD).without_avoidance().run(record=False).to_dict()
    assert blind["collisions"]["robot_human"] > 0, blind["collisions"]


def test_human_models_in_the_scenario_format() -> None:
    base = {
        "robots": [{"name": "r", "start": [0.0, 0.0], "path": [[5.0, 0.0]]}],
        "humans": [{"name": "h", "start": [2.0, -3.0], "model": "social_force", "waypoints": [[2.0, 3.0]],
                    "speed_mps": 1.0, "notices_robots": False, "social": {"human_range_m": 0.4}}],
    }
    human = load_scenario(base, "test.yaml").world.humans[0]
    assert human.model == _core.HumanModel.social_force and human.notices_robots is False
    assert human.social.human_range_m == 0.4
    assert human.social.relaxation_time_s == _core.SocialForceParams().relaxation_time_s
    assert pickle.loads(pickle.dumps(human)).social.human_range_m == 0.4
    # Without `model` the old files keep their meaning.
    legacy = {"robots": base["robots"], "humans": [{"start": [0.0, 1.0], "waypoints": [[1.0, 1.0]], "speed_mps": 0.5},
                                                   {"start": [0.0, 2.0], "velocity": [0.5, 0.0]}]}
    models = [h.model for h in load_scenario(legacy).world.humans]
    assert models == [_core.HumanModel.waypoints, _core.HumanModel.constant]

    def problem(change: dict, field: str, words: str) -> None:
        data = {"robots": base["robots"], "humans": [dict(base["humans"][0], **change)]}
        with pytest.raises(ScenarioError) as error:
            load_scenario(data, "test.yaml")
        hits = [line for line in error.value.lines() if field in line and words in line]
        assert hits, error.value.lines()

    problem({"model": "brownian"}, "humans[0].model", "must be one of constant, waypoints, social_force")
    problem({"model": ["social_force"]}, "humans[0].model", "got a list")  # unhashable: no TypeError
    problem({"model": "constant"}, "humans[0].model", "waypoints need model waypoints or social_force")
    problem({"model": "waypoints"}, "humans[0].notices_robots", "is for model social_force")
    problem({"social": {"anisotropy": 1.5}}, "humans[0].social.anisotropy", "must be in [0, 1]")
    problem({"social": {"human_range_m": 0}}, "humans[0].social.human_range_m", "must be > 0")
    problem({"social": {"max_speed_mps": 0.5}}, "humans[0].social.max_speed_mps", "desired speed")
    problem({"social": {"relaxation_time_s": 0.05}}, "humans[0].social.relaxation_time_s", "dt_s")
    problem({"social": {"tau": 0.5}}, "humans[0].social.tau", "unknown key")
