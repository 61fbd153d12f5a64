"""The paper's three scenarios: zero collisions, every cell of Tables II-IV set against ours with
a bound argued from what the paper leaves open, and the proof that the obstacles matter (the same
files without avoidance collide)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from vofleet.report import PAPER_TABLES
from vofleet.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
PAPER = {name: ROOT / "scenarios" / f"{name}.yaml" for name in PAPER_TABLES}


@pytest.fixture(scope="module")
def runs() -> dict:
    return {name: load_scenario(path).run() for name, path in PAPER.items()}


@pytest.mark.parametrize("name", list(PAPER))
def test_paper_scenario_is_collision_free(runs: dict, name: str) -> None:
    run = runs[name].to_dict()
    assert run["completed"], run["state"]
    assert run["collisions"]["total"] == 0, run["collisions"]
    for robot in run["robots"]:
        assert robot["collisions"]["total"] == 0, robot
        assert robot["min_clearance_m"] is not None and robot["min_clearance_m"] > 0.0, robot


# ---- Tables II-IV, cell by cell ---------------------------------------------------------------
#
# The paper gives Table I and the tables; it leaves open (NOTES.md) the robot and human radii, the
# obstacles' shapes and places, where and when the humans walk, which robot meets which of them,
# the gains (look-ahead, time constants), the VO horizon, the sample counts and the penalty
# weights. Each bound below is a sum of named terms, each what one of those open choices can move
# the cell by, computed from our scenario file's values (the paper's are unknown): a sidestep, a
# wait for a crossing human, the trailing lag of the slot tracker, the paper's print precision.
# Where a cell is fixed by others (mean v = distance / run length, time = path / v_max + time
# spent slower), it is compared on what it adds to them, so that no bound is counted twice. The
# bounds come from the geometry and the controllers; none uses our results. Where our value lies
# outside, the cell is an xfail below with our value, the paper's and the reason, and README's
# "The paper's Tables II-IV" lists them.


@dataclass(frozen=True)
class OpenChoices:
    """What the paper leaves open, in the numbers of one of our scenario files."""

    dt_s: float
    linger_s: float
    leader_v_max_mps: float          # Table I
    follower_v_max_mps: float        # Table I's 6.5 read as 0.65 (NOTES.md)
    goal_tolerance_m: float
    lookahead_m: float
    tracker_time_constant_s: float
    sidestep_m: float                # robot radius + largest obstacle or human circumradius + margin
    yield_s: float                   # the longest a robot waits for a human crossing its way

    @staticmethod
    def of(name: str) -> "OpenChoices":
        world = load_scenario(PAPER[name]).world
        leader, *followers = world.robots
        sizes = [h.radius_m for h in world.humans]
        for obstacle in world.statics:
            vertices = np.asarray(obstacle.vertices)
            sizes.append(obstacle.circle_radius_m if vertices.size == 0 else
                         float(np.max(np.hypot(*(vertices - vertices.mean(axis=0)).T))))
        robot_radius = max(r.radius_m for r in world.robots)
        margin = leader.vo.safety_margin_m
        # To pass a disc that stands (or walks) on its line a robot moves aside by at most the sum
        # of the radii and the margin: any more is a choice no planner needs to make.
        sidestep = robot_radius + max(sizes) + margin
        # A robot that waits for a human crossing its way waits at most while the human walks
        # across the robot's clearance disc, 2 (r + r_h + margin), at its speed (the slowest here).
        human_clearance = robot_radius + max(h.radius_m for h in world.humans) + margin
        slowest = min(float(np.hypot(*h.velocity)) for h in world.humans)
        return OpenChoices(world.dt_s, world.linger_s, leader.drive.v_max_mps,
                           min(f.drive.v_max_mps for f in followers), leader.pursuit.goal_tolerance_m,
                           leader.pursuit.lookahead_m, followers[0].tracker.time_constant_s, sidestep,
                           2.0 * human_clearance / slowest)


def _paper(name: str, robot: str):
    return PAPER_TABLES[name][2][robot]


def _paper_duration_s(name: str, robot: str) -> float:
    """The paper's run length, from its own row: distance / mean v (NOTES.md: 35.0-35.2 s)."""
    row = _paper(name, robot)
    return row.distance / row.mean_v


