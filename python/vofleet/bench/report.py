"""The report of `vofleet bench`: the machine, the Markdown tables (BENCHMARKS.md), the JSON
rows and the log-log plot of cost against N."""

from __future__ import annotations

import json
import math
import os
import platform
import subprocess
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

from .. import _core
from ..figures import new_figure, save_png
from ..files import write_atomic
from .scenes import SPEED_SPREAD, STANDING_SPEED_MPS

__all__ = ["machine_description", "overlaps_cell", "markdown", "plot_cost", "write_outputs"]


def machine_description() -> dict:
    model = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        nproc = subprocess.run(["nproc"], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        nproc = str(os.cpu_count())
    versions = {"vofleet": _core.__version__, "python": platform.python_version(), "numpy": np.__version__}
    for name, module in (("pyrvo", "pyrvo"), ("navground", "navground.core")):
        try:
            from importlib.metadata import version

            __import__(module)
            versions[name] = version(name)
        except Exception:
            pass
    return {"cpu": model, "nproc": nproc, "platform": platform.platform(), "versions": versions}


def _fmt(value: Any, digits: int = 2) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if not math.isfinite(value):
            return "-"
        return f"{value:.{digits}f}"
    return str(value)


def overlaps_cell(r: dict) -> str:
    """Contact episodes, split robot-robot / robot-human when humans are in the scene."""
    if r.get("overlaps") is None:
        return "-"
    # vofleet's own rows also say how many began while the robot moved (at fault, counted once
    # per moving robot in the contact); the peers' rows come from positions only.
    fault = f"; {r['overlaps_at_fault']} at fault" if r.get("overlaps_at_fault") is not None else ""
    if r.get("humans") and r.get("overlaps_robot_human") is not None:
        return f"{r['overlaps']} ({r.get('overlaps_robot_robot')} rr, {r['overlaps_robot_human']} rh{fault})"
    return f"{r['overlaps']} ({fault[2:]})" if fault and r["overlaps"] else str(r["overlaps"])


#: The implementations of the summary, in its column order.
_SUMMARY_IMPLS = ("vofleet-step", "pyrvo-orca", "navground-orca", "navground-hrvo")


def _summary(rows: Sequence[dict]) -> list:
    """One line per scene and size: what each implementation did (robots home of n, in time, the
    step of the last one home, contact episodes), the planner's cost over ORCA's, and vofleet's
    last arrival over ORCA's (the issue's bound is 2)."""
    def cell(r: Optional[dict]) -> str:
        if r is None or r.get("arrived") is None:
            return "-"
        cut = f", cut by the time budget at step {r['steps']}" if r.get("truncated") else ""
        return (f"{r['arrived']}/{r['n']} ({r['arrived_in_time']} in time, {_fmt(r.get('home_at_end'))} at the end), "
                f"last {_fmt(r.get('last_arrival_steps'))}, "
                f"{_fmt(r.get('overlaps'))} overlaps{cut}")
    table: dict = {}
    for r in rows:
        if r.get("impl") in _SUMMARY_IMPLS and r.get("driver") in ("cpp", "python-step", None):
            slot = table.setdefault((r["scene"], r["n"]), {})
            if r["impl"] != "vofleet-step" or r.get("driver") == "cpp" or "vofleet-step" not in slot:
                slot[r["impl"]] = r
        if r.get("impl") == "vofleet-planner" and r.get("ratio_to_pyrvo") is not None:
            table.setdefault((r["scene"], r["n"]), {})["ratio"] = r["ratio_to_pyrvo"]
    if not table:
        return []
    lines = ["", "## Every scene at a glance", "",
             "Each implementation's robots home of n (within 6x free flight: in time; still within their radius "
             "of their goal when the run ends: at the end), the step of the last "
             "one home and its contact episodes (FCL); `cost` is vofleet's planner over pyrvo's ORCA per "
             "agent-step; `last / ORCA` is vofleet's last arrival over ORCA's (both completed runs). A run cut "
             "by the time budget (`--budget-s`) says so: its robots not home may still have been on their way.", "",
             "| scene | n | vofleet | pyrvo ORCA | navground ORCA | navground HRVO | cost | last / ORCA |",
             "| --- | ---: | --- | --- | --- | --- | ---: | ---: |"]
    for (scene, n), slot in table.items():
        ours, orca = slot.get("vofleet-step"), slot.get("pyrvo-orca")
        last = "-"
        if ours and orca and ours.get("completed") and orca.get("completed") and orca.get("last_arrival_steps"):
            last = _fmt(ours["last_arrival_steps"] / orca["last_arrival_steps"], 2)
        lines.append(f"| {scene} | {n} | " + " | ".join(cell(slot.get(impl)) for impl in _SUMMARY_IMPLS)
                     + f" | {_fmt(slot.get('ratio'), 2)} | {last} |")
    return lines


def markdown(rows: Sequence[dict], machine: dict, command: str, seconds: float) -> str:
    lines = ["# Benchmarks", "",
             "Generated by `vofleet bench` (python/vofleet/bench/); do not edit by hand.", "",
             f"- command: `{command}`",
             f"- machine: {machine['cpu']}, nproc {machine['nproc']}, {machine['platform']}",
             "- versions: " + ", ".join(f"{k} {v}" for k, v in machine["versions"].items()),
             f"- wall time of the run: {seconds:.0f} s" if math.isfinite(seconds) else "- wall time of the run: -", "",
             "Cost is the median over repeats of wall time per agent-step (µs), on one core. "
             "`ratio` is that cost over pyrvo's ORCA (do_step alone) on the same scene. "
             "`arrived` counts robots that reached their goal (`in time`: within 6x their free-flight steps; "
             "`at end`: within their radius of it when the run ends, as a robot pushed off its goal may not be); "
             "`steps` is the run's length (to completion, or the step limit, or the time budget: "
             "`trunc`). `min dist` is the least centre distance between two bodies, against the sum "
             "of radii; `overlaps` counts contact episodes. Both come from vofleet's FCL world for "
             "every implementation; vofleet's rows also say how many of them began while the robot "
             "moved (`at fault`, once per moving robot in the contact). vofleet runs with its seeded "
             f"symmetry breaking (`speed_spread` {SPEED_SPREAD:g}, `symmetry_seed` 0: each robot's preferred "
             "command scaled by a factor drawn once from "
             f"[{1 - SPEED_SPREAD:g}, 1]); free flight is measured without it. Every other parameter "
             "of vofleet is its default but for what the scene sets (radius, speeds, 400 samples, 10 "
             f"neighbours; `detour.standing_speed_mps` {STANDING_SPEED_MPS:g}, the default).", "",
             "| scene | n | impl | driver | µs/agent-step | ratio | arrived | in time | at end | last home | steps | "
             "completed | min dist (m) | sum radii (m) | overlaps | note |",
             "| --- | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | --- |"]
    for r in rows:
        note = r.get("skipped", "")
        if r.get("truncated"):
            note = (note + " trunc").strip()
        if r.get("ms_per_step") is not None:
            note = (note + f" {r['ms_per_step']:.1f} ms/step, {r['ms_per_step_without_fcl']:.1f} without FCL").strip()
        if r.get("us_per_agent_step_python_loop") is not None:
            note = (note + f" python loop {r['us_per_agent_step_python_loop']:.2f} µs").strip()
        if r.get("w_sign_changes_per_min") is not None:
            note = (note + f" w sign changes {r['w_sign_changes_per_min']:.1f}/min").strip()
        if r.get("replay_mismatches"):
            note = (note + f" replay mismatches {r['replay_mismatches']}").strip()
        n_label = f"{r['n']}" + (f"+{r['humans']}h" if r.get("humans") else "")
        lines.append(" | ".join(["", r["scene"], n_label, r["impl"], r.get("driver", "-"),
                                 _fmt(r.get("us_per_agent_step"), 3), _fmt(r.get("ratio_to_pyrvo"), 2),
                                 _fmt(r.get("arrived")), _fmt(r.get("arrived_in_time")), _fmt(r.get("home_at_end")),
                                 _fmt(r.get("last_arrival_steps")), _fmt(r.get("steps")),
                                 _fmt(r.get("completed")), _fmt(r.get("min_distance"), 3),
                                 _fmt(r.get("sum_radii"), 2), overlaps_cell(r), note, ""]).strip())
    lines += _summary(rows)
    lines += ["", "## Binding overhead", "",
              "The same vofleet step (µs per agent-step) driven by a plain C++ loop (`cpp`, its own process), "
              "from Python in one call for the whole run (`python-run`) and one call per step "
              "(`python-step`), the two Python ones back to back in one process; on a shared machine "
              "differences of a few percent between these runs are noise. `per call` is the binding's own "
              "cost of one call, measured directly (`Simulation.step(0)`: the same conversion, GIL release "
              "and return, no step); `share` is that cost against one step of the fleet (python-run x n).", "",
              "| scene | n | cpp (µs) | python-run (µs) | python-step (µs) | per call (µs) | share |",
              "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    by_key: dict = {}
    for r in rows:
        if r.get("impl") == "vofleet-step" and r.get("us_per_agent_step") is not None:
            d = by_key.setdefault((r["scene"], r["n"]), {})
            d[r["driver"]] = r["us_per_agent_step"]
            if r.get("binding_us_per_call") is not None:
                d["per_call"] = r["binding_us_per_call"]
    for (scene, n), d in by_key.items():
        per_call = d.get("per_call")
        share = f"{100 * per_call / (d['python-run'] * n):.2g} %" if per_call is not None and d.get("python-run") else "-"
        lines.append(f"| {scene} | {n} | {_fmt(d.get('cpp'), 3)} | {_fmt(d.get('python-run'), 3)} | "
                     f"{_fmt(d.get('python-step'), 3)} | {_fmt(per_call, 2)} | {share} |")
    phase_rows = [r for r in rows if r.get("phases_us")]
    if phase_rows:
        lines += ["", "## Where the step's time goes (µs per agent-step, C++ loop)", "",
                  "| scene | n | index | control (neighbours, pursuit, detour, planner) | move | FCL | ms/step | "
                  "ms/step without FCL |", "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
        for r in phase_rows:
            p = r["phases_us"]
            lines.append(f"| {r['scene']} | {r['n']} | {p['index']:.3f} | {p['control']:.3f} | {p['move']:.3f} | "
                         f"{p['collisions']:.3f} | {r['ms_per_step']:.1f} | {r['ms_per_step_without_fcl']:.1f} |")
    status_rows = [r for r in rows if r.get("planner_by_status")]
    if status_rows:
        lines += ["", "## Where the planner's time goes (C++ replay, by the status of the call)", "",
                  "Every replayed planner call by its `PlanStatus`: `free` (the preferred command is admissible), "
                  "`avoiding` (the first admissible sample in penalty order), `no_admissible` (every sample "
                  "tested, then ranked by time to contact), `braking` (that fallback touches too soon: stop). "
                  "`calls` is the share of calls, `samples` the mean number tested, `µs/call` the mean cost "
                  "of a call (each call made once more and timed alone), `time` the share of the planner's "
                  "time.", "",
                  "| scene | n | status | calls | samples | µs/call | time |",
                  "| --- | ---: | --- | ---: | ---: | ---: | ---: |"]
        for r in status_rows:
            by = {k: v for k, v in r["planner_by_status"].items() if v.get("calls")}
            calls = sum(v["calls"] for v in by.values()) or 1
            timed = all("us_per_call" in v for v in by.values())  # vofleet_bench --by-status
            total = sum(v["calls"] * v["us_per_call"] for v in by.values()) if timed else 0.0
            n_label = f"{r['n']}" + (f"+{r['humans']}h" if r.get("humans") else "")
            for status, v in by.items():
                share = f"{100.0 * v['calls'] * v['us_per_call'] / total:.1f} %" if timed and total > 0 else "-"
                lines.append(f"| {r['scene']} | {n_label} | {status} | {100.0 * v['calls'] / calls:.1f} % | "
                             f"{v['samples']:.1f} | {_fmt(v.get('us_per_call'), 2)} | {share} |")
    return "\n".join(lines) + "\n"


def plot_cost(rows: Sequence[dict], path: Path) -> Path:
    """Log-log cost per agent-step against N on the Circle, one line an implementation."""
    fig = new_figure((6.4, 4.2), dpi=100)
    ax = fig.add_subplot(1, 1, 1)
    series: dict = {}
    for r in rows:
        if r.get("scene") != "circle" or r.get("us_per_agent_step") is None:
            continue
        label = r["impl"] + (f" ({r['driver']})" if r["impl"] == "vofleet-step" else "")
        series.setdefault(label, []).append((r["n"], r["us_per_agent_step"]))
    for label, points in sorted(series.items()):
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("robots N (dense Circle)")
    ax.set_ylabel("cost per agent-step (µs)")
    ax.set_title("Cost per agent-step against N (one core)")
    ax.grid(True, which="both", alpha=0.3)
    if series:
        ax.legend(fontsize="small")
    return save_png(fig, path)


def write_outputs(rows: Sequence[dict], command: str, seconds: float, md_path: Optional[Path],
                  json_path: Optional[Path], plot_path: Optional[Path], machine: Optional[dict] = None) -> list:
    machine = machine or machine_description()
    written = []
    if json_path is not None:
        clean = [{k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in r.items()}
                 for r in rows]
        written.append(write_atomic(json_path, json.dumps({"machine": machine, "command": command, "seconds": seconds,
                                                           "rows": clean}, indent=1) + "\n"))
    if md_path is not None:
        text = markdown(rows, machine, command, seconds)
        if plot_path is not None:
            try:
                rel = os.path.relpath(plot_path, md_path.parent)
            except ValueError:
                rel = str(plot_path)
            text += f"\n![cost per agent-step against N]({rel})\n"
        written.append(write_atomic(md_path, text))
    if plot_path is not None:
        written.append(plot_cost(rows, plot_path))
    return written
