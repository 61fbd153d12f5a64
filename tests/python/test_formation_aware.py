"""Formation-aware avoidance: the followers' slot term in the VO penalty and the leader that slows
down while they lag, on the paper's three scenes (scenarios/paper_*_formation_aware.yaml)."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest

from vofleet import _core
from vofleet.report import PAPER_TABLES
from vofleet.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[2]
NAMES = list(PAPER_TABLES)
PAPER = {name: ROOT / "scenarios" / f"{name}.yaml" for name in NAMES}
AWARE = {name: ROOT / "scenarios" / f"{name}_formation_aware.yaml" for name in NAMES}


@pytest.fixture(scope="module")
def pairs() -> dict:
    """Per scene the paper run's metrics and the formation-aware run (a RunResult, recorded)."""
    return {name: (load_scenario(PAPER[name]).run(record=False).to_dict(), load_scenario(AWARE[name]).run())
            for name in NAMES}


@pytest.mark.parametrize("name", NAMES)
def test_files_differ_from_the_paper_only_in_the_formation_aware_fields(name: str) -> None:
    paper = load_scenario(PAPER[name]).data
    aware = copy.deepcopy(load_scenario(AWARE[name]).data)
    assert aware["name"] == f"{name}_formation_aware"
    vo = aware["defaults"]["vo"]
    assert vo.pop("weight_slot") > 0 and vo.pop("slot_lookahead_s") > 0
    assert aware["robots"][0].pop("leader_slowdown")["gain_per_m"] > 0
    strip = [{k: v for k, v in d.items() if k not in ("name", "description")} for d in (paper, aware)]
    assert strip[0] == strip[1]


@pytest.mark.parametrize("name", NAMES)
def test_collision_free_and_the_formation_is_kept_closer(pairs: dict, name: str) -> None:
    paper, result = pairs[name]
    aware = result.to_dict()
    assert aware["completed"], aware["state"]
    assert aware["collisions"]["total"] == 0, aware["collisions"]
    for robot in aware["robots"]:
        assert robot["min_clearance_m"] is not None and robot["min_clearance_m"] > 0.0, robot
    before = {r["name"]: r["formation_error"] for r in paper["robots"] if r["role"] == "follower"}
    after = {r["name"]: r["formation_error"] for r in aware["robots"] if r["role"] == "follower"}
    assert set(before) == set(after) and len(after) == 2
    # The claim: the followers' mean formation error is lower with it, and so is every
    # follower's RMS and maximum error. (Per follower the mean is lower too, but on paper_m45deg
    # robot2's only by 0.001 m: README "Formation-aware avoidance".)
    mean_before = sum(fe["mean"] for fe in before.values()) / len(before)
    mean_after = sum(fe["mean"] for fe in after.values()) / len(after)
    assert mean_after < mean_before, (before, after)
    for follower in after:
        assert after[follower]["rms"] < before[follower]["rms"], (follower, before, after)
        assert after[follower]["max"] < before[follower]["max"], (follower, before, after)


def _time_lost_s(leader: dict, v_max_mps: float) -> float:
    """What a leader lost to driving below v_max: its time to target less its path at v_max."""
    return leader["time_to_target_s"] - leader["distance_m"] / v_max_mps