def time_spent_slower_s(time_to_target_s: float, distance_m: float, v_max_mps: float) -> float:
    """What a leader lost to driving below v_max: its time to target less its path at v_max."""
    return time_to_target_s - distance_m / v_max_mps


def time_lost_bound_s(c: OpenChoices) -> float:
    # Time to target = distance / v_max + time spent slower; the distance is its own cell. The
    # paper's leader lost no time (distance / time = 0.500-0.501 m/s in all three tables, within
    # its print precision): it sidestepped. Ours may instead wait for the human it meets (the
    # penalty weights that trade slowing against turning are open): at most one crossing,
    # yield_s, plus one period for the step on which arrival is seen.
    return c.yield_s + c.dt_s


def leader_distance_bound_m(c: OpenChoices) -> float:
    # A path that advances along x is no longer than its advance plus the total variation of its
    # lateral offset; one sidestep out and back adds at most 2 sidestep_m. Which robot meets which
    # obstacle is open, so the leader may carry one sidestep more or fewer than the paper's; it
    # stops anywhere within the goal tolerance.
    return 2.0 * c.sidestep_m + c.goal_tolerance_m


def follower_excess_bound_m(c: OpenChoices) -> float:
    # A follower's slot moves as its leader does, so its distance is the leader's plus what it
    # drives off its slot. The paper says both followers went round obstacles at 0 deg and that
    # robot 2 at -45 deg stayed close to its slot; which ones each met is not given: one sidestep
    # more or fewer than the paper's follower, 2 sidestep_m, compared on the excess over the
    # leader so that the leader's own bound is not counted twice.
    return 2.0 * c.sidestep_m


def run_length_bound_s(name: str, c: OpenChoices) -> float:
    # Both runs go on after the leader's arrival: ours linger_s (and the step that ends it), the
    # paper's its run length less its leader's time. The leader's time is its path (compared as
    # the leader's distance) at v_max plus the time it lost (bounded above).
    paper_linger = _paper_duration_s(name, "robot1") - _paper(name, "robot1").time_to_target
    return time_lost_bound_s(c) + c.dt_s + abs(c.linger_s - paper_linger)


# The paper's mean w cells printed with three decimals (NOTES.md, Tables II and III); the rest "0.00".
MEAN_W_DECIMALS = {("paper_0deg", "robot3"): 3, ("paper_m45deg", "robot3"): 3}


def mean_w_bound_radps(name: str, robot: str, c: OpenChoices) -> float:
    # mean w = (final heading - first heading) / run length, exactly (the heading is the integral
    # of w). The paper prints "0.00" (so |w| < 0.005), "-0.000" or "-0.001" (+-0.0005): its robots
    # ended facing the way they started. Ours end facing along the straight path (leader) or along
    # the straight path of their slots (followers), up to the heading their steering law leaves
    # within the goal tolerance at the look-ahead distance, atan(g / Ld).
    decimals = MEAN_W_DECIMALS.get((name, robot), 2)
    return 0.5 * 10.0 ** -decimals + math.atan(c.goal_tolerance_m / c.lookahead_m) / _paper_duration_s(name, robot)



def formation_error_bound_m(name: str, robot: str, c: OpenChoices) -> float:
    # Mean formation error (the statistic the paper leaves open: NOTES.md, report.py's Discussion).
    # 1. Trailing lag: a follower driving v = min(l / t, v_max) trails its slot by v_leader t while
    #    the leader drives; t is open (ours 0.5 s; the paper's robot 2 at -45 deg, 0.194 m, caps
    #    the paper's lag below ours), so the lag may differ by all of ours, over the time the
    #    leader drives.
    t_run = _paper_duration_s(name, robot)
    lag = c.leader_v_max_mps * c.tracker_time_constant_s * _paper(name, "robot1").time_to_target / t_run
    # 2. One encounter more or fewer (which follower meets which obstacle is open, as above): a
    #    follower moves aside by at most sidestep_m and falls behind by at most v_leader * yield_s
    #    while it waits, so its error stays below E = sidestep_m + v_leader yield_s for yield_s, and
    #    then closes at no less than v_follower - v_leader: the integral of the error is at most
    #    E yield_s + E^2 / (2 (v_follower - v_leader)), spread over the run.
    e = c.sidestep_m + c.leader_v_max_mps * c.yield_s
    closing = c.follower_v_max_mps - c.leader_v_max_mps
    encounter = (e * c.yield_s + e * e / (2.0 * closing)) / t_run
    return lag + encounter


