"""Formation shapes and reshaping: the doorway scenario, the scenario format, the binding."""

from __future__ import annotations

import copy
import json
import math
import pickle
from pathlib import Path

import numpy as np
import pytest

from vofleet import _core
from vofleet.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[2]
DOORWAY = ROOT / "scenarios" / "doorway.yaml"
WALL_X = 10.0      # the doorway's wall, 0.3 m thick (scenarios/doorway.yaml)
WALL_HALF = 0.15


@pytest.fixture(scope="module")
def doorway():
    return load_scenario(DOORWAY).run()


def test_doorway_is_collision_free_and_completes(doorway) -> None:
    m = doorway.metrics
    assert m.collisions.total() == 0, m.collisions
    assert m.steps_in_contact == 0
    assert m.completed
    # Every robot went through: all end beyond the wall.
    for s in doorway.recording.robots:
        assert s.x[-1] > WALL_X + 2.0


def test_doorway_is_narrower_than_the_v_and_wide_enough_for_the_column(doorway) -> None:
    world = doorway.scenario.world
    rf = _core.ReshapingFormation(world.formations[0].shapes, 4, 0.3, world.formations[0].reshape)
    door = _core.measure_corridor(_core.Pose2(x=WALL_X, y=0.0, theta=0.0), 1.0, 1.0, 5.0, world.statics)
    assert door.width_m == pytest.approx(1.6)
    assert rf.required_width_m(0) > door.width_m      # the V does not fit
    assert rf.required_width_m(1) < door.width_m      # the column does


def test_doorway_folds_into_a_column_before_the_wall_and_opens_after_it(doorway) -> None:
    names = doorway.scenario.robot_names
    events = list(doorway.reshapes)
    assert [(e.from_shape, e.to_shape) for e in events] == [(0, 1), (1, 0)], [(e.time_s, e.to_shape) for e in events]
    fold, unfold = events
    t = np.asarray(doorway.recording.t)
    xs = np.array([np.asarray(s.x) for s in doorway.recording.robots])  # robot x instant
    k_fold = int(np.searchsorted(t, fold.time_s))
    k_unfold = int(np.searchsorted(t, unfold.time_s))
    # The fold happens with every robot still before the wall, the V returns with every robot past it.
    assert np.all(xs[:, k_fold] < WALL_X - WALL_HALF - 0.3), xs[:, k_fold]
    assert np.all(xs[:, k_unfold] > WALL_X + WALL_HALF + 0.3), xs[:, k_unfold]
    # While any robot is within a footprint of the wall, the formation is a column.
    shape = np.asarray(doorway.recording.formations[0].shape)
    near_wall = np.any(np.abs(xs - WALL_X) < WALL_HALF + 0.3, axis=0)
    assert near_wall.any()
    assert np.all(shape[near_wall] == 1)
    # The corridor that decided each switch: narrower than the V needs, then wide enough for it.
    world = doorway.scenario.world
    rf = _core.ReshapingFormation(world.formations[0].shapes, 4, 0.3, world.formations[0].reshape)
    assert fold.corridor_width_m < rf.required_width_m(0)
    assert unfold.corridor_width_m >= rf.required_width_m(0) + world.formations[0].reshape.hysteresis_m
    # The V came back: at the end every follower is close to its V slot.
    assert shape[-1] == 0
    for name in names[1:]:
        assert doorway.robot(name).formation_error.final < 0.2, name


def test_followers_never_cross_paths_at_a_switch(doorway) -> None:
    for event in doorway.reshapes:
        a, b = np.asarray(event.from_positions), np.asarray(event.to_positions)
        assert sorted(event.slots) == list(range(len(event.slots)))
        for i in range(len(a)):
            for j in range(i + 1, len(a)):
                gap = _core.segment_segment_distance(a[i], b[i], a[j], b[j])
                assert gap > 0.0, (event.time_s, i, j)


def test_doorway_json_lists_the_reshapes(doorway, tmp_path: Path) -> None:
    data = json.loads(doorway.write_json(tmp_path / "run.json").read_text())
    assert [(e["from"], e["to"]) for e in data["reshape_events"]] == [("v", "column"), ("column", "v")]
    assert "reshape at" in doorway.table()


# ---- the scenario format ------------------------------------------------------------------


def scene() -> dict:
    return copy.deepcopy(load_scenario(DOORWAY).data)


def problems(data: dict) -> list[str]:
    with pytest.raises(ScenarioError) as info:
        load_scenario(data, name="t.yaml")
    return info.value.lines()


def assert_problem(data: dict, field: str, words: str = "") -> None:
    lines = problems(data)
    assert any(field in line and words in line for line in lines), lines


