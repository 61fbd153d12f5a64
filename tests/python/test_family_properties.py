"""Property test (Hypothesis) of the planner on the calls the bench's dense families make: the
guarantees of README's "What the planner guarantees, and its tolerances" on a robot's call from
the middle of a jam, not only on the random discs of test_properties.py.

An example is a family (vofleet.bench.families), a size (10 to 30 robots asked), a seed (the
family's and the symmetry breaking's), a number of steps (0 to 300) and, for some, the drive's
acceleration limits (0.8 m/s^2, 2 rad/s^2). The scene runs that many steps as the bench runs it;
then the next call to the planner of every robot not yet home is rebuilt from the simulation:
its pose and current command, the discs its controller was given (the nearest 10 robots at
their positions and velocities now), the scene's walls, its controller's preferred command and
steering target, dt, and the VoParams and DiffDriveParams the scene gives it. A fresh VoPlanner
answers each call as the robot's own did (checked: status, and command as executed), and the
answer must keep:

- every status: a finite command within v, w and the wheel speeds, and with acceleration
  limits within the dynamic window around the current command; never `invalid_input` (the
  input is valid);
- `free`: the preferred command as the drive executes it (apply_limits), unchanged;
- `free`, `avoiding`: its arc (closed form, test_properties.arc) keeps the sum of radii plus
  safety_margin_m from every disc moving on at its velocity over horizon_s and from every wall
  over static_horizon_s; from a disc or wall already inside the margin it gets no closer than
  now, less the arc's largest deviation from the chords the planner tests (computed here from
  the command);
- `no_admissible`, `braking`: a time to contact within [0, horizon_s]; `braking`: the stop
  (the slowest command within reach: (0, 0) without acceleration limits).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, event, given, note, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import vofleet as vf  # noqa: E402
from vofleet import _core  # noqa: E402
from vofleet.bench import families as fam  # noqa: E402
from vofleet.bench import scenes as sc  # noqa: E402

from test_properties import arc  # noqa: E402

SETTINGS = settings(max_examples=120, deadline=None, derandomize=True, print_blob=True,
                    suppress_health_check=[HealthCheck.too_slow])
#: The acceleration-limited variant's drive limits (m/s^2, rad/s^2).
ACCEL_MPS2, ANGULAR_ACCEL_RADPS2 = 0.8, 2.0
TOL = 1e-6  # m: numerical tolerance of the distances (as test_properties.py's)


@dataclasses.dataclass
class Call:
    """One robot's call to the planner, and what its own planner made of it in the simulation."""

    scene: sc.Scene
    robot: int
    planner_robot: vf.PlannerRobot
    preferred: vf.Twist
    target: np.ndarray
    moving: list
    vo: vf.VoParams
    drive: vf.DiffDriveParams
    sim_status: vf.PlanStatus
    sim_command: vf.Twist


def family_world(scene: sc.Scene, accel: bool):
    """The scene's WorldConfig as the bench builds it, with every drive's acceleration limited if `accel`."""
    config = sc.world_config(scene)
    if accel:
        robots = config.robots
        for r in robots:
            r.drive = vf.DiffDriveParams(v_max_mps=scene.v_max_mps, w_max_radps=scene.w_max_radps,
                                         accel_max_mps2=ACCEL_MPS2, angular_accel_max_radps2=ANGULAR_ACCEL_RADPS2)
        config.robots = robots
    return config


def the_stop(current: vf.Twist, drive: vf.DiffDriveParams, dt: float) -> tuple:
    """The slowest command within reach of `current` in dt: (0, 0) without acceleration limits."""
    reach_v, reach_w = drive.accel_max_mps2 * dt, drive.angular_accel_max_radps2 * dt
    v = min(max(0.0, max(drive.v_min_mps, current.v - reach_v)), min(drive.v_max_mps, current.v + reach_v))
    w = min(max(0.0, max(-drive.w_max_radps, current.w - reach_w)), min(drive.w_max_radps, current.w + reach_w))
    return v, w


def family_calls(name: str, n: int, seed: int, steps: int, accel: bool) -> tuple:
    """The calls of every robot not yet home at step `steps` of the family's scene (or at the
    run's last step, when everyone is home sooner), and how many robots braked on the way there;
    each of those executed the stop (asserted here: the one status visible in the simulation's
    own state alone)."""
    scene = dataclasses.replace(fam.family_scene(name, n, seed), symmetry_seed=seed)
    config = family_world(scene, accel)
    sim = _core.Simulation(config)
    now = sim.robots  # the state at time t, which the next step's controllers read
    braked = 0
    for k in range(steps + 1):
        sim.step()
        after = sim.robots
        for i, (r, rc) in enumerate(zip(after, config.robots)):
            if r.status == vf.PlanStatus.braking:
                braked += 1
                stop = the_stop(now[i].command, rc.drive, scene.dt)
                assert (r.command.v, r.command.w) == pytest.approx(stop, abs=1e-12), (k, i, r, now[i].command)
        if k == steps or sim.state != _core.RunState.running:
            break
        now = after
    calls = []
    for i, rc in enumerate(config.robots):
        if now[i].reached:
            continue
        calls.append(Call(scene, i, vf.PlannerRobot(pose=now[i].pose, current=now[i].command, radius_m=rc.radius_m),
                          after[i].preferred, after[i].steer_target, sim.perceived(i), rc.vo, rc.drive,
                          after[i].status, after[i].command))
    return calls, braked


