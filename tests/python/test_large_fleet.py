"""2000 robots through the binding: a few hundred steps of the bench's crowd without a contact,
and the same poses, bit for bit, on one thread and on two (WorldConfig.threads)."""

from __future__ import annotations

import time

import numpy as np
import pytest

from vofleet import _core, bench

ROBOTS = 2000
STEPS = 300
SEED = 1


@pytest.fixture(scope="module")
def runs() -> dict:
    """The crowd stepped STEPS steps with 1 and with 2 controller threads: (simulation, seconds)."""
    # The bench's crowd (bench.crowd_scene: random starts and goals at least half a side apart in
    # a square of 8 m^2 a robot, 126 m here), so robots cross each other's ways from every side.
    # Its humans are left out: they walk straight through everything, so a contact with them is
    # a person walking into a robot (README, "What the planner guarantees"), not a robot's doing.
    # The bench's two dense-crowd settings are put back to the project's defaults: no seeded
    # speed spread (RobotConfig.speed_spread, README advises it for symmetric starts, which
    # these are not) and the default standing speed of the detour.
    scene = bench.crowd_scene(ROBOTS, humans=0, seed=SEED)
    scene.speed_spread = _core.RobotConfig().speed_spread
    scene.standing_speed_mps = _core.DetourParams().standing_speed_mps
    out = {}
    for threads in (1, 2):
        world = bench.world_config(scene, time_limit_s=10.0 * STEPS * scene.dt)
        world.threads = threads
        sim = _core.Simulation(world)
        start = time.perf_counter()
        sim.step(STEPS)
        out[threads] = (sim, time.perf_counter() - start)
        print(f"\n{ROBOTS} robots, {STEPS} steps, {threads} thread(s): {out[threads][1]:.1f} s")
    return out


def _poses(sim) -> np.ndarray:
    return np.array([[r.pose.x, r.pose.y, r.pose.theta] for r in sim.robots])


def test_two_thousand_robots_step_without_contact(runs: dict) -> None:
    sim, _ = runs[1]
    assert sim.step_count == STEPS and sim.state == _core.RunState.running
    metrics = sim.metrics()
    robots = sim.robots
    statuses = [r.status for r in robots]
    print(f"collisions {metrics.collisions.to_dict()}, least clearance {metrics.min_clearance_m:.4f} m, "
          f"planner status at the end: {sum(s != _core.PlanStatus.free for s in statuses)} of {ROBOTS} not free")
    # Ground truth: FCL contact episodes between the footprints (no margin), every step.
    assert metrics.collisions.total() == 0, metrics.collisions.to_dict()
    assert metrics.steps_in_contact == 0
    assert metrics.min_clearance_m > 0.0
    # The claim is not empty: the robots drove, and met. Every one moved, the median one more
    # than half of what STEPS steps at full speed allow, and at the end a quarter or more of
    # them had their preferred command blocked (avoiding, braking, or no admissible sample).
    distances = np.array([r.distance_m for r in metrics.robots])
    full_speed_m = STEPS * sim.config.dt_s * sim.config.robots[0].drive.v_max_mps
    print(f"distance driven: least {distances.min():.1f} m, median {np.median(distances):.1f} m "
          f"of {full_speed_m:.0f} m at full speed")
    assert distances.min() > 0.0 and np.median(distances) > 0.5 * full_speed_m
    assert sum(s != _core.PlanStatus.free for s in statuses) >= ROBOTS // 4


def test_one_thread_and_two_give_the_same_run_bit_for_bit(runs: dict) -> None:
    (one, _), (two, _) = runs[1], runs[2]
    assert two.config.threads == 2 and one.config.threads == 1
    assert _poses(one).tobytes() == _poses(two).tobytes()
    assert [(r.command.v, r.command.w) for r in one.robots] == [(r.command.v, r.command.w) for r in two.robots]
    assert one.metrics().to_dict() == two.metrics().to_dict()
