"""The paper's Tables II-IV beside ours: REPORT.md for `vofleet paper`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

from .results import RunResult

__all__ = ["PAPER_TABLES", "PaperRow", "formation_aware_scenarios", "paper_scenarios", "render_report"]


@dataclass(frozen=True)
class PaperRow:
    """One robot's column of a table of the paper."""

    mean_v: float
    mean_w: float
    distance: float
    time_to_target: Optional[float]
    formation_error: Optional[float]
    collisions: int


# Tables II-IV as printed. Robot 1 is the leader; Robots 2 and 3 the followers (our robot2
# holds the left arm of the V, robot3 the right: the paper does not say which is which).
PAPER_TABLES: dict[str, tuple[str, str, dict[str, PaperRow]]] = {
    "paper_0deg": ("Table II", "humans approach at 0 deg (head-on)", {
        "robot1": PaperRow(0.438, 0.00, 15.365, 30.7, None, 0),
        "robot2": PaperRow(0.488, 0.00, 17.113, None, 1.236, 0),
        "robot3": PaperRow(0.466, -0.000, 16.365, None, 0.627, 0),
    }),
    "paper_m45deg": ("Table III", "humans approach at -45 deg (diagonal)", {
        "robot1": PaperRow(0.434, 0.00, 15.234, 30.4, None, 0),
        "robot2": PaperRow(0.465, 0.00, 16.312, None, 0.194, 0),
        "robot3": PaperRow(0.456, -0.001, 16.015, None, 0.610, 0),
    }),
    "paper_m90deg": ("Table IV", "humans approach at -90 deg (perpendicular)", {
        "robot1": PaperRow(0.434, 0.00, 15.242, 30.4, None, 0),
        "robot2": PaperRow(0.463, 0.00, 16.257, None, 0.89, 0),
        "robot3": PaperRow(0.446, 0.00, 15.663, None, 0.564, 0),
    }),
}


def paper_scenarios(directory: Path) -> list[Path]:
    """The three paper scenario files in `directory`, in the paper's order."""
    return [directory / f"{name}.yaml" for name in PAPER_TABLES]


def formation_aware_scenarios(directory: Path) -> list[Path]:
    """The paper scenarios with formation-aware avoidance (``<name>_formation_aware.yaml``)."""
    return [directory / f"{name}_formation_aware.yaml" for name in PAPER_TABLES]


def _cell(paper: Optional[float], ours: Optional[float], digits: int = 3, relative: bool = True) -> str:
    if paper is None and ours is None:
        return "-"
    if paper is None:
        return f"- / {ours:.{digits}f}"
    if ours is None:
        return f"{paper:.{digits}f} / -"
    diff = ours - paper
    text = f"{paper:.{digits}f} / {ours:.{digits}f} ({diff:+.{digits}f}"
    if relative and abs(paper) > 1e-9:
        text += f", {100 * diff / paper:+.0f}%"
    return text + ")"


def _table(result: RunResult, rows: dict[str, PaperRow]) -> list[str]:
    run = result.to_dict()
    ours = {r["name"]: r for r in run["robots"]}
    names = [n for n in rows if n in ours]
    lines = ["| | " + " | ".join(f"{n} ({ours[n]['role']})" for n in names) + " |",
             "| --- |" + " --- |" * len(names)]

    def row(label: str, cells: Sequence[str]) -> None:
        lines.append(f"| {label} | " + " | ".join(cells) + " |")

    row("Mean linear velocity (m/s)", [_cell(rows[n].mean_v, ours[n]["mean_v"]) for n in names])
    row("Mean angular velocity (rad/s)", [_cell(rows[n].mean_w, ours[n]["mean_w"], relative=False) for n in names])
    row("Distance (m)", [_cell(rows[n].distance, ours[n]["distance_m"]) for n in names])
    row("Time to target (s)", [_cell(rows[n].time_to_target, ours[n]["time_to_target_s"], 1) for n in names])
    row("Formation error, mean (m)", [_cell(rows[n].formation_error,
                                            ours[n]["formation_error"]["mean"] if ours[n]["formation_error"] else None)
                                      for n in names])
    row("Collisions", [f"{rows[n].collisions} / {ours[n]['collisions']['total']}" for n in names])
    lines.append("")
    lines.append("Each cell: paper / ours (difference). Our formation error in full, and clearances:")
    lines.append("")
    lines.append("| robot | mean (m) | RMS (m) | max (m) | final (m) | min clearance (m) | avoiding (s) |")
    lines.append("| --- | --- | --- | --- | --- | --- | --- |")
    for n in names:
        fe = ours[n]["formation_error"]
        clearance = ours[n]["min_clearance_m"]
        c_text = f"{clearance:.3f}" if clearance is not None else "-"
        if fe:
            lines.append(f"| {n} | {fe['mean']:.3f} | {fe['rms']:.3f} | {fe['max']:.3f} | {fe['final']:.3f} | "
                         f"{c_text} | {ours[n]['avoiding_s']:.1f} |")
        else:
            lines.append(f"| {n} | - | - | - | - | {c_text} | {ours[n]['avoiding_s']:.1f} |")
    return lines


