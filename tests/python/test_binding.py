"""Tests of the pybind11 binding vofleet._core: types, conversions, errors and a small run.

Random inputs use fixed seeds; a failing case prints the seed and the input.
"""

from __future__ import annotations

import json
import math
import pickle
import sys
import threading
import time
from typing import Callable, Iterator

import numpy as np
import pytest
from numpy.typing import ArrayLike

import vofleet
import vofleet._core
from vofleet import bench
from vofleet._core import (
    CollisionWorld,
    ConfigError,
    DiffDriveParams,
    FormationSide,
    HumanConfig,
    MovingDisc,
    PlannerRobot,
    PlanStatus,
    Pose2,
    RobotConfig,
    RobotRole,
    RunState,
    Simulation,
    SlotOffset,
    StaticObstacle,
    StaticObstacleKind,
    Twist,
    VoParams,
    VoPlanner,
    WheelSpeeds,
    WorldConfig,
    forward_kinematics,
    integrate,
    inverse_kinematics,
    make_convex_polygon,
    point_obstacle_distance,
    slot_position,
    v_slot,
    wrap_angle,
)

SEED = 20240611
CASES = 500


# ---- kinematics ---------------------------------------------------------------------------


def test_forward_of_inverse_kinematics_is_identity() -> None:
    rng = np.random.default_rng(SEED)
    for _ in range(CASES):
        params = DiffDriveParams(
            wheel_radius_m=float(rng.uniform(0.02, 0.5)),
            track_width_m=float(rng.uniform(0.1, 2.0)),
        )
        twist = Twist(v=float(rng.uniform(-3, 3)), w=float(rng.uniform(-5, 5)))
        back = forward_kinematics(inverse_kinematics(twist, params), params)
        assert back.v == pytest.approx(twist.v, abs=1e-12), f"seed {SEED}: {params} {twist}"
        assert back.w == pytest.approx(twist.w, abs=1e-12), f"seed {SEED}: {params} {twist}"

        wheels = WheelSpeeds(left=float(rng.uniform(-20, 20)), right=float(rng.uniform(-20, 20)))
        again = inverse_kinematics(forward_kinematics(wheels, params), params)
        assert again.left == pytest.approx(wheels.left, abs=1e-9), f"seed {SEED}: {wheels}"
        assert again.right == pytest.approx(wheels.right, abs=1e-9), f"seed {SEED}: {wheels}"


def test_integrate_follows_the_closed_form_circle() -> None:
    rng = np.random.default_rng(SEED + 1)
    for _ in range(CASES):
        x, y, theta = rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-math.pi, math.pi)
        v, w, dt = rng.uniform(-1, 1), rng.uniform(-2, 2), rng.uniform(0.01, 3.0)
        if abs(w) < 1e-3:
            w = 1e-3 if w >= 0 else -1e-3
        end = integrate(Pose2(x=x, y=y, theta=theta), Twist(v=v, w=w), dt)
        # The arc about the centre of curvature c = p + (v/w) (-sin theta, cos theta).
        r = v / w
        cx, cy = x - r * math.sin(theta), y + r * math.cos(theta)
        expected_theta = theta + w * dt
        expected_x = cx + r * math.sin(expected_theta)
        expected_y = cy - r * math.cos(expected_theta)
        case = f"seed {SEED + 1}: pose ({x}, {y}, {theta}) twist ({v}, {w}) dt {dt}"
        assert end.x == pytest.approx(expected_x, abs=1e-9), case
        assert end.y == pytest.approx(expected_y, abs=1e-9), case
        assert wrap_angle(end.theta - expected_theta) == pytest.approx(0.0, abs=1e-9), case
        # Driving on a circle keeps the distance to its centre.
        assert math.hypot(end.x - cx, end.y - cy) == pytest.approx(abs(r), rel=1e-9), case


