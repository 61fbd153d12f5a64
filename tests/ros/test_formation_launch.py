"""The 0-degree paper scenario through formation.launch, with a real roscore, faster than real
time: every cmd_vel at the configured rate, no collision, the leader at its goal, and the
leader's time to target within 10% of ``vofleet run`` of the same file."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from conftest import SCENARIOS, needs_master, wait_for
from vofleet.scenario import load_scenario

SCENARIO = SCENARIOS / "paper_0deg.yaml"


@pytest.fixture(scope="module")
def python_run() -> dict:
    return load_scenario(SCENARIO).run(record=False).to_dict()


@needs_master
def test_paper_0deg_through_ros(launch, recorder, tmp_path: Path, python_run: dict) -> None:
    from geometry_msgs.msg import Twist
    from std_msgs.msg import String
    from vofleet_ros.msg import ControllerState

    robots = [r["name"] for r in python_run["robots"]]
    for name in robots:
        recorder.record(f"/{name}/cmd_vel", Twist)
        recorder.record(f"/{name}/controller_state", ControllerState)
    recorder.record("/world/metrics", String)
    metrics_path = tmp_path / "metrics.json"
    started = time.monotonic()
    run = launch("formation.launch", scenario=SCENARIO, real_time_factor=0, exit_when_done="true",
                 metrics_path=metrics_path)
    code = run.wait(120)
    wall_s = time.monotonic() - started
    assert code == 0, run.output()[-4000:]
    wait_for(lambda: recorder.get("/world/metrics"), 10, "the metrics on /world/metrics")

    ros = json.loads(metrics_path.read_text())
    assert json.loads(recorder.get("/world/metrics")[-1][1].data) == ros
    assert set(ros) == set(python_run)  # the JSON of `vofleet run`
    leader, py_leader = ros["robots"][0], python_run["robots"][0]
    print(f"\nROS: leader time to target {leader['time_to_target']} s, collisions {ros['collisions']['total']}, "
          f"{ros['duration']:.1f} s simulated in {wall_s:.1f} s wall; Python: {py_leader['time_to_target']} s, "
          f"collisions {python_run['collisions']['total']}")

    assert ros["state"] == "completed" and ros["completed"]
    assert ros["collisions"]["total"] == 0, ros["collisions"]
    assert all(r["collisions"]["total"] == 0 for r in ros["robots"])
    assert leader["role"] == "leader" and leader["time_to_target"] is not None  # reached its goal
    assert leader["time_to_target"] == pytest.approx(py_leader["time_to_target"], rel=0.10)
    # The wall time is printed above, not asserted: on a loaded machine "faster than real time"
    # is a measurement, not a property of the code (timings are reported, never asserted).

    # Every controller published one command per period of the scenario's dt_s, on time.
    dt = ros["dt"]
    for name in robots:
        stamps = [m.header.stamp.to_sec() for _, m in recorder.get(f"/{name}/controller_state")]
        commands = recorder.get(f"/{name}/cmd_vel")
        assert stamps[0] <= dt + 1e-6, (name, stamps[0])
        steps = [b - a for a, b in zip(stamps, stamps[1:])]
        assert all(s == pytest.approx(dt, abs=1e-6) for s in steps), (name, sorted(set(round(s, 6) for s in steps)))
        # A tick at t = 0 and one per step; the controllers may tick once more at the end.
        assert ros["steps"] - 1 <= len(stamps) <= ros["steps"] + 2, (name, len(stamps), ros["steps"])
        # One command a tick. The cmd_vel probe may connect some ticks late on a loaded machine
        # (its messages carry no stamp): count from the clock of the first one it heard.
        heard_from = commands[0][0]
        ticks = [t for t in stamps if t >= heard_from - 1e-6]
        assert abs(len(ticks) - len(commands)) <= 1, (name, heard_from, len(ticks), len(commands))
