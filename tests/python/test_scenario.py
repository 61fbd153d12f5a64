"""The scenario loader: what it accepts, and one clear problem per class of bad input."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest

import vofleet
from vofleet.scenario import ScenarioError, load_scenario

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
PAPER = [SCENARIOS / f"paper_{k}.yaml" for k in ("0deg", "m45deg", "m90deg")]


def small_scene() -> dict:
    return {
        "dt_s": 0.1,
        "time_limit_s": 40.0,
        "robots": [
            {"name": "lead", "start": {"x": 0.0, "y": 0.0, "theta_deg": 0.0}, "path": [[0, 0], [6, 0]]},
            {"name": "wing", "leader": "lead", "start": "slot",
             "slot": {"distance_m": 1.5, "angle_deg": 30.0, "side": "left"}},
        ],
        "humans": [{"name": "h", "start": [4.0, -3.0], "heading_deg": 90.0, "speed_mps": 0.4}],
        "obstacles": [{"name": "post", "circle": {"center": [3.0, 2.0], "radius_m": 0.3}}],
    }


def problems_of(data: dict) -> list[str]:
    with pytest.raises(ScenarioError) as info:
        load_scenario(data, name="test.yaml")
    return info.value.lines()


def assert_problem(data: dict, field: str, words: str = "") -> None:
    lines = problems_of(data)
    hits = [line for line in lines if field in line and words in line]
    assert hits, f"no problem naming {field!r} ({words!r}) in {lines}"
    assert all(line.startswith("test.yaml: ") for line in lines)


def test_paper_files_load_and_share_everything_but_the_humans() -> None:
    loaded = [load_scenario(p) for p in PAPER]
    assert [s.name for s in loaded] == ["paper_0deg", "paper_m45deg", "paper_m90deg"]
    for s in loaded:
        assert len(s.world.robots) == 3 and len(s.world.humans) == 2 and len(s.world.statics) == 2
        assert s.world.dt_s == pytest.approx(0.1)
        leader, *followers = s.world.robots
        assert leader.drive.v_max_mps == pytest.approx(0.5)
        assert leader.drive.track_width_m == pytest.approx(0.5)
        assert all(f.drive.v_max_mps == pytest.approx(0.65) for f in followers)
        assert all(r.drive.w_max_radps == pytest.approx(1.0) for r in s.world.robots)
    strip = [{k: v for k, v in s.data.items() if k not in ("name", "description", "humans")} for s in loaded]
    assert strip[0] == strip[1] == strip[2]
    # The humans differ only by their direction of approach: same speed, same radius, and each
    # reaches the same meeting point at the same time.
    for k in range(2):
        humans = [s.world.humans[k] for s in loaded]
        speeds = [float(np.hypot(*h.velocity)) for h in humans]
        assert speeds == pytest.approx([0.5] * 3)
        assert len({h.radius_m for h in humans}) == 1
        # The time T at which the first two files' humans stand at the same point M: the least
        # squares solution of start_0 + v_0 T = start_1 + v_1 T, which must be exact; the third
        # must be at M at T too (to 2 mm: the files write the starts to the millimetre).
        start = [np.asarray(h.start) for h in humans]
        velocity = [np.asarray(h.velocity) for h in humans]
        (t_meet,), *_ = np.linalg.lstsq((velocity[0] - velocity[1])[:, None], start[1] - start[0], rcond=None)
        meet = start[0] + velocity[0] * t_meet
        print(f"human{k + 1}: every file's walks through ({meet[0]:.3f}, {meet[1]:.3f}) at {t_meet:.2f} s")
        assert t_meet > 0
        for p, v in zip(start, velocity):
            np.testing.assert_allclose(p + v * t_meet, meet, atol=2e-3)


@pytest.mark.parametrize("angle, path", list(zip((0.0, -45.0, -90.0), PAPER)))
def test_paper_humans_approach_from_their_direction(angle: float, path: Path) -> None:
    for human in load_scenario(path).world.humans:
        heading = math.degrees(math.atan2(human.velocity[1], human.velocity[0]))
        # Approaching "at angle a" means coming from direction a: walking towards a + 180.
        assert math.isclose((heading - (angle + 180.0) + 180.0) % 360.0 - 180.0, 0.0, abs_tol=1e-9)


def test_dict_and_follower_start_at_slot() -> None:
    s = load_scenario(small_scene())
    lead, wing = s.world.robots
    slot = vofleet.slot_position(leader=lead.start, offset=wing.slot)
    assert (wing.start.x, wing.start.y) == pytest.approx((slot[0], slot[1]))
    assert wing.slot.left_m > 0  # left arm
    assert s.world.humans[0].velocity == pytest.approx([0.0, 0.4], abs=1e-12)


def test_defaults_apply_and_robots_override() -> None:
    data = small_scene()
    data["defaults"] = {"radius_m": 0.25, "drive": {"v_max_mps": 0.4, "w_max_radps": 0.8}}
    data["robots"][1]["drive"] = {"v_max_mps": 0.6}
    lead, wing = load_scenario(data).world.robots
    assert lead.radius_m == wing.radius_m == pytest.approx(0.25)
    assert lead.drive.v_max_mps == pytest.approx(0.4)
    assert wing.drive.v_max_mps == pytest.approx(0.6)
    assert wing.drive.w_max_radps == pytest.approx(0.8)


def test_clockwise_polygon_is_normalised() -> None:
    data = small_scene()
    data["obstacles"] = [{"polygon": {"vertices": [[0, 0], [0, 1], [1, 1], [1, 0]]}}]
    vertices = load_scenario(data).world.statics[0].vertices
    area2 = sum(vertices[i - 1][0] * vertices[i][1] - vertices[i][0] * vertices[i - 1][1] for i in range(4))
    assert area2 > 0  # counter-clockwise


def test_unknown_key_is_an_error_with_a_hint() -> None:
    data = small_scene()
    data["robots"][0]["radus_m"] = 0.3
    assert_problem(data, "robots[0].radus_m", "did you mean 'radius_m'")
    data = small_scene()
    data["robots"][0]["vo"] = {"horizon": 2.0}
    assert_problem(data, "robots[0].vo.horizon", "unknown key")
    data = small_scene()
    data["tyme_limit_s"] = 3
    assert_problem(data, "tyme_limit_s", "unknown key")


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_numbers_are_rejected(value: float) -> None:
    data = small_scene()
    data["robots"][0]["start"]["x"] = value
    assert_problem(data, "robots[0].start.x", "finite")
    data = small_scene()
    data["humans"][0]["start"] = [0.0, value]
    assert_problem(data, "humans[0].start[1]", "finite")


def test_infinite_limit_is_allowed_where_documented() -> None:
    data = small_scene()
    data["robots"][0]["drive"] = {"accel_max_mps2": math.inf}
    assert math.isinf(load_scenario(data).world.robots[0].drive.accel_max_mps2)


def test_angle_keys_are_in_degrees_with_their_bounds_in_degrees() -> None:
    # detour.oncoming_turn_rad is declared with a bound of pi / 2: the file's key is
    # oncoming_turn_deg, bounded by 90 (not by 1.5708).
    data = small_scene()
    data["robots"][0]["detour"] = {"oncoming_turn_deg": 30}
    turn = load_scenario(data).world.robots[0].detour.oncoming_turn_rad
    assert turn == pytest.approx(math.radians(30.0), abs=1e-15)
    data["robots"][0]["detour"] = {"oncoming_turn_deg": 90}
    assert load_scenario(data).world.robots[0].detour.oncoming_turn_rad == pytest.approx(math.pi / 2, abs=1e-15)
    data["robots"][0]["detour"] = {"oncoming_turn_deg": 95}
    assert_problem(data, "robots[0].detour.oncoming_turn_deg", "must be <= 90")


def test_negative_radii_and_limits_are_rejected() -> None:
    data = small_scene()
    data["robots"][1]["radius_m"] = -0.3
    assert_problem(data, "robots[1].radius_m", "must be > 0, got -0.3")
    data = small_scene()
    data["robots"][0]["drive"] = {"v_max_mps": -1}
    assert_problem(data, "robots[0].drive.v_max_mps", "must be > 0")
    data = small_scene()
    data["humans"][0]["radius_m"] = 0
    assert_problem(data, "humans[0].radius_m", "must be > 0")
    data = small_scene()
    data["robots"][1]["slot"]["distance_m"] = -1.5
    assert_problem(data, "robots[1].slot.distance_m", "must be > 0, got -1.5")
    data = small_scene()
    data["obstacles"][0]["circle"]["radius_m"] = -2
    assert_problem(data, "obstacles[0].circle.radius_m", "must be > 0")


def test_follower_of_unknown_leader() -> None:
    data = small_scene()
    data["robots"][1]["leader"] = "nobody"
    assert_problem(data, "robots[1].leader", "nobody")


def test_follower_cycle_and_self_leader() -> None:
    data = small_scene()
    data["robots"][1]["leader"] = "wing"
    data["robots"][1]["start"] = [0, 1]
    assert_problem(data, "robots[1].leader", "another robot")
    data = small_scene()
    data["robots"].append({"name": "third", "leader": "fourth", "start": [0, 2],
                           "slot": {"forward_m": -1, "left_m": 0}})
    data["robots"].append({"name": "fourth", "leader": "third", "start": [0, 3],
                           "slot": {"forward_m": -1, "left_m": 0}})
    assert_problem(data, "leader", "cycle")


def test_duplicate_names() -> None:
    data = small_scene()
    data["robots"][1]["name"] = "lead"
    assert_problem(data, "robots[1].name", "unique")


def test_names_are_unique_among_robots_humans_and_obstacles() -> None:
    data = small_scene()
    data["obstacles"].append(copy.deepcopy(data["obstacles"][0]))
    assert_problem(data, "obstacles[1].name", "unique among robots, humans and obstacles, got 'post' "
                                              "(also obstacles[0].name)")
    data = small_scene()
    data["humans"][0]["name"] = "wing"
    assert_problem(data, "humans[0].name", "(also robots[1].name)")
    # Unnamed humans and obstacles clash with nothing.
    data = small_scene()
    data["humans"].append({"start": [1.0, 1.0], "velocity": [0.0, 0.0]})
    data["humans"].append({"start": [2.0, 1.0], "velocity": [0.0, 0.0]})
    load_scenario(data)


@pytest.mark.parametrize("name", ["../escape", "a/b", ".hidden", "x" * 101, "tab\there", " padded"])
def test_a_scenario_name_must_make_a_file_name(name: str) -> None:
    data = small_scene()
    data["name"] = name
    assert_problem(data, "name", "names the output files")


@pytest.mark.parametrize("field, value, words", [
    (("obstacles", 0, "circle", "radius_m"), 1e12, "must be <= 100"),
    (("robots", 0, "start", "x"), -2e4, "must be within [-10000, 10000]"),
    (("robots", 0, "path", 1, 0), 1e12, "must be within [-10000, 10000]"),
    (("humans", 0, "speed_mps"), 1e3, "must be <= 100"),
    (("humans", 0, "heading_deg"), 720, "must be within [-360, 360]"),
    (("dt_s",), 11.0, "must be <= 10"),
    (("time_limit_s",), 2e5, "must be <= 100000"),
])
def test_numbers_beyond_their_plausible_range_are_refused(field: tuple, value: float, words: str) -> None:
    data = small_scene()
    target = data
    for key in field[:-1]:
        target = target[key]
    target[field[-1]] = value
    path = "".join(f"[{k}]" if isinstance(k, int) else f".{k}" for k in field).lstrip(".")
    assert_problem(data, path, words + " (ranges: docs/scenarios.md)")


def test_numbers_at_their_plausible_bound_are_accepted() -> None:
    data = small_scene()
    data["obstacles"][0]["circle"]["radius_m"] = 100.0
    data["obstacles"][0]["circle"]["center"] = [1e4, -1e4]
    data["humans"][0]["heading_deg"] = -360
    load_scenario(data)


def test_a_run_too_long_or_too_large_to_record_is_refused() -> None:
    data = small_scene()
    data["dt_s"], data["time_limit_s"] = 0.01, 20_000.0  # 2,000,000 steps
    assert_problem(data, "time_limit_s", "must be at most 1000000 control periods")
    data = small_scene()
    data["dt_s"], data["time_limit_s"] = 0.001, 1000.0   # 1,000,000 steps of 3 bodies: allowed
    load_scenario(data)
    data["robots"] += [{"name": f"r{k}", "start": [k, 5.0], "path": [[k, 5.0], [k, 9.0]]} for k in range(100)]
    assert_problem(data, "time_limit_s", "body-steps")


@pytest.mark.parametrize("vertices, words", [
    ([[0, 0], [2, 0], [1, 0.2], [1, 2]], "convex"),           # reflex vertex
    ([[0, 0], [1, 1], [1, 0], [0, 1]], "convex"),             # bow-tie
    ([[0, 0], [1, 0], [2, 0]], "convex"),                     # collinear
    ([[0, 0], [1, 0]], "at least 3"),
    ([[0, 0], [1, 0], [1, 0], [0, 1]], "repeat"),
])
def test_bad_polygons(vertices: list, words: str) -> None:
    data = small_scene()
    data["obstacles"] = [{"name": "rock", "polygon": {"vertices": vertices}}]
    assert_problem(data, "obstacles[0].polygon.vertices", words)


def test_wrong_types_and_shapes() -> None:
    data = small_scene()
    data["dt_s"] = "0.1"
    assert_problem(data, "dt_s", "must be a number")
    data = small_scene()
    data["robots"][0]["path"] = [[1, 2, 3]]
    assert_problem(data, "robots[0].path[0]", "point")
    data = small_scene()
    data["robots"] = {"name": "x"}
    assert_problem(data, "robots", "list")
    data = small_scene()
    data["robots"][0]["avoidance"] = "yes"
    assert_problem(data, "robots[0].avoidance", "true or false")
    data = small_scene()
    data["obstacles"][0] = {"circle": {"center": [0, 0], "radius_m": 1}, "box": {}}
    assert_problem(data, "obstacles[0]", "exactly one")


def test_robot_needs_path_or_leader_and_a_start() -> None:
    data = small_scene()
    del data["robots"][0]["path"]
    assert_problem(data, "robots[0]", "path")
    data = small_scene()
    del data["robots"][0]["start"]
    assert_problem(data, "robots[0].start", "required")
    data = small_scene()
    data["robots"] = []
    assert_problem(data, "robots", "at least one")


def test_every_problem_is_reported_at_once() -> None:
    data = small_scene()
    data["dt_s"] = -1
    data["robots"][0]["radius_m"] = -1
    data["humans"][0]["radius_m"] = -1
    lines = problems_of(data)
    assert len(lines) == 3
    assert sorted(line.split(": must be > 0")[0] for line in lines) == [
        "test.yaml: dt_s", "test.yaml: humans[0].radius_m", "test.yaml: robots[0].radius_m"], lines


def test_files_empty_binary_not_yaml_not_mapping(tmp_path: Path) -> None:
    cases = {
        "empty.yaml": b"   \n",
        "binary.yaml": bytes(range(256)),
        "broken.yaml": b"robots: [\n  - name: a\n",
        "list.yaml": b"- 1\n- 2\n",
        "dup.yaml": b"dt_s: 0.1\ndt_s: 0.2\n",
        # A billion values in a few lines (anchors and aliases), and a list that holds itself.
        "aliases.yaml": ("a0: &a0 [1, 2]\n" + "".join(f"a{k}: &a{k} [{', '.join([f'*a{k - 1}'] * 10)}]\n"
                                                      for k in range(1, 10)) + "robots: *a9\n").encode(),
        "loop.yaml": b"robots: &r [*r]\n",
    }
    expected = {"empty.yaml": "empty", "binary.yaml": "not a YAML file", "broken.yaml": "not valid YAML",
                "list.yaml": "must be a mapping", "dup.yaml": "given twice", "aliases.yaml": "expands to more than",
                "loop.yaml": "expands to more than"}
    for name, content in cases.items():
        path = tmp_path / name
        path.write_bytes(content)
        with pytest.raises(ScenarioError) as info:
            load_scenario(path)
        assert str(path) in str(info.value) and expected[name] in str(info.value), (name, str(info.value))
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "missing.yaml")


def test_nesting_is_refused_past_the_limit_at_the_line_it_goes_past(tmp_path: Path) -> None:
    from vofleet.reader import MAX_FILE_NESTING, read_yaml
    # `a:` is one level (the document's mapping), each list one more.
    at_limit = tmp_path / "at_limit.yaml"
    at_limit.write_text("a: " + "[" * (MAX_FILE_NESTING - 1) + "]" * (MAX_FILE_NESTING - 1) + "\n")
    assert read_yaml(at_limit) is not None
    block = tmp_path / "block.yaml"  # block style, one level per line
    block.write_text("a:\n" + "".join("  " * depth + "- \n" for depth in range(1, MAX_FILE_NESTING + 5)))
    with pytest.raises(ScenarioError) as info:
        read_yaml(block)
    assert info.value.lines() == [f"{block}: not usable YAML at line {MAX_FILE_NESTING + 1}, column "
                                  f"{2 * MAX_FILE_NESTING + 1}: nested more than {MAX_FILE_NESTING} deep"]


def test_scenario_error_is_the_project_exception() -> None:
    assert issubclass(ScenarioError, vofleet.ConfigError)
    assert issubclass(ScenarioError, ValueError)


def test_without_avoidance_leaves_the_original_alone() -> None:
    s = load_scenario(small_scene())
    off = s.without_avoidance()
    assert all(not r.avoidance for r in off.world.robots)
    assert all(r.avoidance for r in s.world.robots)
    assert copy.deepcopy(s.world).robots[0].name == "lead"


def test_symmetry_breaking_keys() -> None:
    data = small_scene()
    data["symmetry_seed"] = 3
    data["defaults"] = {"speed_spread": 0.1}
    data["robots"][1]["speed_spread"] = 0.0
    world = load_scenario(data).world
    assert world.symmetry_seed == 3
    lead, wing = world.robots
    assert lead.speed_spread == pytest.approx(0.1)
    assert wing.speed_spread == 0.0
    # The controller the simulation builds draws from the seed and the robot's name.
    cc = vofleet.controller_config(robot=lead, world=world)
    assert cc.symmetry_seed == vofleet.robot_symmetry_seed(3, "lead")
    assert 0.9 <= cc.symmetry_scale() <= 1.0
    data["robots"][0]["speed_spread"] = 0.7
    assert_problem(data, "speed_spread", "0.5")
    data = small_scene()
    data["symmetry_seed"] = -1
    assert_problem(data, "symmetry_seed")
