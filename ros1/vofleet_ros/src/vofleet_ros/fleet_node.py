"""The ``fleet`` node: starts one controller per robot of a scenario, each in its namespace.

A launch file can not loop over the robots of a scenario file, so formation.launch starts this
node, which reads the scenario and starts ``/<name>/leader`` for every robot that follows a
path and ``/<name>/follower`` for every robot with a leader, as child processes with their
parameters set on the parameter server: ``~scenario``, ``~robot``, and the fleet's own
``~rate_hz``, ``~odom_timeout_s``, ``~input_sync_s`` and ``~leader_timeout_s`` (followers). A child that
dies is reported and not restarted. On shutdown the children are interrupted, then killed.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time

import rospy
import roslib.packages

from .params import BadInput, Param, fail, load_scenario_or_fail, read_params

PARAMS = [
    Param("scenario", None, "str", doc="path of a scenario file"),
    Param("rate_hz", 0.0, "float", "non_negative", "passed to every controller"),
    Param("odom_timeout_s", 0.5, "float", "positive", "passed to every controller"),
    Param("input_sync_s", 0.2, "float", "non_negative", "passed to every controller"),
    Param("leader_timeout_s", 0.5, "float", "positive", "passed to every follower"),
]


def _die_with_parent() -> None:
    """Runs in a child before exec: Linux sends it SIGTERM when the fleet process dies."""
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def _executable(node_type: str) -> str:
    found = roslib.packages.find_node("vofleet_ros", node_type)
    if not found:
        raise BadInput(f"cannot find the {node_type} node of vofleet_ros (is the workspace sourced?)")
    return found[0]


def main() -> int:
    rospy.init_node("fleet")
    try:
        params = read_params(PARAMS)
        scenario = load_scenario_or_fail(params["scenario"])
        executables = {role: _executable(role) for role in ("leader", "follower")}
    except BadInput as error:
        fail(error)
    children: list[tuple[str, subprocess.Popen]] = []
    for robot in scenario.world.robots:
        role = "follower" if robot.is_follower() else "leader"
        node = f"/{robot.name}/{role}"
        if rospy.has_param(node):  # what an earlier run left there
            rospy.delete_param(node)
        rospy.set_param(f"{node}/scenario", os.path.abspath(params["scenario"]))
        rospy.set_param(f"{node}/robot", robot.name)
        for key in ("rate_hz", "odom_timeout_s", "input_sync_s") + (("leader_timeout_s",) if role == "follower" else ()):
            rospy.set_param(f"{node}/{key}", params[key])
        command = [executables[role], f"__name:={role}", f"__ns:=/{robot.name}"]
        children.append((node, subprocess.Popen(command, preexec_fn=_die_with_parent)))
        rospy.loginfo(f"started {node}")

    stopping = False

    def on_shutdown() -> None:
        nonlocal stopping
        stopping = True
        for _, child in children:
            if child.poll() is None:
                child.send_signal(signal.SIGINT)
        deadline = time.monotonic() + 10.0
        for _, child in children:
            try:
                child.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()

    rospy.on_shutdown(on_shutdown)
    reported: set[str] = set()
    while not rospy.is_shutdown():
        for node, child in children:
            code = child.poll()
            if code is not None and node not in reported and not stopping:
                reported.add(node)
                how = f"signal {-code}" if code < 0 else f"exit code {code}"
                rospy.logwarn(f"{node} has stopped ({how}); it is not restarted")
        time.sleep(0.2)
    return 0
