"""Property tests (Hypothesis): the planner's limits and safety, the integrator, and a scenario
loader that answers arbitrary input with its own error only. The seed is derandomised in CI
(print_blob shows the failing example to replay)."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import numpy as np
import pytest
import yaml

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import vofleet as vf  # noqa: E402
from vofleet.scenario import ScenarioError, load_scenario  # noqa: E402

SETTINGS = settings(max_examples=300, deadline=None, derandomize=True, print_blob=True,
                    suppress_health_check=[HealthCheck.too_slow])
finite = st.floats(min_value=-20.0, max_value=20.0, allow_nan=False, allow_infinity=False)
DRIVE = vf.DiffDriveParams(wheel_speed_max_radps=6.0)
VO = vf.VoParams()
RADIUS = 0.3


@st.composite
def scenes(draw):
    pose = vf.Pose2(x=draw(finite), y=draw(finite), theta=draw(st.floats(-math.pi, math.pi)))
    preferred = vf.Twist(v=draw(st.floats(-1.0, 1.0)), w=draw(st.floats(-2.0, 2.0)))
    discs = []
    for _ in range(draw(st.integers(0, 6))):
        angle = draw(st.floats(-math.pi, math.pi))
        dist = draw(st.floats(0.8, 6.0))
        discs.append(vf.MovingDisc(position=[pose.x + dist * math.cos(angle), pose.y + dist * math.sin(angle)],
                                   velocity=[draw(st.floats(-1.0, 1.0)), draw(st.floats(-1.0, 1.0))],
                                   radius_m=draw(st.floats(0.1, 0.5))))
    target = [pose.x + draw(finite), pose.y + draw(finite)]
    return pose, preferred, discs, target


def arc(pose: vf.Pose2, twist: vf.Twist, t: np.ndarray) -> np.ndarray:
    """Closed-form unicycle positions (written here, independent of the core)."""
    if abs(twist.w) < 1e-9:
        local = np.stack([twist.v * t, np.zeros_like(t)], axis=1)
    else:
        r = twist.v / twist.w
        local = np.stack([r * np.sin(twist.w * t), r * (1.0 - np.cos(twist.w * t))], axis=1)
    c, s = math.cos(pose.theta), math.sin(pose.theta)
    return np.stack([pose.x + c * local[:, 0] - s * local[:, 1], pose.y + s * local[:, 0] + c * local[:, 1]], axis=1)


@SETTINGS
@given(scenes())
def test_planner_commands_are_within_limits_and_admissible_ones_are_safe(scene) -> None:
    pose, preferred, discs, target = scene
    planner = vf.VoPlanner(VO, DRIVE)
    result = planner.plan(vf.PlannerRobot(pose=pose, current=vf.Twist(), radius_m=RADIUS), preferred, target,
                          discs, [], 0.1)
    cmd = result.command
    assert math.isfinite(cmd.v) and math.isfinite(cmd.w)
    assert DRIVE.v_min_mps - 1e-9 <= cmd.v <= DRIVE.v_max_mps + 1e-9
    assert abs(cmd.w) <= DRIVE.w_max_radps + 1e-9
    wheels = vf.inverse_kinematics(cmd, DRIVE)
    assert max(abs(wheels.left), abs(wheels.right)) <= DRIVE.wheel_speed_max_radps * (1 + 1e-9)
    if result.status not in (vf.PlanStatus.free, vf.PlanStatus.avoiding):
        return
    t = np.linspace(0.0, VO.horizon_s, 301)
    path = arc(pose, cmd, t)
    for d in discs:
        start_gap = math.hypot(d.position[0] - pose.x, d.position[1] - pose.y) - RADIUS - d.radius_m
        if start_gap < VO.safety_margin_m:
            continue  # already inside the margin: the planner only promises not to close in
        centres = np.asarray(d.position) + np.outer(t, d.velocity)
        gaps = np.hypot(*(path - centres).T) - RADIUS - d.radius_m
        assert gaps.min() >= VO.safety_margin_m - 1e-6, (gaps.min(), cmd)


@SETTINGS
@given(finite, finite, st.floats(-10, 10), st.floats(-2, 2), st.floats(-5, 5), st.floats(0, 5))
def test_integrator_is_finite_for_finite_input(x, y, theta, v, w, dt) -> None:
    p = vf.integrate(vf.Pose2(x=x, y=y, theta=theta), vf.Twist(v=v, w=w), dt)
    assert all(math.isfinite(c) for c in (p.x, p.y, p.theta))
    assert -math.pi < p.theta <= math.pi
    assert math.hypot(p.x - x, p.y - y) <= abs(v) * dt + 1e-9  # a chord is no longer than its arc


yaml_scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12),
                         st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8))
yaml_keys = st.sampled_from(["dt_s", "robots", "humans", "obstacles", "name", "start", "path", "leader",
                             "slot", "radius_m", "drive", "vo", "x", "y", "circle", "box", "polygon",
                             "center", "vertices", "sweep", "defaults", "velocity", "bogus"])
yaml_trees = st.recursive(yaml_scalars, lambda children: st.one_of(
    st.lists(children, max_size=4), st.dictionaries(yaml_keys, children, max_size=5)), max_leaves=30)


@SETTINGS
@given(yaml_trees)
def test_loader_raises_only_its_own_error_on_arbitrary_trees(tree) -> None:
    try:
        load_scenario(tree if isinstance(tree, dict) else {"robots": tree}, name="fuzz.yaml")
    except ScenarioError as error:
        assert str(error).startswith("fuzz.yaml")


@SETTINGS
@given(yaml_trees)
def test_loader_raises_only_its_own_error_on_arbitrary_files(tmp_path_factory, tree) -> None:
    path = tmp_path_factory.mktemp("fuzz") / "f.yaml"
    path.write_text(yaml.safe_dump(tree, allow_unicode=True))
    try:
        load_scenario(path)
    except ScenarioError as error:
        assert str(error).startswith(str(path))


BOMB = "\n".join(["a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]"] + [
    f"{k}: &{k} [" + ", ".join([f"*{p}"] * 9) + "]" for p, k in zip("abcdefgh", "bcdefghi")] + ["robots: *i", ""])


def _cli_measured(*args: str) -> tuple[int, str, float]:
    """Runs `vofleet ARGS`; returns its exit code, stderr and CPU time (user + system, s), from the
    kernel's accounting of that one child (wait4). (Its peak memory there is no measure: Linux
    carries the parent's over exec.)"""
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen([sys.executable, "-m", "vofleet.cli", *args], stdout=subprocess.DEVNULL, stderr=err)
        watchdog = threading.Timer(120.0, proc.kill)  # a hang fails below instead of blocking the suite
        watchdog.start()
        try:
            _, status, usage = os.wait4(proc.pid, 0)
        finally:
            watchdog.cancel()
        proc.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        return proc.returncode, err.read().decode(), usage.ru_utime + usage.ru_stime