def test_integrate_straight_line() -> None:
    end = integrate(Pose2(x=1.0, y=2.0, theta=math.pi / 2), Twist(v=0.5, w=0.0), 2.0)
    assert (end.x, end.y, end.theta) == pytest.approx((1.0, 3.0, math.pi / 2))


def test_vectors_accept_tuples_lists_and_arrays() -> None:
    p = slot_position(Pose2(x=1.0, y=2.0), SlotOffset(forward_m=1.0, left_m=0.0))
    assert isinstance(p, np.ndarray) and p.dtype == np.float64 and p.shape == (2,)
    np.testing.assert_allclose(p, [2.0, 2.0])
    targets: list[ArrayLike] = [(2.0, 2.0), [2.0, 2.0], np.array([2.0, 2.0])]
    for target in targets:
        disc = MovingDisc(position=target, velocity=(0.0, 0.0))
        np.testing.assert_allclose(disc.position, [2.0, 2.0])


# ---- errors -------------------------------------------------------------------------------


def test_config_error_is_a_value_error_naming_the_field() -> None:
    assert issubclass(ConfigError, ValueError)
    assert vofleet.ConfigError is ConfigError
    with pytest.raises(ConfigError, match=r"drive\.track_width_m") as info:
        DiffDriveParams(track_width_m=-1).validate()
    assert isinstance(info.value, ValueError)
    assert info.value.field == "drive.track_width_m"
    assert "-1" in str(info.value)
    with pytest.raises(ConfigError, match=r"^robots\[0\]\.vo\.linear_samples"):
        VoParams(linear_samples=1).validate("robots[0].vo")


def test_simulation_rejects_a_follower_of_an_unknown_leader() -> None:
    world = WorldConfig(
        robots=[
            RobotConfig(name="leader", path=[(0.0, 0.0), (10.0, 0.0)]),
            RobotConfig(name="follower", leader="ghost"),
        ]
    )
    with pytest.raises(ConfigError, match=r"robots\[1\]\.leader") as info:
        Simulation(world)
    assert "ghost" in str(info.value)
    with pytest.raises(ValueError, match=r"robots\[1\]\.leader"):
        world.validate()


def test_constructors_that_validate_raise_config_error() -> None:
    with pytest.raises(ConfigError, match="horizon_s"):
        VoPlanner(VoParams(horizon_s=0.0), DiffDriveParams())
    with pytest.raises(ConfigError, match="polygon"):
        StaticObstacle.polygon([(0, 0), (1, 1), (2, 2)])  # collinear


# ---- points properties ----------------------------------------------------------------------


def test_path_round_trips_an_n_by_2_array() -> None:
    path = np.array([[0.0, 0.0], [3.0, 1.0], [6.0, -2.5], [10.0, 0.0]])
    robot = RobotConfig(name="r", path=path)
    out = robot.path
    assert out.dtype == np.float64 and out.shape == (4, 2)
    np.testing.assert_array_equal(out, path)
    robot.path = [(1, 2), (3, 4)]  # a list of pairs, ints
    np.testing.assert_array_equal(robot.path, [[1.0, 2.0], [3.0, 4.0]])
    robot.path = []
    assert robot.path.shape == (0, 2)
    human = HumanConfig(waypoints=path)
    np.testing.assert_array_equal(human.waypoints, path)


def test_path_rejects_wrong_shapes_naming_the_field() -> None:
    robot = RobotConfig(name="r")
    with pytest.raises(ValueError, match=r"path.*\(5, 3\)"):
        robot.path = np.zeros((5, 3))
    with pytest.raises(ValueError, match="path"):
        robot.path = [1.0, 2.0]
    with pytest.raises(ValueError, match="path"):
        RobotConfig(path=np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match="waypoints"):
        HumanConfig(waypoints=[(1.0, 2.0, 3.0)])
    with pytest.raises(ValueError, match="vertices"):
        StaticObstacle.polygon(np.zeros((4, 3)))


