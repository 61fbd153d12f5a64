"""Sweeps: seeded variants, identical on a process pool and a Dask cluster, nothing lost when
killed, each run replayable alone."""

from __future__ import annotations

import copy
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from vofleet.scenario import ScenarioError, load_scenario
from vofleet.sweep import SweepSpec, read_rows, run_seed, run_sweep, run_variant, summarise, variant

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "scenarios" / "paper_0deg.yaml"


def rows_without_timing(rows: list[dict]) -> list[dict]:
    return [json.loads(json.dumps(r)) for r in rows]


def test_run_seeds_are_spawned_children() -> None:
    a = np.random.default_rng(np.random.SeedSequence(11).spawn(50)[7]).random(3)
    assert np.array_equal(run_seed(11, 7).random(3), a)
    assert not np.array_equal(run_seed(11, 8).random(3), a)


def test_variant_draws_within_the_ranges() -> None:
    data = load_scenario(PAPER).data
    spec = SweepSpec.parse(data["sweep"], "paper")
    base_headings = [h["heading_deg"] for h in data["humans"]]
    for k in range(50):
        out, drawn = variant(data, spec, run_seed(3, k))
        for human, base, d in zip(out["humans"], base_headings, drawn["humans"]):
            assert 0.3 <= human["speed_mps"] <= 1.0
            assert abs(human["heading_deg"] - base) <= 30.0 + 1e-9
            assert d["speed_mps"] == human["speed_mps"]
        for robot in out["robots"]:
            if "slot" in robot:
                assert robot["slot"]["distance_m"] >= 1.2 and robot["slot"]["distance_m"] <= 1.8
                assert 20.0 <= robot["slot"]["angle_deg"] <= 40.0
        load_scenario(out)  # every variant is a valid scenario
    assert "sweep" in data  # the original is left alone


def test_sweep_section_is_validated(tmp_path: Path) -> None:
    text = PAPER.read_text().replace("human_speed_mps: [0.3, 1.0]", "human_speed_mps: [1.0, 0.3]")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(ScenarioError, match=r"sweep.human_speed_mps: low must not exceed high"):
        load_scenario(bad)
    bad.write_text(PAPER.read_text().replace("obstacle_position_m: 0.3", "obstacle_jitter_m: 0.3"))
    with pytest.raises(ScenarioError, match=r"sweep.obstacle_jitter_m: unknown key"):
        load_scenario(bad)


def test_a_failing_run_is_recorded_not_raised() -> None:
    data = load_scenario(PAPER).data
    broken = dict(data, dt_s=-1.0)
    row = run_variant(broken, {}, {}, seed=0, k=0, name="broken")
    assert row["ok"] is False and "dt_s" in row["error"]


