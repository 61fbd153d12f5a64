"""Nodes started with a bad parameter or a bad scenario exit with code 2 and one clear line
per problem on stderr, never a traceback."""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import SCENARIOS, needs_master, run_node

GOOD = str(SCENARIOS / "paper_0deg.yaml")


#: Bad scenario files: (text replaced, by what) in paper_0deg.yaml.
BAD_FILES = {
    "BAD": ("v_max_mps: 0.5 ", "v_max_mps: -0.5 "),
    "BAD_SIZE": ("length_m: 0.6", "length_m: 1.0e+12"),
    "BAD_NAME": ("robot1", "robot 1"),
    "BAD_BINARY": ("name: paper_0deg", "name: paper_0deg\x00"),
    "BAD_YAML": ("path: [[0.0, 0.0], [15.0, 0.0]]", "path: [[0.0, 0.0], [15.0, 0.0]"),  # malformed: a [ unclosed
}


def _bad_scenario(tmp_path: Path, kind: str) -> str:
    old, new = BAD_FILES[kind]
    text = (SCENARIOS / "paper_0deg.yaml").read_text()
    assert old in text
    path = tmp_path / "bad.yaml"
    path.write_text(text.replace(old, new))
    return str(path)


CASES = {
    # name: (node, params, what the line must say)
    "missing scenario file": ("leader", {"scenario": "/nonexistent/scenario.yaml", "robot": "robot1"},
                              ["~scenario: /nonexistent/scenario.yaml: cannot read the file"]),
    # Without a scenario the robot comes from the server (issue 21), with the format's checks.
    "no scenario, no leader": ("follower", {"robot": "robot2"}, ["~leader: is required without ~scenario"]),
    "server value out of range": ("leader", {"robot": "r1", "drive": {"v_max_mps": 5000.0}},
                                  ["~drive/v_max_mps: must be <= 100"]),
    "server key misspelt": ("leader", {"robot": "r1", "vo": {"horizn_s": 3.0}},
                            ["~vo/horizn_s: ", "horizon_s"]),
    "server slot incomplete": ("follower", {"robot": "r2", "leader": "r1", "slot": {"distance_m": 1.0, "angle_deg": 30}},
                               ["~slot/side: is required"]),
    "slot for a leader": ("leader", {"robot": "r1", "slot": {"forward_m": -1.0, "left_m": 1.0}},
                          ["~slot: is for a follower"]),
    "other robots not names": ("leader", {"robot": "r1", "robots": [3]}, ["~robots[0]: must be a robot name"]),
    "server value over the scenario": ("follower", {"scenario": GOOD, "robot": "robot2",
                                                      "tracker": {"time_constant_s": -1.0}},
                                         ["~tracker/time_constant_s: must be > 0, got -1"]),
    "fleet keys with a scenario": ("leader", {"scenario": GOOD, "robot": "robot1", "robots": ["robot2"]},
                                   ["~robots: is only read without ~scenario"]),
    "invalid scenario": ("world", {"scenario": "BAD"},
                         ["~scenario: ", "bad.yaml: defaults.drive.v_max_mps: must be > 0, got -0.5"]),
    "implausible scenario": ("leader", {"scenario": "BAD_SIZE", "robot": "robot1"},
                             ["~scenario: ", "bad.yaml: obstacles[0].box.length_m: must be <= 10000"]),
    "robot name not a ROS name": ("world", {"scenario": "BAD_NAME"},
                                  ["~scenario: ", "bad.yaml: robots[0].name: must be a ROS name", "'robot 1'"]),
    "binary scenario": ("follower", {"scenario": "BAD_BINARY", "robot": "robot2"},
                        ["~scenario: ", "bad.yaml: not a YAML file (binary content)"]),
    "malformed YAML": ("leader", {"scenario": "BAD_YAML", "robot": "robot1"},
                       ["~scenario: ", "bad.yaml: not valid YAML at line 44, column 3: "]),
    "negative rate": ("follower", {"scenario": GOOD, "robot": "robot2", "rate_hz": -10},
                      ["~rate_hz: must be >= 0, got -10"]),
    "timeout not a number": ("follower", {"scenario": GOOD, "robot": "robot2", "leader_timeout_s": "soon"},
                             ["~leader_timeout_s: must be a number, got 'soon'"]),
    "misspelt parameter": ("leader", {"scenario": GOOD, "robot": "robot1", "rate_hx": 10},
                           ["~rate_hx: unknown parameter (did you mean ~rate_hz?)"]),
    "robot not in the scenario": ("leader", {"scenario": GOOD, "robot": "robot9"}, ["no robot called 'robot9'"]),
    "leader node for a follower": ("leader", {"scenario": GOOD, "robot": "robot2"}, ["run the follower node"]),
    "world real time factor": ("world", {"scenario": GOOD, "real_time_factor": -1},
                               ["~real_time_factor: must be >= 0, got -1"]),
}


@needs_master
@pytest.mark.parametrize("case", list(CASES))
def test_bad_input_gives_one_clear_line(case: str, tmp_path: Path) -> None:
    import rospy

    node, params, expected = CASES[case]
    name = "bad_" + case.replace(" ", "_").replace(",", "")
    rospy.set_param("/use_sim_time", True)
    args = [f"__name:={name}"]
    for key, value in params.items():
        if isinstance(value, str) and value in BAD_FILES:
            value = _bad_scenario(tmp_path, value)
        # Set on the server, typed, as a launch file would.
        rospy.set_param(f"/{name}/{key}", value)
    try:
        out = run_node(node, *args)
    finally:
        rospy.delete_param(f"/{name}")
    assert out.returncode == 2, (out.returncode, out.stdout, out.stderr)
    assert "Traceback" not in out.stderr + out.stdout
    lines = [line for line in out.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"/{name}: ")
    for text in expected:
        assert text in lines[0], lines[0]


@needs_master
def test_formation_launch_with_a_bad_path_ends_with_the_clear_line(launch) -> None:
    run = launch("formation.launch", scenario="/nonexistent/scenario.yaml")
    run.wait(120)
    out = run.output()
    assert "/world: ~scenario: /nonexistent/scenario.yaml: cannot read the file: No such file or directory" in out
    assert "Traceback" not in out