def test_path_is_a_read_only_copy() -> None:
    robot = RobotConfig(name="r", path=[(0.0, 0.0), (1.0, 0.0)])
    with pytest.raises(ValueError):
        robot.path[0, 0] = 5.0
    assert robot.path[0, 0] == 0.0


def test_polygons_come_back_counter_clockwise() -> None:
    clockwise = [(0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0)]
    ccw = make_convex_polygon(clockwise)
    assert ccw.shape == (4, 2)
    x, y = ccw[:, 0], ccw[:, 1]
    signed_area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    assert signed_area == pytest.approx(1.0)
    obstacle = StaticObstacle.polygon(clockwise, name="square")
    assert obstacle.kind == StaticObstacleKind.polygon
    np.testing.assert_array_equal(obstacle.vertices, ccw)


def test_box_vertices_follow_the_box() -> None:
    box = StaticObstacle.box((1.0, 2.0), 4.0, 2.0, 0.0, "crate")
    assert box.kind == StaticObstacleKind.box
    np.testing.assert_allclose(box.vertices.min(axis=0), [-1.0, 1.0])
    box.box_center = (0.0, 0.0)
    np.testing.assert_allclose(box.vertices.max(axis=0), [2.0, 1.0])
    assert point_obstacle_distance(box, (4.0, 0.0)) == pytest.approx(2.0)


# ---- pickling --------------------------------------------------------------------------------


def test_configs_pickle_round_trip() -> None:
    world = _small_world()
    world.statics = [
        StaticObstacle.circle((3.0, 4.0), 0.5, "post"),
        StaticObstacle.box((6.0, 4.0), 1.0, 0.5, 0.3, "crate"),
        StaticObstacle.polygon([(8.0, 3.0), (9.0, 3.0), (8.5, 4.0)], "wedge"),
    ]
    copy = pickle.loads(pickle.dumps(world))
    assert repr(copy) == repr(world)
    assert copy.robots[1].leader == "leader"
    np.testing.assert_array_equal(copy.robots[0].path, world.robots[0].path)
    assert [s.kind for s in copy.statics] == [
        StaticObstacleKind.circle,
        StaticObstacleKind.box,
        StaticObstacleKind.polygon,
    ]
    drive = pickle.loads(pickle.dumps(DiffDriveParams(v_max_mps=1.5)))
    assert drive.v_max_mps == 1.5 and math.isinf(drive.accel_max_mps2)


# ---- simulation -------------------------------------------------------------------------------


def _small_world() -> WorldConfig:
    """A leader driving 10 m along +x, a follower in a V slot, a human crossing its way."""
    slot = v_slot(1.0, 0.5, FormationSide.left)
    leader = RobotConfig(name="leader", path=[(0.0, 0.0), (10.0, 0.0)])
    start = slot_position(leader.start, slot)
    follower = RobotConfig(
        name="follower", leader="leader", slot=slot, start=Pose2(x=start[0], y=start[1])
    )
    human = HumanConfig(name="walker", start=(5.0, -5.0), velocity=(0.0, 0.5))
    return WorldConfig(dt_s=0.1, time_limit_s=60.0, linger_s=1.0, robots=[leader, follower],
                       humans=[human])