def _pct(ours: float, paper: float) -> float:
    return 100.0 * (ours - paper) / paper


def _formation_aware_section(pairs: Sequence[tuple[RunResult, RunResult]], figures: dict[str, list[Path]],
                             out_dir: Path) -> list[str]:
    """The paper scenarios with and without formation-aware avoidance, side by side."""
    lines = ["## Formation-aware avoidance", "",
             "The same three scenes with the followers' slot term in the VO penalty (`vo.weight_slot`) and",
             "the leader slowing down while a follower lags (`leader_slowdown`), from",
             "`scenarios/paper_*_formation_aware.yaml` (copies that differ only in those fields). Formation",
             "error of each follower as mean / RMS / max (m):", ""]
    followers = [r["name"] for r in pairs[0][0].to_dict()["robots"] if r["role"] == "follower"] if pairs else []
    lines += ["| scenario | run | " + " | ".join(f"{n} mean / RMS / max (m)" for n in followers)
              + " | leader time to target (s) | collisions | least clearance (m) |",
              "| --- | --- |" + " --- |" * len(followers) + " --- | --- | --- |"]
    changes: list[str] = []
    for baseline, variant in pairs:
        runs = (baseline.to_dict(), variant.to_dict())
        for run, label in zip(runs, ("paper", "formation-aware")):
            robots = {r["name"]: r for r in run["robots"]}
            cells = []
            for n in followers:
                fe = robots[n]["formation_error"] if n in robots else None
                cells.append(f"{fe['mean']:.3f} / {fe['rms']:.3f} / {fe['max']:.3f}" if fe else "-")
            leader = next(r for r in run["robots"] if r["role"] == "leader")
            time = f"{leader['time_to_target_s']:.1f}" if leader["time_to_target_s"] is not None else "not reached"
            lines.append(f"| {baseline.scenario.name} | {label} | " + " | ".join(cells)
                         + f" | {time} | {run['collisions']['total']} | {_metres(run['min_clearance_m'])} |")
        before = {r["name"]: r["formation_error"] for r in runs[0]["robots"] if r["formation_error"]}
        after = {r["name"]: r["formation_error"] for r in runs[1]["robots"] if r["formation_error"]}
        parts = [f"{n} {_pct(after[n]['mean'], before[n]['mean']):+.1f}%" for n in followers
                 if n in before and n in after and before[n]["mean"] > 0]
        times = [next(r for r in run["robots"] if r["role"] == "leader")["time_to_target_s"] for run in runs]
        if None not in times:
            parts.append(f"leader time to target {_pct(times[1], times[0]):+.1f}%")
        changes.append(f"- {baseline.scenario.name}: " + ", ".join(parts) + ".")
    lines += ["", "With formation-aware avoidance, the change of each follower's mean formation error and of the",
              "leader's time to target (the price of waiting for the followers):", ""] + changes + [""]
    for _baseline, variant in pairs:
        for path in figures.get(variant.scenario.name, []):
            rel = path.relative_to(out_dir) if path.is_relative_to(out_dir) else path
            lines.append(f"![{path.stem}]({rel})")
    lines.append("")
    return lines