def chord_deviation(cmd: vf.Twist, span_s: float, pieces: int) -> float:
    """The largest distance (m) between the arc of `cmd` over span_s cut into `pieces` equal
    pieces and the point moving along each piece's chord with it: how far the arc strays from
    what the planner tests (densely sampled: at most a hair below the exact value)."""
    h = span_s / pieces
    s = np.linspace(0.0, h, 2001)
    worst = 0.0
    for k in range(pieces):
        path = arc(vf.Pose2(), cmd, k * h + s)
        chord = path[0] + np.outer(s / h, path[-1] - path[0])
        worst = max(worst, float(np.hypot(*(path - chord).T).max()))
    return worst


def box_distance(box: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance (m) from each point to a wall (centre x, y, length along yaw, width, yaw), 0 inside."""
    cx, cy, length, width, yaw = box
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = points[:, 0] - cx, points[:, 1] - cy
    along, across = c * dx + s * dy, -s * dx + c * dy
    return np.hypot(np.maximum(np.abs(along) - 0.5 * length, 0.0), np.maximum(np.abs(across) - 0.5 * width, 0.0))


@SETTINGS
@given(name=st.sampled_from(sorted(fam.FAMILIES)), n=st.integers(10, 30), seed=st.integers(0, 2**16),
       steps=st.integers(0, 300), accel=st.booleans())
def test_planner_guarantees_hold_on_family_calls(name: str, n: int, seed: int, steps: int, accel: bool) -> None:
    calls, braked = family_calls(name, n, seed, steps, accel)
    assert calls
    if braked:
        event(f"braked on the way{' (accel)' if accel else ''}")
    for call in calls:
        note(f"robot {call.robot}: {call.planner_robot}, preferred {call.preferred}, target {call.target}")
        status = check_call(call)
        event(f"{status.name}{' (accel)' if accel else ''}")  # pytest --hypothesis-show-statistics


def check_call(call: Call) -> vf.PlanStatus:
    """Asserts the guarantees on the planner's answer to `call`; returns its status."""
    vo, drive, scene = call.vo, call.drive, call.scene
    pose, current, radius = call.planner_robot.pose, call.planner_robot.current, call.planner_robot.radius_m
    result = vf.VoPlanner(vo, drive).plan(call.planner_robot, call.preferred, call.target, call.moving,
                                          sc.static_obstacles(scene), scene.dt)
    cmd = result.command
    # The call is the one the robot faced: its own planner (then the drive's limits) said the same.
    assert result.status == call.sim_status, (result.status, call.sim_status)
    executed = vf.apply_limits(cmd, current, scene.dt, drive)
    assert (executed.v, executed.w) == pytest.approx((call.sim_command.v, call.sim_command.w), abs=1e-12)

    assert result.status != vf.PlanStatus.invalid_input
    assert math.isfinite(cmd.v) and math.isfinite(cmd.w)
    assert drive.v_min_mps - 1e-9 <= cmd.v <= drive.v_max_mps + 1e-9
    assert abs(cmd.w) <= drive.w_max_radps + 1e-9
    wheels = vf.inverse_kinematics(cmd, drive)
    assert max(abs(wheels.left), abs(wheels.right)) <= drive.wheel_speed_max_radps * (1 + 1e-9)
    # The dynamic window: reachable from the current command within dt (no limit: everything).
    reach_v, reach_w = drive.accel_max_mps2 * scene.dt, drive.angular_accel_max_radps2 * scene.dt
    assert abs(cmd.v - current.v) <= reach_v + 1e-9 and abs(cmd.w - current.w) <= reach_w + 1e-9, (cmd, current)

    if result.status in (vf.PlanStatus.no_admissible, vf.PlanStatus.braking):
        assert 0.0 <= result.time_to_collision_s <= vo.horizon_s, result.time_to_collision_s
    if result.status == vf.PlanStatus.braking:
        assert (cmd.v, cmd.w) == pytest.approx(the_stop(current, drive, scene.dt), abs=1e-12), (cmd, current)
    if result.status not in (vf.PlanStatus.free, vf.PlanStatus.avoiding):
        return result.status
    if result.status == vf.PlanStatus.free:
        limited = vf.apply_limits(call.preferred, current, scene.dt, drive)
        assert (cmd.v, cmd.w) == pytest.approx((limited.v, limited.w), abs=1e-12), (cmd, call.preferred)

    # Moving discs, moving on at their velocity over the horizon.
    t = np.linspace(0.0, vo.horizon_s, 601)
    path = arc(pose, cmd, t)
    deviation = chord_deviation(cmd, vo.horizon_s, vo.arc_segments)
    here = np.array([pose.x, pose.y])
    for d in call.moving:
        contact = radius + d.radius_m
        start_gap = float(np.hypot(*(d.position - here))) - contact
        gaps = np.hypot(*(path - (d.position + np.outer(t, d.velocity))).T) - contact
        if start_gap >= vo.safety_margin_m:
            assert gaps.min() >= vo.safety_margin_m - TOL, (gaps.min(), d, cmd)
        else:  # already inside the margin: no closer than now, less the arc's deviation
            assert gaps.min() >= start_gap - deviation - TOL, (gaps.min(), start_gap, deviation, d, cmd)
    # Walls, over the static horizon.
    ts = np.linspace(0.0, vo.static_horizon_s, 401)
    static_path = arc(pose, cmd, ts)
    static_deviation = chord_deviation(cmd, vo.static_horizon_s, vo.arc_segments)
    for box in scene.obstacles:
        start = float(box_distance(box, here[None, :])[0]) - radius
        gaps = box_distance(box, static_path) - radius
        if start >= vo.safety_margin_m:
            assert gaps.min() >= vo.safety_margin_m - TOL, (gaps.min(), box, cmd)
        else:
            assert gaps.min() >= start - static_deviation - TOL, (gaps.min(), start, static_deviation, box, cmd)
    return result.status