def test_small_world_runs_to_completion() -> None:
    sim = Simulation(_small_world())
    assert sim.state == RunState.running and sim.step_count == 0
    assert sim.roles == [RobotRole.leader, RobotRole.follower]
    assert vofleet._core.robot_roles(_small_world()) == sim.roles
    assert vofleet._core.followers_error([0.2, math.nan, 0.7]) == 0.7
    assert math.isnan(vofleet._core.followers_error([]))
    assert math.isnan(vofleet._core.followers_error([math.nan]))
    # The neighbour order: the human (id 2) before the robots, by index.
    assert [vofleet._core.neighbour_position(i, 2, 1) for i in range(3)] == [1, 2, 0]
    with pytest.raises(IndexError):
        vofleet._core.neighbour_position(3, 2, 1)
    assert sim.robot_index("follower") == 1 and sim.robot_index("nobody") == -1

    metrics = sim.run()
    assert sim.state == RunState.completed
    assert metrics.completed
    assert metrics.steps == sim.step_count > 0
    # Nobody touched anybody: the planner kept every clearance above zero.
    assert metrics.collisions.total() == 0
    assert metrics.min_clearance_m > 0.0
    assert sim.robots[0].reached and sim.robots[0].pose.x == pytest.approx(10.0, abs=0.2)

    d = metrics.to_dict()
    json.dumps(d)  # plain types only
    assert set(d) >= {"dt_s", "duration_s", "steps", "completed", "robots", "collisions",
                      "steps_in_contact", "min_clearance_m", "mean_samples_evaluated"}
    assert d["collisions"] == {"robot_robot": 0, "robot_human": 0, "robot_static": 0, "total": 0}
    leader, follower = d["robots"]
    robot_keys = {"name", "role", "mean_v", "mean_w", "mean_abs_w", "distance_m",
                  "time_to_target_s", "formation_error", "collisions", "steps_in_contact",
                  "min_clearance_m", "avoiding_s", "mean_samples_evaluated", "at_fault", "passive",
                  "stalls", "stalled_s", "w_sign_changes_per_min", "max_linear_accel_mps2",
                  "max_angular_accel_radps2", "accel_limit_violations"}
    assert set(leader) == robot_keys and set(follower) == robot_keys
    assert (leader["name"], leader["role"]) == ("leader", "leader")
    assert follower["role"] == "follower"
    assert isinstance(leader["time_to_target_s"], float) and follower["time_to_target_s"] is None
    assert leader["formation_error"] is None
    assert set(follower["formation_error"]) == {"mean", "rms", "max", "final"}
    assert metrics.robots[0].formation_error is None
    assert metrics.robots[1].formation_error is not None
    assert metrics.robots[1].formation_error.rms >= metrics.robots[1].formation_error.mean

    rec = sim.recording
    n = sim.step_count + 1
    assert rec.t.dtype == np.float64 and rec.t.shape == (n,)
    np.testing.assert_allclose(rec.t, np.arange(n) * 0.1, atol=1e-9)
    assert len(rec.robots) == 2 and len(rec.humans) == 1
    for series in rec.robots:
        for field in ["x", "y", "theta", "v", "w", "v_preferred", "w_preferred", "target_x",
                      "target_y", "formation_error"]:
            values = getattr(series, field)
            assert values.dtype == np.float64 and values.shape == (n,), field
        for field in ["status", "samples_evaluated"]:
            values = getattr(series, field)
            assert values.dtype.kind == "i" and values.shape == (n,), field
    for field in ["x", "y"]:
        assert getattr(rec.humans[0], field).shape == (n,)
    assert np.all(np.isnan(rec.robots[0].formation_error))
    assert np.all(np.isfinite(rec.robots[1].formation_error))
    # The human really crossed: it walked 0.5 m/s along +y the whole run.
    np.testing.assert_allclose(rec.humans[0].y, -5.0 + 0.5 * rec.t, atol=1e-9)
    # The leader had to avoid it at some point.
    assert np.any(rec.robots[0].status == int(PlanStatus.avoiding))


def test_step_advances_the_requested_number_of_steps() -> None:
    sim = Simulation(_small_world())
    assert sim.step(5) == RunState.running
    assert sim.step_count == 5
    assert sim.time_s == pytest.approx(0.5)
    assert sim.step() == RunState.running and sim.step_count == 6
    assert len(sim.recording.t) == 7
    # A finished run does not step further.
    final = sim.step(100000)
    assert final == RunState.completed
    count = sim.step_count
    assert sim.step(10) == RunState.completed and sim.step_count == count
    with pytest.raises(ValueError):
        sim.step(-1)