@pytest.fixture(scope="module")
def valid_file_cpu_s() -> float:
    """What `vofleet validate` costs on a small valid file (the paper's): start-up, imports, a parse."""
    code, err, cpu_s = _cli_measured("validate", str(Path(__file__).resolve().parents[2] / "scenarios"
                                                     / "paper_0deg.yaml"))
    assert code == 0, err
    return cpu_s


@pytest.mark.parametrize("name, content", [
    ("bomb.yaml", BOMB.encode()),
    ("deep.yaml", b"[" * 20000 + b"]" * 20000),
    ("binary.yaml", bytes(range(256)) * 8),
    ("empty.yaml", b""),
    ("not_yaml.yaml", b"robots: [\n  {name: a,\n"),
    ("latin1.yaml", "name: caf\xe9\n".encode("latin-1")),
])
def test_cli_exits_2_with_one_line_per_problem_promptly(tmp_path: Path, valid_file_cpu_s: float, name: str,
                                                          content: bytes) -> None:
    path = tmp_path / name
    path.write_bytes(content)
    for command in ("validate", "run"):
        code, err, cpu_s = _cli_measured(command, str(path))
        print(f"{command} {name}: exit {code}, {cpu_s:.2f} s CPU ({cpu_s / valid_file_cpu_s:.1f}x a valid file's)")
        assert code == 2, err
        assert "Traceback" not in err
        lines = err.strip().splitlines()
        assert lines and all(line.startswith(str(path)) for line in lines), lines
        # One line per problem, at most ScenarioError.MAX_LINES and a last "... and N more".
        assert len(lines) <= ScenarioError.MAX_LINES + 1 and len(set(lines)) == len(lines), lines
        # Promptly: within 10x the CPU time of validating a small valid file (CPU time, which other
        # work on the machine does not inflate as it does the wall clock). The slowest of these,
        # deep.yaml, takes about 2x: the loader stops at MAX_FILE_NESTING levels, but PyYAML's
        # scanner has read up to 1024 characters ahead by then, each an open bracket it keeps track
        # of (without the limit it went on to Python's recursion limit, 7-11x). What the bound
        # guards against costs far more: the bomb expanded is 9^9 = 387 million list entries
        # (minutes), a hang is killed at 120 s.
        assert cpu_s <= 10.0 * valid_file_cpu_s, (cpu_s, valid_file_cpu_s)
