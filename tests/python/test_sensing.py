"""Sensing uncertainty from Python: the `sensing:` section loads and is checked by name, the noisy
scenario runs, and a small noise sweep writes its table and figure."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from vofleet import _core
from vofleet.cli import main
from vofleet.noise_sweep import noise_overrides, run_noise_sweep
from vofleet.scenario import ScenarioError, load_scenario
from vofleet.sweep import apply_overrides, sensing_seed

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "scenarios" / "paper_0deg.yaml"
NOISY = ROOT / "scenarios" / "paper_0deg_noisy.yaml"


def test_defaults_come_from_the_core_and_perceive_exactly() -> None:
    s = _core.SensingParams()
    assert s.position_sigma_m == 0.0 and s.velocity_sigma_mps == 0.0
    assert math.isinf(s.range_m) and s.latency_s == 0.0
    assert load_scenario(PAPER).world.sensing.__getstate__() == s.__getstate__()
    vo = _core.VoParams()
    assert vo.uncertainty_inflation_m() == 0.0
    vo.position_sigma_m, vo.velocity_sigma_mps, vo.uncertainty_k = 0.1, 0.2, 3.0
    assert vo.uncertainty_inflation_m() == pytest.approx(3.0 * (0.1 + 0.2 * vo.horizon_s / 2.0), abs=1e-15)


def test_noisy_scenario_is_the_paper_scenario_plus_sensing() -> None:
    noisy, paper = load_scenario(NOISY), load_scenario(PAPER)
    s = noisy.world.sensing
    assert (s.position_sigma_m, s.velocity_sigma_mps, s.range_m, s.latency_s, s.seed) == (0.1, 0.05, 6.0, 0.2, 1)
    assert s.latency_steps(noisy.world.dt_s) == 2
    for robot in noisy.world.robots:
        assert robot.vo.position_sigma_m == 0.1 and robot.vo.velocity_sigma_mps == 0.05
        assert robot.vo.uncertainty_k == 2.0
    # Everything else is the original's.
    data = {k: v for k, v in noisy.data.items() if k not in ("sensing", "name", "description")}
    data["defaults"] = dict(data["defaults"], vo={k: v for k, v in data["defaults"]["vo"].items()
                                                  if k not in ("position_sigma_m", "velocity_sigma_mps",
                                                               "uncertainty_k")})
    assert data == {k: v for k, v in paper.data.items() if k not in ("name", "description")}


def test_noisy_scenario_runs_and_perceives_within_range() -> None:
    scenario = load_scenario(NOISY)
    sim = scenario.simulation()
    n = len(scenario.world.robots)
    sensing = scenario.world.sensing
    lag = sensing.latency_steps(scenario.world.dt_s)
    radii = [r.radius_m for r in scenario.world.robots] + [h.radius_m for h in scenario.world.humans]

    def centres() -> np.ndarray:
        """Every disc's centre now: the robots (ids 0..n-1), then the humans (ids n...)."""
        return np.array([[r.pose.x, r.pose.y] for r in sim.robots] + [list(h.position) for h in sim.humans])

    # A disc is perceived exactly when its edge, where it was `lag` steps before the state the
    # step started from, lies within the range of the robot's centre then (sensing.hpp; the
    # planner's own neighbour range is larger here, and 5 discs are fewer than max_neighbours).
    history = [centres()]
    seen_humans = False
    while sim.state == _core.RunState.running:
        sim.step()
        now = len(history) - 1  # the state this step started from
        seen = history[max(0, now - lag)]
        for i in range(n):
            limit = min(sensing.range_m, scenario.world.robots[i].vo.neighbour_range_m)
            edge = np.hypot(*(seen - history[now][i]).T) - np.asarray(radii)
            # A disc on the range's edge (within rounding) may go either way: the leader and a
            # human closing head on at 0.1 m a step come to exactly 6 m.
            tie = {j for j in range(len(radii)) if abs(edge[j] - limit) < 1e-9}
            expected = [j for j in range(len(radii)) if j != i and j not in tie and edge[j] <= limit]
            assert sorted(d.id for d in sim.perceived(i) if d.id not in tie) == expected, (sim.time_s, i, edge)
        seen_humans = seen_humans or any(d.id >= n for i in range(n) for d in sim.perceived(i))
        history.append(centres())
        if sim.step_count == 40:
            # The humans start 12 m and more ahead and close at 1 m/s: beyond the 6 m range for
            # 4 s, while the robots of the V (1.5 m apart) see each other, with noise.
            assert all(sorted(d.id for d in sim.perceived(i)) == [j for j in range(n) if j != i] for i in range(n))
            disc = sim.perceived(1)[0]
            assert disc.position[0] != sim.robots[disc.id].pose.x  # with noise (and latency), never exact
    assert seen_humans
    result = scenario.run(record=False)
    metrics = result.to_dict()
    assert metrics["steps"] > 0
    again = load_scenario(NOISY).run(record=False).to_dict()
    assert json.dumps(again, sort_keys=True) == json.dumps(metrics, sort_keys=True)  # seeded: the same run