def test_outputs_are_copies_that_outlive_the_simulation() -> None:
    sim = Simulation(_small_world())
    sim.step(3)
    robots = sim.robots
    recording = sim.recording
    config = sim.config
    sim.step(3)
    assert len(recording.t) == 4  # a snapshot, not a live view
    del sim
    assert robots[1].formation_error_m >= 0.0
    assert config.robots[0].name == "leader"


def test_results_pickle_round_trip() -> None:
    # A sweep sends metrics and recordings back from worker processes.
    sim = Simulation(_small_world())
    metrics = sim.run()
    assert pickle.loads(pickle.dumps(metrics)).to_dict() == metrics.to_dict()
    recording = pickle.loads(pickle.dumps(sim.recording))
    np.testing.assert_array_equal(recording.t, sim.recording.t)
    np.testing.assert_array_equal(recording.robots[1].status, sim.recording.robots[1].status)
    np.testing.assert_array_equal(recording.humans[0].y, sim.recording.humans[0].y)


def test_simulation_collision_world_is_a_read_only_view() -> None:
    sim = Simulation(_small_world())
    world = sim.collisions
    assert isinstance(world, CollisionWorld)
    assert (world.robot_count, world.human_count) == (2, 1)
    with pytest.raises(ValueError, match="Simulation"):
        world.update([(0.0, 0.0), (1.0, 1.0)], [(5.0, 5.0)])
    del sim  # the view keeps its simulation alive
    assert world.episodes.total() == 0
    no_check = _small_world()
    no_check.check_collisions = False
    assert Simulation(no_check).collisions is None


def test_collision_world_counts_contacts() -> None:
    world = CollisionWorld([0.3, 0.3], [0.3], [StaticObstacle.circle((5.0, 0.0), 0.5)])
    step = world.update([(0.0, 0.0), (0.5, 0.0)], [(10.0, 10.0)])
    assert step.new_episodes == 1 and len(step.contacts) == 1
    assert step.contacts[0].penetration_m == pytest.approx(0.1, abs=1e-6)
    assert step.robot_clearance_m.shape == (2,)
    assert world.episodes.robot_robot == 1
    with pytest.raises(ValueError, match="robot_positions"):
        world.update([(0.0, 0.0)], [(10.0, 10.0)])


def test_simulations_in_two_threads_agree_with_one_after_the_other() -> None:
    results: list[dict[str, object]] = [{}, {}]

    def work(k: int) -> None:
        results[k] = Simulation(_small_world()).run().to_dict()

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results[0] == results[1] == Simulation(_small_world()).run().to_dict()


def _python_progress_during(calls: Iterator[Callable[[], object]], rounds: int = 3) -> list[float]:
    """How far a Python thread counts while each call runs in this thread, relative to how far it
    counts in a sleep as long as the call (a sleep releases the GIL), for `rounds` calls.

    A call that releases the GIL lets the counter run beside it: a ratio near 1 on a free core,
    about 0.5 when the two share one with other work (measured on this project's loaded 2-core
    machine). A call that holds the GIL stops the counter, but for the few switch intervals in
    which the two threads hand the GIL over round the call: the interval is set to 0.1 ms here,
    so that this is about 1% of a call of 0.1 s. Both counts are taken in the same conditions a
    moment apart, so a loaded machine scales both."""
    count = [0]
    stop = threading.Event()

    def counter() -> None:
        while not stop.is_set():
            count[0] += 1

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    thread = threading.Thread(target=counter, daemon=True)
    thread.start()
    ratios = []
    try:
        for _ in range(rounds):
            call = next(calls)
            before, start = count[0], time.perf_counter()
            call()
            elapsed = time.perf_counter() - start
            during = count[0] - before
            before = count[0]
            time.sleep(elapsed)
            ratios.append(during / max(1, count[0] - before))
    finally:
        stop.set()
        thread.join()
        sys.setswitchinterval(interval)
    print(f"progress of a Python thread during the call, relative to a sleep: {[round(r, 3) for r in ratios]}")
    return ratios


