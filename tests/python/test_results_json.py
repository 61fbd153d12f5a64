"""A run's JSON has the one shape docs/results.md documents, written alike by run, sweep and to_dict."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

from vofleet import load_scenario

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "results.md"


def documented_keys() -> dict[str, set[str]]:
    """The keys of each table of docs/results.md, by the section's heading."""
    tables: dict[str, set[str]] = {}
    section = ""
    for line in DOC.read_text().splitlines():
        if line.startswith("## "):
            section = line[3:].strip().strip("`")
            tables[section] = set()
        m = re.match(r"\| (`[^|]+`) \|", line)
        if m and section:
            tables[section].update(re.findall(r"`([^`]+)`", m.group(1)))
    return tables


def _finite_or_none_everywhere(value: object) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(_finite_or_none_everywhere(v) for v in value.values())
    if isinstance(value, list):
        return all(_finite_or_none_everywhere(v) for v in value)
    return True


def test_doorway_json_has_exactly_the_documented_keys(tmp_path):
    doc = documented_keys()
    result = load_scenario(ROOT / "scenarios" / "doorway.yaml").run(record=False)
    data = json.loads(result.to_json())
    assert set(data) == doc["Top level"]
    for robot in data["robots"]:
        assert set(robot) == doc["robots[]"], robot["name"]
        for counts in ("collisions", "at_fault", "passive"):
            assert set(robot[counts]) == {"robot_robot", "robot_human", "robot_static", "total"}
    follower = next(r for r in data["robots"] if r["role"] == "follower")
    assert set(follower["formation_error"]) == {"mean", "rms", "max", "final"}
    assert data["reshape_events"], "the doorway reshapes"
    for event in data["reshape_events"]:
        assert set(event) == doc["reshape_events[]"]
    assert data["reshapes"] == len(data["reshape_events"])
    assert _finite_or_none_everywhere(data)
    # The file the CLI writes is the same document.
    path = result.write_json(tmp_path / "doorway.json")
    assert json.loads(path.read_text()) == data


def test_metrics_are_the_cores_with_units():
    result = load_scenario(ROOT / "scenarios" / "paper_0deg.yaml").run(record=False)
    data = result.to_dict()
    core = result.metrics.to_dict()
    assert data["duration_s"] == core["duration_s"] == result.metrics.duration_s
    for ours, theirs, robot in zip(data["robots"], core["robots"], result.metrics.robots):
        assert ours["distance_m"] == theirs["distance_m"] == robot.distance_m
        assert ours["time_to_target_s"] == robot.time_to_target_s
        assert ours["role"] == robot.role.name
