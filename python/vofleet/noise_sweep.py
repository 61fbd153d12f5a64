"""Noise sweeps: the scenario's seeded sweep run at several sensing noise levels, each with and
without the planner told of the noise.

Level s sets the scenario's ``sensing.position_sigma_m`` to s and ``sensing.velocity_sigma_mps``
to ``velocity_ratio * s`` (so velocity_ratio is in 1/s); the range and latency stay as the
scenario's ``sensing:`` section has them. "Inflated" runs also tell every robot's planner the
same sigmas (``defaults.vo.position_sigma_m`` and ``velocity_sigma_mps``; ``uncertainty_k`` as
the scenario has it), so that each moving disc's margin grows by
k * (sigma_p + sigma_v * horizon_s / 2); "plain" runs tell it nothing. Run k draws the same scene
(the ``sweep:`` section, ``SeedSequence(seed)`` child k) and the same noise seed at every level
and in both settings, so the settings differ only where they are meant to.

Each setting is an ordinary sweep (``run_sweep``: JSON Lines, resumed when started again, a
failed run recorded), written to ``OUT/level<s>_<plain|inflated>.jsonl``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

from .figures import new_figure, save_png
from .files import write_atomic
from .scenario import load_scenario
from .sweep import run_sweep, summarise

__all__ = ["noise_overrides", "run_noise_sweep", "noise_table", "plot_noise_sweep"]

SETTINGS = (False, True)  # inflation off, on


def noise_overrides(level: float, velocity_ratio: float, inflate: bool) -> dict:
    """The overrides (see sweep.apply_overrides) of one level and setting."""
    sigmas = {"position_sigma_m": float(level), "velocity_sigma_mps": float(velocity_ratio * level)}
    told = sigmas if inflate else {"position_sigma_m": 0.0, "velocity_sigma_mps": 0.0}
    return {"sensing": dict(sigmas), "vo": dict(told)}


def _label(inflate: bool) -> str:
    return "inflated" if inflate else "plain"


def run_noise_sweep(path: str, levels: Sequence[float], runs: int, seed: int, out_dir: Path,
                    velocity_ratio: float = 0.5, workers: Optional[int] = None,
                    progress: Optional[Callable[[str, int, int, int], None]] = None) -> list[dict]:
    """Runs every level in both settings; returns one entry per (level, setting) with its
    summary (sweep.summarise) and the inflation the planner used (m, per robot's vo)."""
    scenario = load_scenario(path)
    out_dir = Path(out_dir)
    results = []
    for level in levels:
        for inflate in SETTINGS:
            overrides = noise_overrides(level, velocity_ratio, inflate)
            name = f"level{level:g}_{_label(inflate)}"
            report = None if progress is None else (lambda d, f, t, n=name: progress(n, d, f, t))
            rows = run_sweep(path, runs, seed, out_dir / f"{name}.jsonl", workers=workers, progress=report,
                             overrides=overrides)
            vo = scenario.world.robots[0].vo
            vo.position_sigma_m = overrides["vo"]["position_sigma_m"]
            vo.velocity_sigma_mps = overrides["vo"]["velocity_sigma_mps"]
            results.append({"position_sigma_m": float(level), "velocity_sigma_mps": float(velocity_ratio * level),
                            "inflated": inflate, "inflation_m": vo.uncertainty_inflation_m(),
                            "summary": summarise(rows)})
    return results


def noise_table(results: Sequence[dict]) -> str:
    """A Markdown table: one row per level and setting."""

    def num(x: Optional[float], digits: int = 3) -> str:
        return "-" if x is None else f"{x:.{digits}f}"

    lines = ["| sigma_p (m) | sigma_v (m/s) | planner | inflation (m) | runs | success | runs with collision "
             "| collisions | robot-robot | robot-human | at fault | passive | formation error mean (m) | p90 (m) "
             "| timeouts | stalls |",
             "| ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
             "| ---: |"]
    for r in results:
        s = r["summary"]
        rate = "-" if s["success_rate"] is None else f"{100 * s['success_rate']:.0f}%"
        lines.append(
            f"| {r['position_sigma_m']:g} | {r['velocity_sigma_mps']:g} | {_label(r['inflated'])} "
            f"| {num(r['inflation_m'], 2)} | {s['runs']} | {rate} | {s['runs_with_collision']} "
            f"| {s['collisions']['total']} | {s['collisions']['robot_robot']} | {s['collisions']['robot_human']} "
            f"| {s['at_fault']['total']} | {s['passive']['total']} "
            f"| {num(s['formation_error_mean']['mean'])} | {num(s['formation_error_mean']['p90'])} "
            f"| {s['timeouts']} | {s['stalls']} |")
    return "\n".join(lines)


def plot_noise_sweep(results: Sequence[dict], path: Path, title: str) -> Path:
    """Collisions (total, at fault, passive) and the followers' mean formation error against the
    noise level, one colour per setting."""
    fig = new_figure((10.0, 4.2))
    axes = fig.subplots(1, 2)
    colours = {False: "tab:red", True: "tab:blue"}
    for inflate in SETTINGS:
        rs = [r for r in results if r["inflated"] == inflate]
        x = [r["position_sigma_m"] for r in rs]
        colour, label = colours[inflate], ("inflated cones" if inflate else "plain cones")
        for key, style in (("collisions", "-"), ("at_fault", "--"), ("passive", ":")):
            name = {"collisions": "total", "at_fault": "at fault", "passive": "passive"}[key]
            axes[0].plot(x, [r["summary"][key]["total"] for r in rs], style, marker="o", color=colour,
                         label=f"{label}: {name}")
        fe = [r["summary"]["formation_error_mean"]["mean"] for r in rs]
        axes[1].plot(x, [float("nan") if v is None else v for v in fe], "-", marker="o", color=colour, label=label)
    runs = results[0]["summary"]["runs"] if results else 0
    axes[0].set_xlabel("position noise sigma_p (m)")
    axes[0].set_ylabel(f"contact episodes over {runs} runs")
    axes[0].legend(fontsize=7)
    axes[1].set_xlabel("position noise sigma_p (m)")
    axes[1].set_ylabel("followers' formation error, mean (m)")
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"{title}: sensing noise, with and without inflated cones")
    return save_png(fig, path)


def write_summary(results: Sequence[dict], out_dir: Path, header: dict[str, Any]) -> Path:
    """The results as JSON (``summary.json``) and the table as Markdown (``summary.md``)."""
    out_dir = Path(out_dir)
    write_atomic(out_dir / "summary.json", json.dumps({"noise_sweep": header, "results": list(results)}, indent=1))
    return write_atomic(out_dir / "summary.md", noise_table(results) + "\n")