def _busy_world() -> WorldConfig:
    """100 robots crossing (the bench's crowd, no humans) for 20 s: about 0.2 s of stepping."""
    world = bench.world_config(bench.crowd_scene(100, humans=0, seed=2), time_limit_s=20.0)
    world.threads = 1
    return world


@pytest.mark.parametrize("method", ["step", "run"])
def test_step_and_run_release_the_gil(method: str) -> None:
    """Another Python thread makes progress while one long Simulation.step(n) or run() runs: it
    would stand still if the call held the GIL (the control test below shows the measure tells)."""
    sims = [Simulation(_busy_world()) for _ in range(3)]
    calls = iter([(lambda s=s: s.step(200)) if method == "step" else s.run for s in sims])
    ratios = _python_progress_during(calls)
    assert all(s.step_count == 200 for s in sims)
    # Best of three: a burst of other work can starve the counter in one round, but a call that
    # holds the GIL cannot let it count in any (the control below: under 0.1, measured 0.001-0.03).
    assert max(ratios) > 0.2, ratios


def test_the_gil_measure_tells_a_call_that_holds_it() -> None:
    """The control: sorting a list of floats holds the GIL throughout (no Python code runs in
    it), and the measure of the test above reports the counter standing still."""
    data = np.random.default_rng(SEED).random(1_500_000).tolist()
    ratios = _python_progress_during(iter([lambda: sorted(data)] * 3))
    assert max(ratios) < 0.1, ratios


# ---- planner ---------------------------------------------------------------------------------


def test_planner_avoids_a_disc_head_on() -> None:
    drive = DiffDriveParams()
    planner = VoPlanner(VoParams(), drive)
    robot = PlannerRobot(pose=Pose2(), current=Twist(v=0.5, w=0.0), radius_m=0.3)
    preferred = Twist(v=0.5, w=0.0)
    oncoming = MovingDisc(position=(2.0, 0.0), velocity=(-0.5, 0.0), radius_m=0.3)
    result = planner.plan(robot, preferred, (10.0, 0.0), [oncoming], [], 0.1)
    assert result.status == PlanStatus.avoiding
    cmd = result.command
    assert drive.v_min_mps - 1e-9 <= cmd.v <= drive.v_max_mps + 1e-9
    assert abs(cmd.w) <= drive.w_max_radps + 1e-9
    assert (cmd.v, cmd.w) != (preferred.v, preferred.w)
    # It avoids: held for the horizon, the command keeps the sum of the radii and the margin from
    # the disc driving on (README, "What the planner guarantees"), where the preferred one hits.
    params = planner.params
    for command, clear in ((cmd, True), (preferred, False)):
        gaps = []
        for t in np.linspace(0.0, params.horizon_s, 301):
            p = integrate(robot.pose, command, float(t))
            gaps.append(math.hypot(p.x - (2.0 - 0.5 * t), p.y) - 0.6)
        assert (min(gaps) >= params.safety_margin_m - 1e-9) is clear, (command, min(gaps))
    # With nothing around the preferred command comes back unchanged.
    free = planner.plan(robot, preferred, (10.0, 0.0))
    assert free.status == PlanStatus.free
    assert (free.command.v, free.command.w) == (preferred.v, preferred.w)


# ---- module ------------------------------------------------------------------------------------


def test_version_is_set() -> None:
    assert isinstance(vofleet.__version__, str) and vofleet.__version__
    assert vofleet._core.__version__ == vofleet.__version__


def test_reprs_list_the_fields() -> None:
    text = repr(DiffDriveParams())
    assert text.startswith("DiffDriveParams(") and "track_width_m=0.5" in text
    assert "leader='leader'" in repr(_small_world().robots[1])
