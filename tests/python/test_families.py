"""The bench's scene families (vofleet.bench.families): their geometry, and vofleet on each of
them at a small size with the bench's settings (the project's defaults, 400 samples).

What every family must give: starts and goals 1.0 m apart (0.4 m gaps) and clear of the walls,
straight paths that free flight drives home, the same scene from the same seed. What vofleet
must do on them: never touch anything (FCL, the simulation's own check). Bringing every robot
home within 6x its free flight does not hold yet in every family (issue "Planner"): those
families are listed in JAMMED with what was measured, as strict xfails, so that a family that
starts to pass must be moved out of the list.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vofleet import _core
from vofleet.bench import families as fam
from vofleet.bench import scenes as sc

SIZES = (10, 50, 200)


def pairwise_min(points: np.ndarray) -> float:
    d = np.hypot(*(points[:, None, :] - points[None, :, :]).transpose(2, 0, 1))
    d[np.diag_indices(len(points))] = np.inf
    return float(d.min())


@pytest.mark.parametrize("name", sorted(fam.FAMILIES))
@pytest.mark.parametrize("n", SIZES)
def test_family_geometry(name: str, n: int) -> None:
    scene = fam.family_scene(name, n, seed=3)
    # Whole groups of about n robots.
    assert 0.5 * n <= scene.n <= 2.0 * n + 8, scene.n
    assert scene.starts.shape == (scene.n, 3) and scene.goals.shape == (scene.n, 2)
    # 1.0 m between centres at the start and at the goals: gaps of 0.4 m.
    assert pairwise_min(scene.starts[:, :2]) >= fam.SPACING_M - 1e-9
    assert pairwise_min(scene.goals) >= fam.SPACING_M - 1e-9
    # Every robot goes somewhere, facing its goal.
    delta = scene.goals - scene.starts[:, :2]
    assert np.all(np.hypot(*delta.T) >= fam.SPACING_M)
    assert np.allclose(np.arctan2(delta[:, 1], delta[:, 0]), scene.starts[:, 2])
    # Clear of the walls, at the start and at the goal, by more than the safety margin.
    for points in (scene.starts[:, :2], scene.goals):
        world = _core.CollisionWorld([scene.radius_m] * scene.n, [], sc.static_obstacles(scene),
                                     clearance_range_m=2.0)
        world.update(np.ascontiguousarray(points), np.zeros((0, 2)))
        assert world.episodes.total() == 0
        assert world.min_clearance_m >= 0.2 - 1e-9
    # Alone, every robot drives its straight path home, and that path keeps clear of the walls
    # (the robots of the check pass through each other: only walls count).
    assert np.all(np.isfinite(scene.free_flight())), scene.free_flight()
    world = _core.CollisionWorld([scene.radius_m] * scene.n, [], sc.static_obstacles(scene), clearance_range_m=2.0)
    for t in np.linspace(0.0, 1.0, 81):
        world.update(np.ascontiguousarray(scene.starts[:, :2] * (1.0 - t) + scene.goals * t), np.zeros((0, 2)))
    assert world.episodes.robot_static == 0, name


@pytest.mark.parametrize("name", sorted(fam.FAMILIES))
def test_family_is_its_seed(name: str) -> None:
    a, b = fam.family_scene(name, 40, seed=5), fam.family_scene(name, 40, seed=5)
    assert np.array_equal(a.starts, b.starts) and np.array_equal(a.goals, b.goals)
    assert np.array_equal(a.obstacles, b.obstacles)


def test_shuffle_is_a_seeded_derangement() -> None:
    a, b = fam.shuffle_scene(49, seed=1), fam.shuffle_scene(49, seed=2)
    assert not np.array_equal(a.goals, b.goals)
    for scene in (a, b):
        # Every goal is another robot's start: a permutation of the cells, none kept.
        starts = {tuple(p) for p in scene.starts[:, :2].round(9)}
        goals = [tuple(p) for p in scene.goals.round(9)]
        assert set(goals) == starts and len(set(goals)) == scene.n
        assert all(g != tuple(s) for g, s in zip(goals, scene.starts[:, :2].round(9)))


def test_walls_where_the_family_says() -> None:
    corridor = fam.corridor_scene(60)
    # Two walls along x whose inner faces are 4 m apart; every robot between them, all the way.
    walls = corridor.obstacles
    assert walls.shape == (2, 5)
    inner = sorted(abs(y) - 0.5 * width for _, y, _, width, _ in walls)
    assert inner == pytest.approx([2.0, 2.0])
    assert np.all(np.abs(corridor.starts[:, 1]) <= 1.0 + 1e-9) and np.all(np.abs(corridor.goals[:, 1]) <= 1.0 + 1e-9)
    half_length = 0.5 * walls[0, 2]
    assert np.all(np.abs(corridor.starts[:, 0]) < half_length) and np.all(np.abs(corridor.goals[:, 0]) < half_length)
    # Half the robots drive each way.
    assert np.sum(corridor.goals[:, 0] > corridor.starts[:, 0]) == corridor.n // 2
    doorway = fam.doorway_scene(20)
    # The wall across x = 0 leaves a door of 2.2 m; every path goes through it.
    tops = sorted(y - 0.5 * width for _, y, _, width, _ in doorway.obstacles if y > 0)
    bottoms = sorted(y + 0.5 * width for _, y, _, width, _ in doorway.obstacles if y < 0)
    assert tops[0] - bottoms[-1] == pytest.approx(2.2)
    assert np.all(np.sign(doorway.starts[:, 0]) == -np.sign(doorway.goals[:, 0]))


def test_the_crossings_cross_at_their_angle() -> None:
    for name, angle in (("cross90", 90.0), ("cross45", 45.0)):
        scene = fam.family_scene(name, 32)
        directions = {round(math.degrees(a), 6) for a in scene.starts[:, 2]}
        assert sorted(directions) == pytest.approx([0.0, angle])


def test_unknown_family_and_bad_size_are_errors() -> None:
    with pytest.raises(ValueError, match="unknown scene family 'spiral'.*swap2"):
        fam.family_scene("spiral", 10)
    with pytest.raises(ValueError, match="at least 2"):
        fam.family_scene("swap2", 1)


def test_scenes_for_sizes_the_families_and_caps_them() -> None:
    scenes = sc.scenes_for(["swap4", "circle"], [16, 2000], crowd_n=10, seed=0)
    assert [(s.name, s.n) for s in scenes] == [("swap4", 16), ("circle", 16), ("circle", 2000)]


# What vofleet does on each family, at about 16 robots, with the bench's settings.

#: Families where not every robot is home within 6x its free flight yet, with what was
#: measured (robots home of the scene's, and the overlaps: 0).
JAMMED = {
    "corridor": "15 of 18 home in time: the last meet face to face between the walls; 0 contacts",
    "cross90": "17 of 18 home in time: the last circles its goal, walled in by robots home round it; 0 contacts",
    "shuffle": "10 of 16 home in time; 0 contacts",
    "swap2": "17 of 18 home in time: one is walled in by the other group's robots home round it; 0 contacts",
}


def run_family(name: str, n: int = 16):  # -> (scene, metrics)
    scene = fam.family_scene(name, n, seed=0)
    sim = _core.Simulation(sc.world_config(scene))
    sim.run()
    return scene, sim.metrics()


@pytest.mark.parametrize("name", sorted(fam.FAMILIES))
def test_vofleet_never_touches_anything(name: str) -> None:
    scene, metrics = run_family(name)
    assert metrics.collisions.total() == 0, (name, metrics.collisions)
    assert metrics.min_clearance_m > 0.0


@pytest.mark.parametrize("name", [pytest.param(name, marks=pytest.mark.xfail(reason=JAMMED[name], strict=True))
                                  if name in JAMMED else name for name in sorted(fam.FAMILIES)])
def test_vofleet_brings_every_robot_home_in_time(name: str) -> None:
    scene, metrics = run_family(name)
    free = scene.free_flight()
    late = [(i, r.time_to_target_s) for i, r in enumerate(metrics.robots)
            if r.time_to_target_s is None or round(r.time_to_target_s / scene.dt) > sc.ARRIVAL_FACTOR * free[i]]
    assert not late, late


def test_jammed_families_are_families() -> None:
    assert set(JAMMED) <= set(fam.FAMILIES)
