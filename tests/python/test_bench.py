"""A smoke run of `vofleet bench` (tiny scenes, one repeat) so that the benchmark cannot rot. Its
timings are printed, never asserted: only that every row is there and well formed, that the
outcomes are sane, and that the report, the JSON and the plot are written."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest

from vofleet import bench
from vofleet.cli import main

REQUIRED = {"scene", "n", "impl", "arrived", "home_at_end", "us_per_agent_step", "steps", "completed", "min_distance", "sum_radii",
            "overlaps"}


def test_bench_smoke_run_writes_report_json_and_plot(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    md, js, png = tmp_path / "BENCHMARKS.md", tmp_path / "bench.json", tmp_path / "plot.png"
    impls = "vofleet-planner,vofleet-step,pyrvo-orca,navground-orca,navground-hrvo,numpy"
    code = main(["bench", "--scenes", "circle,crowd,doorway", "--sizes", "4", "--crowd-n", "4", "--repeats", "1",
                 "--budget-s", "20", "--impls", impls, "--out-md", str(md), "--json", str(js), "--plot", str(png)])
    out = capsys.readouterr()
    assert code == 0, out.err
    rows = json.loads(js.read_text())["rows"]
    print("\n" + "\n".join(f"{r['scene']} n={r['n']} {r['impl']} {r.get('driver', '')}: "
                           f"{r.get('us_per_agent_step')} us/agent-step" for r in rows))
    measured = [r for r in rows if "skipped" not in r]
    assert {r["impl"] for r in measured} >= {"vofleet-step", "numpy"}
    for r in measured:
        assert REQUIRED <= set(r), r
        assert r["us_per_agent_step"] > 0 and math.isfinite(r["us_per_agent_step"])
        assert 0 <= r["arrived"] <= r["n"]
        assert 0 <= r["home_at_end"] <= r["n"]
        assert r["steps"] > 0
    for r in rows:
        if r["impl"] == "vofleet-step":
            assert r["overlaps"] == 0, r  # four robots swap on a circle of 4 m or through a door
            assert r["overlaps_at_fault"] == 0, r
            assert r["completed"], r
            assert r["home_at_end"] == r["n"], r  # none left pushed off its goal (station keeping)
        if r.get("driver") == "python-run":
            assert r["binding_us_per_call"] > 0 and math.isfinite(r["binding_us_per_call"]), r
    text = md.read_text()
    assert "| per call (µs) | share |" in text
    assert "| scene | n | impl |" in text and "nproc" in text and "vofleet bench" in text
    assert "## Every scene at a glance" in text and "| doorway | 4 |" in text
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_scenes_have_the_issue_geometry() -> None:
    s = bench.circle_scene(100)
    radius = max(4.0, 1.2 * 100 * 2 * 0.3 / math.pi)
    assert s.n == 100 and s.radius_m == 0.3 and s.dt == 0.1 and s.v_max_mps == 1.0 and s.samples == 400
    assert math.hypot(*s.starts[7, :2]) == pytest.approx(radius)
    assert s.goals[7] == pytest.approx(-s.starts[7, :2])
    rvo = bench.rvo_circle_scene()
    assert (rvo.n, rvo.radius_m, rvo.v_max_mps) == (250, 1.5, 2.0)
    crowd = bench.crowd_scene(20, seed=3)
    again = bench.crowd_scene(20, seed=3)
    assert crowd.humans == 4 and (crowd.starts == again.starts).all() and (crowd.goals == again.goals).all()


def test_numpy_reference_agrees_with_the_cone_test() -> None:
    """The NumPy VO keeps the preferred command when nothing is near; against a head-on disc it
    leaves the preferred command, which the core's cone test (eq 12, _core.in_truncated_cone)
    puts inside the disc's truncated VO, for one the core's test puts outside."""
    import numpy as np

    from vofleet import _core

    scene = bench.circle_scene(2)
    vo = bench.NumpyVo(scene)
    pos = np.array([[0.0, 0.0]])
    theta = np.array([0.0])
    pref = np.array([[1.0, 0.0]])
    target = np.array([[5.0, 0.0]])
    far = vo.plan(pos, theta, pref, target, np.array([[[50.0, 0.0]]]), np.zeros((1, 1, 2)), np.array([[0.3]]),
                  np.array([[True]]))
    assert far[0] == pytest.approx([1.0, 0.0])
    disc_position, disc_velocity = np.array([2.0, 0.0]), np.array([-1.0, 0.0])
    near = vo.plan(pos, theta, pref, target, disc_position[None, None, :], disc_velocity[None, None, :],
                   np.array([[0.3]]), np.array([[True]]))
    assert not np.allclose(near[0], [1.0, 0.0])
    radius = 0.3 + scene.radius_m + vo.margin

    def in_cone(command: np.ndarray) -> bool:
        # The command's chord over the horizon as a velocity, as the NumPy VO tests it.
        chord = vo.chord_local(np.array([command[0]]), np.array([command[1]]))[0] / scene.horizon_s
        return _core.in_truncated_cone(disc_position - pos[0], chord - disc_velocity, radius, scene.horizon_s)

    assert in_cone(pref[0]) and not in_cone(near[0]), near[0]


def test_overlaps_column_says_how_many_were_at_fault() -> None:
    from vofleet.bench.report import overlaps_cell

    assert overlaps_cell({"overlaps": 3, "humans": 20, "overlaps_robot_robot": 1, "overlaps_robot_human": 2,
                          "overlaps_at_fault": 1}) == "3 (1 rr, 2 rh; 1 at fault)"
    assert overlaps_cell({"overlaps": 2, "overlaps_at_fault": 2}) == "2 (2 at fault)"
    assert overlaps_cell({"overlaps": 0, "overlaps_at_fault": 0}) == "0"
    assert overlaps_cell({"overlaps": 4}) == "4"  # a peer: positions only


def test_bad_bench_arguments_exit_2(capsys: pytest.CaptureFixture) -> None:
    assert main(["bench", "--impls", "orca9000"]) == 2
    assert "orca9000" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["circle", "doorway"])
def test_the_cpp_smoke_scene_is_the_one_bench_writes(tmp_path: Path, name: str) -> None:
    """benchmarks/smoke_NAME4.txt (the C++ bench's smoke tests, ctest) are the scenes of 4 robots
    as written now."""
    checked_in = Path(__file__).resolve().parents[2] / "benchmarks" / f"smoke_{name}4.txt"
    scene = bench.circle_scene(4) if name == "circle" else bench.family_scene(name, 4)
    written = bench.write_scene_file(scene, tmp_path / "scene.txt")
    assert checked_in.read_text() == written.read_text(), f"regenerate with bench.write_scene_file(... {name} 4 ...)"


def test_report_breaks_the_planner_down_by_status() -> None:
    row = {"scene": "circle", "n": 10, "impl": "vofleet-planner", "driver": "cpp", "us_per_agent_step": 5.0,
           "planner_by_status": {"free": {"calls": 60, "samples": 1.0, "us_per_call": 1.0},
                                 "avoiding": {"calls": 30, "samples": 90.0, "us_per_call": 10.0},
                                 "no_admissible": {"calls": 10, "samples": 403.0, "us_per_call": 50.0},
                                 "invalid_input": {"calls": 0, "samples": 0.0, "us_per_call": 0.0}}}
    machine = {"cpu": "test", "nproc": 1, "platform": "test", "versions": {}}
    text = bench.markdown([row], machine, "vofleet bench", 1.0)
    table = text.split("## Where the planner's time goes")[1]
    # Time shares: 60 * 1 + 30 * 10 + 10 * 50 = 860 us in all; statuses never met are left out.
    assert "| circle | 10 | avoiding | 30.0 % | 90.0 | 10.00 | 34.9 % |" in table
    assert "| circle | 10 | no_admissible | 10.0 % | 403.0 | 50.00 | 58.1 % |" in table
    assert "invalid_input" not in table


def test_an_executable_older_than_the_sources_is_told(tmp_path: Path) -> None:
    """Without --build-cpp a found vofleet_bench is used as it is: bench warns when sources of the
    checkout changed after it was built (its rows would time older code)."""
    for name in ("CMakeLists.txt", "cpp/src/planner.cpp", "cpp/include/planner.hpp", "benchmarks/bench.cpp"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("")
        os.utime(tmp_path / name, (1000.0, 1000.0))
    exe = tmp_path / "build" / "bench" / "vofleet_bench"
    exe.parent.mkdir(parents=True)
    exe.write_text("")
    os.utime(exe, (2000.0, 2000.0))
    assert bench.newer_sources(exe, tmp_path) == []
    os.utime(tmp_path / "cpp/src/planner.cpp", (3000.0, 3000.0))
    os.utime(tmp_path / "CMakeLists.txt", (3000.0, 3000.0))
    assert bench.newer_sources(exe, tmp_path) == ["CMakeLists.txt", "cpp/src/planner.cpp"]