# Cells where ours lies outside its argued bound (README, "The paper's Tables II-IV"). All are
# mean w, and all come from what the robots do after the leader has arrived, which the paper does
# not specify; its ~0 mean w shows that its robots ended facing forward. Ours do not, for two
# reasons: the leader at its goal still avoids, and robot3 catching up with it from behind at
# 0.65 m/s is, in its VO, a disc on a collision course, so it drives 0.1-0.15 m on and turns
# 0.03-0.31 rad, which turns the V's slots with it; and eq (7)-(11) steer a follower to a point,
# not a pose, so a follower whose slot moved behind or beside it turns round to reach it and stops
# facing the way it drove in.
CAUSE = " (after the leader's arrival: README, \"The paper's Tables II-IV\")"
XFAIL = {
    ("paper_0deg", "robot2", "mean_w"):
        "ours -0.085 rad/s, paper 0.00: robot2 turns -3.0 rad, all of it after the leader turned "
        "0.2 rad at its goal, which left robot2's slot 0.29 m behind it" + CAUSE,
    ("paper_0deg", "robot3", "mean_w"):
        "ours -0.040 rad/s, paper -0.000: robot3 turns -1.4 rad; 1.6 m from its slot when the "
        "leader arrives (after human2 and the pillar), it drives into it from the left" + CAUSE,
    ("paper_m45deg", "robot3", "mean_w"):
        "ours +0.033 rad/s, paper -0.001: robot3 turns +1.2 rad, -0.9 rad while avoiding and +2.1 "
        "rad catching up with its slot after the leader arrived" + CAUSE,
    ("paper_m90deg", "robot1", "mean_w"):
        "ours 0.0085 rad/s, paper 0.00, bound 0.0078: the leader turns 0.31 rad at its goal, "
        "out of robot3's way" + CAUSE,
    ("paper_m90deg", "robot2", "mean_w"):
        "ours -0.023 rad/s, paper 0.00: robot2 turns -0.84 rad, all of it after the leader turned "
        "at its goal" + CAUSE,
}
CELLS = ("mean_v", "mean_w", "distance_m", "time_to_target_s", "formation_error", "collisions")


def _cases() -> list:
    cases = []
    for name, (_, _, rows) in PAPER_TABLES.items():
        for robot in rows:
            for cell in CELLS:
                reason = XFAIL.get((name, robot, cell))
                marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
                cases.append(pytest.param(name, robot, cell, marks=marks, id=f"{name}-{robot}-{cell}"))
    return cases