def render_report(results: Sequence[RunResult], controls: Sequence[RunResult], figures: dict[str, list[Path]],
                  out_dir: Path, command: str, version: str,
                  formation_aware: Sequence[tuple[RunResult, RunResult]] = ()) -> str:
    """REPORT.md: each paper table beside ours, the no-avoidance control runs, formation-aware
    avoidance (pairs of a paper run and its formation-aware run; figures keyed by the latter's
    name), a discussion."""
    lines = [
        "# vofleet: the paper's three scenarios, reproduced",
        "",
        f"Generated by `{command}` (vofleet {version}). The scenario files are `scenarios/paper_*.yaml`;",
        "every value the paper leaves open is chosen once there, commented, and shared by all three:",
        "only the humans' direction of approach differs. Collisions are counted by FCL (contact",
        "episodes between footprints, without the planner's safety margin).",
        "",
    ]
    notes: list[str] = []
    for result in results:
        key = result.scenario.name
        if key not in PAPER_TABLES:
            continue
        table_name, what, rows = PAPER_TABLES[key]
        run = result.to_dict()
        lines += [f"## {table_name}: {what} (`{key}`)", ""]
        lines += _table(result, rows)
        lines.append("")
        c = run["collisions"]
        lines.append(f"Run: {run['state']} after {run['duration_s']:.1f} s; collisions {c['total']} "
                     f"(robot-robot {c['robot_robot']}, robot-human {c['robot_human']}, "
                     f"robot-static {c['robot_static']}); least clearance {_metres(run['min_clearance_m'])}.")
        lines.append("")
        for path in figures.get(key, []):
            rel = path.relative_to(out_dir) if path.is_relative_to(out_dir) else path
            if path.suffix == ".png":
                lines.append(f"![{path.stem}]({rel})")
            else:
                lines.append(f"Animation: [{rel}]({rel})")
        lines.append("")
        leader = next(r for r in run["robots"] if r["role"] == "leader")
        paper_leader = rows["robot1"]
        if leader["time_to_target_s"] is not None and paper_leader.time_to_target is not None:
            notes.append(f"{key}: leader time to target {leader['time_to_target_s']:.1f} s against "
                         f"{paper_leader.time_to_target:.1f} s ({_pct(leader['time_to_target_s'], paper_leader.time_to_target):+.1f}%), "
                         f"path {leader['distance_m']:.2f} m against {paper_leader.distance:.3f} m "
                         f"({_pct(leader['distance_m'], paper_leader.distance):+.1f}%).")
        else:
            notes.append(f"{key}: the leader did not reach its goal.")

    if controls:
        lines += ["## The obstacles matter: the same files without avoidance", "",
                  "With `--no-avoidance` every robot's preferred command (Pure Pursuit or slot tracking)",
                  "goes straight to the wheels. The formation then hits what the planner avoided:", "",
                  "| scenario | collisions | robot-robot | robot-human | robot-static | least clearance (m) |",
                  "| --- | --- | --- | --- | --- | --- |"]
        for control in controls:
            run = control.to_dict()
            c = run["collisions"]
            lines.append(f"| {run['scenario']} | {c['total']} | {c['robot_robot']} | {c['robot_human']} | "
                         f"{c['robot_static']} | {_metres(run['min_clearance_m'])} |")
        lines.append("")

    if formation_aware:
        lines += _formation_aware_section(formation_aware, figures, out_dir)

    lines += ["## Discussion", ""]
    lines += [f"- {n}" for n in notes]
    lines += [
        "- Which formation error is set against the paper's: the **mean** over the run. The paper does",
        "  not say whether its figure is a mean, an RMS, a maximum or a final value; its errors (0.19 to",
        "  1.24 m) are too large for final values of a follower that has settled, and too small for the",
        "  maxima of a follower that leaves its slot to let a human pass, so a mean is the likeliest.",
        "  All four are in the tables above.",
        "- Mean velocities are taken over every step of the run, standing still included, and the run",
        "  goes on 4.5 s after the leader arrives (`linger_s`). The paper's tables imply the same",
        "  convention: in every row distance / mean v is 35.0-35.2 s while the leader arrives after",
        "  30.4-30.7 s.",
        "- Formation error of a follower that drives `v = min(l / t, v_max)` (eq 7-11) never reaches zero",
        "  while the leader moves: it trails its slot by about `v_leader * t` (0.25 m with t = 0.5 s).",
        "  Followers reach their slots only after the leader stops.",
        "- Followers' maximum speed is 0.65 m/s, not the printed 6.5 m/s (see the scenario files).",
        "- Differences from the paper come from what it leaves open: robot and human radii, obstacle",
        "  shapes and positions, where and when the humans walk, the VO horizon, the sample counts and the",
        "  penalty weights. They were chosen once, before comparing, and not tuned to its numbers; the",
        "  paper's MATLAB code is not published, so no cell can be expected to match exactly. Mean angular",
        "  velocities are near zero in both, as turns to one side are undone by turns to the other.",
        "",
    ]
    return "\n".join(line for line in lines) + "\n"


def _metres(x: Optional[float]) -> str:
    """A clearance in m; None means nothing came within the measured range."""
    return "beyond range" if x is None else f"{x:.3f} m"
