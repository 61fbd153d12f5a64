"""The leader's node is killed in mid-run: the followers brake to a stop within their
leader_timeout_s plus 0.5 s (of simulated time), stay stopped, and nothing collides.

Everything the test waits for is an event: the leader's node up, the /clock reaching the kill
time, the launch ending, the last messages arriving; the deadlines are safety nets only. The run
is in lockstep, so the world steps only once every controller that answers has answered: a slow
machine makes the run slower, not different. Only where the kill lands depends on how fast the
signal goes out from the probe's clock callback while the world steps on (a few steps at most;
the assertions are relative to the leader's last tick, and hold anywhere between the humans'
passing and the leader's arrival)."""

from __future__ import annotations

import json
import os
import signal
import threading
from pathlib import Path

from conftest import SCENARIOS, needs_master, node_pid, wait_for
from vofleet.scenario import load_scenario

SCENARIO = SCENARIOS / "paper_0deg.yaml"
LEADER_TIMEOUT_S = 0.5
# Late enough that both humans have passed the robots they meet (at 12 s and 22.6 s), so that no
# human walks into a robot standing still afterwards; before the leader's arrival (30.9 s).
KILL_AT_S = 26.0
# The world waits this long (wall) for the dead leader once, then steps without it; for the live
# controllers it is a safety net. input_sync_s: a controller's tick waits for its inputs, and a
# follower once, after the kill, for its leader's state in vain: shorter than the world's wait,
# so that the world still waits for the followers then.
LOCKSTEP_TIMEOUT_S = 5.0
INPUT_SYNC_S = 2.0


@needs_master
def test_followers_stop_when_the_leader_node_dies(launch, recorder, probe_node: str, tmp_path: Path) -> None:
    from geometry_msgs.msg import Twist
    from vofleet_ros.msg import ControllerState

    arrival_s = load_scenario(SCENARIO).run(record=False).to_dict()["robots"][0]["time_to_target_s"]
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
                 metrics_path=metrics_path, leader_timeout_s=LEADER_TIMEOUT_S, lockstep_timeout_s=LOCKSTEP_TIMEOUT_S,
                 input_sync_s=INPUT_SYNC_S)

    def leader_up() -> bool:
        try:
            pid["leader"] = node_pid("/robot1/leader", probe_node)
            return True
        except (LookupError, OSError):
            return False

    # The world waits for every controller before its first step: the leader is up before t = 0.
    wait_for(leader_up, 120, "/robot1/leader to come up")
    recorder.listeners.append(kill_when_due)
    assert run.wait(300) == 0, run.output()[-4000:]
    assert killed.is_set(), "the run ended before the leader could be killed"
    ros = json.loads(metrics_path.read_text())

    leader_states = recorder.get("/robot1/controller_state")
    last = max(m.header.stamp.to_sec() for _, m in leader_states)
    print(f"\nthe leader's last state at {last:.1f} s (the kill at the probe's clock of {KILL_AT_S:g} s)")
    # It may die before its tick at the kill, or some ticks after it (see the docstring).
    assert last >= KILL_AT_S - 0.25, last
    assert last < arrival_s - 1.0, f"the kill came too late ({last:.1f} s): the leader had (nearly) arrived"
    # The dead leader cost the world one lockstep wait, and only it (the warning the formation
    # test fails on, seen here to be given).
    timeouts = run.lockstep_timeouts()
    assert len(timeouts) == 1 and "from robot1 within" in timeouts[0], timeouts

    # The probe may miss some messages on a loaded machine (a publisher keeps 10 for a subscriber
    # that falls behind): what is asserted holds for every message heard, with or without gaps.
    last_step_s = ros["duration_s"] - ros["dt_s"] - 1e-6
    stop_by_s = last + LEADER_TIMEOUT_S + 0.5
    for name in followers:
        def states_() -> list:
            return sorted(((m.header.stamp.to_sec(), m) for _, m in recorder.get(f"/{name}/controller_state")),
                          key=lambda tm: tm[0])

        # The world needed the state of the last step; it may still be on its way to the probe.
        wait_for(lambda: states_()[-1][0] >= last_step_s, 30, f"{name}'s controller_state of the last step")
        states = states_()
        before = [m for t, m in states if last - 3.0 <= t <= last]
        assert any(m.command.linear.x > 0.05 for m in before), f"{name} was not moving before the kill"
        moving = [t for t, m in states if t > last and (m.command.linear.x != 0.0 or m.command.angular.z != 0.0)]
        print(f"{name}: its last moving command heard at {max(moving, default=last):.1f} s")
        # Every state from leader_timeout_s + 0.5 s after the leader's last tick on: zero, and
        # STOPPED for the silent leader; there are some (the run goes on to its time limit).
        after = [m for t, m in states if t >= stop_by_s]
        assert after, name
        assert all(m.command.linear.x == 0.0 and m.command.angular.z == 0.0 for m in after), (name, moving)
        assert all(m.status == ControllerState.STOPPED and "robot1" in m.reason for m in after), name
        # What was on cmd_vel agrees: it ends in zeros, the last 5 s of standing still at least
        # (the commands carry no stamp; the run stands still for longer than 15 s), once the
        # probe has heard them.
        standing_ticks = int(round((ros["duration_s"] - stop_by_s) / ros["dt_s"]))
        assert standing_ticks > 150, standing_ticks

        def commands() -> list:
            return [(m.linear.x, m.angular.z) for _, m in recorder.get(f"/{name}/cmd_vel")]

        wait_for(lambda: len(commands()) > 50 and all(c == (0.0, 0.0) for c in commands()[-50:]), 30,
                 f"{name}'s last 50 commands on cmd_vel to be zeros")
        assert any(v > 0.05 for v, _ in commands()), f"no driving command of {name} heard"

    assert ros["state"] == "time_limit"  # the leader never arrives
    assert ros["collisions"]["total"] == 0, ros["collisions"]
    assert all(r["collisions"]["total"] == 0 for r in ros["robots"]), ros["robots"]