@pytest.mark.parametrize("key, value, message", [
    ("position_sigma_m", -0.1, "sensing.position_sigma_m: must be >= 0"),
    ("range_m", 0.0, "sensing.range_m: must be > 0"),
    ("latency_s", 200.0, "sensing.latency_s: must be at most 1000 control periods"),
    ("seed", 1.5, "sensing.seed: must be a whole number"),
    ("latency", 0.1, "sensing.latency: unknown key"),
])
def test_sensing_section_is_validated_by_name(key: str, value: float, message: str) -> None:
    data = load_scenario(PAPER).data
    data["sensing"] = {key: value}
    with pytest.raises(ScenarioError, match=message):
        load_scenario(data)


def test_overrides_set_the_noise_and_the_told_sigmas() -> None:
    data = load_scenario(PAPER).data
    out = apply_overrides(data, noise_overrides(0.1, 0.5, True), seed=3, k=4)
    assert out["sensing"] == {"position_sigma_m": 0.1, "velocity_sigma_mps": 0.05, "seed": sensing_seed(3, 4)}
    assert out["defaults"]["vo"]["position_sigma_m"] == 0.1 and out["defaults"]["vo"]["weight_heading"] == 0.5
    plain = apply_overrides(data, noise_overrides(0.1, 0.5, False), seed=3, k=4)
    assert plain["defaults"]["vo"]["position_sigma_m"] == 0.0
    assert "sensing" not in data  # the original is left alone
    assert sensing_seed(3, 4) != sensing_seed(3, 5)


def test_small_noise_sweep_writes_table_and_figure(tmp_path: Path) -> None:
    results = run_noise_sweep(str(PAPER), [0.0, 0.2], runs=2, seed=7, out_dir=tmp_path, workers=1)
    assert [(r["position_sigma_m"], r["inflated"]) for r in results] == [(0.0, False), (0.0, True), (0.2, False),
                                                                         (0.2, True)]
    assert all(r["summary"]["runs"] == 2 and r["summary"]["failures"] == 0 for r in results)
    assert results[3]["inflation_m"] == pytest.approx(2.0 * (0.2 + 0.1 * 1.5))
    # Without noise, telling the planner zero sigmas changes nothing: the same runs bit for bit.
    rows = [json.loads(line)["metrics"] for name in ("level0_plain", "level0_inflated")
            for line in (tmp_path / f"{name}.jsonl").read_text().splitlines()[1:]]
    assert rows[:2] == rows[2:]
    # With noise the runs differ from the exact ones.
    noisy = [json.loads(line)["metrics"] for line in (tmp_path / "level0.2_plain.jsonl").read_text().splitlines()[1:]]
    assert noisy != rows[:2]
    # The command line: the same sweep resumes (nothing to run) and writes the table and figure.
    code = main(["noise-sweep", str(PAPER), "--levels", "0,0.2", "--runs", "2", "--seed", "7", "--workers", "1",
                 "--out", str(tmp_path)])
    assert code == 0
    table = (tmp_path / "summary.md").read_text().splitlines()
    assert len(table) == 2 + 4 and "| 0.2 | 0.1 | inflated | 0.70 | 2 |" in table[-1]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["results"][2]["summary"] == results[2]["summary"]
    png = tmp_path / "noise_sweep.png"
    assert png.is_file() and png.stat().st_size > 10_000
    assert len((tmp_path / "level0.2_inflated.jsonl").read_text().splitlines()) == 3  # header + 2 runs, not 4


def test_noise_sweep_rejects_bad_levels(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["noise-sweep", str(PAPER), "--levels", "0,-0.1", "--runs", "1", "--out", str(tmp_path)]) == 2
    assert "--levels" in capsys.readouterr().err
