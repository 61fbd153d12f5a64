"""Time series of a run: the followers' formation error (Fig. 9, 12, 15), also of two runs over
each other, and the robots' velocities with the planner's interventions (Fig. 10, 13, 16)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..figures import PathLike, figure_legend, line_handle, new_figure, patch_handle, save_png
from .scene import Scene

if TYPE_CHECKING:
    from ..results import RunResult

__all__ = ["plot_formation_error", "plot_formation_error_comparison", "plot_velocities"]


def plot_formation_error(result: "RunResult", path: PathLike) -> Path:
    """Writes each follower's formation error over time, with its mean as a line (PNG).

    The formation error is the distance (m) between a follower and its slot (eq 5, 6); the
    mean is the run's ``formation_error.mean`` metric, the value set against the paper.

    Parameters
    ----------
    result
        A recorded run.
    path
        The PNG to write.

    Returns
    -------
    pathlib.Path
        `path`.
    """
    scene = Scene(result)
    fig = new_figure((7.5, 4.2))
    ax = fig.subplots()
    followers = [r for r in scene.robots if r.is_follower]
    for robot in followers:
        ax.plot(scene.t, robot.formation_error, color=robot.colour, linewidth=1.5, label=robot.name)
        mean = scene.fe_means.get(robot.name)
        if mean is None:
            finite = robot.formation_error[np.isfinite(robot.formation_error)]
            mean = float(finite.mean()) if finite.size else float("nan")
        if math.isfinite(mean):
            ax.axhline(mean, color=robot.colour, linestyle="--", linewidth=1.0,
                       label=f"{robot.name} mean: {mean:.3f} m")
    if not followers:
        ax.text(0.5, 0.5, "no followers in this scenario", transform=ax.transAxes, ha="center",
                va="center", color="0.4")
    ax.set_xlim(float(scene.t[0]), float(scene.t[-1]))
    ax.set_ylim(bottom=0.0)
    # Shape changes of reshaping formations: a new shape moves the slots, the error jumps.
    formations = result.scenario.world.formations
    for event in result.reshapes:
        shape = formations[event.formation].shapes[event.to_shape].kind.name
        ax.axvline(event.time_s, color="0.35", linestyle=":", linewidth=1.0)
        ax.annotate(f"to {shape}", (event.time_s, 1.0), xycoords=("data", "axes fraction"), xytext=(3, -3),
                    textcoords="offset points", ha="left", va="top", fontsize="small", color="0.25")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("formation error (m)")
    ax.set_title(f"{scene.name}: formation error of the followers")
    ax.grid(True, color="0.9", linewidth=0.6)
    if followers:
        ax.legend(loc="best", fontsize="small")
    return save_png(fig, path)


def plot_formation_error_comparison(baseline: "RunResult", variant: "RunResult", path: PathLike,
                                    labels: tuple[str, str] = ("paper", "formation-aware")) -> Path:
    """Writes the followers' formation error of two runs of the same scene over each other (PNG).

    For formation-aware avoidance (README): `baseline` is the paper scenario, `variant` the same
    scene with the slot term and the leader slowdown. Each follower keeps its colour; the baseline
    is drawn solid, the variant dashed, and the legend gives each run's mean error.

    Parameters
    ----------
    baseline, variant
        Recorded runs whose followers have the same names.
    path
        The PNG to write.
    labels
        What to call the two runs in the legend.

    Returns
    -------
    pathlib.Path
        `path`.
    """
    scenes = (Scene(baseline), Scene(variant))
    fig = new_figure((7.5, 4.2))
    ax = fig.subplots()
    end = 0.0
    for scene, label, style in zip(scenes, labels, ("-", "--")):
        end = max(end, float(scene.t[-1]))
        for robot in (r for r in scene.robots if r.is_follower):
            mean = scene.fe_means.get(robot.name, float("nan"))
            ax.plot(scene.t, robot.formation_error, color=robot.colour, linestyle=style, linewidth=1.4,
                    label=f"{robot.name}, {label}: mean {mean:.3f} m")
    ax.set_xlim(0.0, end)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("formation error (m)")
    ax.set_title(f"{scenes[0].name}: formation error, {labels[0]} (solid) and {labels[1]} (dashed)")
    ax.grid(True, color="0.9", linewidth=0.6)
    ax.legend(loc="best", fontsize="small")
    return save_png(fig, path)


# --------------------------------------------------------------------------------------------
# Velocities (Fig. 10, 13, 16)


def _intervals(t: np.ndarray, mask: np.ndarray) -> list[tuple[float, float]]:
    """Time intervals (s) of the steps flagged by `mask`: entry k covers (t[k-1], t[k]]."""
    out: list[tuple[float, float]] = []
    start = None
    for k in range(1, t.size):
        if mask[k] and start is None:
            start = t[k - 1]
        elif not mask[k] and start is not None:
            out.append((float(start), float(t[k - 1])))
            start = None
    if start is not None:
        out.append((float(start), float(t[-1])))
    return out


def plot_velocities(result: "RunResult", path: PathLike) -> Path:
    """Writes each robot's linear and angular velocity over time, on stacked axes (PNG).

    The executed command is solid, the preferred command (Pure Pursuit or slot tracker) dashed
    and faint. A strip below them shows, one row per robot, the steps in which its VO planner
    did not pass the preferred command on: light for ``avoiding`` (the best admissible sample),
    dark for ``no_admissible``, ``braking`` or ``invalid_input``. (Shading the velocity axes themselves
    mixes the robots' colours where their intervals overlap.)

    Parameters
    ----------
    result
        A recorded run.
    path
        The PNG to write.

    Returns
    -------
    pathlib.Path
        `path`.
    """
    scene = Scene(result)
    n = len(scene.robots)
    fig = new_figure((8.5, 6.2 + 0.18 * n))
    ax_v, ax_w, ax_s = fig.subplots(3, 1, sharex=True,
                                    gridspec_kw={"height_ratios": [1.0, 1.0, 0.12 + 0.09 * n]})
    # The leader last, so that its line is on top.
    for robot in reversed(scene.robots):
        for ax, executed, preferred in ((ax_v, robot.v, robot.v_preferred), (ax_w, robot.w, robot.w_preferred)):
            # Entry k is the command of the step that ended at t[k].
            ax.plot(scene.t, preferred, color=robot.colour, linestyle="--", linewidth=1.0, alpha=0.55,
                    drawstyle="steps-pre")
            ax.plot(scene.t, executed, color=robot.colour, linewidth=1.4, drawstyle="steps-pre")
    for row, robot in enumerate(scene.robots):
        y = n - 1 - row
        for statuses, alpha in (((1,), 0.45), ((2, 3, 4), 1.0)):
            spans = _intervals(scene.t, np.isin(robot.status, statuses))
            if spans:
                ax_s.broken_barh([(a, b - a) for a, b in spans], (y - 0.35, 0.7), facecolors=robot.colour,
                                 alpha=alpha, linewidth=0)
    ax_s.set_ylim(-0.6, n - 0.4)
    ax_s.set_yticks(range(n), [r.name for r in reversed(scene.robots)], fontsize="small")
    ax_s.tick_params(axis="y", length=0)
    never = not any(np.any(r.status != 0) for r in scene.robots)
    ax_s.set_title("VO planner changed the preferred command" + (": never" if never else ""),
                   fontsize="small", loc="left", pad=3)
    ax_v.set_ylabel("linear velocity v (m/s)")
    ax_w.set_ylabel("angular velocity ω (rad/s)")
    ax_s.set_xlabel("time (s)")
    ax_s.set_xlim(float(scene.t[0]), float(scene.t[-1]))
    for ax in (ax_v, ax_w):
        ax.grid(True, color="0.9", linewidth=0.6)
        ax.axhline(0.0, color="0.5", linewidth=0.6)
    ax_s.grid(True, axis="x", color="0.9", linewidth=0.6)
    robots = [(line_handle(color=r.colour, linewidth=1.4), r.label) for r in scene.robots]
    styles = [(line_handle(color="0.2", linewidth=1.4), "executed command"),
              (line_handle(color="0.2", linestyle="--", alpha=0.55), "preferred command"),
              (patch_handle(facecolor="0.2", alpha=0.45), "avoiding"),
              (patch_handle(facecolor="0.2"), "no admissible sample / braking / invalid input")]
    figure_legend(fig, [robots, styles])
    fig.suptitle(f"{scene.name}: velocities of the robots")
    return save_png(fig, path)
