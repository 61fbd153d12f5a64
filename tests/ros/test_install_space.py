"""The package from its install space (``catkin_make install``, which tools/ros-test.sh runs into
``build/ros1_ws/install``): the nodes, launch files, messages and scenarios are there, and
formation.launch runs a paper scenario from there alone, without the devel space or the
sources, to the result of ``vofleet run``."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

from conftest import REQUIRE_ROS, SCENARIOS, needs_master, wait_for_nodes_gone

INSTALL = os.environ.get("VOFLEET_ROS_INSTALL", "")
#: Variables a sourced catkin workspace sets: cleared, so that only the install space is seen.
WORKSPACE_VARIABLES = ("ROS_PACKAGE_PATH", "PYTHONPATH", "CMAKE_PREFIX_PATH", "LD_LIBRARY_PATH", "PKG_CONFIG_PATH",
                       "ROSLISP_PACKAGE_DIRECTORIES", "CATKIN_SHELL")

needs_install = pytest.mark.skipif(not INSTALL and not REQUIRE_ROS,
                                   reason="no install space (tools/ros-test.sh sets VOFLEET_ROS_INSTALL)")


def in_install_space(command: str, timeout_s: float) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in WORKSPACE_VARIABLES}
    env["PATH"] = ":".join(p for p in env["PATH"].split(":") if "ros1_ws/devel" not in p)
    return subprocess.run(["bash", "-c", f"source {INSTALL}/setup.bash && {command}"], capture_output=True, text=True,
                          timeout=timeout_s, env=env)


@needs_install
def test_the_install_space_has_the_nodes_launch_files_messages_and_scenarios() -> None:
    assert INSTALL, "VOFLEET_ROS_INSTALL is not set: run tools/ros-test.sh"
    share = Path(INSTALL) / "share" / "vofleet_ros"
    for node in ("world", "leader", "follower", "fleet", "dynparam"):
        assert os.access(Path(INSTALL) / "lib" / "vofleet_ros" / node, os.X_OK), node
    for launch_file in ("formation.launch", "robot.launch", "world.launch", "paper_0deg.launch"):
        assert (share / "launch" / launch_file).is_file(), launch_file
    assert (share / "scenarios" / "paper_0deg.yaml").read_text() == (SCENARIOS / "paper_0deg.yaml").read_text()
    out = in_install_space("python3 -c 'import rospkg, vofleet_ros.msg as m, vofleet_ros.frames; "
                           "print(rospkg.RosPack().get_path(\"vofleet_ros\")); print(m.__file__); "
                           "print(m.ControllerState.STOPPED)'", 60)
    assert out.returncode == 0, out.stderr
    found, module, stopped = out.stdout.split()
    assert Path(found).resolve() == share.resolve()
    assert Path(module).resolve().is_relative_to(Path(INSTALL).resolve()), module
    assert stopped == "5"


@needs_master
@needs_install
def test_formation_launch_runs_from_the_install_space(tmp_path: Path) -> None:
    from vofleet.scenario import load_scenario

    metrics = tmp_path / "metrics.json"
    out = in_install_space(f"roslaunch vofleet_ros paper_0deg.launch real_time_factor:=0 exit_when_done:=true "
                           f"metrics_path:={metrics}", 600)
    wait_for_nodes_gone()
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]
    ros = json.loads(metrics.read_text())
    direct = load_scenario(SCENARIOS / "paper_0deg.yaml").run(record=False).to_dict()
    assert ros["completed"] and ros["collisions"]["total"] == 0, ros["collisions"]
    assert [r["name"] for r in ros["robots"]] == [r["name"] for r in direct["robots"]]
    assert direct["robots"][0]["time_to_target_s"] is not None
    for r, d in zip(ros["robots"], direct["robots"]):
        if d["time_to_target_s"] is None:  # a follower: no target of its own
            assert r["time_to_target_s"] is None, r["name"]
        else:
            assert r["time_to_target_s"] == pytest.approx(d["time_to_target_s"], rel=1e-9), r["name"]
        assert r["distance_m"] == pytest.approx(d["distance_m"], rel=1e-9), r["name"]