@pytest.mark.parametrize("name, robot, cell", _cases())
def test_every_cell_of_the_paper_table_within_its_argued_bound(runs: dict, name: str, robot: str,
                                                               cell: str) -> None:
    c = OpenChoices.of(name)
    paper = _paper(name, robot)
    ours = runs[name].to_dict()
    me = next(r for r in ours["robots"] if r["name"] == robot)
    leader = ours["robots"][0]
    assert (leader["name"], leader["role"]) == ("robot1", "leader")
    follower = me["role"] == "follower"

    def within(value: float, expected: float, bound: float, what: str) -> None:
        print(f"{name} {robot} {what}: ours {value:.4f}, paper {expected:.4f}, difference "
              f"{value - expected:+.4f}, bound +-{bound:.4f}")
        assert abs(value - expected) <= bound, (what, value, expected, bound)

    if cell == "collisions":
        assert me["collisions"]["total"] == paper.collisions == 0, me["collisions"]
    elif cell == "time_to_target_s":
        if paper.time_to_target is None:  # the paper gives it for the leader only; so do we
            assert follower and me["time_to_target_s"] is None
        else:
            v_max = c.leader_v_max_mps
            print(f"{name} {robot} time to target: ours {me['time_to_target_s']:.1f} s, paper "
                  f"{paper.time_to_target:.1f} s")
            within(time_spent_slower_s(me["time_to_target_s"], me["distance_m"], v_max),
                   time_spent_slower_s(paper.time_to_target, paper.distance, v_max), time_lost_bound_s(c),
                   "time to target less distance / v_max (s)")
    elif cell == "distance_m":
        if follower:
            within(me["distance_m"] - leader["distance_m"], paper.distance - _paper(name, "robot1").distance,
                   follower_excess_bound_m(c), "distance beyond the leader's (m)")
        else:
            within(me["distance_m"], paper.distance, leader_distance_bound_m(c), "distance (m)")
    elif cell == "mean_v":
        # mean v = distance / run length in both (the next test; NOTES.md for the paper's rows), so
        # with the distance compared above, what mean v adds is the run length, distance / mean v.
        # The paper's is set off by the time the leaders' paths differ by at v_max (their distance
        # cells), so that what is compared is the lost time and the linger.
        t_ours = me["distance_m"] / me["mean_v"]
        t_paper = (_paper_duration_s(name, robot)
                   + (leader["distance_m"] - _paper(name, "robot1").distance) / c.leader_v_max_mps)
        print(f"{name} {robot} mean v: ours {me['mean_v']:.4f}, paper {paper.mean_v:.3f}")
        within(t_ours, t_paper, run_length_bound_s(name, c), "run length, distance / mean v (s)")
    elif cell == "mean_w":
        within(me["mean_w"], paper.mean_w, mean_w_bound_radps(name, robot, c), "mean w (rad/s)")
    elif cell == "formation_error":
        if paper.formation_error is None:
            assert not follower and me["formation_error"] is None
        else:
            within(me["formation_error"]["mean"], paper.formation_error,
                   formation_error_bound_m(name, robot, c), "formation error, mean (m)")
    else:
        raise AssertionError(cell)


@pytest.mark.parametrize("name", list(PAPER))
def test_mean_velocities_follow_the_papers_convention(runs: dict, name: str) -> None:
    """The identities the mean-v and mean-w bounds above rest on: the run goes on linger_s after
    the leader arrives (the paper's rows imply about 4.5 s), mean v is the distance over the whole
    run, standing still included, and mean w the heading turned over the whole run."""
    result = runs[name]
    run = result.to_dict()
    c = OpenChoices.of(name)
    leader = run["robots"][0]
    assert abs(run["duration_s"] - leader["time_to_target_s"] - c.linger_s) <= c.dt_s + 1e-9, run["duration_s"]
    for robot, series in zip(run["robots"], result.recording.robots):
        assert robot["mean_v"] * run["duration_s"] == pytest.approx(robot["distance_m"], rel=1e-9), robot["name"]
        turned = np.unwrap(np.asarray(series.theta))
        assert robot["mean_w"] * run["duration_s"] == pytest.approx(turned[-1] - turned[0], abs=1e-9), robot["name"]


@pytest.mark.parametrize("name", list(PAPER))
def test_formation_error_reported_four_ways(runs: dict, name: str) -> None:
    for robot in runs[name].to_dict()["robots"]:
        fe = robot["formation_error"]
        if robot["role"] != "follower":
            assert fe is None
            continue
        assert set(fe) == {"mean", "rms", "max", "final"}
        assert all(math.isfinite(v) and v >= 0 for v in fe.values())
        assert fe["mean"] <= fe["rms"] + 1e-12 <= fe["max"] + 2e-12


@pytest.mark.parametrize("name", list(PAPER))
def test_without_avoidance_the_formation_collides(name: str) -> None:
    run = load_scenario(PAPER[name]).without_avoidance().run(record=False).to_dict()
    assert run["avoidance"] is False
    assert run["collisions"]["total"] > 0, run["collisions"]
    # Both kinds of obstacle stand in the way: humans and static obstacles.
    assert run["collisions"]["robot_human"] > 0
    assert run["collisions"]["robot_static"] > 0


def test_json_has_the_documented_keys(runs: dict, tmp_path: Path) -> None:
    path = runs["paper_0deg"].write_json(tmp_path / "run.json")
    data = json.loads(path.read_text())
    assert {"scenario", "dt_s", "duration_s", "robots", "collisions", "min_clearance_m"} <= set(data)
    assert set(data["collisions"]) == {"robot_robot", "robot_human", "robot_static", "total"}
    for robot in data["robots"]:
        assert {"name", "role", "mean_v", "mean_w", "distance_m", "time_to_target_s", "formation_error",
                "collisions", "min_clearance_m", "avoiding_s"} <= set(robot)
        assert robot["role"] in ("leader", "follower", "independent")
    assert [p.name for p in tmp_path.iterdir()] == ["run.json"]  # no temporary file left


