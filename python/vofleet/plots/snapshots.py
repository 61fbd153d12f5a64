"""Snapshots (Fig. 8, 11, 14): the robots, humans and obstacles at a few instants, one panel each."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Optional, Sequence

from ..figures import PathLike, figure_legend, legend_lines, new_figure, save_png
from .scene import Scene, format_time
from .world_view import WorldView

if TYPE_CHECKING:
    from ..results import RunResult

__all__ = ["plot_snapshots"]


def _panel_layout(n: int, width_m: float, height_m: float) -> tuple[int, int, float]:
    """Rows, columns and scale (inches per metre) that make the panels largest on a page."""
    max_width_in, max_height_in = 12.0, 10.0
    best = (1, n, 0.0)
    best_score = 0.0
    for rows in range(1, n + 1):
        cols = math.ceil(n / rows)
        if (rows - 1) * cols >= n:
            continue
        # Room for titles, tick labels and the legend.
        scale = min((max_width_in - 0.9) / (cols * width_m),
                    (max_height_in - 1.8 - 0.55 * rows) / (rows * height_m))
        # An empty panel wastes a corner of the page: take such a grid only when much larger.
        score = scale * (1.0 if rows * cols == n else 0.8)
        if score > best_score:
            best, best_score = (rows, cols, scale), score
    return best


def plot_snapshots(result: "RunResult", path: PathLike,
                   times: Sequence[Optional[float]] = (10.0, 20.0, None)) -> Path:
    """Writes the robots, humans and obstacles at a few instants, one panel each (PNG).

    Each panel shows the robots as their footprints with a heading tick and their trails so
    far, the slots (eq 5, 6) the followers' controllers tracked as crosses, the humans as discs
    with their paths so far (dashed), the static obstacles in grey and each path follower's
    waypoints (dotted). The panels share their limits (the whole run) and an equal aspect, like
    Fig. 8, 11 and 14.

    A follower's cross is the recording's target at that instant (``target_x``, ``target_y``):
    the slot its controller tracked in the step that ended then, from the leader's pose at the
    start of that step and in the formation's shape of that step (a reshaping formation's
    column in a doorway, not the configured slot). At t = 0, before the first step, there is
    none.

    Parameters
    ----------
    result
        A recorded run.
    path
        The PNG to write.
    times
        The instants (s) to show, one panel each; None is the end of the run. Each is taken
        at the nearest recorded instant (so one past the end shows the end).

    Returns
    -------
    pathlib.Path
        `path`.

    Raises
    ------
    ValueError
        The run was not recorded, `times` is empty or a time is not finite.
    """
    scene = Scene(result)
    times = list(times)
    if not times:
        raise ValueError("plot_snapshots: give at least one time")
    indices = [scene.index_at(t) for t in times]
    x0, x1, y0, y1 = scene.limits()
    rows, cols, scale = _panel_layout(len(indices), x1 - x0, y1 - y0)
    width_in = cols * (x1 - x0) * scale + 0.9
    legend_in = 0.22 * legend_lines(WorldView.legend_shape(scene), 4 if width_in >= 10.0 else 3) + 0.2
    fig = new_figure((width_in, rows * ((y1 - y0) * scale + 0.55) + 0.6 + legend_in))
    axes = fig.subplots(rows, cols, sharex=True, sharey=True, squeeze=False).ravel()
    view = None
    for ax, k in zip(axes, indices):
        view = WorldView(ax, scene)
        view.update(k)
        end = " (end)" if k == scene.instants - 1 else ""
        ax.set_title(f"t = {format_time(float(scene.t[k]))}{end}")
    for ax in axes[len(indices):]:
        ax.set_visible(False)
    for i, ax in enumerate(axes[:len(indices)]):
        row, col = divmod(i, cols)
        if row == rows - 1 or i + cols >= len(indices):
            ax.set_xlabel("x (m)")
        if col == 0:
            ax.set_ylabel("y (m)")
    assert view is not None
    figure_legend(fig, view.legend_rows())
    fig.suptitle(f"{scene.name}: robots, humans and obstacles")
    return save_png(fig, path)