@pytest.mark.parametrize("name", NAMES)
def test_the_leader_pays_in_time_what_its_slowdown_law_says(pairs: dict, name: str) -> None:
    paper, result = pairs[name]
    aware = result.to_dict()
    world = result.scenario.world
    leader = world.robots[0]
    v_max, dt = leader.drive.v_max_mps, world.dt_s
    assert paper["robots"][0]["time_to_target_s"] is not None and aware["robots"][0]["time_to_target_s"] is not None
    # The coupling acts: the leader waits for its followers and arrives later.
    assert aware["robots"][0]["time_to_target_s"] > paper["robots"][0]["time_to_target_s"]
    # Driven at v_max * s, a leader loses the integral of 1 - s, s its law applied to the
    # followers' largest formation error at each step (their recorded errors; the law from the
    # core). On top of that its VO costs what it costs without the coupling (the paper run's
    # lost time), give or take one wait for a human crossing its way: a slower leader meets the
    # humans at other moments, and may have to wait where it had swerved, or the other way round.
    # The wait is 2 (r + r_h + margin) / v_h, the human walking across the leader's clearance disc.
    arrival = int(round(aware["robots"][0]["time_to_target_s"] / dt))
    errors = np.vstack([np.asarray(s.formation_error) for s in result.recording.robots[1:]])[:, :arrival]
    scale = np.array([_core.leader_speed_scale(float(e), leader.leader_slowdown) for e in errors.max(axis=0)])
    law = float(np.sum(1.0 - scale) * dt)
    assert scale.min() < 1.0 and scale.min() >= leader.leader_slowdown.min_speed_fraction
    r_human = max(h.radius_m for h in world.humans)
    slowest = min(math.hypot(*h.velocity) for h in world.humans)
    wait = 2.0 * (leader.radius_m + r_human + leader.vo.safety_margin_m) / slowest
    lost = _time_lost_s(aware["robots"][0], v_max)
    vo_alone = _time_lost_s(paper["robots"][0], v_max)
    print(f"{name}: lost {lost:.2f} s; the law's 1 - s {law:.2f} s + the VO's alone {vo_alone:.2f} s; "
          f"bound +-{wait + dt:.2f} s")
    assert abs(lost - (law + vo_alone)) <= wait + dt


def test_leader_speed_scale_from_python_follows_the_law() -> None:
    p = _core.LeaderSlowdownParams(gain_per_m=1.0, dead_band_m=0.5, min_speed_fraction=0.3)
    assert _core.leader_speed_scale(0.5, p) == 1.0
    assert _core.leader_speed_scale(1.5, p) == pytest.approx(0.5)
    assert _core.leader_speed_scale(100.0, p) == pytest.approx(0.3)
    assert _core.leader_speed_scale(math.nan, p) == 1.0
    assert _core.leader_speed_scale(100.0, _core.LeaderSlowdownParams()) == 1.0  # off by default
    assert _core.VoParams().weight_slot == 0.0


def test_planner_slot_term_from_python() -> None:
    # A disc dead ahead blocks the straight command; the slot to the right makes the planner
    # pass on the right, nearer the slot, where without it keep-right and heading pick the left.
    drive = _core.DiffDriveParams()
    robot = _core.PlannerRobot(pose=_core.Pose2(0.0, 0.0, 0.0), current=_core.Twist(0.5, 0.0))
    disc = _core.MovingDisc(position=[1.5, 0.0], velocity=[0.0, 0.0], radius_m=0.3)
    slot = [1.0, -1.0]
    with_slot = _core.VoPlanner(_core.VoParams(weight_slot=3.0), drive)
    aware = with_slot.plan(robot, _core.Twist(0.5, 0.0), [4.0, 0.0], [disc], slot_ahead=slot)
    plain = with_slot.plan(robot, _core.Twist(0.5, 0.0), [4.0, 0.0], [disc])
    assert aware.status == plain.status == _core.PlanStatus.avoiding
    assert aware.command.w < 0.0  # turns right, towards the slot

    def distance(command: _core.Twist) -> float:
        end = _core.integrate(robot.pose, command, 1.0)
        return math.hypot(end.x - slot[0], end.y - slot[1])

    assert distance(aware.command) < distance(plain.command)


@pytest.mark.parametrize("section, key, value, words", [
    ("vo", "weight_slot", -1.0, "must be >= 0"),
    ("vo", "slot_lookahead_s", 0.0, "must be > 0"),
    ("vo", "slot_lookahead_s", 5.0, "must be <= horizon_s"),
    ("leader_slowdown", "gain_per_m", -0.5, "must be >= 0"),
    ("leader_slowdown", "dead_band_m", -0.1, "must be >= 0"),
    ("leader_slowdown", "min_speed_fraction", 0.0, "must be > 0"),
    ("leader_slowdown", "min_speed_fraction", 1.5, "must be <= 1"),
])
def test_bad_values_name_the_field(section: str, key: str, value: float, words: str) -> None:
    data = load_scenario(AWARE["paper_0deg"]).data
    data = copy.deepcopy(data)
    data["robots"][0].setdefault(section, {})[key] = value
    with pytest.raises(ScenarioError) as info:
        load_scenario(data, name="test.yaml")
    lines = info.value.lines()
    assert any(f"robots[0].{section}.{key}" in line and words in line for line in lines), lines