def test_process_pool_and_local_dask_cluster_agree(tmp_path: Path) -> None:
    distributed = pytest.importorskip("dask.distributed")
    pool_rows = run_sweep(str(PAPER), runs=6, seed=5, out=tmp_path / "pool.jsonl", workers=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        dask_rows = run_sweep(str(PAPER), runs=6, seed=5, out=tmp_path / "dask.jsonl", client=client)
    assert [r["run"] for r in pool_rows] == list(range(6))
    assert rows_without_timing(pool_rows) == rows_without_timing(dask_rows)
    assert all(r["ok"] for r in pool_rows)
    # Different runs really differ.
    assert len({json.dumps(r["drawn"]) for r in pool_rows}) == 6


def test_replaying_one_run_gives_its_row(tmp_path: Path) -> None:
    rows = run_sweep(str(PAPER), runs=4, seed=9, out=tmp_path / "s.jsonl", workers=1)
    out = subprocess.run([sys.executable, "-m", "vofleet.cli", "run", str(PAPER), "--sweep-run", "2", "--seed", "9",
                          "--json", str(tmp_path / "replay.json")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    replay = json.loads((tmp_path / "replay.json").read_text())
    assert replay == rows[2]["metrics"]  # every metric of the run, to the last bit


def test_killed_sweep_restarts_and_ends_with_every_run_once(tmp_path: Path) -> None:
    out = tmp_path / "killed.jsonl"
    runs = 60
    command = [sys.executable, "-m", "vofleet.cli", "sweep", str(PAPER), "--runs", str(runs), "--seed", "4",
               "--workers", "1", "--out", str(out)]
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline:
        _, rows = read_rows(out)
        if len(rows) >= 5:
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    _, before = read_rows(out)
    assert 5 <= len(before) < runs, "the sweep was not killed midway"
    done = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    _, rows = read_rows(out)
    assert sorted(r["run"] for r in rows) == list(range(runs))
    # The runs finished before the kill were kept, not run again.
    kept = {r["run"]: r for r in before}
    assert all(json.dumps(rows_without_timing([r])[0]) == json.dumps(kept[r["run"]]) for r in rows if r["run"] in kept)


def test_another_sweep_in_the_same_file_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "s.jsonl"
    run_sweep(str(PAPER), runs=2, seed=1, out=out, workers=1)
    with pytest.raises(ScenarioError, match="another sweep"):
        run_sweep(str(PAPER), runs=2, seed=2, out=out, workers=1)


def test_summary_counts(tmp_path: Path) -> None:
    rows = run_sweep(str(PAPER), runs=4, seed=1, out=tmp_path / "s.jsonl", workers=1)
    assert all(r["ok"] and r["metrics"]["completed"] and r["metrics"]["collisions"]["total"] == 0 for r in rows)
    # Known outcomes: run 1 a timeout, run 2 with two contacts with a human (one at fault),
    # run 3 both, and a fifth run that failed to run.
    rows = copy.deepcopy(rows)
    for k in (1, 3):
        rows[k]["metrics"]["completed"] = False
    for k in (2, 3):
        rows[k]["metrics"]["collisions"] = {"robot_robot": 0, "robot_human": 2, "robot_static": 0, "total": 2}
        rows[k]["metrics"]["at_fault"] = {"robot_robot": 0, "robot_human": 1, "robot_static": 0, "total": 1}
    rows.append({"run": 4, "seed": 1, "ok": False, "error": "RuntimeError: boom"})
    s = summarise(rows)
    assert (s["runs"], s["failures"], s["success"], s["timeouts"], s["runs_with_collision"]) == (5, 1, 1, 2, 2)
    assert s["success_rate"] == pytest.approx(1 / 5)
    assert s["collisions"] == {"robot_robot": 0, "robot_human": 4, "robot_static": 0, "total": 4}
    assert s["at_fault"]["total"] == 2
    assert s["errors"] == ["RuntimeError: boom"]
    fe = s["formation_error_mean"]
    means = [r["formation_error"]["mean"] for row in rows[:4] for r in row["metrics"]["robots"] if r["formation_error"]]
    assert fe["max"] == max(means) and fe["mean"] == pytest.approx(float(np.mean(means)))
    assert fe["p50"] <= fe["p90"] <= fe["p99"] <= fe["max"]


def test_cli_sweep_writes_rows_summary_and_figure(tmp_path: Path) -> None:
    out = tmp_path / "cli.jsonl"
    done = subprocess.run([sys.executable, "-m", "vofleet.cli", "sweep", str(PAPER), "--runs", "4", "--seed", "2",
                           "--workers", "2", "--out", str(out)], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert "success (completed, no collision)" in done.stdout and "formation error" in done.stdout
    assert out.with_suffix(".png").is_file()
    bad = subprocess.run([sys.executable, "-m", "vofleet.cli", "sweep", str(PAPER), "--runs", "0"],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "--runs" in bad.stderr and "Traceback" not in bad.stderr


def test_a_sweep_on_a_scheduler_address_resumes_where_it_stopped(tmp_path: Path) -> None:
    """`--scheduler tcp://HOST:PORT`: the address path (not a Client handed in), and its resume."""
    distributed = pytest.importorskip("dask.distributed")
    out = tmp_path / "addr.jsonl"
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  scheduler_port=0, dashboard_address=None) as cluster:
        address = cluster.scheduler_address
        assert address.startswith("tcp://127.0.0.1:")
        full = run_sweep(str(PAPER), runs=6, seed=3, out=out, scheduler=address)
        # As if the sweep had been killed after its header and three rows.
        lines = out.read_text().splitlines(keepends=True)
        assert len(lines) == 7
        out.write_text("".join(lines[:4]))
        computed: list[int] = []
        resumed = run_sweep(str(PAPER), runs=6, seed=3, out=out, scheduler=address,
                            progress=lambda done, failed, total: computed.append(done))
    # Only the three missing runs ran again (progress starts at the three kept), with the same results.
    assert computed == [3, 4, 5, 6]
    assert sorted(r["run"] for r in resumed) == list(range(6))
    assert rows_without_timing(resumed) == rows_without_timing(full)