def test_time_series_cover_the_run(runs: dict) -> None:
    result = runs["paper_m90deg"]
    n = result.metrics.steps + 1
    assert len(result.recording.t) == n
    for series in result.recording.robots:
        assert len(series.x) == len(series.formation_error) == n


def _vofleet(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "vofleet.cli", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=600)


def test_cli_run_prints_table_and_writes_json(tmp_path: Path) -> None:
    out = _vofleet("run", str(PAPER["paper_0deg"]), "--json", str(tmp_path / "r.json"))
    assert out.returncode == 0, out.stderr
    assert "Mean linear velocity (m/s)" in out.stdout and "robot1 (leader)" in out.stdout
    assert json.loads((tmp_path / "r.json").read_text())["scenario"] == "paper_0deg"


def test_cli_bad_input_exits_2_with_one_line_per_problem(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("dt_s: -1\nrobots: []\n")
    for command in ("run", "validate"):
        out = _vofleet(command, str(bad))
        assert out.returncode == 2
        assert "Traceback" not in out.stderr
        lines = out.stderr.strip().splitlines()
        assert lines == [f"{bad}: dt_s: must be > 0, got -1", f"{bad}: robots: needs at least one robot"]
    out = _vofleet("run", str(PAPER["paper_0deg"]), "--cones", "nobody")
    assert out.returncode == 2 and "nobody" in out.stderr and "Traceback" not in out.stderr


def test_cli_help_shows_usage_defaults_and_units() -> None:
    helps = {}
    for command in ("run", "paper", "validate", "schema", "sweep", "noise-sweep", "bench"):
        out = _vofleet(command, "--help")
        assert out.returncode == 0
        assert "usage: vofleet" in out.stdout
        helps[command] = out.stdout
        if command != "validate":  # its only argument is the files
            assert "(default:" in out.stdout, command
    assert "(m/s)" in helps["run"] and "(rad/s)" in helps["run"]  # the table's columns
    assert "(m)" in helps["noise-sweep"]  # the noise levels


def test_paper_command_writes_report_and_figures(tmp_path: Path) -> None:
    out = _vofleet("paper", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    report = (tmp_path / "REPORT.md").read_text()
    for table in ("Table II", "Table III", "Table IV"):
        assert table in report
    assert "without avoidance" in report
    assert "## Formation-aware avoidance" in report
    for name in PAPER:
        assert f"| {name} | paper |" in report and f"| {name} | formation-aware |" in report
        figure = tmp_path / f"{name}_formation_aware_formation_error.png"
        assert figure.is_file() and figure.stat().st_size > 1000, figure
        assert (tmp_path / f"{name}_formation_aware.json").is_file()
    for name in PAPER:
        for suffix in ("_snapshots.png", "_formation_error.png", "_velocities.png", "_animation.gif"):
            path = tmp_path / f"{name}{suffix}"
            assert path.is_file() and path.stat().st_size > 1000, path
        assert (tmp_path / f"{name}.json").is_file()
        assert (tmp_path / f"{name}_no_avoidance.json").is_file()
    assert "Table II" in out.stdout  # the report is printed too
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary files


def test_schema_doc_is_up_to_date() -> None:
    from vofleet.schema import markdown

    doc = ROOT / "docs" / "scenarios.md"
    assert doc.read_text() == markdown() + "\n", "regenerate with: vofleet schema --out docs/scenarios.md"


@pytest.mark.parametrize("script", ["formation_demo.py", "parameter_loop.py"])
def test_python_examples_run(script: str, tmp_path: Path) -> None:
    args = [str(tmp_path)] if script == "formation_demo.py" else []
    out = subprocess.run([sys.executable, str(ROOT / "examples" / script), *args], capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, out.stdout + out.stderr
    if script == "formation_demo.py":
        assert (tmp_path / "formation_demo_snapshots.png").is_file()
    else:
        assert "horizon (s)" in out.stdout and len(out.stdout.strip().splitlines()) == 6
