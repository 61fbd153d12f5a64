"""The leader's node is killed in mid-run: the followers brake to a stop within their
leader_timeout_s plus 0.5 s, and nothing collides while they stop."""

from __future__ import annotations

import json
import os
import signal
import threading
from pathlib import Path

from conftest import SCENARIOS, needs_master, node_pid, wait_for

SCENARIO = SCENARIOS / "paper_0deg.yaml"
LEADER_TIMEOUT_S = 0.5
# Late enough that both humans have passed the robots they meet (at 12 s and 22.6 s), so that no
# human walks into a robot standing still afterwards; early enough that the leader still drives.
KILL_AT_S = 26.0


@needs_master
def test_followers_stop_when_the_leader_node_dies(launch, recorder, probe_node: str, tmp_path: Path) -> None:
    from geometry_msgs.msg import Twist
    from vofleet_ros.msg import ControllerState

    followers = ["robot2", "robot3"]
    for name in ["robot1"] + followers:
        recorder.record(f"/{name}/controller_state", ControllerState)
    for name in followers:
        recorder.record(f"/{name}/cmd_vel", Twist)
    killed = threading.Event()
    pid = {}

    def kill_when_due(clock_s: float) -> None:
        if clock_s >= KILL_AT_S and not killed.is_set():
            killed.set()
            os.kill(pid["leader"], signal.SIGKILL)

    metrics_path = tmp_path / "metrics.json"
    run = launch("formation.launch", scenario=SCENARIO, real_time_factor=0, exit_when_done="true",
                 metrics_path=metrics_path, leader_timeout_s=LEADER_TIMEOUT_S)

    def leader_up() -> bool:
        try:
            pid["leader"] = node_pid("/robot1/leader", probe_node)
            return True
        except (LookupError, OSError):
            return False

    wait_for(leader_up, 60, "/robot1/leader to come up")
    recorder.listeners.append(kill_when_due)
    assert run.wait(180) == 0, run.output()[-4000:]
    assert killed.is_set(), "the run ended before the leader could be killed"

    leader_states = recorder.get("/robot1/controller_state")
    last = max(m.header.stamp.to_sec() for _, m in leader_states)
    # It may die before its tick at the kill, or some ticks after it: the world runs as fast as it
    # can while the signal goes out from the recorder's clock callback (on a busy machine the
    # leader got to 27.4 s). Before 29 s it still drives (alone it arrives at 30.9 s).
    assert KILL_AT_S - 0.25 <= last < KILL_AT_S + 3.0, last
    for name in followers:
        states = [(m.header.stamp.to_sec(), m) for _, m in recorder.get(f"/{name}/controller_state")]
        before = [m for t, m in states if last - 1.0 <= t <= last]
        assert any(m.command.linear.x > 0.05 for m in before), f"{name} was not moving before the kill"
        after = [(t, m) for t, m in states if t > last]
        # From its first zero command on, the follower stays stopped and says why.
        moving = [t for t, m in after if m.command.linear.x != 0.0 or m.command.angular.z != 0.0]
        stopped_at = min(t for t, m in after if t > max(moving, default=last))
        print(f"\n{name}: leader's last state at {last:.1f} s, stopped at {stopped_at:.1f} s")
        assert stopped_at - last <= LEADER_TIMEOUT_S + 0.5, (name, last, stopped_at)
        assert all(m.status == ControllerState.STOPPED and "robot1" in m.reason for t, m in after if t >= stopped_at)
        # What was on cmd_vel agrees: only zeros once the follower stopped (the recorder's
        # clock lags the tick by at most a step).
        late = [m for clock, m in recorder.get(f"/{name}/cmd_vel") if clock >= stopped_at + 0.2]
        assert late and all(m.linear.x == 0.0 and m.angular.z == 0.0 for m in late), name

    ros = json.loads(metrics_path.read_text())
    assert ros["state"] == "time_limit"  # the leader never arrives
    assert ros["collisions"]["total"] == 0, ros["collisions"]
    assert all(r["collisions"]["total"] == 0 for r in ros["robots"]), ros["robots"]