def test_followers_start_at_the_first_shape_and_default_to_every_follower() -> None:
    data = scene()
    del data["formations"][0]["followers"]
    s = load_scenario(data, name="t.yaml")
    assert s.world.formations[0].followers == ["f1", "f2", "f3", "f4"]
    v = _core.v_formation(4, 1.5, math.radians(30.0))
    for robot, slot in zip(s.world.robots[1:], v):
        p = _core.slot_position(leader=s.world.robots[0].start, offset=slot)
        assert robot.start.x == pytest.approx(p[0]) and robot.start.y == pytest.approx(p[1])


def test_every_shape_kind_loads() -> None:
    data = scene()
    data["formations"][0]["shapes"] = [
        {"kind": "line", "spacing_m": 1.0}, {"kind": "wedge", "spacing_m": 1.0},
        {"kind": "diamond", "spacing_m": 1.0},
        {"kind": "offsets", "offsets": [[-1.0, 0.5], [-1.0, -0.5], [-2.0, 0.5], [-2.0, -0.5]]},
        {"kind": "column"},
    ]
    shapes = load_scenario(data, name="t.yaml").world.formations[0].shapes
    assert [s.kind.name for s in shapes] == ["line", "wedge", "diamond", "offsets", "column"]
    assert shapes[4].spacing_m == pytest.approx(_core.FormationShape().spacing_m)  # the C++ default


def test_bad_formations_name_the_field() -> None:
    data = scene()
    data["robots"][1]["slot"] = {"forward_m": -1.0, "left_m": 0.0}
    assert_problem(data, "robots[1].slot", "formations[0]")
    data = scene()
    data["formations"][0]["shapes"][1]["kind"] = "triangle"
    assert_problem(data, "formations[0].shapes[1].kind", "column")
    data = scene()
    data["formations"][0]["shapes"][1] = {"kind": "offsets", "offsets": [[-1, 0], [-2, 0]]}
    assert_problem(data, "formations[0].shapes[1].offsets", "one offset per follower")
    data = scene()
    data["formations"][0]["followers"] = ["f1", "leader"]
    assert_problem(data, "formations[0].followers[1]", "follower of 'leader'")
    data = scene()
    data["formations"][0]["reshape"]["hysteresis_m"] = -0.1
    assert_problem(data, "formations[0].reshape.hysteresis_m", ">= 0")
    data = scene()
    data["formations"][0]["reshape"]["lookahed_m"] = 3.0
    assert_problem(data, "formations[0].reshape.lookahed_m", "lookahead_m")
    data = scene()
    data["formations"][0]["shapes"][1]["spacing_m"] = 0.0
    assert_problem(data, "formations[0].shapes[1].spacing_m", "> 0")
    data = scene()
    data["formations"][0]["shapes"][1]["angle_deg"] = 20.0
    assert_problem(data, "formations[0].shapes[1].angle_deg", "only for kind: v")
    data = scene()
    data["formations"][0]["leader"] = "ghost"
    assert_problem(data, "formations[0].leader", "ghost")
    data = scene()
    data["formations"][0]["shapes"] = []
    assert_problem(data, "formations[0].shapes", "at least one")
    data = scene()
    del data["robots"][1]["leader"]
    data["robots"][1]["path"] = [[0, 0], [1, 0]]
    assert_problem(data, "formations[0].followers[0]", "follower of")


# ---- the binding --------------------------------------------------------------------------


def test_binding_mirrors_the_core_and_pickles() -> None:
    shape = _core.FormationShape(kind=_core.ShapeKind.diamond, spacing_m=2.0)
    slots = _core.shape_slots(shape, 3)
    assert [(s.forward_m, s.left_m) for s in slots] == [
        (pytest.approx(-math.sqrt(2)), pytest.approx(-math.sqrt(2))),
        (pytest.approx(-math.sqrt(2)), pytest.approx(math.sqrt(2))),
        (pytest.approx(-2 * math.sqrt(2)), pytest.approx(0.0))]
    assert _core.shape_width_m(_core.line_formation(4, 1.0)) == pytest.approx(4.0)
    config = load_scenario(DOORWAY).world.formations[0]
    back = pickle.loads(pickle.dumps(config))
    assert back.followers == config.followers and back.shapes[1].kind == _core.ShapeKind.column
    assert back.reshape.lookahead_m == pytest.approx(5.0)
    with pytest.raises(_core.ConfigError) as info:
        _core.shape_slots(_core.FormationShape(kind=_core.ShapeKind.offsets), 2, "s")
    assert info.value.field == "s.offsets"
    assert _core.assign_slots([[0, 0], [1, 0]], [[1, 1], [0, 1]]) == [1, 0]
