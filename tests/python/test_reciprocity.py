"""Reciprocal modes (vo.reciprocity): from the scenario format and the bench into the core, and
the small dense Circle without contact in every mode."""

from __future__ import annotations

import math

import pytest

from vofleet import _core, bench
from vofleet.scenario import ScenarioError, load_scenario


def two_robots(vo: dict) -> dict:
    return {"defaults": {"vo": vo},
            "robots": [{"name": "a", "start": [0.0, 0.0], "path": [[0, 0], [6, 0]]},
                       {"name": "b", "start": {"x": 6.0, "y": 0.0, "theta_deg": 180.0}, "path": [[6, 0], [0, 0]]}]}


def test_default_is_vo_and_every_mode_loads() -> None:
    assert _core.VoParams().reciprocity == _core.Reciprocity.vo
    assert load_scenario(two_robots({}), name="t.yaml").world.robots[0].vo.reciprocity == _core.Reciprocity.vo
    for name in ("vo", "rvo", "hrvo"):
        world = load_scenario(two_robots({"reciprocity": name}), name="t.yaml").world
        assert [r.vo.reciprocity.name for r in world.robots] == [name, name]


@pytest.mark.parametrize("value", ["orca", "RVO", 1, True, None])
def test_bad_reciprocity_names_the_field(value: object) -> None:
    with pytest.raises(ScenarioError) as info:
        load_scenario(two_robots({"reciprocity": value}), name="t.yaml")
    lines = info.value.lines()
    assert any("defaults.vo.reciprocity" in line and "one of vo, rvo, hrvo" in line for line in lines), lines


def test_the_flag_on_moving_discs() -> None:
    assert _core.MovingDisc().reciprocating is False  # humans and unknown discs: plain VO
    disc = _core.MovingDisc(position=(2.0, 0.0), velocity=(-0.5, 0.0), reciprocating=True)
    assert disc.reciprocating is True
    apex = _core.reciprocal_apex(_core.Reciprocity.rvo, (2.0, 0.0), (0.5, 0.0), (-0.5, 0.0), 0.7)
    assert apex == pytest.approx([0.0, 0.0])


def test_bench_runs_each_scene_per_mode() -> None:
    scenes = bench.scenes_for(["circle"], [4, 6], 4, 1, ["vo", "rvo", "hrvo"])
    assert [(s.n, s.reciprocity) for s in scenes] == [(4, "vo"), (4, "rvo"), (4, "hrvo"),
                                                      (6, "vo"), (6, "rvo"), (6, "hrvo")]
    world = bench.world_config(scenes[2])
    assert all(r.vo.reciprocity == _core.Reciprocity.hrvo for r in world.robots)


@pytest.mark.parametrize("mode", ["vo", "rvo", "hrvo"])
def test_small_dense_circle_has_no_overlap_in_any_mode(mode: str) -> None:
    """The bench's dense differential-drive Circle with N = 10: no contact (FCL episodes), the
    least clearance stays positive, and every robot arrives within 6x its free-flight time."""
    scene = bench.circle_scene(10)
    scene.reciprocity = mode
    world = bench.world_config(scene)
    assert all(r.vo.reciprocity.name == mode for r in world.robots)
    metrics = _core.Simulation(world).run()
    # Free flight: the steps each robot takes alone with the same controller (the bench runs
    # it without avoidance and without the symmetry breaking).
    limit_s = bench.ARRIVAL_FACTOR * scene.free_flight() * scene.dt
    arrivals = [r.time_to_target_s for r in metrics.robots]
    print(f"\n{mode}: completed {metrics.completed} after {metrics.steps} steps, least clearance "
          f"{metrics.min_clearance_m:.3f} m, overlaps {metrics.collisions.total()}, last arrival "
          f"{max(t or math.inf for t in arrivals):.1f} s of {limit_s.min():.1f} s allowed")
    assert metrics.collisions.total() == 0
    assert metrics.min_clearance_m > 0.0
    assert math.isfinite(metrics.min_clearance_m)
    for robot, t, limit in zip(metrics.robots, arrivals, limit_s):
        assert t is not None and t <= limit + 1e-9, (robot.name, t, limit)


def test_scenario_run_honours_the_mode() -> None:
    """Two robots head on: rvo and hrvo take other paths than vo (the mode reaches the planner)."""
    ends = {}
    for mode in ("vo", "rvo", "hrvo"):
        result = load_scenario(two_robots({"reciprocity": mode}), name="t.yaml").run()
        assert result.metrics.collisions.total() == 0
        ends[mode] = result.recording.robots[0].y.copy()
    assert not (ends["rvo"].shape == ends["vo"].shape and (ends["rvo"] == ends["vo"]).all())
    assert not (ends["hrvo"].shape == ends["vo"].shape and (ends["hrvo"] == ends["vo"]).all())
